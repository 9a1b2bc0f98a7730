#pragma once
// A seeded, reproducible realisation of a wave spectrum as N linear components.
//
// Frequencies: all on the lattice omega = n * delta, delta = 2 pi / T_r, with T_r the simulated
// duration, or longer if the band would otherwise give fewer than 4 lattice cells per bin
// (T_r = max(duration, 8 pi N / (omega_max - omega_min))). The band [omega_min, omega_max] is split
// into N equal-width bins of whole lattice cells and each component takes one random lattice
// frequency in its bin. A sum of lattice frequencies repeats with period T_r / gcd(n_i);
// make_realisation enforces gcd(n_i) = 1 (N >= 2), so the fundamental period is exactly T_r >=
// duration and the series never repeats within the run (with equal spacing d omega it would repeat
// after 2 pi / d omega, e.g. 314 s for 100 components over 2 rad/s). Distinct lattice frequencies
// are also orthogonal over T_r, which FFT synthesis uses.
//
// Amplitudes are deterministic, a_i = sqrt(2 S(omega_i) d omega_i), d omega_i the bin width;
// phases are uniform random in [0, 2 pi). (Deterministic amplitudes fix m0 exactly; Tucker,
// Challenor & Carter 1984, Appl. Ocean Res. 6(2), show they understate the variability of wave
// groups over short records: a known trade-off.) Directions (short-crested
// seas): stratified quantiles of the cos-2s distribution, (perm_i + u_i)/N, randomly permuted
// across frequencies (single-summation: one direction per frequency, so the field stays ergodic).
//
// Randomness: one std::mt19937_64 seeded with `seed`, its raw 64-bit output converted to doubles
// by taking the top 53 bits (u = (r >> 11) * 2^-53), in a fixed draw order (frequency offsets,
// phases, then the direction permutation and offsets). The draws are bit-identical on every
// machine; derived values (amplitude, k) go through libm (exp, pow, tanh).
#include <cstddef>
#include <cstdint>
#include <limits>

#include "hydro/wave_components.hpp"
#include "hydro/wave_spectrum.hpp"

namespace icesim::hydro {

struct RealisationParams {
  std::size_t components = 200;  // waves.components
  std::uint64_t seed = 1;        // waves.seed
  double omega_min_rad_s = 0.0;  // waves.omega_min; 0 = automatic, 0.5 omega_p
  double omega_max_rad_s = 0.0;  // waves.omega_max; 0 = automatic, 4 omega_p
  double duration_s = 10800.0;   // simulated duration = repeat period T_r
  double direction_rad = 0.0;    // waves.direction (degrees in files), travel direction
  double spreading_s = std::numeric_limits<double>::infinity();  // waves.spreading_s; inf = off

  void validate() const;  // throws core::InputError naming the key
};

// Uniform double in [0, 1) from the top 53 bits of one mt19937_64 draw.
double unit_uniform(std::uint64_t raw);

WaveComponents make_realisation(const WaveSpectrum& spectrum, const RealisationParams& p,
                                double depth_m, double g_m_s2);

}  // namespace icesim::hydro
