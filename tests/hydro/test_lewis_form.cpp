// Lewis forms: mapping coefficients, validity range and the multipole (Ursell-Tasai) coefficients
// against Ursell's semicircle solution computed independently in ursell_semicircle.hpp.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/errors.hpp"
#include "hydro/frank_close_fit.hpp"
#include "hydro/lewis_form.hpp"
#include "tests/hydro/ursell_semicircle.hpp"

namespace icesim::hydro {
namespace {

constexpr double kRho = 1025.0, kG = 9.81;

TEST(LewisForm, SemicircleHasZeroMappingCoefficients) {
  const LewisCoefficients c = lewis_coefficients(2.0, 2.0, std::numbers::pi / 4.0);
  EXPECT_NEAR(c.a1, 0.0, 1e-12);
  EXPECT_NEAR(c.a3, 0.0, 1e-12);
  EXPECT_NEAR(c.scale_m, 2.0, 1e-12);
}

// The mapped contour must reproduce the half-breadth, draught and area it was built from
// (b = M(1+a1+a3), T = M(1-a1+a3), A = pi/2 M^2 (1 - a1^2 - 3 a3^2): Journee & Massie 2001, 6.3).
TEST(LewisForm, ContourReproducesBreadthDraughtAndArea) {
  for (auto [b, t, sigma] : {std::tuple{1.0, 1.0, 0.95}, std::tuple{1.5, 1.0, 0.8},
                             std::tuple{0.6, 1.0, 0.7}, std::tuple{2.0, 0.8, 0.9}}) {
    const LewisCoefficients c = lewis_coefficients(b, t, sigma);
    std::vector<double> y, z;
    lewis_contour(c, 4001, y, z);
    double area = 0.0;
    for (std::size_t i = 1; i < y.size(); ++i)
      area += (z[i] - z[i - 1]) * (y[i] + y[i - 1]);  // 2 int y dz
    EXPECT_NEAR(y.back(), b, 1e-9 * b);
    EXPECT_NEAR(-z.front(), t, 1e-9 * t);
    // Polygon of 4000 chords: relative area error O(1e-7).
    EXPECT_NEAR(area / (2.0 * b * t), sigma, 1e-5) << "b=" << b << " t=" << t;
  }
}

TEST(LewisForm, OutsideValidityRangeIsAnInputError) {
  EXPECT_THROW(lewis_coefficients(1.0, 1.0, 0.2), core::InputError);  // below (3pi/32)(2 - 1/H0)
  EXPECT_THROW(lewis_coefficients(1.0, 1.0, 1.3),
               core::InputError);  // above (pi/32)(10 + H0 + 1/H0)
  EXPECT_THROW(lewis_coefficients(-1.0, 1.0, 0.8), core::InputError);
  EXPECT_NO_THROW(lewis_coefficients(1.0, 1.0, 1.0));  // the square: a3 = -0.14, inside the range
}

// Heave of a semicircle against Ursell (1949). The reference and the Lewis code share no code;
// both are converged to better than 0.5 % in their truncations, so 3 % is the brief's tolerance
// with margin for the damping at high frequency, where b33 becomes small.
TEST(LewisForm, SemicircleHeaveMatchesUrsell) {
  const double r = 1.5;
  const LewisForm lewis(r, r, std::numbers::pi / 4.0);
  const double m0 = kRho * std::numbers::pi * r * r / 2.0;
  for (double xi : {0.05, 0.1, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 2.5}) {
    const double nu = xi / r, w = std::sqrt(nu * kG);
    const test::SemicircleHeave ref = test::ursell_semicircle_heave(r, nu);
    const SectionCoefficients2d c = lewis.solve(w, kRho, kG);
    EXPECT_NEAR(c.a33 / m0, ref.added_mass_coefficient, 0.03 * ref.added_mass_coefficient)
        << "xi=" << xi;
    EXPECT_NEAR(c.b33 / (m0 * w), ref.damping_coefficient, 0.03 * ref.damping_coefficient)
        << "xi=" << xi;
  }
}

// Sway of a Lewis form: the multipole method against Frank close-fit on the same contour. Two
// independent discretisations of the same boundary-value problem; both converge to < 1 %, the
// lid of the Frank solver adds an O(panel) error of about 1 % of the low-frequency a22 here.
TEST(LewisForm, SwayMatchesFrankCloseFitOnTheSameContour) {
  for (auto [b, t, sigma] :
       {std::tuple{1.0, 1.0, std::numbers::pi / 4.0}, std::tuple{1.5, 1.0, 0.8}}) {
    const LewisForm lewis(b, t, sigma);
    std::vector<double> y, z;
    lewis_contour(lewis.coefficients(), 65, y, z);
    FrankCloseFit frank(y, z, FrankParams{64});
    const double m0 = kRho * std::numbers::pi * b * b / 2.0;
    for (double xi : {0.1, 0.3, 0.6, 1.0, 1.5}) {
      const double w = std::sqrt(xi / b * kG);
      const SectionCoefficients2d cl = lewis.solve(w, kRho, kG);
      const SectionCoefficients2d cf = frank.solve(w, kRho, kG);
      // Scale: the zero-frequency-like sway added mass, so small values near the a22 minimum
      // are compared on the same absolute footing.
      const double scale_a = std::max(std::abs(cf.a22), 0.5 * m0);
      const double scale_b = std::max(std::abs(cf.b22), 0.25 * m0 * w);
      EXPECT_NEAR(cl.a22, cf.a22, 0.03 * scale_a) << "xi=" << xi << " b=" << b;
      EXPECT_NEAR(cl.b22, cf.b22, 0.03 * scale_b) << "xi=" << xi << " b=" << b;
      EXPECT_NEAR(cl.a33, cf.a33, 0.02 * cf.a33) << "xi=" << xi << " b=" << b;
      EXPECT_NEAR(cl.b33, cf.b33, 0.03 * std::max(cf.b33, 0.1 * m0 * w))
          << "xi=" << xi << " b=" << b;
    }
  }
}

}  // namespace
}  // namespace icesim::hydro
