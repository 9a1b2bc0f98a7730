#include "hydro/sea_state.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "core/errors.hpp"

namespace icesim::hydro {

namespace {

[[noreturn]] void fail(const std::string& key, const std::string& expected, double got) {
  std::ostringstream os;
  os << key << ": expected " << expected << ", got " << got;
  throw core::InputError(os.str());
}

// Sum of the per-component kinematics at one point; Deep selects exp(k z) profiles.
struct Sums {
  double u = 0, v = 0, w = 0, ax = 0, ay = 0, az = 0, p = 0;
};

}  // namespace

void SeaEnvironment::validate() const {
  if (std::isnan(depth_m) || !(depth_m > 0.0)) fail("water.depth", "a positive number", depth_m);
  if (!(density_kg_m3 > 0.0) || !std::isfinite(density_kg_m3))
    fail("water.density", "a positive number", density_kg_m3);
  if (!(gravity_m_s2 > 0.0) || !std::isfinite(gravity_m_s2))
    fail("water.gravity", "a positive number", gravity_m_s2);
  if (!current_m_s.allFinite()) throw core::InputError("current.velocity: expected finite values");
}

SeaState::SeaState(const SeaEnvironment& env) : env_(env) {
  env_.validate();
  precompute();
}

SeaState::SeaState(const WaveSpectrumParams& spectrum, const RealisationParams& realisation,
                   const SeaEnvironment& env)
    : env_(env) {
  env_.validate();
  components_ =
      make_realisation(WaveSpectrum(spectrum), realisation, env_.depth_m, env_.gravity_m_s2);
  precompute();
}

SeaState::SeaState(WaveComponents components, const SeaEnvironment& env)
    : env_(env), components_(std::move(components)) {
  env_.validate();
  components_.validate();
  precompute();
}

void SeaState::precompute() {
  const std::size_t n = components_.size();
  for (auto* v : {&kx_, &ky_, &k_, &omega_, &phase_, &cos_dir_, &sin_dir_, &a_, &a_omega_,
                  &a_omega2_, &rho_g_a_, &inv_sinh_, &inv_cosh_})
    v->resize(n);
  amplitude_sum_ = 0.0;
  const double h = env_.depth_m;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = components_.amplitude_m[i];
    const double w = components_.omega_rad_s[i];
    const double k = components_.k_rad_m[i];
    cos_dir_[i] = std::cos(components_.direction_rad[i]);
    sin_dir_[i] = std::sin(components_.direction_rad[i]);
    kx_[i] = k * cos_dir_[i];
    ky_[i] = k * sin_dir_[i];
    k_[i] = k;
    omega_[i] = w;
    phase_[i] = components_.phase_rad[i];
    a_[i] = a;
    a_omega_[i] = a * w;
    a_omega2_[i] = a * w * w;
    rho_g_a_[i] = env_.density_kg_m3 * env_.gravity_m_s2 * a;
    // cosh k(z+h)/sinh kh = (e^kz + e^-k(z+2h)) / (1 - e^-2kh), and likewise for the others:
    // the exponent form never overflows (z >= -h) and tends to e^kz in deep water.
    const double e2 = std::isinf(h) ? 0.0 : std::exp(-2.0 * k * h);
    inv_sinh_[i] = 1.0 / (1.0 - e2);
    inv_cosh_[i] = 1.0 / (1.0 + e2);
    amplitude_sum_ += a;
  }
}

double SeaState::eta_at(double t, double x, double y) const {
  double eta = 0.0;
  const std::size_t n = a_.size();
  for (std::size_t i = 0; i < n; ++i)
    eta += a_[i] * std::cos(kx_[i] * x + ky_[i] * y - omega_[i] * t + phase_[i]);  // Airy eta
  return eta;
}

void SeaState::elevation(double t, std::span<const double> x, std::span<const double> y,
                         std::span<double> eta) const {
  if (x.size() != y.size() || x.size() != eta.size())
    throw core::RunError("SeaState::elevation: x, y and eta differ in length");
  for (std::size_t p = 0; p < x.size(); ++p) eta[p] = eta_at(t, x[p], y[p]);
}

