// Verification of the retardation function K(t) from B(w) and of Ogilvie's relation, against the
// closed-form kernel of synthetic_radiation.hpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"
#include "hydro/retardation_function.hpp"
#include "synthetic_radiation.hpp"

namespace icesim::hydro {
namespace {

using testing::frequency_grid;
using testing::heave_kernel;

struct Curve {
  std::vector<double> w, b, a_minus_inf;
};

Curve tabulate(const testing::SyntheticKernel& kern, const std::vector<double>& w) {
  Curve c{w, {}, {}};
  for (double x : w) {
    c.b.push_back(kern.damping(x));
    c.a_minus_inf.push_back(kern.added_mass_minus_inf(x));
  }
  return c;
}

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

TEST(Retardation, FftEqualsDirectTrapezoidalSum) {
  const auto kern = heave_kernel();
  const Curve c = tabulate(kern, frequency_grid(0.05, 6.0, 120));
  RetardationOptions o;
  o.time_step_s = 0.05;
  o.duration_s = 20.0;
  const RetardationFunction fft = retardation_function(c.w, c.b, o);
  const RetardationFunction direct = retardation_function_direct(c.w, c.b, o);
  ASSERT_EQ(fft.values.size(), direct.values.size());
  ASSERT_EQ(fft.values.size(), 401u);
  double err = 0.0;
  for (std::size_t k = 0; k < fft.values.size(); ++k) {
    err = std::max(err, std::abs(fft.values[k] - direct.values[k]));
  }
  // Same sum evaluated two ways: only round-off of an N = 800 term sum may differ.
  EXPECT_LT(err, 1e-10 * max_abs(direct.values));
}

TEST(Retardation, MatchesClosedFormKernel) {
  const auto kern = heave_kernel();
  const Curve c = tabulate(kern, frequency_grid(0.05, 6.0, 120));
  RetardationOptions o;
  o.time_step_s = 0.05;
  o.duration_s = 40.0;
  const RetardationFunction k = retardation_function(c.w, c.b, o);
  const double k0 = kern.k(0.0);
  const double err0 = std::abs(k.values[0] - k0);
  double err = 0.0;  // over t >= 0.5 s
  for (std::size_t i = 10; i < k.values.size(); ++i) {
    err = std::max(err, std::abs(k.values[i] - kern.k(k.time(i))));
  }
  std::printf("K(0) error / K(0) = %.3e; max error over t >= 0.5 s / K(0) = %.3e; p = %.3f\n",
              err0 / k0, err / k0, k.tail_exponent);
  // K(0) = (2/pi) integral of B is set by the tail: beyond the last frequency (6 rad/s) lies
  // about 10 % of that integral, and the extrapolated w^-p tail (p fitted 2.08, true local decay
  // about 2) gets it to about 5 %, so 0.5 % of K(0); 1 % is the bound. For t > 0 the tail's
  // contribution oscillates away (sin(W t_k) = 0, remainder O(1/(W t)^2)), and what remains is
  // interpolation of 120 points (about 1e-4 of K(0)): bound 0.1 %.
  EXPECT_LT(err0, 1e-2 * k0);
  EXPECT_LT(err, 1e-3 * k0);
  EXPECT_GE(k.tail_exponent, 2.0);
}

TEST(Retardation, FittedTailExponentOfPowerLaw) {
  // Data that decay as w^-4: the fitted tail exponent must be 4.
  std::vector<double> w = frequency_grid(0.5, 4.0, 8), b;
  for (double x : w) b.push_back(std::pow(x, -4.0));
  RetardationTransform t({0.05, 10.0, 0.0});
  const ResampledDamping r = t.resample(w, b);
  EXPECT_NEAR(r.tail_exponent, 4.0, 1e-9);
  // Growing or sign-changing ends fall back to the slowest admissible decay, p = 2.
  std::vector<double> rising = {1.0, 2.0, 3.0};
  const ResampledDamping r2 = t.resample(std::vector<double>{1.0, 2.0, 3.0}, rising);
  EXPECT_DOUBLE_EQ(r2.tail_exponent, 2.0);
}

TEST(Retardation, OgilvieRelationRecoversAddedMass) {
  const auto kern = heave_kernel();
  const Curve c = tabulate(kern, frequency_grid(0.05, 6.0, 120));
  // Exact K samples: isolates the quadrature of Ogilvie's relation.
  RetardationFunction exact;
  exact.time_step_s = 0.05;
  for (int i = 0; i <= 1200; ++i) exact.values.push_back(kern.k(0.05 * i));
  const std::vector<double> da = added_mass_minus_inf(exact, c.w);
  const std::vector<double> b = damping_from_retardation(exact, c.w);
  double err_a = 0.0, err_b = 0.0;
  for (std::size_t i = 0; i < c.w.size(); ++i) {
    err_a = std::max(err_a, std::abs(da[i] - c.a_minus_inf[i]));
    err_b = std::max(err_b, std::abs(b[i] - c.b[i]));
  }
  std::printf("Ogilvie from exact K: max |A-Ainf| error / peak = %.3e, B error / peak = %.3e\n",
              err_a / max_abs(c.a_minus_inf), err_b / max_abs(c.b));
  // Piecewise-linear K with dt = 0.05 s: error O(dt^2 K''/8) ~ 1e-3 of the peak; 60 s truncation
  // leaves exp(-15). 0.2 % of the peak is the bound.
  EXPECT_LT(err_a, 2e-3 * max_abs(c.a_minus_inf));
  EXPECT_LT(err_b, 2e-3 * max_abs(c.b));

  // A_inf from A(w) and the K computed from the tabulated B only (the path used when a database
  // has no A_inf): within 1 % of the peak of A(w) - A_inf.
  const double a_inf = 2.5e6;
  std::vector<double> a;
  for (double x : c.a_minus_inf) a.push_back(a_inf + x);
  const RetardationFunction k = retardation_function(c.w, c.b, {0.05, 60.0, 0.0});
  double spread = 0.0;
  const double est = estimate_added_mass_inf(c.w, a, k, &spread);
  std::printf("A_inf estimate error / peak(A-Ainf) = %.3e, spread %.3e\n",
              (est - a_inf) / max_abs(c.a_minus_inf), spread / max_abs(c.a_minus_inf));
  EXPECT_LT(std::abs(est - a_inf), 1e-2 * max_abs(c.a_minus_inf));
}

TEST(Retardation, RejectsBadOptionsAndData) {
  const std::vector<double> w = {0.5, 1.0, 1.5}, b = {1.0, 2.0, 1.0};
  try {
    retardation_function(w, b, {-0.1, 10.0, 0.0});
    FAIL() << "expected InputError";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("retardation.time_step_s"), std::string::npos);
  }
  EXPECT_THROW(retardation_function(w, b, {0.05, 10.0, 0.5}), core::InputError);  // p <= 1
  EXPECT_THROW(retardation_function(std::vector<double>{0.5, 0.4, 1.0}, b), core::InputError);
  EXPECT_THROW(retardation_function(w, std::vector<double>{1.0, NAN, 1.0}), core::InputError);
  // Data above the Nyquist frequency pi/dt of the requested sampling are refused.
  EXPECT_THROW(retardation_function(std::vector<double>{1.0, 2.0, 80.0}, b, {0.05, 10.0, 0.0}),
               core::InputError);
}

}  // namespace
}  // namespace icesim::hydro
