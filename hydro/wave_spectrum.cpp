#include "hydro/wave_spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/errors.hpp"
#include "hydro/gauss_legendre.hpp"

namespace icesim::hydro {

namespace {

std::string period_key(PeriodKind k) {
  switch (k) {
    case PeriodKind::peak:
      return "waves.tp";
    case PeriodKind::zero_crossing:
      return "waves.tz";
    case PeriodKind::mean:
      return "waves.t1";
  }
  return "waves.tp";
}

[[noreturn]] void fail(const std::string& key, const std::string& expected, double got) {
  std::ostringstream os;
  os << key << ": expected " << expected << ", got " << got;
  throw core::InputError(os.str());
}

}  // namespace

void WaveSpectrumParams::validate() const {
  if (!(hs_m > 0.0) || !std::isfinite(hs_m)) fail("waves.hs", "a positive number", hs_m);
  if (!(period_s > 0.0) || !std::isfinite(period_s))
    fail(period_key(period_kind), "a positive number", period_s);
  // The DNV period relations are fitted for 1 <= gamma <= 7 (DNV-RP-C205 sec. 3.5.5); outside it
  // neither Tz/T1 conversion nor the A_gamma normalisation is trustworthy.
  if (kind == SpectrumKind::jonswap && (!(gamma >= 1.0) || !(gamma <= 7.0)))
    fail("waves.gamma", "a number in [1, 7]", gamma);
}

double tz_over_tp(double g) {
  return 0.6673 + 0.05037 * g - 0.006230 * g * g + 0.0003341 * g * g * g;  // DNV-RP-C205 sec. 3.5.5
}

double t1_over_tp(double g) {
  return 0.7303 + 0.04936 * g - 0.006556 * g * g + 0.0003610 * g * g * g;  // DNV-RP-C205 sec. 3.5.5
}

WaveSpectrum::WaveSpectrum(const WaveSpectrumParams& p) {
  p.validate();
  hs_ = p.hs_m;
  gamma_ = p.kind == SpectrumKind::pierson_moskowitz ? 1.0 : p.gamma;
  double tp = p.period_s;
  if (p.period_kind == PeriodKind::zero_crossing) tp = p.period_s / tz_over_tp(gamma_);
  if (p.period_kind == PeriodKind::mean) tp = p.period_s / t1_over_tp(gamma_);
  omega_p_ = 2.0 * std::numbers::pi / tp;
  norm_ = gamma_ == 1.0 ? 1.0 : 1.0 - 0.287 * std::log(gamma_);  // A_gamma, DNV-RP-C205 sec. 3.5.5
  if (p.normalise_hs) norm_ *= hs_ * hs_ / 16.0 / moment(0);     // m0 = Hs^2/16 exactly
}

double WaveSpectrum::peak_period_s() const { return 2.0 * std::numbers::pi / omega_p_; }

double WaveSpectrum::density(double w) const {
  if (!(w > 0.0)) return 0.0;
  const double x = w / omega_p_;
  const double x4 = x * x * x * x;
  // Pierson-Moskowitz shape, DNV-RP-C205 sec. 3.5.5.
  const double pm =
      norm_ * (5.0 / 16.0) * hs_ * hs_ * (1.0 / (omega_p_ * x4 * x)) * std::exp(-1.25 / x4);
  if (gamma_ == 1.0) return pm;
  const double sigma = w <= omega_p_ ? 0.07 : 0.09;  // DNV-RP-C205 sec. 3.5.5
  const double d = (w - omega_p_) / (sigma * omega_p_);
  return pm * std::pow(gamma_, std::exp(-0.5 * d * d));  // DNV-RP-C205 sec. 3.5.5
}

double WaveSpectrum::moment(int n) const {
  if (n >= 4) throw core::InputError("spectral moment m_" + std::to_string(n) + " diverges");
  // Body: x = omega/omega_p in [0.3, 10]. Panels of 0.025 omega_p resolve the peak enhancement
  // (width 0.07 omega_p) with 20 nodes each.
  constexpr double x_lo = 0.3;
  constexpr double x_hi = 10.0;
  const double body = integrate_gl([&](double w) { return std::pow(w, n) * density(w); },
                                   x_lo * omega_p_, x_hi * omega_p_, 388);
  // Tail beyond x_hi, where gamma^exp(..) = 1 exactly in double: with u = x^-4,
  // int_X^inf x^(n-5) exp(-1.25 x^-4) dx = (1/4) int_0^U u^(-n/4) exp(-1.25 u) du, U = X^-4,
  // expanded in the series of exp (converges after a few terms since U = 1e-4).
  const double a = n / 4.0;
  const double u_max = 1.0 / (x_hi * x_hi * x_hi * x_hi);
  double series = 0.0;
  double term_coef = 1.0;  // (-1.25)^j / j!
  for (int j = 0; j < 12; ++j) {
    series += term_coef * std::pow(u_max, j + 1 - a) / (j + 1 - a);
    term_coef *= -1.25 / (j + 1);
  }
  // Back to omega: S dw w^n = A (5/16) Hs^2 omega_p^n x^(n-5) exp(..) dx (DNV-RP-C205 sec. 3.5.5);
  const double tail = norm_ * (5.0 / 16.0) * hs_ * hs_ * std::pow(omega_p_, n) * 0.25 * series;
  return body + tail;
}

double WaveSpectrum::band_moment(int n, double lo, double hi) const {
  if (!(hi > lo)) return 0.0;
  lo = std::max(lo, 0.0);
  // Panels no wider than 0.01 omega_p (so the peak is resolved wherever the band lies).
  const auto panels = static_cast<std::size_t>(std::ceil((hi - lo) / (0.01 * omega_p_))) + 1;
  return integrate_gl([&](double w) { return std::pow(w, n) * density(w); }, lo, hi, panels);
}

double WaveSpectrum::zero_crossing_period_s() const {
  return 2.0 * std::numbers::pi * std::sqrt(moment(0) / moment(2));  // DNV-RP-C205 sec. 3.5.5
}

double WaveSpectrum::mean_period_s() const {
  return 2.0 * std::numbers::pi * moment(0) / moment(1);  // DNV-RP-C205 sec. 3.5.5
}

}  // namespace icesim::hydro
