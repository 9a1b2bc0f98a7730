// A cable whose top is attached to another block (a rigid body standing in for the crane tip).
#include <gtest/gtest.h>

#include "core/rigid_body_block.hpp"
#include "gear/cable_block.hpp"
#include "tests/gear/cable_test_util.hpp"

namespace icesim::gear {
namespace {

TEST(CableAttached, TopFollowsTheBodyAndTheWrenchActsAtTheAttachmentPoint) {
  // A very heavy body drifting at 0.2 m/s carries a hanging line 1 m to the side of its
  // reference point; in vacuum at rest the line pulls down with its weight, and the moment
  // about the body's reference point is r x F (Wrench::of_force_at).
  core::RigidBodyBlock::Params bp;
  bp.mass_kg = 1e12;
  bp.inertia_kg_m2 = core::Mat3::Identity() * 1e12;
  bp.velocity_m_s = core::Vec3(0.2, 0, 0);
  CableSection s;
  s.segments = 10;
  s.segment_length_m = 1.0;
  s.mass_per_length_kg_m = 2.0;
  s.axial_stiffness_n = 1e5;
  s.internal_damping_n_s = 20.0;
  CableParams p;
  p.sections = {s};
  p.top_end = EndKind::kAttached;
  p.attachment_point_m = {1.0, 0.0, 0.0};
  p.top_position_m = {1.0, 0.0, 0.0};
  p.bottom_position_m = {1.0, 0.0, -10.0};
  p.settling_damping_1_s = 2.0;
  core::System sys;
  sys.add(std::make_unique<core::RigidBodyBlock>("crane", bp));
  auto& cable = static_cast<CableBlock&>(sys.add(std::make_unique<CableBlock>("line", p, nullptr)));
  sys.connect("crane.pose", "line.top_pose");
  sys.connect("crane.twist", "line.top_twist");
  sys.connect("line.top_wrench", "crane.external_wrench");
  sys.finalize();
  std::vector<double> x(sys.state_size());
  sys.initial_state(x);
  const double t_end = 20.0;
  testing::run_rk4(sys, x, 0.8 * cable.stable_step_limit(), t_end, [](double) {});
  sys.evaluate_outputs(t_end, x);
  const std::size_t li = static_cast<std::size_t>(sys.find("line"));
  const auto w = testing::output(sys, li, "top_wrench");
  const double weight = 20.0 * 9.80665;
  // Steady drift: settling damping acts on absolute velocity, so the line trails slightly;
  // the vertical pull is the weight within 0.1 % (drag-like damping is horizontal).
  EXPECT_NEAR(w[2], -weight, 1e-3 * weight);
  // Moment about the body's reference point: r = (1, 0, 0) -> M = r x F (to 1e-5: the body
  // turns by ~1e-9 rad under the moment, and r_z F_x then enters).
  EXPECT_NEAR(w[4], -1.0 * w[2], 1e-5 * weight);
  EXPECT_NEAR(w[5], 1.0 * w[1], 1e-5 * weight);
  // The bottom node has followed the body: 0.2 m/s x 20 s = 4 m forward.
  const std::size_t n = cable.node_count();
  const std::size_t off = sys.state_offset(li);
  EXPECT_NEAR(x[off + CableBlock::position_index(n - 1, 0)], 1.0 + 0.2 * t_end, 0.5);
}

}  // namespace
}  // namespace icesim::gear
