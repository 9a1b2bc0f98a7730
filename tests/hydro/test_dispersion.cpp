// Verification of the linear dispersion relation omega^2 = g k tanh(k h).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/errors.hpp"
#include "hydro/dispersion.hpp"

using namespace icesim::hydro;

namespace {
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double g = 9.80665;
}  // namespace

// Independent table: roots x = k h of x tanh x = y, y = omega^2 h / g, computed for this test by
// 200 bisection steps in Python's decimal module at 50 significant digits (the y = 1 root,
// 1.19967864025773..., is the classical constant). Shallow (y = 0.001) to deep (y = 10) water;
// 2e-15 is ~10 ulps.
TEST(Dispersion, MatchesIndependentHighPrecisionTable) {
  struct Row {
    double y, x;
  };
  const Row table[] = {{0.001, 0.03162804803080889731}, {0.1, 0.32159590469121039970},
                       {0.5, 0.77170231920910422397},   {1.0, 1.19967864025773383391},
                       {2.0, 2.06533813897470472807},   {5.0, 5.00045360818390986643},
                       {10.0, 10.0000000412230691350}};
  for (const Row& r : table) {
    for (double h : {0.5, 10.0, 300.0}) {
      const double omega = std::sqrt(r.y * g / h);
      EXPECT_NEAR(wave_number(omega, h, g) * h / r.x, 1.0, 2e-15) << "y = " << r.y << " h = " << h;
    }
  }
}

// Deep water: exactly k = omega^2 / g for h = inf and once tanh(kh) rounds to 1.
TEST(Dispersion, DeepWaterLimit) {
  for (double w : {0.1, 0.5, 1.0, 3.0, 10.0}) {
    EXPECT_EQ(wave_number(w, inf, g), w * w / g);
    EXPECT_EQ(angular_frequency(w * w / g, inf, g), std::sqrt(g * (w * w / g)));
  }
  EXPECT_EQ(wave_number(2.0, 1000.0, g), 4.0 / g);  // kh = 408
  // Near-deep water, kh ~ 5.1: k / k0 - 1 = 1/tanh(kh) - 1 = 2 e^-2kh / (1 - e^-2kh), i.e.
  // 2 e^-2kh to a relative 1e-4 (e^-2kh = 3.7e-5): the solver does not snap to the deep limit.
  {
    const double k = wave_number(1.0, 50.0, g);
    const double e2 = std::exp(-2.0 * k * 50.0);
    EXPECT_NEAR((k * g - 1.0) / (2.0 * e2), 1.0, 1e-4);
  }
  EXPECT_DOUBLE_EQ(group_velocity(1.0, inf, g), 0.5 * std::sqrt(g / 1.0));  // c_g = c/2
  EXPECT_EQ(wave_number(0.0, 10.0, g), 0.0);
}

// Shallow water: x tanh x = y gives x = sqrt(y) (1 + y/6 + 11 y^2/360 + ...), so
// k sqrt(g h) / omega = 1 + y/6 up to a remainder below y^2 for small y.
TEST(Dispersion, ShallowWaterLimit) {
  for (double h : {0.01, 0.1, 1.0}) {
    for (double w : {0.01, 0.05, 0.1}) {
      const double y = w * w * h / g;
      ASSERT_LT(y, 0.002);
      const double ratio = wave_number(w, h, g) * std::sqrt(g * h) / w;
      EXPECT_NEAR(ratio, 1.0 + y / 6.0, y * y + 4e-16) << "h = " << h << " w = " << w;
      const double k = wave_number(w, h, g);
      EXPECT_NEAR(group_velocity(k, h, g) / std::sqrt(g * h), 1.0, y);  // c_g -> sqrt(g h)
    }
  }
}

// Residual of omega^2 = g k tanh(kh) and the round trip omega -> k -> omega, over 6 decades of
// depth and 3 of frequency: converged to a few ulps.
TEST(Dispersion, ResidualAndInverseRoundTrip) {
  double worst_residual = 0.0, worst_round_trip = 0.0;
  for (double h = 0.05; h < 2e4; h *= 1.7) {
    for (double w = 0.01; w < 20.0; w *= 1.3) {
      const double k = wave_number(w, h, g);
      worst_residual =
          std::max(worst_residual, std::abs(g * k * std::tanh(k * h) - w * w) / (w * w));
      worst_round_trip = std::max(worst_round_trip, std::abs(angular_frequency(k, h, g) / w - 1.0));
    }
  }
  EXPECT_LT(worst_residual, 1e-14);
  EXPECT_LT(worst_round_trip, 1e-14);
}

// Group velocity against the finite difference d omega / d k (central, step 1e-5 k: truncation
// O(1e-10), rounding O(1e-11)).
TEST(Dispersion, GroupVelocityIsDomegaDk) {
  for (double h : {2.0, 20.0, inf}) {
    for (double k : {0.01, 0.1, 1.0}) {
      const double dk = 1e-5 * k;
      const double fd =
          (angular_frequency(k + dk, h, g) - angular_frequency(k - dk, h, g)) / (2.0 * dk);
      EXPECT_NEAR(group_velocity(k, h, g) / fd, 1.0, 1e-9) << h << " " << k;
    }
  }
}

TEST(Dispersion, RejectsInvalidInput) {
  EXPECT_THROW(wave_number(-1.0, 10.0, g), icesim::core::InputError);
  EXPECT_THROW(wave_number(1.0, 0.0, g), icesim::core::InputError);
  EXPECT_THROW(wave_number(1.0, -5.0, g), icesim::core::InputError);
  EXPECT_THROW(wave_number(1.0, 10.0, 0.0), icesim::core::InputError);
  EXPECT_THROW(wave_number(std::nan(""), 10.0, g), icesim::core::InputError);
}
