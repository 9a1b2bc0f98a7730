// The winch: hauling in removes nodes at the top, paying out inserts them.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "gear/cable_block.hpp"
#include "tests/gear/cable_test_util.hpp"
#include "tests/gear/uniform_current_water.hpp"

namespace icesim::gear {
namespace {

CableParams pot_line(double speed) {
  CableSection s;
  s.segments = 30;
  s.segment_length_m = 1.0;
  s.mass_per_length_kg_m = 0.5;
  s.diameter_m = 0.02;
  s.axial_stiffness_n = 1.0e5;
  s.internal_damping_n_s = 50.0;
  CableParams p;
  p.sections = {s};
  p.point_masses = {PointMass{30, 20.0, 0.005, 0.3, 1.2, 0.5}};  // a pot at the bottom
  p.top_position_m = {0, 0, 5.0};
  p.bottom_position_m = {0, 0, -25.0};
  p.settling_damping_1_s = 1.0;
  p.winch.enabled = true;
  p.winch.speed_m_s = speed;
  p.winch.start_time_s = 5.0;
  return p;
}

// dt 0: 0.8 x the rk4 stable step.
void check_hauling(const std::string& method, double dt) {
  const double v = 0.5;
  auto water = std::make_shared<testing::UniformCurrentWater>();
  core::System sys;
  auto& cable =
      static_cast<CableBlock&>(sys.add(std::make_unique<CableBlock>("cable", pot_line(v), water)));
  sys.finalize();
  std::vector<double> x(sys.state_size());
  sys.initial_state(x);
  sys.evaluate_outputs(0.0, x);
  const double m0 = testing::output(sys, 0, "total_mass")[0];
  const double l0 = testing::output(sys, 0, "unstretched_length")[0];
  double prev_t = std::nan(""), prev_n = 31, last_tension = 0.0;
  double worst_jump_removal = 0.0, worst_jump_other = 0.0;
  int removals = 0;
  if (dt == 0) dt = 0.8 * cable.stable_step_limit();
  testing::run_fixed(sys, x, method, dt, 17.0, [&](double t) {
    const double tension = testing::output(sys, 0, "top_tension")[0];
    const double n = testing::output(sys, 0, "node_count")[0];
    const double len = testing::output(sys, 0, "unstretched_length")[0];
    const double mass = testing::output(sys, 0, "total_mass")[0];
    const double hauled = testing::output(sys, 0, "hauled_mass")[0];
    const double hauled_length = v * std::max(0.0, t - 5.0);
    // Unstretched length follows the winch; merges change it only by the strain difference of
    // the two merged segments times the short one's length (< 1e-3 m here).
    // The winch starts with a jump in speed; the step across it integrates the jump with an
    // error of up to v dt (1e-2 m at 20 ms), which stays in the bookkeeping afterwards.
    const double tol = std::max(2e-3, v * dt);
    EXPECT_NEAR(len, l0 - hauled_length, tol) << "t = " << t;
    // First removal after 0.5 m, then one per nominal metre (+-1 for event granularity).
    EXPECT_NEAR(n, 31 - std::floor(hauled_length + 0.5), 1.0) << "t = " << t;
    // Mass conservation: what left the line is what the winch took.
    EXPECT_NEAR(m0 - mass, hauled, 1e-9 * m0) << "t = " << t;
    // And it is the rope's mass per length times the hauled length (merge corrections tiny).
    EXPECT_NEAR(hauled, 0.5 * hauled_length, std::max(2e-3, 0.5 * v * dt)) << "t = " << t;
    if (!std::isnan(prev_t) && t > 6.0) {
      const double jump = std::abs(tension - last_tension);
      if (n != prev_n) {
        ++removals;
        worst_jump_removal = std::max(worst_jump_removal, jump);
      } else {
        worst_jump_other = std::max(worst_jump_other, jump);
      }
    }
    prev_t = t;
    prev_n = n;
    last_tension = tension;
  });
  sys.evaluate_outputs(17.0, x);
  const double tension = testing::output(sys, 0, "top_tension")[0];
  std::printf(
      "winch (%s, dt %.3g s): %d removals, worst tension jump at removal %.4f N, elsewhere "
      "%.4f N, T %.2f N\n",
      method.c_str(), dt, removals, worst_jump_removal, worst_jump_other, tension);
  EXPECT_GE(removals, 5);
  // Smooth: a removal moves the top tension by under 1 % of its value.
  EXPECT_LT(worst_jump_removal, 0.01 * tension);
}

TEST(Winch, HaulingFollowsSpeedAccountsMassAndKeepsTensionSmooth) { check_hauling("rk4", 0.0); }

TEST(Winch, HaulingWithImexFollowsSpeedAccountsMassAndKeepsTensionSmooth) {
  check_hauling("imex_ark324", 0.02);
}

TEST(Winch, PayingOutInsertsNodes) {
  const double v = -0.5;
  auto water = std::make_shared<testing::UniformCurrentWater>();
  core::System sys;
  auto& cable =
      static_cast<CableBlock&>(sys.add(std::make_unique<CableBlock>("cable", pot_line(v), water)));
  sys.finalize();
  std::vector<double> x(sys.state_size());
  sys.initial_state(x);
  sys.evaluate_outputs(0.0, x);
  const double m0 = testing::output(sys, 0, "total_mass")[0];
  const double dt = 0.8 * cable.stable_step_limit();
  testing::run_rk4(sys, x, dt, 11.0, [&](double) {});
  sys.evaluate_outputs(11.0, x);
  // The winch starts inside one step, so the paid-out length is exact to within |v| dt.
  const double tol = 0.5 * dt;
  // 3 m paid out: the top segment (1 m) grows past 1.5 m at 0.5 m, then every metre.
  EXPECT_EQ(testing::output(sys, 0, "node_count")[0], 31 + 3);
  EXPECT_NEAR(testing::output(sys, 0, "unstretched_length")[0], 33.0, tol);
  EXPECT_NEAR(testing::output(sys, 0, "total_mass")[0] - m0, 0.5 * 3.0, 0.5 * tol);
  EXPECT_NEAR(testing::output(sys, 0, "hauled_mass")[0], -0.5 * 3.0, 0.5 * tol);
}

}  // namespace
}  // namespace icesim::gear
