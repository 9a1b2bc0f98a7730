// Verification of the seeded realisation, FFT synthesis, Welch estimate and cos-2s spreading.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <numbers>
#include <numeric>
#include <random>
#include <vector>

#include "core/errors.hpp"
#include "hydro/directional_spreading.hpp"
#include "hydro/gauss_legendre.hpp"
#include "hydro/sea_state.hpp"
#include "hydro/spectral_estimate.hpp"
#include "hydro/time_series_synthesis.hpp"
#include "hydro/wave_realisation.hpp"

using namespace icesim::hydro;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double g = 9.80665;
constexpr double pi = std::numbers::pi;

WaveSpectrumParams spectrum_params() {
  WaveSpectrumParams p;
  p.hs_m = 3.0;
  p.period_s = 10.0;
  p.gamma = 3.3;
  return p;
}

// The 3-hour case: 200 components, deterministic amplitudes, long-crested.
RealisationParams three_hours(std::uint64_t seed) {
  RealisationParams r;
  r.components = 200;
  r.seed = seed;
  r.duration_s = 10800.0;
  return r;
}

}  // namespace

TEST(Realisation, UnitUniformUsesTheTop53Bits) {
  EXPECT_EQ(unit_uniform(0), 0.0);
  EXPECT_EQ(unit_uniform(~std::uint64_t{0}), 1.0 - 0x1.0p-53);
  EXPECT_EQ(unit_uniform(std::uint64_t{1} << 63), 0.5);
  EXPECT_EQ(unit_uniform(2047), 0.0);  // the low 11 bits are discarded
}

// Same seed: bit-identical components and FFT series. Different seed: different ones. The draw
// order is the documented one (N frequency offsets, then N phases), pinned against an
// independent engine, so any machine with a standard mt19937_64 gives the same phases.
TEST(Realisation, SeedReproducesComponentsAndSeriesBitForBit) {
  const WaveSpectrum spec(spectrum_params());
  const WaveComponents a = make_realisation(spec, three_hours(2026), inf, g);
  const WaveComponents b = make_realisation(spec, three_hours(2026), inf, g);
  const WaveComponents c = make_realisation(spec, three_hours(2027), inf, g);
  EXPECT_EQ(a.lattice_index, b.lattice_index);
  EXPECT_EQ(a.amplitude_m, b.amplitude_m);
  EXPECT_EQ(a.omega_rad_s, b.omega_rad_s);
  EXPECT_EQ(a.k_rad_m, b.k_rad_m);
  EXPECT_EQ(a.direction_rad, b.direction_rad);
  EXPECT_EQ(a.phase_rad, b.phase_rad);
  EXPECT_NE(a.phase_rad, c.phase_rad);
  EXPECT_NE(a.lattice_index, c.lattice_index);

  std::mt19937_64 rng(2026);
  for (int i = 0; i < 200; ++i) rng();  // the frequency offsets
  for (std::size_t i = 0; i < 200; ++i) EXPECT_EQ(a.phase_rad[i], 2.0 * pi * unit_uniform(rng()));

  const ElevationSeries sa = synthesise_elevation(a, 10.0, 5.0, 0.0, 0.25);
  const ElevationSeries sb = synthesise_elevation(b, 10.0, 5.0, 0.0, 0.25);
  const ElevationSeries sc = synthesise_elevation(c, 10.0, 5.0, 0.0, 0.25);
  EXPECT_EQ(sa.eta_m, sb.eta_m);
  EXPECT_NE(sa.eta_m, sc.eta_m);
}

