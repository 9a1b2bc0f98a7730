// Verification of the JONSWAP / Pierson-Moskowitz spectrum (DNV-RP-C205 sec. 3.5.5).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "core/errors.hpp"
#include "hydro/wave_spectrum.hpp"

using namespace icesim::hydro;

namespace {

WaveSpectrum jonswap(double hs, double tp, double gamma, bool normalise = false) {
  WaveSpectrumParams p;
  p.hs_m = hs;
  p.period_s = tp;
  p.gamma = gamma;
  p.normalise_hs = normalise;
  return WaveSpectrum(p);
}

}  // namespace

// Pierson-Moskowitz moments in closed form: with u = (omega/omega_p)^-4,
// m_n = (5/16) Hs^2 omega_p^n (1/4) Gamma(1 - n/4) 1.25^-(1 - n/4). This checks the quadrature
// (body + analytic tail) itself; agreement to 1e-12 means it is converged to rounding.
TEST(WaveSpectrum, PiersonMoskowitzMomentsMatchClosedForm) {
  WaveSpectrumParams p;
  p.kind = SpectrumKind::pierson_moskowitz;
  p.hs_m = 3.0;
  p.period_s = 9.0;
  const WaveSpectrum s(p);
  const double wp = 2.0 * std::numbers::pi / 9.0;
  for (int n = -1; n <= 3; ++n) {
    const double a = 1.0 - n / 4.0;
    const double exact =
        (5.0 / 16.0) * 9.0 * std::pow(wp, n) * 0.25 * std::tgamma(a) / std::pow(1.25, a);
    EXPECT_NEAR(s.moment(n) / exact, 1.0, 1e-12) << "n = " << n;
  }
  EXPECT_NEAR(s.moment(0), 9.0 / 16.0, 1e-12 * 9.0 / 16.0);
}

// m0 = Hs^2/16. DNV's A_gamma = 1 - 0.287 ln gamma is itself a fit: measured m0 error +0.24 %
// at gamma = 3.3 and -1.75 % at gamma = 7 (an independent 400 000-point midpoint rule in Python
// gives the same figures), so 0.5 % holds for gamma 1 and 3.3 but gamma = 7 needs 2 %. With
// normalise_hs the spectrum is rescaled and m0 is exact to quadrature accuracy.
TEST(WaveSpectrum, ZerothMomentGivesHs) {
  const double hs = 2.5;
  const double target = hs * hs / 16.0;
  EXPECT_NEAR(jonswap(hs, 10.0, 1.0).moment(0) / target, 1.0, 0.005);
  EXPECT_NEAR(jonswap(hs, 10.0, 3.3).moment(0) / target, 1.0, 0.005);
  EXPECT_NEAR(jonswap(hs, 10.0, 7.0).moment(0) / target, 1.0, 0.02);
  EXPECT_GT(std::abs(jonswap(hs, 10.0, 7.0).moment(0) / target - 1.0),
            0.015);  // the known fit error
  for (double g : {1.0, 3.3, 7.0})
    EXPECT_NEAR(jonswap(hs, 10.0, g, true).moment(0) / target, 1.0, 1e-12) << "gamma " << g;
}

// The two quadratures (moment: fixed panels + analytic tail; band_moment: 0.01 omega_p panels)
// agree. The band stops at 100 omega_p; beyond it the density is A (5/16) Hs^2 omega_p^4 w^-5
// times exp(-1.25 x^-4) = 1 - 1.3e-8, so the remainder is added in closed form,
// A (5/16) Hs^2 omega_p^n 100^(n-4)/(4-n), leaving an error below 1e-8 * remainder.
TEST(WaveSpectrum, QuadraturesAgree) {
  const WaveSpectrum s = jonswap(4.0, 12.0, 3.3);
  const double wp = s.peak_frequency_rad_s();
  const double a_gamma = 1.0 - 0.287 * std::log(3.3);
  for (int n = 0; n <= 2; ++n) {
    const double rest =
        a_gamma * (5.0 / 16.0) * 16.0 * std::pow(wp, n) * std::pow(100.0, n - 4) / (4.0 - n);
    EXPECT_NEAR((s.band_moment(n, 0.25 * wp, 100.0 * wp) + rest) / s.moment(n), 1.0, 1e-11) << n;
  }
}

// The peak is at omega_p = 2 pi / Tp for every gamma: golden-section search of S. Golden
// section on a smooth maximum resolves the abscissa to ~sqrt(eps) relative, so 1e-6.
TEST(WaveSpectrum, PeakLiesAtTp) {
  for (double g : {1.0, 2.0, 3.3, 7.0}) {
    const WaveSpectrum s = jonswap(1.0, 8.0, g);
    const double wp = 2.0 * std::numbers::pi / 8.0;
    double a = 0.7 * wp, b = 1.3 * wp;
    const double r = (std::sqrt(5.0) - 1.0) / 2.0;
    for (int i = 0; i < 200; ++i) {
      const double c = b - r * (b - a), d = a + r * (b - a);
      if (s.density(c) > s.density(d))
        b = d;
      else
        a = c;
    }
    EXPECT_NEAR(0.5 * (a + b) / wp, 1.0, 1e-6) << "gamma " << g;
    EXPECT_DOUBLE_EQ(s.peak_frequency_rad_s(), wp);
    EXPECT_DOUBLE_EQ(s.peak_period_s(), 8.0);
  }
}

