// Regular waves: the steady heave response of the block matches the frequency-domain RAO
//   |z| / a = |X3(w)| / | -w^2 (m + A33(w)) + j w (B33(w) + B_visc) + C33 |
// with the exact A(w), B(w) of the closed-form kernel. Plus unit checks of the excitation
// interpolation, symmetry and encounter frequency.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "hydro/sea_state.hpp"
#include "run_system.hpp"
#include "synthetic_ship.hpp"
#include "tests/vessel/regular_wave_fit.hpp"
#include "vessel/cummins_vessel_block.hpp"

namespace icesim::vessel {
namespace {

std::shared_ptr<hydro::SeaState> regular_wave(double a, double w, double dir, double g) {
  return vessel_testing::regular_wave(a, w, dir, g, 0.3);
}
using vessel_testing::harmonic_amplitude;

TEST(WaveResponse, SteadyHeaveMatchesFrequencyDomainRao) {
  const double g = 9.80665, amp = 0.5;
  const auto kernel = testing::ship_heave_kernel();
  for (double w : {0.6, 1.1, 1.6}) {
    VesselParams p = testing::synthetic_ship_params();
    p.linear_damping[2] = 1.0e5;  // also checks that B_visc enters like B(w)
    core::System sys;
    sys.add(std::make_unique<CumminsVesselBlock>("ship", p, regular_wave(amp, w, 0.0, g)));
    sys.finalize();
    const double period = 2 * M_PI / w;
    const double t_end = 160.0, window = std::floor(30.0 / period) * period;
    std::vector<double> ts, zs;
    testing::run_system(sys, testing::rk4(0.02), t_end,
                        [&](double t, const std::vector<double>& x) {
                          if (t >= t_end - window - 1e-9) {
                            ts.push_back(t);
                            zs.push_back(x[2]);
                          }
                        });
    const double measured = harmonic_amplitude(ts, zs, w);
    const std::complex<double> j(0, 1);
    const std::complex<double> h =
        -w * w * (testing::kMass + testing::kHeaveAddedInf + kernel.added_mass_minus_inf(w)) +
        j * w * (kernel.damping(w) + p.linear_damping[2]) + testing::kHeaveStiffness;
    const double expected = std::abs(testing::heave_excitation(w, g)) * amp / std::abs(h);
    std::printf("w = %.2f rad/s: |z| = %.5f m, RAO %.5f m, error %.3f %%\n", w, measured, expected,
                100 * (measured / expected - 1));
    // 2 % (issue 5): fit error of B, A (< 2 %), RK4 at w dt < 0.04 (~1e-6) and the transient
    // (decayed by e^-10 after 130 s) all stay below it.
    EXPECT_NEAR(measured / expected, 1.0, 0.02) << "w = " << w;
  }
}

TEST(WaveExcitation, InterpolatesAtNodesAndMirrorsForSymmetricHulls) {
  auto db = testing::synthetic_ship_database();
  db->excitation_at(1, 10, 1) = {3.0, -1.0};  // sway at beam seas
  const WaveExcitation ex(*db, regular_wave(1.0, 1.0, 0.0, db->g_m_s2)->components());
  const double w10 = db->omega_rad_s[10];
  EXPECT_NEAR(std::abs(ex.transfer(2, w10, 0.0) - testing::heave_excitation(w10, db->g_m_s2)), 0,
              1e-9);
  // Headings tabulated on [0, pi]: port-starboard symmetry flips sway.
  EXPECT_NEAR(std::abs(ex.transfer(1, w10, M_PI / 2) - std::complex<double>(3, -1)), 0, 1e-9);
  EXPECT_NEAR(std::abs(ex.transfer(1, w10, -M_PI / 2) - std::complex<double>(-3, 1)), 0, 1e-9);
  // Half-way in frequency: linear interpolation.
  const double wm = 0.5 * (db->omega_rad_s[20] + db->omega_rad_s[21]);
  const auto xm = 0.5 * (testing::heave_excitation(db->omega_rad_s[20], db->g_m_s2) +
                         testing::heave_excitation(db->omega_rad_s[21], db->g_m_s2));
  EXPECT_NEAR(std::abs(ex.transfer(2, wm, 0.3) - xm), 0, 1e-9 * std::abs(xm));
  EXPECT_EQ(ex.transfer(2, 7.0, 0.0), std::complex<double>(0.0));  // beyond the table
}

TEST(WaveExcitation, ForwardSpeedGivesTheEncounterFrequency) {
  // A ship moving at U into head seas (waves travel along -x while it moves along +x: beta = pi)
  // sees its heave force oscillate at w_e = w + k U; counted from zero crossings over 200 s.
  auto db = testing::synthetic_ship_database();
  const double g = db->g_m_s2, w = 0.8, u = 5.0, k = w * w / g;
  const WaveExcitation ex(*db, regular_wave(1.0, w, M_PI, g)->components());
  int crossings = 0;
  double prev = 0;
  const double dt = 0.01, duration = 200;
  for (int n = 0; n <= static_cast<int>(duration / dt); ++n) {
    const double t = n * dt;
    const double f = ex.force(t, u * t, 0.0, 0.0, u, nullptr)[2];
    if (n > 0 && (prev > 0) != (f > 0)) ++crossings;
    prev = f;
  }
  const double we = w + k * u;  // w - k U cos(beta), beta = pi (Fossen 2011)
  const double expected = 2 * duration * we / (2 * M_PI);
  std::printf("encounter: %d crossings, expected %.1f\n", crossings, expected);
  EXPECT_NEAR(crossings, expected, 2.0);  // +-1 crossing at each end
}

}  // namespace
}  // namespace icesim::vessel
