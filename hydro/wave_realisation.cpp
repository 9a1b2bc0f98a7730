#include "hydro/wave_realisation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <random>
#include <sstream>

#include "core/errors.hpp"
#include "hydro/directional_spreading.hpp"
#include "hydro/dispersion.hpp"

namespace icesim::hydro {

namespace {

[[noreturn]] void fail(const std::string& key, const std::string& expected, double got) {
  std::ostringstream os;
  os << key << ": expected " << expected << ", got " << got;
  throw core::InputError(os.str());
}

// Integer in [0, n) from one draw: floor(u n), deterministic in IEEE arithmetic.
std::int64_t draw_index(std::mt19937_64& rng, std::int64_t n) {
  const auto j = static_cast<std::int64_t>(unit_uniform(rng()) * static_cast<double>(n));
  return std::min(j, n - 1);
}

}  // namespace

double unit_uniform(std::uint64_t raw) {
  return static_cast<double>(raw >> 11) * 0x1.0p-53;  // 53 bits: every value exact in double
}

void RealisationParams::validate() const {
  if (components < 1) fail("waves.components", "a positive integer", 0.0);
  if (!(duration_s > 0.0) || !std::isfinite(duration_s))
    fail("duration", "a positive number", duration_s);
  if (!(omega_min_rad_s >= 0.0) || !std::isfinite(omega_min_rad_s))
    fail("waves.omega_min", "a non-negative number (0 = automatic)", omega_min_rad_s);
  if (!(omega_max_rad_s >= 0.0) || !std::isfinite(omega_max_rad_s))
    fail("waves.omega_max", "a non-negative number (0 = automatic)", omega_max_rad_s);
  if (omega_max_rad_s > 0.0 && omega_min_rad_s > 0.0 && !(omega_max_rad_s > omega_min_rad_s))
    fail("waves.omega_max", "a value above waves.omega_min", omega_max_rad_s);
  if (!std::isfinite(direction_rad)) fail("waves.direction", "a finite angle", direction_rad);
  if (std::isnan(spreading_s) || !(spreading_s > 0.0))
    fail("waves.spreading_s", "a positive number (or off)", spreading_s);
}

WaveComponents make_realisation(const WaveSpectrum& spectrum, const RealisationParams& p,
                                double depth_m, double g) {
  p.validate();
  const double wp = spectrum.peak_frequency_rad_s();
  const double w_lo = p.omega_min_rad_s > 0.0 ? p.omega_min_rad_s : 0.5 * wp;
  const double w_hi = p.omega_max_rad_s > 0.0 ? p.omega_max_rad_s : 4.0 * wp;
  if (!(w_hi > w_lo)) fail("waves.omega_max", "a value above waves.omega_min", w_hi);

  // Lattice delta = 2 pi / T_r (see the header for why the repeat period is T_r). T_r is the
  // duration, lengthened if needed so that every bin holds at least 4 lattice cells (short runs
  // with many components); a longer period still never repeats within the run.
  const double t_min =
      2.0 * std::numbers::pi * 4.0 * static_cast<double>(p.components) / (w_hi - w_lo);
  const double repeat_period = std::max(p.duration_s, t_min);
  const double delta = 2.0 * std::numbers::pi / repeat_period;
  const auto n_lo = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(w_lo / delta)));
  const auto n_hi = static_cast<std::int64_t>(std::floor(w_hi / delta));
  const std::int64_t cells = n_hi - n_lo + 1;
  const auto n = static_cast<std::int64_t>(p.components);
  if (cells < n)  // cannot happen: T_r gives >= 4 N - 1 cells; kept as a guard
    throw core::RunError("make_realisation: fewer frequency cells than components");

  std::mt19937_64 rng(p.seed);
  WaveComponents c;
  c.frequency_step_rad_s = delta;
  c.lattice_index.resize(p.components);
  c.amplitude_m.resize(p.components);
  c.omega_rad_s.resize(p.components);
  c.k_rad_m.resize(p.components);
  c.direction_rad.resize(p.components);
  c.phase_rad.resize(p.components);
  std::vector<std::int64_t> bin_lo(p.components);
  std::vector<std::int64_t> bin_width(p.components);

  // Bin i holds lattice cells [n_lo + floor(i cells/N), n_lo + floor((i+1) cells/N)).
  for (std::int64_t i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    bin_lo[ui] = n_lo + i * cells / n;
    bin_width[ui] = n_lo + (i + 1) * cells / n - bin_lo[ui];
    c.lattice_index[ui] = bin_lo[ui] + draw_index(rng, bin_width[ui]);
  }
  for (std::size_t i = 0; i < p.components; ++i)
    c.phase_rad[i] = 2.0 * std::numbers::pi * unit_uniform(rng());

  // Enforce gcd(n_i) = 1 (fundamental period exactly T_r): if needed, move one component within
  // its bin to an index coprime with the gcd of the others (for N = 2 about 40 % of seeds
  // need it; for large N almost none).
  // A single component is a sinusoid and repeats after its own period whatever we do: skip it.
  std::int64_t g_all = n == 1 ? 1 : 0;
  for (auto idx : c.lattice_index) g_all = n == 1 ? 1 : std::gcd(g_all, idx);
  for (std::size_t i = 0; i < p.components && g_all != 1; ++i) {
    std::int64_t g_rest = 0;
    for (std::size_t j = 0; j < p.components; ++j)
      if (j != i) g_rest = std::gcd(g_rest, c.lattice_index[j]);
    for (std::int64_t m = bin_lo[i]; m < bin_lo[i] + bin_width[i]; ++m) {
      if (std::gcd(g_rest, m) == 1) {
        c.lattice_index[i] = m;
        g_all = 1;
        break;
      }
    }
  }
  if (g_all != 1)
    throw core::InputError(
        "waves.components: cannot place frequencies so that the series does not repeat within "
        "the duration (use more components or a wider band)");

  for (std::size_t i = 0; i < p.components; ++i) {
    const double w = static_cast<double>(c.lattice_index[i]) * delta;
    const double dw = static_cast<double>(bin_width[i]) * delta;
    c.omega_rad_s[i] = w;
    c.amplitude_m[i] = std::sqrt(2.0 * spectrum.density(w) * dw);  // a = sqrt(2 S d omega)
    c.k_rad_m[i] = wave_number(w, depth_m, g);
  }

  // Directions: stratified cos-2s quantiles, randomly permuted over frequencies (Fisher-Yates
  // with our own index draws, so the order is the same on every standard library).
  const DirectionalSpreading spreading(p.direction_rad, p.spreading_s);
  if (spreading.long_crested()) {
    std::fill(c.direction_rad.begin(), c.direction_rad.end(), p.direction_rad);
  } else {
    std::vector<std::int64_t> perm(p.components);
    std::iota(perm.begin(), perm.end(), 0);
    for (std::int64_t i = n - 1; i > 0; --i)
      std::swap(perm[static_cast<std::size_t>(i)],
                perm[static_cast<std::size_t>(draw_index(rng, i + 1))]);
    for (std::size_t i = 0; i < p.components; ++i) {
      const double u =
          (static_cast<double>(perm[i]) + unit_uniform(rng())) / static_cast<double>(n);
      c.direction_rad[i] = spreading.quantile(u);
    }
  }
  return c;
}

}  // namespace icesim::hydro
