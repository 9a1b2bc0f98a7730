// Frank close-fit: a semicircle against Ursell (independent reference), exact high-frequency and
// roll limits, a rectangle (B/T = 2) against its Lewis form, and irregular-frequency suppression at
// the analytically known irregular frequencies of the rectangle.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/errors.hpp"
#include "hydro/frank_close_fit.hpp"
#include "hydro/green_function_2d.hpp"
#include "hydro/lewis_form.hpp"
#include "tests/hydro/ursell_semicircle.hpp"

namespace icesim::hydro {
namespace {

constexpr double kRho = 1025.0, kG = 9.81;
constexpr double kPi = std::numbers::pi;

void semicircle(double r, int n, std::vector<double>& y, std::vector<double>& z) {
  y.clear();
  z.clear();
  for (int i = 0; i <= n; ++i) {
    const double t = 0.5 * kPi * i / n;
    y.push_back(r * std::sin(t));
    z.push_back(-r * std::cos(t));
  }
  z.back() = 0.0;
}

// exp(w) E1(w) against A&S Table 5.6 style values computed from the defining integral by
// quadrature here: E1(x) for real x and the principal-value relation F = Re[e^w (E1 + i pi)].
TEST(GreenFunction2d, PrincipalValueIntegralMatchesQuadrature) {
  const double nu = 1.3;
  for (auto [y, z] :
       {std::pair{0.3, -0.5}, std::pair{2.0, -0.4}, std::pair{0.0, -1.0}, std::pair{5.0, -0.2}}) {
    // Reference: F by the test's own ray/real-axis quadrature of the complex PV integral.
    const std::complex<double> p = test::wave_source_pv(std::complex<double>(y, z), nu);
    const RegularWavePart s = regular_wave_part(y, z, nu);
    const double f = s.s - std::log(std::hypot(y, z));
    EXPECT_NEAR(f, p.real(), 1e-8) << "y=" << y << " z=" << z;
  }
  // Continued-fraction branch against the series branch at the switch radius.
  const std::complex<double> w(-19.9, 3.0), w2(-20.1, 3.0);
  EXPECT_NEAR(std::abs(exp_e1(w) - exp_e1(w2)), 0.0, 2e-3);  // smooth, |d/dw| ~ 1/|w|^2
}

// Heave of a semicircle against Ursell (1949): 3 % (brief). Frank's polygon of 48 chords has an
// area error of 0.03 % and the solution converges at second order in the panel size.
TEST(FrankCloseFit, SemicircleHeaveMatchesUrsell) {
  const double r = 2.0;
  std::vector<double> y, z;
  semicircle(r, 48, y, z);
  FrankCloseFit frank(y, z, FrankParams{48});
  const double m0 = kRho * kPi * r * r / 2.0;
  for (double xi : {0.05, 0.1, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 2.5}) {
    const double nu = xi / r, w = std::sqrt(nu * kG);
    const test::SemicircleHeave ref = test::ursell_semicircle_heave(r, nu);
    const SectionCoefficients2d c = frank.solve(w, kRho, kG);
    EXPECT_NEAR(c.a33 / m0, ref.added_mass_coefficient, 0.03 * ref.added_mass_coefficient)
        << "xi=" << xi;
    EXPECT_NEAR(c.b33 / (m0 * w), ref.damping_coefficient, 0.03 * ref.damping_coefficient)
        << "xi=" << xi;
    // Roll about the centre of a circle moves no water (normal velocity y nz - z ny = 0).
    EXPECT_NEAR(c.a44, 0.0, 1e-3 * m0 * r * r);
    EXPECT_NEAR(c.b44, 0.0, 1e-3 * m0 * r * r * w);
    EXPECT_GT(c.b22, 0.0);
  }
}

// As omega -> infinity (phi = 0 on z = 0) the heaving semicircle is half of a circle in unbounded
// fluid: a33 = rho pi R^2 / 2 exactly (Ursell 1949; Journee & Massie 2001, 6.3).
TEST(FrankCloseFit, SemicircleInfiniteFrequencyAddedMass) {
  const double r = 1.0;
  std::vector<double> y, z;
  semicircle(r, 64, y, z);
  FrankCloseFit frank(y, z, FrankParams{64});
  const SectionCoefficients2d c = frank.solve_infinite_frequency(kRho);
  EXPECT_NEAR(c.a33 / (kRho * kPi * r * r / 2.0), 1.0, 0.01);
  EXPECT_EQ(c.b33, 0.0);
  // The finite-frequency solution approaches it (xi = 40).
  const SectionCoefficients2d h = frank.solve(std::sqrt(40.0 * kG / r), kRho, kG);
  EXPECT_NEAR(h.a33 / c.a33, 1.0, 0.05);
}

// Frank on the exact Lewis contour against the Lewis multipole method (same shape, independent
// methods): 2 % on heave. Then the true rectangle B/T = 2 against its Lewis form (same b, T and
// sigma = 1): the Lewis form rounds the bilge (a3 = -0.14), which Vugts (1968) and Journee &
// Massie (6.3) show to change heave coefficients by up to about 10 %; we allow 12 %.
TEST(FrankCloseFit, RectangleAgainstLewisForm) {
  const double b = 1.0, t = 1.0;
  const LewisForm lewis(b, t, 1.0);
  std::vector<double> ly, lz;
  lewis_contour(lewis.coefficients(), 65, ly, lz);
  FrankCloseFit on_lewis(ly, lz, FrankParams{64});
  FrankCloseFit rectangle({0.0, b, b}, {-t, -t, 0.0}, FrankParams{40});
  const double m0 = kRho * kPi * b * b / 2.0;
  for (double xi : {0.1, 0.25, 0.5, 0.75, 1.0, 1.25}) {
    const double w = std::sqrt(xi / b * kG);
    const SectionCoefficients2d cl = lewis.solve(w, kRho, kG);
    const SectionCoefficients2d cf = on_lewis.solve(w, kRho, kG);
    const SectionCoefficients2d cr = rectangle.solve(w, kRho, kG);
    EXPECT_NEAR(cf.a33, cl.a33, 0.02 * cl.a33) << "xi=" << xi;
    EXPECT_NEAR(cf.b33, cl.b33, 0.02 * cl.b33 + 0.005 * m0 * w) << "xi=" << xi;
    EXPECT_NEAR(cr.a33, cl.a33, 0.12 * cl.a33) << "xi=" << xi;
    EXPECT_NEAR(cr.b33, cl.b33, 0.12 * cl.b33 + 0.01 * m0 * w) << "xi=" << xi;
    // The rectangle, with more displaced fluid near the bilge, has the larger heave added mass.
    EXPECT_GT(cr.a33, cl.a33) << "xi=" << xi;
  }
}

// Irregular frequencies of a source distribution are the eigenfrequencies of the interior
// problem phi = 0 on the contour, phi_z = nu phi on the lid (John 1950). For a rectangle of beam
// B and draught T: phi = cos(k y) sinh(k (z + T)), k = n pi / B, nu = k coth(k T); n = 1 is
// symmetric (heave), n = 2 antisymmetric (sway, roll). For B = 2, T = 1: nu = 1.7127 and 3.1533.
TEST(FrankCloseFit, IrregularFrequenciesAreSuppressedByTheLid) {
  const double b = 1.0, t = 1.0;
  const std::vector<double> y{0.0, b, b}, z{-t, -t, 0.0};
  FrankCloseFit plain(y, z, FrankParams{40, 0});
  FrankCloseFit lid(y, z, FrankParams{40, -1});
  const double m0 = kRho * kPi * b * b / 2.0;
  for (int n : {1, 2}) {
    const double k = n * kPi / (2.0 * b);
    const double nu_irr = k / std::tanh(k * t);
    const double w = std::sqrt(nu_irr * kG);
    const SectionCoefficients2d cp = plain.solve(w, kRho, kG);
    const double rc_plain =
        n == 1 ? plain.last_rcond_symmetric() : plain.last_rcond_antisymmetric();
    const SectionCoefficients2d cl = lid.solve(w, kRho, kG);
    // Neighbours 4 % away on either side, with the lid: the lid result must be smooth there.
    const SectionCoefficients2d lo = lid.solve(w * 0.98, kRho, kG);
    const SectionCoefficients2d hi = lid.solve(w * 1.02, kRho, kG);
    if (n == 1) {
      EXPECT_NEAR(cl.a33, 0.5 * (lo.a33 + hi.a33), 0.01 * cl.a33);
      EXPECT_NEAR(cl.b33, 0.5 * (lo.b33 + hi.b33), 0.05 * cl.b33);
      EXPECT_GT(cl.b33, 0.0);
      // Without the lid the heave solution is spoiled (here the damping even turns negative).
      EXPECT_GT(std::abs(cp.b33 - cl.b33), 2.0 * cl.b33);
    } else {
      EXPECT_NEAR(cl.a22, 0.5 * (lo.a22 + hi.a22), 0.02 * m0);
      EXPECT_NEAR(cl.b22, 0.5 * (lo.b22 + hi.b22), 0.02 * m0 * w);
      EXPECT_GT(std::abs(cp.b22 - cl.b22), 0.1 * cl.b22);
    }
    // Detection: the plain system's condition collapses at the irregular frequency.
    plain.solve(0.9 * w, kRho, kG);
    const double rc_near = n == 1 ? plain.last_rcond_symmetric() : plain.last_rcond_antisymmetric();
    EXPECT_LT(rc_plain, 0.1 * rc_near) << "n=" << n;
  }
}

TEST(FrankCloseFit, RejectsContoursNotEndingOnTheWaterline) {
  EXPECT_THROW(FrankCloseFit({0.0, 1.0}, {-1.0, -0.2}), core::InputError);
  EXPECT_THROW(FrankCloseFit({0.0, -1.0}, {-1.0, 0.0}), core::InputError);
  EXPECT_THROW(FrankCloseFit({0.0, 1.0}, {-1.0, 0.0}, FrankParams{2}), core::InputError);
}

}  // namespace
}  // namespace icesim::hydro
