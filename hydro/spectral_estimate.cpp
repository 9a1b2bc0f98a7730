#include "hydro/spectral_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/errors.hpp"
#include "hydro/fftw_support.hpp"

namespace icesim::hydro {

double SpectralEstimate::m0() const {
  double s = 0.0;
  for (double d : density_m2_s_rad) s += d;
  return s * d_omega_rad_s;
}

double SpectralEstimate::band_integral(double lo, double hi) const {
  double s = 0.0;
  for (std::size_t k = 0; k < omega_rad_s.size(); ++k)
    if (omega_rad_s[k] >= lo && omega_rad_s[k] < hi) s += density_m2_s_rad[k];
  return s * d_omega_rad_s;
}

double SpectralEstimate::hs_m() const { return 4.0 * std::sqrt(m0()); }  // Hs = 4 sqrt(m0)

double SpectralEstimate::tp_s() const {
  if (density_m2_s_rad.size() < 3) return 0.0;
  const auto it = std::max_element(density_m2_s_rad.begin() + 1, density_m2_s_rad.end() - 1);
  const auto k = static_cast<std::size_t>(it - density_m2_s_rad.begin());
  const double ym = density_m2_s_rad[k - 1], y0 = density_m2_s_rad[k], yp = density_m2_s_rad[k + 1];
  const double denom = ym - 2.0 * y0 + yp;
  // Vertex of the parabola through three equally spaced points.
  const double shift = denom != 0.0 ? 0.5 * (ym - yp) / denom : 0.0;
  return 2.0 * std::numbers::pi / (omega_rad_s[k] + shift * d_omega_rad_s);
}

SpectralEstimate welch_psd(std::span<const double> series, double dt, std::size_t seg) {
  if (seg < 8 || seg % 2 != 0 || seg > series.size())
    throw core::InputError("welch: segment length must be even, >= 8 and <= the series length (" +
                           std::to_string(series.size()) + "), got " + std::to_string(seg));
  if (!(dt > 0.0)) throw core::InputError("welch: dt must be positive");
  const std::size_t hop = seg / 2;  // 50 % overlap
  const std::size_t segments = (series.size() - seg) / hop + 1;
  const std::size_t nb = seg / 2 + 1;

  std::vector<double> window(seg);
  double wsum2 = 0.0;
  for (std::size_t j = 0; j < seg; ++j) {
    // Periodic Hann window, w_j = (1 - cos(2 pi j / L)) / 2 (Harris 1978, Proc. IEEE 66(1)).
    window[j] = 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * static_cast<double>(j) /
                                      static_cast<double>(seg)));
    wsum2 += window[j] * window[j];
  }

  FftwReal in = fftw_real_buffer(seg);
  FftwComplex out = fftw_complex_buffer(nb);
  const FftwPlan plan([&] {
    return fftw_plan_dft_r2c_1d(static_cast<int>(seg), in.get(), out.get(), FFTW_ESTIMATE);
  });

  SpectralEstimate e;
  e.segments = segments;
  e.d_omega_rad_s = 2.0 * std::numbers::pi / (static_cast<double>(seg) * dt);
  e.omega_rad_s.resize(nb);
  e.density_m2_s_rad.assign(nb, 0.0);
  for (std::size_t k = 0; k < nb; ++k) e.omega_rad_s[k] = static_cast<double>(k) * e.d_omega_rad_s;

  for (std::size_t s = 0; s < segments; ++s) {
    const double* x = series.data() + s * hop;
    double mean = 0.0;
    for (std::size_t j = 0; j < seg; ++j) mean += x[j];
    mean /= static_cast<double>(seg);
    for (std::size_t j = 0; j < seg; ++j) in[j] = (x[j] - mean) * window[j];
    fftw_execute(plan.get());
    for (std::size_t k = 0; k < nb; ++k)
      e.density_m2_s_rad[k] += out[k][0] * out[k][0] + out[k][1] * out[k][1];
  }
  // One-sided density per rad/s: 2 |X|^2 dt / (2 pi U) averaged over segments, U = sum w^2.
  const double scale = dt / (std::numbers::pi * wsum2 * static_cast<double>(segments));
  for (std::size_t k = 0; k < nb; ++k) {
    const bool edge = k == 0 || k == nb - 1;
    e.density_m2_s_rad[k] *= edge ? 0.5 * scale : scale;
  }
  return e;
}

double hs_from_series(std::span<const double> series) {
  if (series.empty()) return 0.0;
  double mean = 0.0;
  for (double v : series) mean += v;
  mean /= static_cast<double>(series.size());
  double var = 0.0;
  for (double v : series) var += (v - mean) * (v - mean);
  var /= static_cast<double>(series.size());
  return 4.0 * std::sqrt(var);  // Hs = 4 sqrt(m0)
}

}  // namespace icesim::hydro
