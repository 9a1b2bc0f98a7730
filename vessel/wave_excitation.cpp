#include "vessel/wave_excitation.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"
#include "core/sin_cos.hpp"

namespace icesim::vessel {

namespace {
constexpr double kTwoPi = 2.0 * M_PI;
// DOFs whose excitation changes sign when the wave comes from the other side.
constexpr bool kAntisymmetric[6] = {false, true, false, true, false, true};
}  // namespace

WaveExcitation::WaveExcitation(const hydro::HydroDatabase& db, const hydro::WaveComponents& c) {
  if (c.size() == 0) return;
  if (db.num_headings() == 0 || db.excitation.empty())
    throw core::InputError("vessel.database: has no wave excitation but the sea has waves");
  omega_table_ = db.omega_rad_s;
  heading_table_ = db.heading_rad;
  x_ = db.excitation;
  // A forward-speed database (strip theory at U) tabulates X by the wave frequency.
  by_wave_frequency_ = db.forward_speed_m_s > 0.0;
  const double lo = heading_table_.front(), hi = heading_table_.back();
  symmetric_ = lo >= -1e-9 && hi <= M_PI + 1e-9;
  periodic_ = !symmetric_ || (hi - lo) >= kTwoPi - 1e-9;
  if (symmetric_ && periodic_) symmetric_ = false;
  amplitude_ = c.amplitude_m;
  omega_ = c.omega_rad_s;
  k_ = c.k_rad_m;
  dir_ = c.direction_rad;
  phase_ = c.phase_rad;
  cos_dir_.resize(c.size());
  sin_dir_.resize(c.size());
  for (std::size_t m = 0; m < c.size(); ++m) {
    cos_dir_[m] = std::cos(dir_[m]);
    sin_dir_[m] = std::sin(dir_[m]);
  }
}

WaveExcitation::Bracket WaveExcitation::bracket(double w, double beta) const {
  Bracket k;
  k.negative = w < 0;
  w = std::abs(w);
  const std::size_t nw = omega_table_.size(), nb = heading_table_.size();
  if (w > omega_table_.back()) {
    k.zero = true;
    return k;
  }
  if (w > omega_table_.front()) {
    k.i1 = static_cast<std::size_t>(std::upper_bound(omega_table_.begin(), omega_table_.end(), w) -
                                    omega_table_.begin());
    if (k.i1 >= nw) k.i1 = nw - 1;
    k.i0 = k.i1 - 1;
    k.fw = (w - omega_table_[k.i0]) / (omega_table_[k.i1] - omega_table_[k.i0]);
  }
  double b = beta - heading_table_.front();
  b = b - kTwoPi * std::floor(b / kTwoPi) + heading_table_.front();  // [lo, lo + 2 pi)
  if (symmetric_) {
    b = std::remainder(beta, kTwoPi);  // [-pi, pi]
    if (b < 0) {
      b = -b;
      k.mirrored = true;
    }
  }
  if (nb > 1) {
    const double lo = heading_table_.front(), hi = heading_table_.back();
    if (b >= hi) {
      if (periodic_ && hi - lo < kTwoPi - 1e-9) {
        k.j0 = nb - 1;
        k.j1 = 0;
        k.fb = (b - hi) / (lo + kTwoPi - hi);
      } else {
        k.j0 = k.j1 = nb - 1;
      }
    } else if (b > lo) {
      k.j1 = static_cast<std::size_t>(
          std::upper_bound(heading_table_.begin(), heading_table_.end(), b) -
          heading_table_.begin());
      k.j0 = k.j1 - 1;
      k.fb = (b - heading_table_[k.j0]) / (heading_table_[k.j1] - heading_table_[k.j0]);
    }
  }
  return k;
}

std::complex<double> WaveExcitation::interpolate(int dof, const Bracket& k) const {
  if (k.zero) return 0.0;
  const std::size_t nw = omega_table_.size(), nb = heading_table_.size();
  auto at = [&](std::size_t iw, std::size_t ib) {
    return x_[(static_cast<std::size_t>(dof) * nw + iw) * nb + ib];
  };
  // Bilinear interpolation in (w, beta)
  const std::complex<double> v =
      (1 - k.fw) * ((1 - k.fb) * at(k.i0, k.j0) + k.fb * at(k.i0, k.j1)) +
      k.fw * ((1 - k.fb) * at(k.i1, k.j0) + k.fb * at(k.i1, k.j1));
  const double sign = k.mirrored && kAntisymmetric[dof] ? -1.0 : 1.0;
  return k.negative ? sign * std::conj(v) : sign * v;
}

std::complex<double> WaveExcitation::transfer(int dof, double w, double beta) const {
  return interpolate(dof, bracket(w, beta));
}

core::Vec6 WaveExcitation::force(double t, double x, double y, double psi, double u,
                                 double* elevation) const {
  core::Vec6 f = core::Vec6::Zero();
  double eta = 0.0;
  for (std::size_t m = 0; m < amplitude_.size(); ++m) {
    const double beta = dir_[m] - psi;
    const double we = omega_[m] - k_[m] * u * std::cos(beta);  // encounter frequency
    // Incident-wave phase at the ship: a cos(w t - k.x - phi) = Re{a exp(j arg)}
    const double arg = omega_[m] * t - k_[m] * (x * cos_dir_[m] + y * sin_dir_[m]) - phase_[m];
    double sin_arg, cos_arg;
    core::sin_cos(arg, sin_arg, cos_arg);
    const std::complex<double> e = amplitude_[m] * std::complex<double>(cos_arg, sin_arg);
    eta += e.real();
    // One table search per component, shared by the DOFs.
    const Bracket k = bracket(by_wave_frequency_ ? omega_[m] : we, beta);
    if (k.zero) continue;
    for (int i = 0; i < 6; ++i) f[i] += (interpolate(i, k) * e).real();
  }
  if (elevation) *elevation = eta;
  return f;
}

}  // namespace icesim::vessel
