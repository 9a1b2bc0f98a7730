#pragma once
// The ice-field block: many rigid floes in waves and current, structure-of-arrays (docs/floes.md).
//
// States (contiguous segments, recorded):
//   floe_position          3N  m      centre of mass, global frame
//   floe_orientation       4N  1      unit quaternion [w x y z], body -> global
//   floe_velocity          3N  m/s    velocity of the centre of mass, body frame
//   floe_angular_velocity  3N  rad/s  body frame
// Outputs: floe_count, mean_speed (m/s), max_speed (m/s), kinetic_energy (J, with added mass);
// with an active region (ice/active_region.hpp) the last three are over the active floes and
// active_floe_count is added;
// with detection regions, floes_in_<region> (count of floe centres inside, ice/detection_regions).
// Input hull_pose (the vessel) when there is a hull or a detection region.
//
// Equations per floe, body frame, with the added mass A diagonal (REFERENCES.md sec. 3;
// Kirchhoff's equations for a body with an added-mass tensor: Newman 1977, "Marine
// Hydrodynamics", sec. 4.13; Fossen 2011, "Handbook of Marine Craft Hydrodynamics", sec. 6.3):
//   M_A dv/dt + w x (M_A v)                = F_hydro + F_weight + F_contact
//   I_A dw/dt + w x (I_A w) + v x (M_A v)  = M_hydro + M_contact
// with M_A = diag(m + A11, m + A22, m + A33) (the effective mass per axis) and
// I_A = I + diag(A44, A55, A66). The Coriolis / centripetal terms follow from the effective
// masses so that the kinetic energy 1/2 v.M_A v + 1/2 w.I_A w is what these terms conserve. With
// A = 0 they are exactly core::rigid_body_rates.
//
// Hydrodynamic hold: with hydro_interval > 0 the hydrodynamic wrench is computed at the first
// evaluation whose step starts in a new interval (index floor(step_start / interval)) and held
// for every evaluation until the next interval, so all Runge-Kutta stages of a step see the same
// value and the result does not depend on how often derivatives are evaluated. A held
// hydrostatic restoring force lags the motion, which acts as negative damping (about
// zeta = -w_n h / 4 for a hold interval h), so by default (hydro_hold_correction) the held wrench
// gets the linear hydrostatic correction -C (x - x_held) in heave, roll and pitch, with
// C33 = rho g A_wp and C44 = rho g V GM_T, C55 = rho g V GM_L of the level prism (Faltinsen 1990,
// "Sea Loads on Ships and Offshore Structures", ch. 2), evaluated at every stage.
#include <memory>
#include <vector>

#include "core/block.hpp"
#include "core/huge_page_allocator.hpp"
#include "core/water_kinematics.hpp"
#include "hydro/floe_hydrodynamics.hpp"
#include "ice/contact_pipeline.hpp"
#include "ice/floe_field.hpp"
#include "ice/floe_shape.hpp"
#include "ice/ice_field_params.hpp"

namespace icesim::ice {

class IceFieldBlock final : public core::Block {
 public:
  // Floes from the parameters' field (generated or read from CSV).
  IceFieldBlock(std::string name, const IceFieldParams& p,
                std::shared_ptr<const core::WaterKinematics> water);
  // Floes from an explicit field (tests, tools).
  IceFieldBlock(std::string name, const FloeField& field, const IceFieldParams& p,
                std::shared_ptr<const core::WaterKinematics> water);

  void initial_state(core::StateView x) const override;
  void outputs(const core::StepContext& c, core::ConstStateView x,
               core::OutputView y) const override;
  void derivatives(const core::StepContext& c, core::ConstStateView x,
                   core::StateView dx) const override;
  // Contact history advances once per accepted step (ice/contact_pipeline.hpp).
  bool has_commit_step() const override { return contact_ != nullptr; }
  void commit_step(const core::StepContext& c, core::ConstStateView x) override;
  // Ends the run once the stop_when_empty regions are all empty (the field has passed).
  // Also re-selects the active floes (active_region) every update interval.
  bool has_events() const override { return !p_.stop_regions.empty() || p_.active.enabled; }
  core::EventResult after_step(const core::StepContext& c, core::StateBuffer& x) override;
  double stable_step_limit() const override;
  std::string stable_step_reason() const override;
  // Per hull panel: accumulated normal and tangential impulse and shear work (wear model input).
  std::vector<core::FinalDataset> final_datasets() const override;
  const ContactPipeline* contact() const { return contact_.get(); }

  std::size_t floe_count() const { return shapes_.size(); }
  const FloeShape& shape(std::size_t i) const { return shapes_[i]; }
  const hydro::FloeHydrodynamics& hydrodynamics() const { return hydro_; }
  const IceFieldParams& params() const { return p_; }
  double mass_kg(std::size_t i) const { return mass_[i]; }
  // Effective (rigid body + added) masses and inertia per floe, body axes.
  core::Vec3 effective_mass_kg(std::size_t i) const;
  const core::Mat3& effective_inertia_kg_m2(std::size_t i) const { return inertia_eff_[i]; }
  // Kinetic energy with added mass (J) and hydrostatic-gravitational potential energy (J, calm
  // water: m g z + rho g integral of (-z) over the submerged volume) of floe i in state x.
  double kinetic_energy_j(core::ConstStateView x, std::size_t i) const;
  double calm_potential_energy_j(core::ConstStateView x, std::size_t i) const;