// Frequencies: on the lattice 2 pi n / T, one per documented bin, all distinct, gcd(n) = 1, so
// the fundamental period is the full duration: the series does not repeat at T/2, T/3, T/5
// (every shorter period of a lattice sum is T/p for a prime p dividing gcd(n)).
TEST(Realisation, FrequenciesDoNotRepeatWithinTheDuration) {
  const WaveSpectrum spec(spectrum_params());
  const RealisationParams rp = three_hours(11);
  const WaveComponents c = make_realisation(spec, rp, inf, g);
  const double delta = 2.0 * pi / rp.duration_s;
  EXPECT_EQ(c.frequency_step_rad_s, delta);
  const double wp = spec.peak_frequency_rad_s();
  const auto n_lo = static_cast<std::int64_t>(std::ceil(0.5 * wp / delta));
  const auto n_hi = static_cast<std::int64_t>(std::floor(4.0 * wp / delta));
  const std::int64_t cells = n_hi - n_lo + 1, n = 200;
  std::int64_t gcd_all = 0;
  for (std::int64_t i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    EXPECT_GE(c.lattice_index[ui], n_lo + i * cells / n);
    EXPECT_LT(c.lattice_index[ui], n_lo + (i + 1) * cells / n);
    EXPECT_EQ(c.omega_rad_s[ui], static_cast<double>(c.lattice_index[ui]) * delta);
    gcd_all = std::gcd(gcd_all, c.lattice_index[ui]);
  }
  EXPECT_EQ(gcd_all, 1);

  const ElevationSeries s = synthesise_elevation(c, 0.0, 0.0, 0.0, 0.25);
  const std::size_t m = s.eta_m.size();
  ASSERT_EQ(m, 43200u);  // 10800 s / 0.25 s, already 2^6 3^3 5^2
  for (std::size_t p : {2u, 3u, 5u}) {
    double worst = 0.0;
    for (std::size_t j = 0; j < m; ++j)
      worst = std::max(worst, std::abs(s.eta_m[j] - s.eta_m[(j + m / p) % m]));
    EXPECT_GT(worst, 1.0) << "T/" << p;  // Hs = 3 m: a repeat would give ~1e-12
  }
  // And it does repeat after the full T (the direct sum through SeaState).
  const SeaState sea(c, SeaEnvironment{});
  for (double t : {0.0, 123.4, 5000.0})
    EXPECT_NEAR(sea.elevation_at(t + rp.duration_s, 7.0, -3.0), sea.elevation_at(t, 7.0, -3.0),
                1e-9);
}

// FFT synthesis equals the direct sum of cosines (and SeaState's elevation) at every sample.
// The direct sum's phases omega t carry a rounding of ~ omega t eps = 2.5 * 1e4 * 2.2e-16 =
// 6e-12 rad each; summed over amplitudes (sum a ~ 20 m) that is ~1e-10 m, so 1e-9 m.
TEST(Realisation, FftSynthesisAgreesWithDirectSum) {
  const WaveSpectrum spec(spectrum_params());
  RealisationParams rp = three_hours(5);
  rp.spreading_s = 10.0;
  rp.direction_rad = 0.4;
  const WaveComponents c = make_realisation(spec, rp, 60.0, g);
  const double x = 35.0, y = -12.0, t0 = 100.0;
  const ElevationSeries s = synthesise_elevation(c, x, y, t0, 0.5);
  ASSERT_NEAR(s.dt_s * static_cast<double>(s.eta_m.size()), rp.duration_s, 1e-9);
  const std::vector<double> head = direct_elevation(c, x, y, t0, s.dt_s, 2000);
  for (std::size_t j = 0; j < head.size(); ++j) EXPECT_NEAR(s.eta_m[j], head[j], 1e-9) << j;
  const SeaState sea(c, SeaEnvironment{.depth_m = 60.0});
  for (std::size_t j = 0; j < s.eta_m.size(); j += 997) {
    const double t = t0 + static_cast<double>(j) * s.dt_s;
    EXPECT_NEAR(s.eta_m[j], sea.elevation_at(t, x, y), 1e-9) << j;
  }
}

