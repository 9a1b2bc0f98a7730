// Static verification of the cable block: the elastic catenary with part of the line on the
// seabed, and a weighted rope in a uniform current.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "gear/cable_block.hpp"
#include "tests/gear/cable_test_util.hpp"
#include "tests/gear/uniform_current_water.hpp"
#include "tests/verification/elastic_catenary.hpp"

namespace icesim::gear {
namespace {

constexpr double kPi = 3.14159265358979323846;

// dt 0: 0.8 x the method's stable step.
void check_catenary(const std::string& method, double dt, double t_end) {
  // 100 m chain-like line, anchor on a 30 m deep seabed, fairlead at the surface 80 m away.
  const double depth = 30.0, span = 80.0;
  CableSection s;
  s.segments = 50;
  s.segment_length_m = 2.0;
  s.mass_per_length_kg_m = 10.0;
  s.diameter_m = 0.05;
  s.axial_stiffness_n = 1.0e6;
  s.internal_damping_n_s = 2.0e3;
  CableParams p;
  p.sections = {s};
  p.top_end = EndKind::kFixed;
  p.bottom_end = EndKind::kFixed;
  p.top_position_m = {span, 0.0, 0.0};
  p.bottom_position_m = {0.0, 0.0, -depth};
  p.settling_damping_1_s = 0.5;         // settle quickly; vanishes with the velocities at rest
  p.seabed.friction_coefficient = 0.0;  // the analytic solution is frictionless (C_B = 0)
  auto water = std::make_shared<testing::UniformCurrentWater>(core::Vec3::Zero(), depth);
  core::System sys;
  auto& cable = static_cast<CableBlock&>(sys.add(std::make_unique<CableBlock>("cable", p, water)));
  sys.finalize();
  std::vector<double> x(sys.state_size());
  sys.initial_state(x);
  const bool imex = method.rfind("imex_", 0) == 0;
  if (dt == 0) dt = 0.8 * (imex ? cable.explicit_part_step_limit() : cable.stable_step_limit());
  testing::run_fixed(sys, x, method, dt, t_end, [](double) {});
  sys.evaluate_outputs(t_end, x);

  const double area = 0.25 * kPi * s.diameter_m * s.diameter_m;
  const double w = (s.mass_per_length_kg_m - 1025.0 * area) * 9.80665;  // submerged weight, N/m
  const auto exact = verification::elastic_catenary(span, depth, 100.0, w, s.axial_stiffness_n);
  ASSERT_GT(exact.grounded_length_m, 10.0);  // the case really has line on the seabed
  const double tension = testing::output(sys, 0, "top_tension")[0];
  // Grounded length from the seabed reaction: it carries the submerged weight of the grounded
  // line except the anchor node's half segment, which the anchor holds.
  const double bed = testing::output(sys, 0, "seabed_normal_force")[0];
  const double grounded = bed / w + 0.5 * s.segment_length_m;
  ::testing::Test::RecordProperty("tension_model_n", std::to_string(tension));
  ::testing::Test::RecordProperty("tension_exact_n", std::to_string(exact.fairlead_tension_n()));
  ::testing::Test::RecordProperty("grounded_model_m", std::to_string(grounded));
  ::testing::Test::RecordProperty("grounded_exact_m", std::to_string(exact.grounded_length_m));
  std::printf("catenary (%s, dt %.3g s): T %.3f vs %.3f N; grounded %.4f vs %.4f m\n",
              method.c_str(), dt, tension, exact.fairlead_tension_n(), grounded,
              exact.grounded_length_m);
  // 1 %: the brief's criterion; the lumped line's error is O(segment length^2) well below it.
  EXPECT_NEAR(tension, exact.fairlead_tension_n(), 0.01 * exact.fairlead_tension_n());
  EXPECT_NEAR(grounded, exact.grounded_length_m, 0.01 * exact.grounded_length_m);
  // The horizontal force on the fairlead is H.
  const auto wr = testing::output(sys, 0, "top_wrench");
  EXPECT_NEAR(-wr[0], exact.horizontal_n, 0.01 * exact.horizontal_n);
  // At rest: every free node's velocity is tiny (the settling damping no longer matters).
  for (std::size_t i = 0; i < cable.node_count(); ++i)
    for (int k = 0; k < 3; ++k) EXPECT_LT(std::abs(x[CableBlock::velocity_index(i, k)]), 1e-3);
}

TEST(CableStatics, ElasticCatenaryWithSeabedMatchesAnalytic) { check_catenary("rk4", 0.0, 80.0); }

TEST(CableStatics, ElasticCatenaryWithSeabedMatchesAnalyticImex) {
  // The IMEX step is 50 ms, ~11x the explicit axial limit of this line. Slow (~6-15 s on the
  // shared machine): the slack start falling onto the seabed forces many step halvings.
  check_catenary("imex_ark324", 0.05, 80.0);
}

TEST(CableStatics, WeightedRopeInCurrentSettlesAtDragAngle) {
  // A neutrally buoyant, drag-free rope carries a clump weight with drag: at rest the rope is
  // straight and leans at tan(theta) = D / W_submerged, D = 1/2 rho Cd A U^2 (Morison drag).
  // Drag overdamps the swing (slow mode rate ~ (W/L) / (rho Cd A U)), so the rope is short and
  // the clump heavy enough to settle to ~1e-6 within the run.
  const double u = 1.0, rho = 1025.0, g = 9.80665;
  CableSection s;
  s.segments = 10;
  s.segment_length_m = 1.0;
  s.diameter_m = 0.02;
  s.mass_per_length_kg_m = rho * 0.25 * kPi * s.diameter_m * s.diameter_m;  // neutral
  s.axial_stiffness_n = 1.0e5;
  s.internal_damping_n_s = 50.0;
  s.normal_drag_coefficient = 0.0;
  s.tangential_drag_coefficient = 0.0;
  PointMass clump{10, 170.0, 0.01, 0.5, 1.0, 0.5};
  CableParams p;
  p.sections = {s};
  p.point_masses = {clump};
  p.top_position_m = {0, 0, -1.0};
  p.bottom_position_m = {0, 0, -11.0};
  p.settling_damping_1_s = 1.0;
  auto water = std::make_shared<testing::UniformCurrentWater>(core::Vec3(u, 0, 0));
  core::System sys;
  auto& cable = static_cast<CableBlock&>(sys.add(std::make_unique<CableBlock>("cable", p, water)));
  sys.finalize();
  std::vector<double> x(sys.state_size());
  sys.initial_state(x);
  testing::run_rk4(sys, x, 0.8 * cable.stable_step_limit(), 60.0, [](double) {});
  const std::size_t n = cable.node_count();
  auto pos = [&](std::size_t i, int axis) { return x[CableBlock::position_index(i, axis)]; };
  auto vel = [&](std::size_t i, int axis) { return x[CableBlock::velocity_index(i, axis)]; };
  const double dx = pos(n - 1, 0) - pos(0, 0), dz = pos(n - 1, 2) - pos(0, 2);
  const double drag = 0.5 * rho * clump.drag_coefficient * clump.drag_area_m2 * u * u;
  const double weight = (clump.mass_kg - rho * clump.volume_m3) * g;
  const double expected = drag / weight;
  std::printf("current: tan(theta) %.6f vs %.6f (bottom velocity %.2e %.2e m/s)\n", dx / -dz,
              expected, vel(n - 1, 0), vel(n - 1, 2));
  // 0.1 %: the state is at rest to ~1e-6 m/s, so only the settling residue remains.
  EXPECT_NEAR(dx / -dz, expected, 1e-3 * expected);
  // Straight: the middle node lies on the chord.
  const std::size_t m = n / 2;
  const double frac = (pos(m, 2) - pos(0, 2)) / dz;
  EXPECT_NEAR(pos(m, 0), pos(0, 0) + frac * dx, 1e-3);
}

}  // namespace
}  // namespace icesim::gear
