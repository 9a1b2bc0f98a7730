#include "hydro/sea_state.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <utility>

#include "core/errors.hpp"
#include "core/sin_cos.hpp"

namespace icesim::hydro {

namespace {

[[noreturn]] void fail(const std::string& key, const std::string& expected, double got) {
  std::ostringstream os;
  os << key << ": expected " << expected << ", got " << got;
  throw core::InputError(os.str());
}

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
                  &a_omega2_, &rho_g_a_, &inv_sinh_, &inv_cosh_, &exp_2kh_})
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
    exp_2kh_[i] = e2;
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
  kinematics_with_elevation(t, x, y, z, u, v, w, ax, ay, az, p_dyn, {});
}

void SeaState::kinematics_with_elevation(double t, std::span<const double> x,
                                         std::span<const double> y, std::span<const double> z,
                                         std::span<double> u, std::span<double> v,
                                         std::span<double> w, std::span<double> ax,
                                         std::span<double> ay, std::span<double> az,
                                         std::span<double> p_dyn, std::span<double> eta) const {
  const std::size_t m = x.size();
  if (y.size() != m || z.size() != m || u.size() != m || v.size() != m || w.size() != m ||
      ax.size() != m || ay.size() != m || az.size() != m || p_dyn.size() != m ||
      (!eta.empty() && eta.size() != m))
    throw core::RunError("SeaState::kinematics: point and output spans differ in length");
  if (std::isinf(env_.depth_m))
    kinematics_chunks<true>(t, x, y, z, u, v, w, ax, ay, az, p_dyn, eta);
  else
    kinematics_chunks<false>(t, x, y, z, u, v, w, ax, ay, az, p_dyn, eta);
}