// Hs of the 3-hour realisation.
// (1) Over the full period distinct lattice frequencies are orthogonal on the grid, so the
//     sample variance of the FFT series is exactly sum a_i^2 / 2 (to rounding, 1e-12).
// (2) That sum is a stratified estimate of int S over the band: each bin contributes
//     S(omega_i) d omega_i with omega_i uniform over the bin's W lattice cells. Its mean is the
//     step-delta Riemann sum of S (its difference from the integral is added as a bias) and its
//     variance is sum_i Var_i, Var_i the exact variance of S dw_i over the bin's W cells. The
//     200 bins are independent, so the sum is close to Gaussian and we allow 4 sigma.
// (3) For comparison, a Gaussian sea (random amplitudes, or a measured record) over T has
//     Var(m0_hat) = (2 pi / T) int S^2 d omega (the sample variance of a Gaussian process,
//     e.g. Bendat & Piersol, Random Data, sec. 8.2), i.e. here a relative sigma of several %:
//     deterministic amplitudes remove nearly all of it, since only the in-bin placement is random.
TEST(Realisation, ThreeHourHsWithinStatisticalTolerance) {
  const WaveSpectrum spec(spectrum_params());
  const RealisationParams rp = three_hours(2026);
  const WaveComponents c = make_realisation(spec, rp, inf, g);
  const ElevationSeries s = synthesise_elevation(c, 0.0, 0.0, 0.0, 0.25);

  double m0_components = 0.0;
  for (double a : c.amplitude_m) m0_components += 0.5 * a * a;
  const double hs_series = hs_from_series(s.eta_m);
  EXPECT_NEAR(hs_series / (4.0 * std::sqrt(m0_components)), 1.0, 1e-12);  // (1)

  const double delta = c.frequency_step_rad_s;
  const double wp = spec.peak_frequency_rad_s();
  const auto n_lo = static_cast<std::int64_t>(std::ceil(0.5 * wp / delta));
  const auto n_hi = static_cast<std::int64_t>(std::floor(4.0 * wp / delta));
  const std::int64_t cells = n_hi - n_lo + 1, n = 200;
  double var = 0.0, riemann = 0.0;
  for (std::int64_t i = 0; i < n; ++i) {
    const std::int64_t lo = n_lo + i * cells / n, hi = n_lo + (i + 1) * cells / n;
    // Exact variance of S(omega_i) dw_i with omega_i uniform over the bin's W cells.
    double sum = 0.0, sum2 = 0.0;
    for (std::int64_t m = lo; m < hi; ++m) {
      const double sv = spec.density(static_cast<double>(m) * delta);
      sum += sv;
      sum2 += sv * sv;
      riemann += sv * delta;
    }
    const double w_cells = static_cast<double>(hi - lo);
    const double dw = w_cells * delta;
    var += (sum2 / w_cells - (sum / w_cells) * (sum / w_cells)) * dw * dw;  // (2)
  }
  const double band =
      spec.band_moment(0, static_cast<double>(n_lo) * delta, static_cast<double>(n_hi + 1) * delta);
  const double sigma_m0 = std::sqrt(var);
  const double bias = std::abs(riemann - band);
  // int S^2 d omega by quadrature of the squared density over the band.
  const double int_s2 = integrate_gl([&](double w) { return spec.density(w) * spec.density(w); },
                                     0.5 * wp, 4.0 * wp, 400);
  const double gauss_rel = std::sqrt(2.0 * pi / rp.duration_s * int_s2) / band;  // (3)

  const double rel_err_m0 = (m0_components - band) / band;
  const double tol_m0 = (4.0 * sigma_m0 + bias) / band;
  std::cout << "[ 3-hour Hs ] target Hs (band) " << 4.0 * std::sqrt(band) << " m, realised "
            << hs_series << " m, rel. error " << 0.5 * rel_err_m0 << "; tolerance (4 sigma) "
            << 0.5 * tol_m0 << " (sigma " << 0.5 * sigma_m0 / band << "); Gaussian-sea sigma of Hs "
            << 0.5 * gauss_rel << "\n";
  EXPECT_LT(std::abs(rel_err_m0), tol_m0);
  // Deterministic amplitudes: sigma 6x smaller than a Gaussian sea's (variance ~40x); require 4x.
  EXPECT_LT(sigma_m0 / band, 0.25 * gauss_rel);
  // Against the full-spectrum Hs: the band [0.5, 4] omega_p omits 0.08 % of m0.
  EXPECT_NEAR(hs_series / (4.0 * std::sqrt(spec.moment(0))), 1.0, 0.5 * tol_m0 + 0.0005);
}

// The Welch spectrum of the 3-hour series follows the target in bands of 0.15 rad/s.
// Tolerance from a conservative Gaussian model: a Hann segment's periodogram bins have 2 degrees
// of freedom; K segments with 50 % overlap correlate pairwise by (sum w_j w_{j+L/2} / sum w^2)^2
// = (1/3)^2 = 1/9, giving nu_bin = 2K / (1 + 2/9); adjacent Hann bins correlate by (2/3)^2 and
// next-adjacent by (1/6)^2, so a band of n_b bins has nu = nu_bin n_b / (1 + 8/9 + 1/18). The
// relative sigma of the band integral is sqrt(2/nu); we allow 4 sigma. (The random-phase,
// deterministic-amplitude series is less variable than the Gaussian model, so this bounds it.)
TEST(Realisation, WelchSpectrumFollowsTheTarget) {
  const WaveSpectrum spec(spectrum_params());
  const WaveComponents c = make_realisation(spec, three_hours(99), inf, g);
  const ElevationSeries s = synthesise_elevation(c, 0.0, 0.0, 0.0, 0.25);
  const SpectralEstimate e = welch_psd(s.eta_m, s.dt_s, 2048);
  ASSERT_EQ(e.segments, 41u);
  const double nu_bin = 2.0 * static_cast<double>(e.segments) / (1.0 + 2.0 / 9.0);
  const double m0 = spec.moment(0);
  int bands = 0;
  for (double lo = 0.40; lo < 1.75; lo += 0.15) {
    const double hi = lo + 0.15;
    const double target = spec.band_moment(0, lo, hi);
    if (target < 0.02 * m0) continue;
    const double n_b = 0.15 / e.d_omega_rad_s;
    const double nu = nu_bin * n_b / (1.0 + 8.0 / 9.0 + 1.0 / 18.0);
    const double tol = 4.0 * std::sqrt(2.0 / nu);
    const double got = e.band_integral(lo, hi);
    std::cout << "[ Welch band ] " << lo << "-" << hi << " rad/s: target " << target
              << " m^2, estimate " << got << " m^2, rel. error " << got / target - 1.0
              << " (tolerance " << tol << ")\n";
    EXPECT_NEAR(got / target, 1.0, tol) << lo;
    ++bands;
  }
  EXPECT_GE(bands, 4);
  // Whole-spectrum Hs from the estimate, and Tp: the parabola-refined peak. With nu_bin = 67 a
  // bin's relative sigma is 17 %; at omega_p (1 +- 8 %) JONSWAP (gamma 3.3) has fallen to
  // 55 % of the peak, 2.6 sigma below it, so the estimated Tp lies within 8 %.
  EXPECT_NEAR(e.hs_m() / hs_from_series(s.eta_m), 1.0, 0.01);
  EXPECT_NEAR(e.tp_s() / 10.0, 1.0, 0.08);
}