// Tz = 2 pi sqrt(m0/m2) and T1 = 2 pi m0/m1 from the moments against the DNV polynomials. The
// polynomials are fits; measured over gamma = 1..7 in steps the worst deviation is 0.20 % (Tz)
// and 0.22 % (T1), both at gamma = 1 (exact PM: Tz/Tp = 0.71037, T1/Tp = 0.77177 against 0.71177
// and 0.77346), so the tolerance is 0.25 %.
TEST(WaveSpectrum, PeriodsFromMomentsMatchDnvRelations) {
  for (double g = 1.0; g <= 7.0 + 1e-9; g += 0.5) {
    const WaveSpectrum s = jonswap(1.0, 10.0, g);
    EXPECT_NEAR(s.zero_crossing_period_s() / (10.0 * tz_over_tp(g)), 1.0, 0.0025) << g;
    EXPECT_NEAR(s.mean_period_s() / (10.0 * t1_over_tp(g)), 1.0, 0.0025) << g;
  }
  // REFERENCES.md: at gamma = 3.3 the ratios are 0.7777 and 0.8348.
  EXPECT_NEAR(tz_over_tp(3.3), 0.7777, 5e-5);
  EXPECT_NEAR(t1_over_tp(3.3), 0.8348, 5e-5);
}

// Giving Tz or T1 gives the same spectrum as the equivalent Tp.
TEST(WaveSpectrum, TzAndT1GiveTheEquivalentTpSpectrum) {
  const double tp = 11.0;
  for (double g : {1.0, 3.3, 5.0}) {
    WaveSpectrumParams p;
    p.hs_m = 3.0;
    p.gamma = g;
    p.period_s = tp;
    const WaveSpectrum ref(p);
    p.period_kind = PeriodKind::zero_crossing;
    p.period_s = tp * tz_over_tp(g);
    const WaveSpectrum from_tz(p);
    p.period_kind = PeriodKind::mean;
    p.period_s = tp * t1_over_tp(g);
    const WaveSpectrum from_t1(p);
    EXPECT_NEAR(from_tz.peak_period_s(), tp, 1e-13 * tp);
    EXPECT_NEAR(from_t1.peak_period_s(), tp, 1e-13 * tp);
    for (double w = 0.2; w < 2.0; w += 0.05) {
      EXPECT_NEAR(from_tz.density(w), ref.density(w), 1e-11 * ref.density(w) + 1e-300);
      EXPECT_NEAR(from_t1.density(w), ref.density(w), 1e-11 * ref.density(w) + 1e-300);
    }
  }
  // The crab-vessel study's mean period of 11 s: T1 = 11 s at gamma 3.3 means Tp = 13.18 s.
  WaveSpectrumParams p;
  p.period_kind = PeriodKind::mean;
  p.period_s = 11.0;
  EXPECT_NEAR(WaveSpectrum(p).peak_period_s(), 11.0 / 0.834767, 1e-3);
}

TEST(WaveSpectrum, PiersonMoskowitzIgnoresGamma) {
  WaveSpectrumParams p;
  p.kind = SpectrumKind::pierson_moskowitz;
  p.gamma = 5.0;
  const WaveSpectrum s(p);
  EXPECT_EQ(s.gamma(), 1.0);
  EXPECT_DOUBLE_EQ(s.density(0.7), jonswap(p.hs_m, p.period_s, 1.0).density(0.7));
  EXPECT_EQ(s.density(0.0), 0.0);
  EXPECT_EQ(s.density(-1.0), 0.0);
}

TEST(WaveSpectrum, ValidationNamesTheKey) {
  auto message = [](WaveSpectrumParams p) {
    try {
      p.validate();
    } catch (const icesim::core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  WaveSpectrumParams p;
  p.hs_m = -1.0;
  EXPECT_EQ(message(p), "waves.hs: expected a positive number, got -1");
  p = {};
  p.period_kind = PeriodKind::zero_crossing;
  p.period_s = 0.0;
  EXPECT_NE(message(p).find("waves.tz"), std::string::npos);
  p = {};
  p.gamma = 8.0;
  EXPECT_NE(message(p).find("waves.gamma"), std::string::npos);
  p = {};
  EXPECT_EQ(message(p), "no error");
  EXPECT_THROW(jonswap(1.0, 10.0, 3.3).moment(4), icesim::core::InputError);
}
