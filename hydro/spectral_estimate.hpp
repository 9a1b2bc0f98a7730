#pragma once
// Welch power spectral density estimate (Welch 1967, IEEE Trans. Audio Electroacoust. 15(2)):
// Hann-windowed segments with 50 % overlap, mean removed per segment, periodograms averaged.
// One-sided density in m^2 s/rad: S(omega_k) = 2 |X_k|^2 dt / (2 pi sum w_j^2) (factor 1 at
// k = 0 and Nyquist), so that sum S d omega equals the series variance (Parseval).
#include <cstddef>
#include <span>
#include <vector>

namespace icesim::hydro {

struct SpectralEstimate {
  std::vector<double> omega_rad_s;       // k d omega, k = 0..L/2
  std::vector<double> density_m2_s_rad;  // one-sided S(omega)
  double d_omega_rad_s = 0.0;            // 2 pi / (L dt)
  std::size_t segments = 0;

  double m0() const;  // sum S d omega [m^2]
  // sum of S d omega over bins whose centre lies in [lo, hi).
  double band_integral(double omega_lo_rad_s, double omega_hi_rad_s) const;
  double hs_m() const;  // 4 sqrt(m0)
  // 2 pi / omega at the largest bin, refined by a parabola through it and its neighbours.
  double tp_s() const;
};

// segment_length L (even, >= 8, <= series length). Throws core::InputError otherwise.
SpectralEstimate welch_psd(std::span<const double> series, double dt_s, std::size_t segment_length);

// Hs = 4 sqrt(m0) with m0 the sample variance of the series (mean removed).
double hs_from_series(std::span<const double> series);

}  // namespace icesim::hydro
