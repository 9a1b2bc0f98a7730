#include "vessel/vessel_params.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <filesystem>

#include "core/errors.hpp"
#include "hydro/hydro_database_h5.hpp"
#include "hydro/wamit_reader.hpp"

namespace icesim::vessel {

void TowingParams::validate() const {
  if (!std::isfinite(speed_m_s)) throw core::InputError("towing.speed: expected a number");
  if (!(ramp_time_s >= 0)) throw core::InputError("towing.ramp_time: expected >= 0");
}

void VesselParams::validate() const {
  if (!database) throw core::InputError("database: required");
  if (!(mass_kg > 0)) throw core::InputError("mass: expected a positive number");
  Eigen::SelfAdjointEigenSolver<core::Mat3> es(inertia_kg_m2);
  if (!inertia_kg_m2.isApprox(inertia_kg_m2.transpose(), 1e-12) ||
      !(es.eigenvalues().minCoeff() > 0))
    throw core::InputError("inertia: expected a symmetric positive-definite tensor");
  for (int i = 0; i < 6; ++i) {
    if (!(linear_damping[i] >= 0)) throw core::InputError("linear_damping: expected values >= 0");
    if (!(quadratic_damping[i] >= 0))
      throw core::InputError("quadratic_damping: expected values >= 0");
  }
  if (radiation_max_order < 1) throw core::InputError("radiation.max_order: expected >= 1");
  if (!(radiation_tolerance > 0)) throw core::InputError("radiation.tolerance: expected > 0");
  resistance.validate();
  speed_control.validate();
  heading_control.validate();
  waypoints.validate();
  towing.validate();
  if (towing.enabled && speed_control.enabled)
    throw core::InputError("towing: the towing carriage and speed_control exclude each other");
}

namespace {
core::Vec6 vec6(const core::ParamReader& r, const std::string& key) {
  core::Vec6 v = core::Vec6::Zero();
  if (!r.has(key)) return v;
  const std::vector<double> n = r.numbers(key);
  if (n.size() != 6) r.fail(key, "six numbers [surge, sway, heave, roll, pitch, yaw]");
  for (int i = 0; i < 6; ++i) v[i] = n[static_cast<std::size_t>(i)];
  return v;
}
}  // namespace

VesselParams VesselParams::read(const core::ParamReader& r, const core::BuildContext& ctx) {
  VesselParams p;
  p.database_file = r.string("database");
  const std::filesystem::path file = ctx.resolve_path(p.database_file);
  const std::string ext = file.extension().string();
  if (ext == ".h5" || ext == ".hdf5") {
    p.database = std::make_shared<hydro::HydroDatabase>(hydro::read_hydro_database_h5(file));
  } else {
    p.database = std::make_shared<hydro::HydroDatabase>(
        hydro::read_wamit(hydro::WamitFiles::from_root(file, true)));
  }
  if (auto rad = r.optional_child("radiation")) {
    p.radiation_max_order = static_cast<int>(rad->integer("max_order", 1, 40, 12));
    p.radiation_tolerance = rad->positive("tolerance", 0.02);
  }
  p.mass_kg = r.positive("mass");
  const std::vector<double> in = r.numbers("inertia");
  if (in.size() == 3) {
    p.inertia_kg_m2 = core::Vec3(in[0], in[1], in[2]).asDiagonal();
  } else if (in.size() == 6) {
    p.inertia_kg_m2 << in[0], in[3], in[4], in[3], in[1], in[5], in[4], in[5], in[2];
  } else {
    r.fail("inertia", "[Ixx, Iyy, Izz] or [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] in kg m2 about the CoG");
  }
  p.cog_m = r.vec3("cog", core::Vec3::Zero());
  p.linear_damping = vec6(r, "linear_damping");
  p.quadratic_damping = vec6(r, "quadratic_damping");
  if (auto res = r.optional_child("resistance")) {
    p.resistance.model = res->choice("model", {"none", "table", "ittc57"});
    if (p.resistance.model == "table") {
      p.resistance.table_speed_m_s = res->numbers("speed");
      p.resistance.table_resistance_n = res->numbers("resistance");
    } else if (p.resistance.model == "ittc57") {
      p.resistance.wetted_surface_m2 = res->positive("wetted_surface");
      p.resistance.waterline_length_m = res->positive("length");
      p.resistance.form_factor = res->non_negative("form_factor", 0.0);
      p.resistance.kinematic_viscosity_m2_s = res->positive("kinematic_viscosity", 1.19e-6);
    }
    p.resistance.density_kg_m3 = p.database->rho_kg_m3;
  }
  if (auto sc = r.optional_child("speed_control")) {
    p.speed_control.enabled = true;
    p.speed_control.set_speed_m_s = sc->number("speed");
    p.speed_control.kp_n_s_m = sc->non_negative("kp", p.speed_control.kp_n_s_m);
    p.speed_control.ki_n_m = sc->non_negative("ki", p.speed_control.ki_n_m);
    p.speed_control.max_thrust_n = sc->number("max_thrust", p.speed_control.max_thrust_n);
    p.speed_control.min_thrust_n = sc->number("min_thrust", p.speed_control.min_thrust_n);
    p.speed_control.feedforward = sc->boolean("feedforward", true);
    if (!(p.speed_control.max_thrust_n > p.speed_control.min_thrust_n))
      sc->fail("max_thrust", "a number above min_thrust");
  }
  if (auto hc = r.optional_child("heading_control")) {
    p.heading_control.enabled = true;
    p.heading_control.set_heading_rad = hc->angle_deg("heading", 0.0);
    p.heading_control.kp_n_m_rad = hc->non_negative("kp", p.heading_control.kp_n_m_rad);
    p.heading_control.ki_n_m_rad_s = hc->non_negative("ki", p.heading_control.ki_n_m_rad_s);
    p.heading_control.kd_n_m_s_rad = hc->non_negative("kd", p.heading_control.kd_n_m_s_rad);
    p.heading_control.max_moment_n_m = hc->positive("max_moment", p.heading_control.max_moment_n_m);
  }
  if (auto wp = r.optional_child("waypoints")) {
    const std::vector<double> xy = wp->numbers("points");
    if (xy.size() < 4 || xy.size() % 2 != 0)
      wp->fail("points", "a flat list [x0, y0, x1, y1, ...] of at least two waypoints in m");
    for (std::size_t i = 0; i < xy.size(); i += 2) {
      p.waypoints.x_m.push_back(xy[i]);
      p.waypoints.y_m.push_back(xy[i + 1]);
    }
    p.waypoints.lookahead_m = wp->positive("lookahead", p.waypoints.lookahead_m);
    p.waypoints.acceptance_radius_m =
        wp->non_negative("acceptance_radius", p.waypoints.acceptance_radius_m);
    if (!p.heading_control.enabled) wp->fail("", "a heading_control section to steer with");
  }
  if (auto tw = r.optional_child("towing")) {
    p.towing.enabled = true;
    p.towing.speed_m_s = tw->number("speed");
    p.towing.ramp_time_s = tw->non_negative("ramp_time", 0.0);
  }
  p.position_m = r.vec3("position", core::Vec3::Zero());
  p.attitude_rad = r.vec3("attitude", core::Vec3::Zero()) * (M_PI / 180.0);
  p.velocity = vec6(r, "velocity");
  for (int i = 3; i < 6; ++i) p.velocity[i] *= M_PI / 180.0;  // deg/s in the file
  p.crane_tip_m = r.vec3("crane_tip", core::Vec3::Zero());
  if (r.has("hull_mesh")) p.hull_mesh_file = ctx.resolve_path(r.string("hull_mesh"));
  p.waterline_z_m = r.number("waterline_z", 0.0);
  try {
    p.validate();
  } catch (const core::InputError& e) {
    r.fail("", e.what());
  }
  return p;
}

}  // namespace icesim::vessel
