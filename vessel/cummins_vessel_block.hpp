#pragma once
// The vessel: the 6-DOF Cummins equation (Cummins 1962; REFERENCES.md sec. 1)
//   (M_RB + A_inf) nu' + mu + B_l nu + B_q |nu| nu + C eta_p + C_c(nu) nu = F_wave + tau + F_ext
// with the radiation memory mu from the fitted state-space models (Perez & Fossen 2008; its
// states are block states), in a seakeeping frame that follows the mean path (Fossen 2011,
// Handbook, ch. 5-6, unified seakeeping/manoeuvring model). How the motions are split:
//   - the frame's origin is the horizontal position (x, y) of the reference point and its x axis
//     points along the heading psi; x, y, psi are integrated in the global frame without any
//     small-angle assumption (x' = u cos psi - v sin psi, y' = u sin psi + v cos psi, psi' = r),
//     so the ship can travel and turn freely;
//   - heave z, roll phi and pitch theta are perturbations about the calm-water equilibrium and
//     stay linear (phi' = p, theta' = q, z' = w, restoring C eta_p with eta_p = [0 0 z phi theta
//     0]; the C columns of surge, sway and yaw are ignored: a free-floating body has none);
//   - nu = [u v w p q r] is the velocity in this frame; all six DOFs share the one linear mass
//     matrix M_RB + A_inf and the radiation models. The memory term sees the total velocity:
//     the fitted models have zero static gain (K(jw) -> 0 as w -> 0, since B(0) = 0), so a
//     steady forward speed or turn rate produces no memory force, only its changes do;
//   - manoeuvring Coriolis/centripetal forces of the horizontal DOFs (Fossen 2011 eq. 6.43,
//     3-DOF C(nu) of M_RB + A_inf, which includes the Munk moment) are added; steady-speed
//     seakeeping cross terms of the unified model (Fossen 2011 eq. 5.x, the U L matrices) are
//     not modelled.
// Controls: calm-water resistance, PI speed control (thrust along x) or a towing carriage that
// prescribes u (tow force reported), PID heading control with LOS waypoint guidance.
//
// States: position [x y z] (m), attitude [phi theta psi] (rad), velocity [u v w p q r],
//   radiation (the state-space states, if any), speed_integral (m), heading_integral (rad s),
//   waypoint_segment (index of the active segment, changed only between steps).
// Inputs:  external_wrench (optional; global frame, moment about the reference point).
// Outputs: pose, twist (reference point, global), cog_position, speed (m/s over ground),
//   heading (rad), euler_angles (roll pitch yaw), thrust (N), yaw_moment (N m), tow_force (N,
//   feedthrough), wave_elevation (m at the reference point), cross_track_error (m),
//   crane_tip_pose, crane_tip_twist.
#include <memory>

#include "core/block.hpp"
#include "core/water_kinematics.hpp"
#include "hydro/radiation_state_space.hpp"
#include "vessel/calm_water_resistance.hpp"
#include "vessel/hull_geometry.hpp"
#include "vessel/vessel_params.hpp"
#include "vessel/wave_excitation.hpp"

namespace icesim::hydro {
class SeaState;
}

namespace icesim::vessel {

class CumminsVesselBlock final : public core::Block {
 public:
  // `sea` may be null (calm water); if it is a hydro::SeaState its components drive F_wave.
  // If the database has no radiation models, they are fitted here (hydro::fit_radiation_models).
  CumminsVesselBlock(std::string name, VesselParams p,
                     std::shared_ptr<const core::WaterKinematics> sea = nullptr);

  void initial_state(core::StateView x) const override;
  void outputs(const core::StepContext& c, core::ConstStateView x,
               core::OutputView y) const override;
  void derivatives(const core::StepContext& c, core::ConstStateView x,
                   core::StateView dx) const override;
  core::EventResult after_step(const core::StepContext& c, core::StateBuffer& x) override;
  bool has_events() const override { return p_.waypoints.enabled(); }

  const VesselParams& params() const { return p_; }
  const hydro::HydroDatabase& database() const { return *db_; }
  const hydro::RadiationStateSpace& radiation() const { return radiation_; }
  const std::vector<hydro::RadiationPairModel>& radiation_models() const { return models_; }
  const core::Mat6& mass_matrix() const { return mass_; }  // M_RB + A_inf
  const core::Mat6& rigid_body_mass() const { return m_rb_; }
  const HullGeometry& hull() const { return hull_; }  // for the ice contact pipeline
  const WaveExcitation& wave_excitation() const { return waves_; }

 private:
  struct Dynamics {
    core::Vec6 acceleration = core::Vec6::Zero();  // nu'
    double tow_force_n = 0.0;
    double thrust_n = 0.0, speed_integral_rate = 0.0;
    double yaw_moment_n_m = 0.0, heading_integral_rate = 0.0;
    double wave_elevation_m = 0.0;
    double cross_track_m = 0.0;
  };
  Dynamics dynamics(const core::StepContext& c, core::ConstStateView x) const;
  double tow_speed(double t) const;
  double tow_acceleration(double t) const;

  VesselParams p_;
  std::shared_ptr<const hydro::HydroDatabase> db_;
  std::shared_ptr<const core::WaterKinematics> sea_;
  std::vector<hydro::RadiationPairModel> models_;
  hydro::RadiationStateSpace radiation_;
  WaveExcitation waves_;
  CalmWaterResistance resistance_;
  HullGeometry hull_;
  core::Mat6 m_rb_, mass_, mass_inv_, stiffness_;
  Eigen::Matrix<double, 5, 5> towed_inv_;  // inverse of M without surge row/column
  core::StateId position_, attitude_, velocity_, radiation_state_, speed_i_, heading_i_, segment_;
  bool has_radiation_state_ = false;
  core::InputId wrench_in_;
  core::OutputId pose_out_, twist_out_, cog_out_, speed_out_, heading_out_, euler_out_, thrust_out_,
      yaw_out_, tow_out_, eta_out_, xte_out_, tip_pose_out_, tip_twist_out_;
};

// M_RB about the reference point for a CoG at r_g (Fossen 2011 eq. 3.44):
//   [ m I, -m S(r_g) ; m S(r_g), I_g - m S(r_g)^2 ]
core::Mat6 rigid_body_mass_matrix(double mass_kg, const core::Mat3& inertia_cog_kg_m2,
                                  const core::Vec3& cog_m);

}  // namespace icesim::vessel
