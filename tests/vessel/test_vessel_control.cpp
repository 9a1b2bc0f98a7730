// Resistance, propulsion and guidance of the vessel block in calm water: the PI speed controller
// reaches and holds the set speed, LOS waypoint guidance follows a polyline with bounded
// cross-track error, and the towing carriage reports the calm-water resistance as tow force.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/errors.hpp"
#include "run_system.hpp"
#include "synthetic_ship.hpp"
#include "vessel/calm_water_resistance.hpp"
#include "vessel/cummins_vessel_block.hpp"

namespace icesim::vessel {
namespace {

// R = 5000 U^2 N tabulated at 0, 2, 4, 6 m/s.
CalmWaterResistanceParams table_resistance() {
  CalmWaterResistanceParams r;
  r.model = "table";
  r.table_speed_m_s = {0, 2, 4, 6};
  r.table_resistance_n = {0, 2.0e4, 8.0e4, 1.8e5};
  return r;
}

// Output value by port name after a full evaluation at state x.
double output_scalar(core::System& sys, double t, const std::vector<double>& x,
                     const std::string& port) {
  sys.evaluate_outputs(t, x);
  const core::Block& b = sys.block(0);
  for (const auto& p : b.output_ports())
    if (p.name == port) return sys.outputs_of(0)[p.offset];
  throw std::runtime_error("no port " + port);
}

TEST(CalmWaterResistance, TableAndIttc57) {
  const CalmWaterResistance t(table_resistance());
  EXPECT_DOUBLE_EQ(t.resistance_n(3.0), 5.0e4);  // linear between the rows
  EXPECT_DOUBLE_EQ(t.resistance_n(8.0), 1.8e5 * (8.0 / 6.0) * (8.0 / 6.0));
  EXPECT_DOUBLE_EQ(t.surge_force_n(-3.0), 5.0e4);
  // ITTC 1957: Re = 1e9 -> C_F = 0.075 / 7^2.
  EXPECT_NEAR(ittc57_friction_coefficient(1e9), 0.075 / 49.0, 1e-15);
  CalmWaterResistanceParams p;
  p.model = "ittc57";
  p.wetted_surface_m2 = 1000;
  p.waterline_length_m = 60;
  p.form_factor = 0.2;
  const CalmWaterResistance r(p);
  const double u = 5.0, re = u * 60 / 1.19e-6;
  EXPECT_NEAR(r.resistance_n(u),
              0.5 * 1025 * 1000 * 25 * 1.2 * 0.075 / std::pow(std::log10(re) - 2, 2), 1e-6);
  p.form_factor = -1;
  EXPECT_THROW(p.validate(), core::InputError);
}

TEST(SpeedController, AntiWindupHoldsTheIntegralWhileSaturated) {
  SpeedControllerParams p;
  p.enabled = true;
  p.set_speed_m_s = 5.0;
  p.max_thrust_n = 1.0e5;
  const SpeedControlOutput s = speed_control(p, 0.0, 0.0, 2.0e5);
  EXPECT_DOUBLE_EQ(s.thrust_n, 1.0e5);
  EXPECT_DOUBLE_EQ(s.integral_rate_m_s, 0.0);
  const SpeedControlOutput s2 = speed_control(p, 6.0, 0.0, 0.0);  // desaturating: integrates
  EXPECT_DOUBLE_EQ(s2.integral_rate_m_s, -1.0);
}

TEST(VesselControl, SpeedControllerReachesAndHoldsTheSetSpeed) {
  VesselParams p = testing::synthetic_ship_params();
  p.resistance = table_resistance();
  p.speed_control.enabled = true;
  p.speed_control.set_speed_m_s = 4.0;
  p.speed_control.max_thrust_n = 3.0e5;
  core::System sys;
  sys.add(std::make_unique<CumminsVesselBlock>("ship", p));
  sys.finalize();
  double max_dev_late = 0, last_u = 0;
  std::vector<double> last_x;
  testing::run_system(sys, testing::rk4(0.1), 200.0, [&](double t, const std::vector<double>& x) {
    if (t > 100) max_dev_late = std::max(max_dev_late, std::abs(x[6] - 4.0));
    last_u = x[6];
    last_x = x;
  });
  const double thrust = output_scalar(sys, 200.0, last_x, "thrust");
  std::printf("speed after 200 s %.5f m/s, max deviation after 100 s %.2e, thrust %.0f N\n", last_u,
              max_dev_late, thrust);
  EXPECT_LT(max_dev_late, 0.01);  // holds 4 m/s within 0.25 %
  // At steady speed the thrust balances resistance + linear surge damping: 8e4 + 2e4 * 4.
  EXPECT_NEAR(thrust, 8.0e4 + 2.0e4 * 4.0, 0.01 * 1.6e5);
}

TEST(VesselControl, WaypointGuidanceFollowsAPolyline) {
  VesselParams p = testing::synthetic_ship_params();
  p.resistance = table_resistance();
  p.speed_control.enabled = true;
  p.speed_control.set_speed_m_s = 4.0;
  p.speed_control.max_thrust_n = 3.0e5;
  p.heading_control.enabled = true;
  // Heading loop (Izz + A66 = 3e8 kg m2, N_r = 5e7): w_n = sqrt(Kp / I) = 0.58 rad/s, damping
  // ratio (Kd + N_r) / (2 sqrt(Kp I)) = 1.9, slowest pole ~ 6 s.
  p.heading_control.kp_n_m_rad = 1.0e8;
  p.heading_control.kd_n_m_s_rad = 6.0e8;
  p.heading_control.ki_n_m_rad_s = 1.0e5;
  p.heading_control.max_moment_n_m = 3.0e7;
  p.waypoints.x_m = {0, 400, 400, 0};
  p.waypoints.y_m = {0, 0, 400, 400};
  p.waypoints.lookahead_m = 80;
  p.waypoints.acceptance_radius_m = 60;
  p.position_m = core::Vec3(0, -20, 0);  // starts 20 m off the first leg
  core::System sys;
  sys.add(std::make_unique<CumminsVesselBlock>("ship", p));
  sys.finalize();
  const std::size_t seg_index = sys.state_size() - 1;  // waypoint_segment is the last state
  double max_xte = 0, max_xte_settled = 0;
  double seg_time = 0, prev_seg = 0;
  std::vector<double> last;
  testing::run_system(sys, testing::rk4(0.1), 330.0, [&](double t, const std::vector<double>& x) {
    if (x[seg_index] != prev_seg) {
      prev_seg = x[seg_index];
      seg_time = t;
    }
    const double e = std::abs(output_scalar(sys, t, x, "cross_track_error"));
    if (t > 60) max_xte = std::max(max_xte, e);
    if (t - seg_time > 60) max_xte_settled = std::max(max_xte_settled, e);
    last = x;
  });
  std::printf(
      "waypoints: segment %.0f at the end, position (%.1f, %.1f), max |e| %.2f m after "
      "60 s, %.2f m once a leg has settled (60 s after switching)\n",
      last[seg_index], last[0], last[1], max_xte, max_xte_settled);
  EXPECT_EQ(last[seg_index], 2.0);  // reached the last leg
  EXPECT_LT(last[0], 150.0);        // and travelled well along it (towards x = 0)
  EXPECT_NEAR(last[1], 400.0, 2.0);
  // Right after a switch the cross-track error to the new leg equals the acceptance radius
  // (60 m); it must only shrink from there (overshoot across the new leg included) ...
  EXPECT_LT(max_xte, 60.0 + 1.0);
  EXPECT_LT(max_xte_settled, 3.0);  // ... and the legs are tracked closely once settled
}

TEST(VesselControl, TowingCarriageReportsTheResistanceAtTowSpeed) {
  VesselParams p = testing::synthetic_ship_params();
  p.resistance = table_resistance();
  p.towing.enabled = true;
  p.towing.speed_m_s = 3.0;
  p.towing.ramp_time_s = 20.0;
  core::System sys;
  sys.add(std::make_unique<CumminsVesselBlock>("ship", p));
  sys.finalize();
  std::vector<double> last;
  double max_other = 0;
  testing::run_system(sys, testing::rk4(0.1), 120.0, [&](double, const std::vector<double>& x) {
    last = x;
    for (int i = 7; i < 12; ++i)
      max_other = std::max(max_other, std::abs(x[static_cast<std::size_t>(i)]));
  });
  const double tow = output_scalar(sys, 120.0, last, "tow_force");
  const double expected = 5.0e4 + 2.0e4 * 3.0;  // R(3) from the table + linear surge damping
  std::printf("towing at %.3f m/s: tow force %.1f N, expected %.1f N\n", last[6], tow, expected);
  EXPECT_NEAR(last[6], 3.0, 1e-9);
  EXPECT_NEAR(tow, expected, 1e-6 * expected);
  EXPECT_LT(max_other, 1e-9);  // nothing excites the free DOFs in calm water
}

}  // namespace
}  // namespace icesim::vessel