  // Floes simulated now (all of them without an active region); ids ascending.
  std::size_t active_floe_count() const {
    return p_.active.enabled ? active_ids_.size() : floe_count();
  }
  bool is_active(std::size_t i) const { return !p_.active.enabled || is_active_[i] != 0; }
  // Id of the k-th active floe (k < active_floe_count()).
  std::size_t active_floe(std::size_t k) const { return p_.active.enabled ? active_ids_[k] : k; }

  core::StateId position_id() const { return position_; }
  core::StateId orientation_id() const { return orientation_; }
  core::StateId velocity_id() const { return velocity_; }
  core::StateId angular_velocity_id() const { return angular_velocity_; }

 private:
  void build(const FloeField& field);
  // Fills the hydrodynamic wrench workspace for the state x, honouring hydro_interval.
  void update_hydro(const core::StepContext& c, core::ConstStateView x) const;
  // Where the contact pipeline (ice/contact_pipeline) plugs in: it will fill contact_force_ and
  // contact_moment_ (body frame, about each floe's centre of mass) from the floe poses and
  // velocities in x: broadphase, common-plane narrowphase and the contact law (REFERENCES.md
  // sec. 4), plus the hull contact from an input port. Until it is wired in there is no contact
  // and the arrays stay zero; nothing is faked here.
  void compute_contact_forces(const core::StepContext& c, core::ConstStateView x) const;

  IceFieldParams p_;
  std::shared_ptr<const core::WaterKinematics> water_;
  mutable hydro::FloeHydrodynamics hydro_;  // mutable: its active-floe mask follows the region
  std::vector<FloeShape> shapes_;
  std::vector<core::Vec3> initial_position_;
  // Per floe (SoA where the hot loop reads them).
  std::vector<double> mass_;
  std::vector<double> meff_x_, meff_y_, meff_z_;
  std::vector<core::Mat3> inertia_eff_, inv_inertia_eff_;
  std::vector<double> c33_, c44_, c55_;  // hydrostatic stiffness of the level floe

  core::StateId position_, orientation_, velocity_, angular_velocity_;
  core::OutputId count_out_, mean_speed_out_, max_speed_out_, energy_out_;

  // Workspaces (3N each), filled by outputs()/derivatives(), never reallocated.
  mutable std::vector<double> hydro_force_, hydro_moment_;
  mutable std::vector<double> contact_force_, contact_moment_;
  // Contact: the pipeline (null when contact is off), the floes in its global SoA form, the hull.
  void fill_contact_state(core::ConstStateView x) const;
  void read_hull_inputs(const core::StepContext& c) const;
  std::unique_ptr<ContactPipeline> contact_;
  mutable ContactOutput contact_out_;
  // In huge pages, as the pipeline's own per-floe arrays (core/huge_page_allocator.hpp).
  mutable core::HugePageVector<double> sx_, sy_, sz_, sqw_, sqx_, sqy_, sqz_, svx_, svy_, svz_,
      swx_, swy_, swz_;
  mutable std::vector<core::Pose> hull_pose_;
  mutable std::vector<core::Twist> hull_twist_;
  bool has_hull_ = false;
  bool has_hull_pose_ = false;  // hull_pose input declared (a hull mesh or detection regions)
  std::vector<core::OutputId> region_out_;
  mutable std::vector<double> region_counts_;
  core::InputId hull_pose_in_, hull_twist_in_;
  core::OutputId hull_wrench_out_, contacts_out_;
  // Active region: the selection is made at the first evaluation, then after steps ending on an
  // update time; it changes the right-hand side, so the integrator restarts when it changes.
  bool select_active(const core::Pose& vessel, std::span<const double> positions) const;
  void ensure_active_selected(const core::StepContext& c, core::ConstStateView x) const;
  mutable bool active_selected_ = false;
  // A floe that enters the region starts moving with the water (see after_step); with
  // start_with_the_water every floe does so at t = 0.
  void set_moving_with_the_water(double t, std::size_t i, std::span<double> pos,
                                 std::span<double> q, std::span<double> v,
                                 std::span<double> w) const;
  mutable std::vector<std::uint32_t> active_ids_, next_ids_, entered_ids_;
  mutable std::vector<std::uint8_t> is_active_;
  long active_update_index_ = 0;  // index of the last update time handled
  core::OutputId active_out_;
  mutable long hydro_interval_index_ = -1;       // interval of the held hydro wrench (-1: none)
  mutable std::vector<double> held_z_, held_q_;  // heave (N) and attitude (4N) when held
};

}  // namespace icesim::ice