// Welch scaling on a sinusoid at a bin centre: Parseval holds exactly (sum S d omega = a^2/2),
// the energy sits in the peak bin and its two Hann neighbours in the ratio 1 : 1/4 (Hann
// spectral window at offsets 0 and +-1 bin: 1/2 and 1/4 in amplitude), and Tp is exact.
TEST(Welch, SinusoidScalingIsExact) {
  const double dt = 0.1, a = 1.7;
  const std::size_t seg = 512, total = 512 * 20;
  const double omega = 2.0 * pi * 37.0 / (static_cast<double>(seg) * dt);  // bin 37
  std::vector<double> x(total);
  for (std::size_t j = 0; j < total; ++j)
    x[j] = a * std::cos(omega * static_cast<double>(j) * dt + 0.3);
  const SpectralEstimate e = welch_psd(x, dt, seg);
  EXPECT_NEAR(e.m0() / (0.5 * a * a), 1.0, 1e-12);
  EXPECT_NEAR(e.density_m2_s_rad[36] / e.density_m2_s_rad[37], 0.25, 1e-12);
  EXPECT_NEAR(e.density_m2_s_rad[38] / e.density_m2_s_rad[37], 0.25, 1e-12);
  EXPECT_NEAR(e.tp_s(), 2.0 * pi / omega, 1e-9);
  EXPECT_THROW(welch_psd(x, dt, 7), icesim::core::InputError);
}

// cos-2s: normalised, mean cosine s/(s+1) (cos theta = 2 cos^2(theta/2) - 1 and the Beta-function
// ratio I(s+1)/I(s) = (s + 1/2)/(s + 1)), quantile inverts the cdf, symmetric about the mean.
TEST(Spreading, Cos2sNormalisationMomentsAndQuantiles) {
  for (double s : {0.5, 1.0, 5.0, 20.0, 300.0}) {
    const double theta0 = 0.7;
    const DirectionalSpreading d(theta0, s);
    const double total =
        integrate_gl([&](double th) { return d.density(th); }, theta0 - pi, theta0 + pi, 400);
    EXPECT_NEAR(total, 1.0, 1e-12) << s;
    const double mean_cos =
        integrate_gl([&](double th) { return std::cos(th - theta0) * d.density(th); }, theta0 - pi,
                     theta0 + pi, 400);
    EXPECT_NEAR(mean_cos, s / (s + 1.0), 1e-12) << s;
    EXPECT_NEAR(d.quantile(0.5), theta0, 1e-12);
    for (double u : {0.01, 0.2, 0.37, 0.9}) {
      const double q = d.quantile(u);
      const double cdf =
          integrate_gl([&](double th) { return d.density(th); }, theta0 - pi, q, 400);
      EXPECT_NEAR(cdf, u, 1e-11) << s << " " << u;
      EXPECT_NEAR(d.quantile(1.0 - u) - theta0, theta0 - q, 1e-11);
    }
  }
  const DirectionalSpreading lc(0.3, inf);
  EXPECT_TRUE(lc.long_crested());
  EXPECT_EQ(lc.quantile(0.9), 0.3);
  EXPECT_THROW(DirectionalSpreading(0.0, 0.0), icesim::core::InputError);
  EXPECT_THROW(DirectionalSpreading(0.0, -2.0), icesim::core::InputError);
}