// Points are processed in chunks of chunk_points with the components outer and the chunk's
// points inner: bench_sea_state measured this order ~1.3x faster than points outer (busy shared
// machine, so roughly), the inner loop is branch-free, and the stack chunk needs no allocation.
// Each component's cos/sin is computed once per point: the elevation pass (needed for stretching,
// for points near the surface and for eta_out) keeps them in a per-thread cache that the
// kinematics pass reads; and e^-k(z+2h) = e^-2kh / e^kz costs a division instead of a second exp.
template <bool Deep>
void SeaState::kinematics_chunks(double t, std::span<const double> x, std::span<const double> y,
                                 std::span<const double> z, std::span<double> u,
                                 std::span<double> v, std::span<double> w, std::span<double> ax,
                                 std::span<double> ay, std::span<double> az,
                                 std::span<double> p_dyn, std::span<double> eta_out) const {
  constexpr std::size_t chunk_points = 128;
  const double h = env_.depth_m;
  const bool wheeler = env_.stretching == Stretching::wheeler;
  const std::size_t n = a_.size();
  const std::size_t m = x.size();
  const core::Vec3& cur = env_.current_m_s;
  thread_local std::vector<double> cache;
  if (cache.size() < 2 * n * chunk_points) cache.resize(2 * n * chunk_points);
  double* cc = cache.data();
  double* cs = cache.data() + n * chunk_points;
  std::array<double, chunk_points> eta{}, ze{}, su{}, sv{}, sw{}, sax{}, say{}, saz{}, sp{};

  for (std::size_t p0 = 0; p0 < m; p0 += chunk_points) {
    const std::size_t q = std::min(chunk_points, m - p0);
    const double* xp = x.data() + p0;
    const double* yp = y.data() + p0;
    bool need_eta = wheeler || !eta_out.empty();
    for (std::size_t j = 0; j < q; ++j) {
      ze[j] = Deep ? z[p0 + j] : std::max(z[p0 + j], -h);  // below the bed: the bed values
      need_eta = need_eta || ze[j] > -amplitude_sum_;
      eta[j] = 0.0;
    }
    if (need_eta) {
      for (std::size_t i = 0; i < n; ++i) {
        const double kx = kx_[i], ky = ky_[i], ph = phase_[i] - omega_[i] * t, a = a_[i];
        double* ci = cc + i * chunk_points;
        double* si = cs + i * chunk_points;
        for (std::size_t j = 0; j < q; ++j) {
          const double psi = kx * xp[j] + ky * yp[j] + ph;
          core::sin_cos(psi, si[j], ci[j]);
          eta[j] += a * ci[j];  // Airy eta
        }
      }
    }
    for (std::size_t j = 0; j < q; ++j) {
      const double zp = std::min(ze[j], eta[j]);  // above the surface: the surface values
      if (wheeler) {
        // Wheeler (1970): z' = h (z - eta)/(h + eta); deep-water limit z - eta.
        ze[j] = Deep ? zp - eta[j] : (h + eta[j] > 0.0 ? h * (zp - eta[j]) / (h + eta[j]) : -h);
      } else {
        ze[j] = zp;
      }
      su[j] = sv[j] = sw[j] = sax[j] = say[j] = saz[j] = sp[j] = 0.0;
    }
    for (std::size_t i = 0; i < n; ++i) {
      const double kx = kx_[i], ky = ky_[i], k = k_[i], ph = phase_[i] - omega_[i] * t;
      const double aw = a_omega_[i], aw2 = a_omega2_[i], rga = rho_g_a_[i], e2 = exp_2kh_[i];
      const double is = inv_sinh_[i], ic = inv_cosh_[i], cd = cos_dir_[i], sd = sin_dir_[i];
      const double* ci = cc + i * chunk_points;
      const double* si = cs + i * chunk_points;
      for (std::size_t j = 0; j < q; ++j) {
        double c, sn;
        if (need_eta) {
          c = ci[j];
          sn = si[j];
        } else {
          const double psi = kx * xp[j] + ky * yp[j] + ph;
          core::sin_cos(psi, sn, c);
        }
        const double ep = std::exp(k * ze[j]);
        // e^-k(z+2h); e^kz underflows only where e^-2kh already has (kh > ~372), then 0.
        const double em = Deep || e2 == 0.0 ? 0.0 : e2 / ep;
        const double ch = (ep + em) * is;  // cosh k(z+h) / sinh kh
        const double sh = (ep - em) * is;  // sinh k(z+h) / sinh kh
        const double pr = (ep + em) * ic;  // cosh k(z+h) / cosh kh
        const double uh = aw * ch * c;
        const double ah = aw2 * ch * sn;
        su[j] += uh * cd;
        sv[j] += uh * sd;
        sw[j] += aw * sh * sn;
        sax[j] += ah * cd;
        say[j] += ah * sd;
        saz[j] -= aw2 * sh * c;
        sp[j] += rga * pr * c;
      }
    }
    for (std::size_t j = 0; j < q; ++j) {
      u[p0 + j] = su[j] + cur.x();
      v[p0 + j] = sv[j] + cur.y();
      w[p0 + j] = sw[j] + cur.z();
      ax[p0 + j] = sax[j];
      ay[p0 + j] = say[j];
      az[p0 + j] = saz[j];
      p_dyn[p0 + j] = sp[j];
      if (!eta_out.empty()) eta_out[p0 + j] = eta[j];
    }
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

namespace icesim::hydro {

void SeaState::surface_patch(double t, std::span<const double> x, std::span<const double> y,
                             std::span<const double> z, const PatchKinematics& out) const {
  const std::size_t m = x.size();
  for (const std::span<double>* s :
       {&out.eta, &out.eta_x, &out.eta_y, &out.u, &out.v, &out.w, &out.ax, &out.ay, &out.az,
        &out.fax, &out.fay, &out.faz, &out.daz_dx, &out.daz_dy})
    if (s->size() != m)
      throw core::RunError("SeaState::surface_patch: point and output spans differ in length");
  if (y.size() != m || z.size() != m)
    throw core::RunError("SeaState::surface_patch: point and output spans differ in length");
  const std::size_t nw = m * a_.size();
  if ((!out.area_weight.empty() && out.area_weight.size() != nw) ||
      (!out.slope_weight.empty() && out.slope_weight.size() != nw))
    throw core::RunError("SeaState::surface_patch: weights are not points x components");
  if (std::isinf(env_.depth_m))
    surface_patch_chunks<true>(t, x, y, z, out);
  else
    surface_patch_chunks<false>(t, x, y, z, out);
}

// Same formulas and stretching as kinematics_chunks (Airy; DNV-RP-C205 Table 3-1), plus
//   d eta / dx = -sum a k_x sin psi,   d a_z / dx = sum a omega^2 (sinh../sinh kh) k_x sin psi,
// with the cos/sin of each component computed once: the first pass (elevation and slope) keeps
// them in a per-thread cache that the second pass (kinematics at the stretched depth) reads.
template <bool Deep>
void SeaState::surface_patch_chunks(double t, std::span<const double> x, std::span<const double> y,
                                    std::span<const double> z, const PatchKinematics& out) const {
  constexpr std::size_t chunk_points = 64;
  const double h = env_.depth_m;
  const bool wheeler = env_.stretching == Stretching::wheeler;
  const std::size_t n = a_.size();
  const std::size_t m = x.size();
  const core::Vec3& cur = env_.current_m_s;
  thread_local std::vector<double> cache;
  if (cache.size() < 2 * n * chunk_points) cache.resize(2 * n * chunk_points);
  double* cc = cache.data();
  double* cs = cache.data() + n * chunk_points;
  std::array<double, chunk_points> eta{}, ex{}, ey{}, ze{}, su{}, sv{}, sw{}, sax{}, say{}, saz{},
      sdx{}, sdy{}, fax{}, fay{}, faz{};
  const bool weighted = !out.area_weight.empty() || !out.slope_weight.empty();
  const auto weight = [n](std::span<const double> w, std::size_t p, std::size_t i) {
    return w.empty() ? 1.0 : w[p * n + i];
  };

  for (std::size_t p0 = 0; p0 < m; p0 += chunk_points) {
    const std::size_t q = std::min(chunk_points, m - p0);
    const double* xp = x.data() + p0;
    const double* yp = y.data() + p0;
    for (std::size_t j = 0; j < q; ++j) eta[j] = ex[j] = ey[j] = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double kx = kx_[i], ky = ky_[i], ph = phase_[i] - omega_[i] * t, a = a_[i];
      double* ci = cc + i * chunk_points;
      double* si = cs + i * chunk_points;
      for (std::size_t j = 0; j < q; ++j) {
        const double psi = kx * xp[j] + ky * yp[j] + ph;
        double c, sn;
        core::sin_cos(psi, sn, c);
        ci[j] = c;
        si[j] = sn;
        const double wa = weighted ? weight(out.area_weight, p0 + j, i) : 1.0;
        const double ws = weighted ? weight(out.slope_weight, p0 + j, i) : 1.0;
        eta[j] += wa * a * c;  // Airy eta
        ex[j] -= ws * a * kx * sn;
        ey[j] -= ws * a * ky * sn;
      }
    }
    for (std::size_t j = 0; j < q; ++j) {
      const double zb = Deep ? z[p0 + j] : std::max(z[p0 + j], -h);  // below the bed: the bed
      const double zp = std::min(zb, eta[j]);  // above the surface: the surface values
      if (wheeler)                             // Wheeler (1970), as kinematics_chunks
        ze[j] = Deep ? zp - eta[j] : (h + eta[j] > 0.0 ? h * (zp - eta[j]) / (h + eta[j]) : -h);
      else
        ze[j] = zp;
      su[j] = sv[j] = sw[j] = sax[j] = say[j] = saz[j] = sdx[j] = sdy[j] = 0.0;
      fax[j] = fay[j] = faz[j] = 0.0;
    }
    for (std::size_t i = 0; i < n; ++i) {
      const double kx = kx_[i], ky = ky_[i], k = k_[i];
      const double aw = a_omega_[i], aw2 = a_omega2_[i];
      const double is = inv_sinh_[i], cd = cos_dir_[i], sd = sin_dir_[i];
      const double* ci = cc + i * chunk_points;
      const double* si = cs + i * chunk_points;
      for (std::size_t j = 0; j < q; ++j) {
        const double c = ci[j], sn = si[j];
        const double ep = std::exp(k * ze[j]);
        // e^-k(z+2h) = e^-2kh / e^kz, as kinematics_chunks.
        const double em = Deep || exp_2kh_[i] == 0.0 ? 0.0 : exp_2kh_[i] / ep;
        const double ch = (ep + em) * is;  // cosh k(z+h) / sinh kh
        const double sh = (ep - em) * is;  // sinh k(z+h) / sinh kh
        const double uh = aw * ch * c;
        const double ah = aw2 * ch * sn;
        const double vs = aw2 * sh * sn;
        const double wa = weighted ? weight(out.area_weight, p0 + j, i) : 1.0;
        const double ws = weighted ? weight(out.slope_weight, p0 + j, i) : 1.0;
        su[j] += uh * cd;
        sv[j] += uh * sd;
        sw[j] += aw * sh * sn;
        sax[j] += ah * cd;
        say[j] += ah * sd;
        saz[j] -= aw2 * sh * c;
        fax[j] += wa * ah * cd;
        fay[j] += wa * ah * sd;
        faz[j] -= wa * aw2 * sh * c;
        sdx[j] += ws * vs * kx;
        sdy[j] += ws * vs * ky;
      }
    }
    for (std::size_t j = 0; j < q; ++j) {
      out.eta[p0 + j] = eta[j];
      out.eta_x[p0 + j] = ex[j];
      out.eta_y[p0 + j] = ey[j];
      out.u[p0 + j] = su[j] + cur.x();
      out.v[p0 + j] = sv[j] + cur.y();
      out.w[p0 + j] = sw[j] + cur.z();
      out.ax[p0 + j] = sax[j];
      out.ay[p0 + j] = say[j];
      out.az[p0 + j] = saz[j];
      out.fax[p0 + j] = fax[j];
      out.fay[p0 + j] = fay[j];
      out.faz[p0 + j] = faz[j];
      out.daz_dx[p0 + j] = sdx[j];
      out.daz_dy[p0 + j] = sdy[j];
    }
  }
}

}  // namespace icesim::hydro
