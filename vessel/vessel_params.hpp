#pragma once
// Parameters of the Cummins vessel block (`type: vessel`), SI units in the field names. The keys
// of the scenario file are documented in docs/vessel.md; read() goes through core::ParamReader so
// every error names file, line, column and key.
#include <memory>
#include <string>

#include "core/block_registry.hpp"
#include "core/param_reader.hpp"
#include "core/types.hpp"
#include "hydro/hydro_database.hpp"
#include "vessel/calm_water_resistance.hpp"
#include "vessel/heading_controller.hpp"
#include "vessel/speed_controller.hpp"
#include "vessel/waypoint_guidance.hpp"

namespace icesim::vessel {

struct TowingParams {
  bool enabled = false;      // towing-carriage mode: surge speed prescribed, 5 DOFs free
  double speed_m_s = 0.0;    // carriage speed
  double ramp_time_s = 0.0;  // linear ramp from 0 (0: towed at full speed from t = 0)
  void validate() const;
};

struct VesselParams {
  // Hydrodynamics: the database (already loaded, e.g. by read() from `database`).
  std::shared_ptr<const hydro::HydroDatabase> database;
  std::string database_file;     // for messages and the resolved scenario
  int radiation_max_order = 12;  // used when the database carries no fitted models
  double radiation_tolerance = 0.02;

  // Rigid body, about the reference point (the database origin, body frame x fwd, y port, z up).
  double mass_kg = 0.0;
  core::Mat3 inertia_kg_m2 = core::Mat3::Identity();  // about the centre of gravity, body axes
  core::Vec3 cog_m = core::Vec3::Zero();              // centre of gravity in the body frame

  core::Vec6 linear_damping = core::Vec6::Zero();     // diagonal, N s/m and N m s/rad
  core::Vec6 quadratic_damping = core::Vec6::Zero();  // diagonal, N s2/m2 and N m s2/rad2

  CalmWaterResistanceParams resistance;
  SpeedControllerParams speed_control;
  HeadingControllerParams heading_control;
  WaypointGuidanceParams waypoints;
  TowingParams towing;

  // Initial state: reference point position (x, y global; z the heave offset from equilibrium),
  // roll, pitch, yaw (rad), velocity in the seakeeping frame [u v w p q r].
  core::Vec3 position_m = core::Vec3::Zero();
  core::Vec3 attitude_rad = core::Vec3::Zero();
  core::Vec6 velocity = core::Vec6::Zero();

  core::Vec3 crane_tip_m = core::Vec3::Zero();  // body-frame point of the crane_tip outputs

  std::string hull_mesh_file;  // STL or OBJ in the body frame; empty: no mesh
  double waterline_z_m = 0.0;  // still waterline height in the body frame

  void validate() const;  // throws core::InputError naming the key
  // Reads `type: vessel`; the database file is resolved against the scenario directory and read
  // as HDF5 (.h5/.hdf5) or as a WAMIT root (ROOT.1, ROOT.3, ROOT.hst).
  static VesselParams read(const core::ParamReader& r, const core::BuildContext& ctx);
};

}  // namespace icesim::vessel