// Directions of a short-crested realisation: stratified quantiles, one per stratum, so the
// sample mean of cos(theta - theta0) differs from s/(s+1) by at most the average range of cos
// over a stratum, bounded by its total variation 4 over N strata: 4/N.
TEST(Spreading, RealisationDirectionsFollowTheDistribution) {
  const WaveSpectrum spec(spectrum_params());
  RealisationParams rp = three_hours(3);
  rp.direction_rad = 1.0;
  rp.spreading_s = 6.0;
  const WaveComponents c = make_realisation(spec, rp, inf, g);
  double mean_cos = 0.0;
  for (double th : c.direction_rad) mean_cos += std::cos(th - 1.0);
  mean_cos /= 200.0;
  EXPECT_NEAR(mean_cos, 6.0 / 7.0, 4.0 / 200.0);
  std::vector<double> sorted = c.direction_rad;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_NE(sorted, c.direction_rad);  // permuted across frequencies, not in frequency order

  rp.spreading_s = inf;
  const WaveComponents lc = make_realisation(spec, rp, inf, g);
  for (double th : lc.direction_rad) EXPECT_EQ(th, 1.0);
}

// Two components: gcd(n1, n2) > 1 for ~40 % of random pairs (1 - 6/pi^2), so over 20 seeds the
// coprime repair runs several times; every result must be coprime and stay in its bin.
// One component (a sinusoid) is accepted as drawn.
TEST(Realisation, CoprimeRepairForFewComponents) {
  const WaveSpectrum spec(spectrum_params());
  RealisationParams rp = three_hours(0);
  rp.components = 2;
  const double delta = 2.0 * pi / rp.duration_s;
  const double wp = spec.peak_frequency_rad_s();
  const auto n_lo = static_cast<std::int64_t>(std::ceil(0.5 * wp / delta));
  const auto n_hi = static_cast<std::int64_t>(std::floor(4.0 * wp / delta));
  const std::int64_t mid = n_lo + (n_hi - n_lo + 1) / 2;
  int repaired = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    rp.seed = seed;
    const WaveComponents c = make_realisation(spec, rp, inf, g);
    EXPECT_EQ(std::gcd(c.lattice_index[0], c.lattice_index[1]), 1) << seed;
    EXPECT_GE(c.lattice_index[0], n_lo);
    EXPECT_LT(c.lattice_index[0], mid);
    EXPECT_GE(c.lattice_index[1], mid);
    EXPECT_LE(c.lattice_index[1], n_hi);
    // Replay the raw draw of component 0 to see whether the repair moved it.
    std::mt19937_64 rng(seed);
    const auto drawn0 =
        n_lo + static_cast<std::int64_t>(unit_uniform(rng()) * static_cast<double>(mid - n_lo));
    if (drawn0 != c.lattice_index[0]) ++repaired;
  }
  EXPECT_GT(repaired, 0);
  rp.components = 1;
  EXPECT_EQ(make_realisation(spec, rp, inf, g).size(), 1u);
}

TEST(Realisation, ValidationNamesTheKey) {
  const WaveSpectrum spec(spectrum_params());
  RealisationParams rp = three_hours(1);
  // A short run with many components: the repeat period is lengthened to give 4 lattice cells
  // per bin, T_r = 8 pi N / band, still longer than the run.
  rp.components = 500;
  rp.duration_s = 300.0;
  {
    const WaveComponents c = make_realisation(spec, rp, inf, g);
    const double band = 3.5 * spec.peak_frequency_rad_s();
    const double t_r = 2.0 * pi / c.frequency_step_rad_s;
    EXPECT_NEAR(t_r, 8.0 * pi * 500.0 / band, 1e-9 * t_r);
    EXPECT_GT(t_r, rp.duration_s);
    std::int64_t gcd_all = 0;
    for (auto idx : c.lattice_index) gcd_all = std::gcd(gcd_all, idx);
    EXPECT_EQ(gcd_all, 1);
  }
  try {
    rp.components = 0;
    (void)make_realisation(spec, rp, inf, g);
    ADD_FAILURE() << "expected an InputError";
  } catch (const icesim::core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("waves.components"), std::string::npos);
  }
  rp = three_hours(1);
  rp.components = 0;
  EXPECT_THROW(make_realisation(spec, rp, inf, g), icesim::core::InputError);
  rp = three_hours(1);
  rp.spreading_s = -1.0;
  EXPECT_THROW(make_realisation(spec, rp, inf, g), icesim::core::InputError);
  WaveComponents explicit_list = make_realisation(spec, three_hours(1), inf, g);
  explicit_list.lattice_index.clear();
  EXPECT_THROW(synthesise_elevation(explicit_list, 0, 0, 0, 0.5), icesim::core::InputError);
}