void SeaState::kinematics(double t, std::span<const double> x, std::span<const double> y,
                          std::span<const double> z, std::span<double> u, std::span<double> v,
                          std::span<double> w, std::span<double> ax, std::span<double> ay,
                          std::span<double> az, std::span<double> p_dyn) const {
  const std::size_t m = x.size();
  if (y.size() != m || z.size() != m || u.size() != m || v.size() != m || w.size() != m ||
      ax.size() != m || ay.size() != m || az.size() != m || p_dyn.size() != m)
    throw core::RunError("SeaState::kinematics: point and output spans differ in length");
  const double h = env_.depth_m;
  const bool deep = std::isinf(h);
  const bool wheeler = env_.stretching == Stretching::wheeler;
  const std::size_t n = a_.size();
  const core::Vec3& cur = env_.current_m_s;

  // Points outer, components inner: each point's sums stay in registers and the component
  // arrays stream contiguously (measured faster than the transposed order in bench_sea_state).
  for (std::size_t p = 0; p < m; ++p) {
    const double xp = x[p];
    const double yp = y[p];
    double zp = deep ? z[p] : std::max(z[p], -h);  // below the seabed: values at the seabed
    // The elevation is needed for stretching and for points that may lie above the surface.
    const bool need_eta = wheeler || zp > -amplitude_sum_;
    const double eta = need_eta ? eta_at(t, xp, yp) : 0.0;
    if (zp > eta) zp = eta;  // above the surface: values at the surface
    double ze = zp;
    if (wheeler) {
      // Wheeler (1970): z' = h (z - eta)/(h + eta); deep-water limit z - eta.
      ze = deep ? zp - eta : (h + eta > 0.0 ? h * (zp - eta) / (h + eta) : -h);
    }
    Sums s;
    for (std::size_t i = 0; i < n; ++i) {
      const double psi = kx_[i] * xp + ky_[i] * yp - omega_[i] * t + phase_[i];
      const double c = std::cos(psi);
      const double sn = std::sin(psi);
      const double ep = std::exp(k_[i] * ze);
      const double em = deep ? 0.0 : std::exp(-k_[i] * (ze + 2.0 * h));
      const double ch = (ep + em) * inv_sinh_[i];  // cosh k(z+h) / sinh kh
      const double sh = (ep - em) * inv_sinh_[i];  // sinh k(z+h) / sinh kh
      const double pr = (ep + em) * inv_cosh_[i];  // cosh k(z+h) / cosh kh
      const double uh = a_omega_[i] * ch * c;
      const double ah = a_omega2_[i] * ch * sn;
      s.u += uh * cos_dir_[i];
      s.v += uh * sin_dir_[i];
      s.w += a_omega_[i] * sh * sn;
      s.ax += ah * cos_dir_[i];
      s.ay += ah * sin_dir_[i];
      s.az -= a_omega2_[i] * sh * c;
      s.p += rho_g_a_[i] * pr * c;
    }
    u[p] = s.u + cur.x();
    v[p] = s.v + cur.y();
    w[p] = s.w + cur.z();
    ax[p] = s.ax;
    ay[p] = s.ay;
    az[p] = s.az;
    p_dyn[p] = s.p;
  }
}

PointKinematics SeaState::kinematics_at(double t, const core::Vec3& point) const {
  PointKinematics k;
  double u, v, w, ax, ay, az, p;
  auto one = [](const double& d) { return std::span<const double>(&d, 1); };
  auto out = [](double& d) { return std::span<double>(&d, 1); };
  kinematics(t, one(point.x()), one(point.y()), one(point.z()), out(u), out(v), out(w), out(ax),
             out(ay), out(az), out(p));
  k.velocity_m_s = {u, v, w};
  k.acceleration_m_s2 = {ax, ay, az};
  k.dynamic_pressure_pa = p;
  return k;
}

}  // namespace icesim::hydro
