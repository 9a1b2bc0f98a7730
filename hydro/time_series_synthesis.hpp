#pragma once
// FFT synthesis of the wave elevation at one point on a regular time grid: one inverse real FFT
// (FFTW c2r) in place of N cosines per sample. Exact (to rounding) for components on a frequency
// lattice omega_i = n_i delta, as make_realisation produces: the series then has period
// T_r = 2 pi / delta and the grid is dt = T_r / M.
#include <cstddef>
#include <vector>

#include "hydro/wave_components.hpp"

namespace icesim::hydro {

struct ElevationSeries {
  double t0_s = 0.0;
  double dt_s = 0.0;
  std::vector<double> eta_m;  // eta(t0 + j dt), j = 0..M-1, one full period T_r = M dt
};

// Smallest M = 2^a 3^b 5^c 7^d (fast FFT sizes) with T_r / M <= max_dt_s and M > 2 max(n_i)
// (all components below the Nyquist frequency). Throws core::InputError if the components carry
// no lattice or max_dt_s <= 0.
ElevationSeries synthesise_elevation(const WaveComponents& c, double x_m, double y_m, double t0_s,
                                     double max_dt_s);

// The same series by the direct sum of cosines (the reference FFT synthesis must agree with).
std::vector<double> direct_elevation(const WaveComponents& c, double x_m, double y_m, double t0_s,
                                     double dt_s, std::size_t samples);

}  // namespace icesim::hydro
