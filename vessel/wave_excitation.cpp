#include "vessel/wave_excitation.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"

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

std::complex<double> WaveExcitation::transfer(int dof, double w, double beta) const {
  const bool negative = w < 0;
  w = std::abs(w);
  const std::size_t nw = omega_table_.size(), nb = heading_table_.size();
  // Frequency bracket
  std::size_t i0 = 0, i1 = 0;
  double fw = 0.0;
  if (w > omega_table_.back()) return 0.0;
  if (w <= omega_table_.front()) {
    i0 = i1 = 0;
  } else {
    i1 = static_cast<std::size_t>(std::upper_bound(omega_table_.begin(), omega_table_.end(), w) -
                                  omega_table_.begin());
    if (i1 >= nw) i1 = nw - 1;
    i0 = i1 - 1;
    fw = (w - omega_table_[i0]) / (omega_table_[i1] - omega_table_[i0]);
  }
  // Heading bracket
  double sign = 1.0;
  double b = beta - heading_table_.front();
  b = b - kTwoPi * std::floor(b / kTwoPi) + heading_table_.front();  // [lo, lo + 2 pi)
  if (symmetric_) {
    b = std::remainder(beta, kTwoPi);  // [-pi, pi]
    if (b < 0) {
      b = -b;
      if (kAntisymmetric[dof]) sign = -1.0;
    }
  }
  std::size_t j0 = 0, j1 = 0;
  double fb = 0.0;
  if (nb > 1) {
    const double lo = heading_table_.front(), hi = heading_table_.back();
    if (b >= hi) {
      if (periodic_ && hi - lo < kTwoPi - 1e-9) {
        j0 = nb - 1;
        j1 = 0;
        fb = (b - hi) / (lo + kTwoPi - hi);
      } else {
        j0 = j1 = nb - 1;
      }
    } else if (b <= lo) {
      j0 = j1 = 0;
    } else {
      j1 = static_cast<std::size_t>(
          std::upper_bound(heading_table_.begin(), heading_table_.end(), b) -
          heading_table_.begin());
      j0 = j1 - 1;
      fb = (b - heading_table_[j0]) / (heading_table_[j1] - heading_table_[j0]);
    }
  }
  auto at = [&](std::size_t iw, std::size_t ib) {
    return x_[(static_cast<std::size_t>(dof) * nw + iw) * nb + ib];
  };
  // Bilinear interpolation in (w, beta)
  const std::complex<double> v = (1 - fw) * ((1 - fb) * at(i0, j0) + fb * at(i0, j1)) +
                                 fw * ((1 - fb) * at(i1, j0) + fb * at(i1, j1));
  return negative ? sign * std::conj(v) : sign * v;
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
    const std::complex<double> e =
        amplitude_[m] * std::complex<double>(std::cos(arg), std::sin(arg));
    eta += e.real();
    for (int i = 0; i < 6; ++i) f[i] += (transfer(i, we, beta) * e).real();
  }
  if (elevation) *elevation = eta;
  return f;
}

}  // namespace icesim::vessel
