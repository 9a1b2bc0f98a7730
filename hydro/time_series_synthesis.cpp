#include "hydro/time_series_synthesis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "core/errors.hpp"
#include "hydro/fftw_support.hpp"

namespace icesim::hydro {

namespace {

bool is_smooth(std::size_t m) {
  for (std::size_t p : {2u, 3u, 5u, 7u})
    while (m % p == 0) m /= p;
  return m == 1;
}

}  // namespace

ElevationSeries synthesise_elevation(const WaveComponents& c, double x, double y, double t0,
                                     double max_dt) {
  if (c.lattice_index.size() != c.size() || !(c.frequency_step_rad_s > 0.0))
    throw core::InputError(
        "time-series synthesis: the components carry no frequency lattice (use a realisation)");
  if (!(max_dt > 0.0)) throw core::InputError("time-series synthesis: dt must be positive");
  const double period = 2.0 * std::numbers::pi / c.frequency_step_rad_s;
  std::int64_t n_max = 0;
  for (auto n : c.lattice_index) n_max = std::max(n_max, n);
  auto m = static_cast<std::size_t>(std::ceil(period / max_dt));
  m = std::max<std::size_t>(m, static_cast<std::size_t>(2 * n_max + 1));
  if (m % 2 != 0) ++m;
  while (!is_smooth(m)) m += 2;

  const std::size_t nc = m / 2 + 1;
  FftwComplex spec = fftw_complex_buffer(nc);
  FftwReal out = fftw_real_buffer(m);
  for (std::size_t j = 0; j < nc; ++j) spec[j][0] = spec[j][1] = 0.0;
  // eta_j = sum a cos(theta_i - 2 pi n_i j / M), theta_i = k.x + phi - omega t0, is the real
  // backward DFT sum_n X_n e^{+2 pi i n j / M} with X_{n_i} += (a/2) e^{-i theta_i} and its
  // Hermitian mirror (FFTW manual sec. 4.8.3, the c2r definition).
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double theta =
        c.k_rad_m[i] * (x * std::cos(c.direction_rad[i]) + y * std::sin(c.direction_rad[i])) +
        c.phase_rad[i] - c.omega_rad_s[i] * t0;
    const auto n = static_cast<std::size_t>(c.lattice_index[i]);
    spec[n][0] += 0.5 * c.amplitude_m[i] * std::cos(theta);
    spec[n][1] -= 0.5 * c.amplitude_m[i] * std::sin(theta);
  }
  {
    const FftwPlan plan([&] {
      return fftw_plan_dft_c2r_1d(static_cast<int>(m), spec.get(), out.get(), FFTW_ESTIMATE);
    });
    fftw_execute(plan.get());
  }
  ElevationSeries s;
  s.t0_s = t0;
  s.dt_s = period / static_cast<double>(m);
  s.eta_m.assign(out.get(), out.get() + m);
  return s;
}

std::vector<double> direct_elevation(const WaveComponents& c, double x, double y, double t0,
                                     double dt, std::size_t samples) {
  std::vector<double> eta(samples, 0.0);
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double kx =
        c.k_rad_m[i] * (x * std::cos(c.direction_rad[i]) + y * std::sin(c.direction_rad[i])) +
        c.phase_rad[i];
    for (std::size_t j = 0; j < samples; ++j) {
      const double t = t0 + static_cast<double>(j) * dt;
      eta[j] += c.amplitude_m[i] * std::cos(kx - c.omega_rad_s[i] * t);  // Airy eta
    }
  }
  return eta;
}

}  // namespace icesim::hydro
