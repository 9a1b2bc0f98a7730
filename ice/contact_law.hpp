#pragma once
// Contact force laws, chosen per material pair. A law computes the force on body A from the
// contact kinematics and the pair's committed history; it never writes the history. The caller
// commits the returned next-history once per accepted step (commit_history), so the force can be
// evaluated at any number of Runge-Kutta trial states within a step.
//
// Conventions: normal n is unit from A to B; the relative velocity is v_B - v_A at the contact
// point; the approach rate is -n.(v_B - v_A) (the rate of growth of the overlap). B receives the
// opposite force.
#include <string>
#include <variant>

#include "core/types.hpp"

namespace icesim::ice {

struct ContactKinematics {
  double depth_m = 0.0;  // overlap d > 0
  double area_m2 = 0.0;  // contact area A_c
  core::Vec3 normal = core::Vec3::UnitX();
  core::Vec3 relative_velocity_m_s = core::Vec3::Zero();            // v_B - v_A at the point
  core::Vec3 relative_angular_velocity_rad_s = core::Vec3::Zero();  // w_A - w_B (rolling)
  double effective_mass_kg = 1.0;                                   // m_A m_B / (m_A + m_B)
  double effective_radius_m = 1.0;  // R_A R_B / (R_A + R_B) (Hertz; rolling lever arm)
  double dt_s = 0.0;                // time since the committed history (the trial step length)
  // This contact's share of the body pair's stiffness and damping (1 for floe-floe; a hull panel
  // gets its share of the floe's hull contact area, ice/contact_pipeline.cpp). The laws scale
  // their springs and dashpots by it; the plastic cap s_c A_c uses the contact's own area.
  double stiffness_share = 1.0;
};

// What a pair remembers between accepted steps.
struct ContactHistoryState {
  core::Vec3 tangential_force_n = core::Vec3::Zero();  // tangential spring force on A
  double max_depth_m = 0.0;        // largest overlap of this contact (hysteretic law)
  double plastic_overlap_m = 0.0;  // permanent (crushed) part of the overlap (viscoelastic-plastic)
};

struct ContactForce {
  core::Vec3 force_on_a_n = core::Vec3::Zero();    // B gets -force_on_a_n
  core::Vec3 torque_on_a_nm = core::Vec3::Zero();  // rolling resistance (Hertz-Mindlin), B gets -
  double normal_force_n = 0.0;                     // |Fn| >= 0, never attractive
  core::Vec3 tangential_force_n = core::Vec3::Zero();  // on A
  bool sliding = false;
  bool plastic = false;      // normal force capped by s_c A_c
  ContactHistoryState next;  // history to commit if this evaluation belongs to an accepted step
};

// Hopkins' viscoelastic-plastic law (REFERENCES.md 4). The normal dashpot is either one k_nv for
// every pair (normal_damping_n_s_m) or, when a restitution is set, the same damping ratio for every
// pair, k_nv = 2 zeta sqrt(k_ns m_eff) (zeta ~ 1 / sqrt(m_eff) for a fixed k_nv: in the crab
// scenario 20 m floes had 4-6 times less damping than the lightest 10 m floes and gave back
// 80-85 % of the elastic energy stored at the plastic cap; docs/contact.md, "Damping by
// restitution").
struct ViscoelasticPlasticParams {
  double normal_stiffness_n_m = 1e7;      // k_ns
  double normal_damping_n_s_m = 1e5;      // k_nv, used while restitution == 0
  double compressive_strength_pa = 2e6;   // s_c
  double tangential_stiffness_n_m = 5e6;  // k_ts
  double friction = 0.3;                  // mu
  double restitution = 0.0;               // e of a head-on impact; 0: the fixed k_nv above
  double damping_ratio = 0.0;             // zeta that gives e (set_restitution), else unused
  // d_y > 0: the spring stiffens to at least s_c A_c / d_y, so crushing starts after at most d_y
  // of elastic overlap whatever the contact area (0: k_ns alone; docs/contact.md).
  double yield_overlap_m = 0.0;
  // Sets restitution and the damping ratio whose no-attraction head-on restitution it is.
  void set_restitution(double e);
  // The normal spring of a contact of area A_c carrying the stiffness share s: s k_ns, or
  // s_c A_c / d_y if larger (that term already belongs to this contact's own area).
  double normal_stiffness_for(double area_m2, double share) const;
  // Its dashpot, for effective mass m_eff: s k_nv, or with a restitution 2 zeta sqrt(k m_eff s)
  // with k = normal_stiffness_for(...), which sums over a floe's hull panels to 2 zeta sqrt(K m).
  double normal_damping_for(double stiffness_n_m, double effective_mass_kg, double share) const;
  void validate(const std::string& key = "contact") const;
};

// Head-on restitution of a linear spring-dashpot that never attracts, at damping ratio zeta < 1:
// the contact ends when k d + c d' = 0, before the overlap closes (Schwager & Poeschel 2007, Phys.
// Rev. E 75:051304, the "no-attraction" case):
//   e = exp(-(zeta / sqrt(1 - zeta^2)) (pi - atan2(2 zeta sqrt(1 - zeta^2), 1 - 2 zeta^2))).
// It falls from 1 at zeta = 0 to exp(-2) at critical damping.
double no_attraction_restitution(double damping_ratio);
// Its inverse on [exp(-2), 1] (bisection to 1e-14).
double damping_ratio_for_restitution(double restitution);
// The smallest restitution an underdamped no-attraction dashpot can give: exp(-2).
inline constexpr double kMinLinearRestitution = 0.1353352832366127;

// Hertz-Mindlin no-slip (REFERENCES.md 4; the EDEM formulation).
struct HertzMindlinParams {
  double youngs_modulus_a_pa = 1e9;
  double poisson_ratio_a = 0.3;
  double youngs_modulus_b_pa = 1e9;
  double poisson_ratio_b = 0.3;
  double restitution = 0.3;  // e in (0, 1]
  double friction = 0.3;
  double rolling_friction = 0.0;  // mu_r
  void validate(const std::string& key = "contact") const;
  double effective_youngs_modulus_pa() const;  // E*
  double effective_shear_modulus_pa() const;   // G*
};

// Hysteretic linear spring (Walton & Braun 1986; the Rocky DEM model, REFERENCES.md 4).
struct HystereticLinearParams {
  double loading_stiffness_n_m = 1e7;       // K_nl
  double restitution = 0.3;                 // e: unloading stiffness K_nu = K_nl / e^2
  double tangential_stiffness_ratio = 1.0;  // r_K: K_t = r_K K_nl
  double friction = 0.3;
  void validate(const std::string& key = "contact") const;
};

struct ViscoelasticPlasticLaw {
  ViscoelasticPlasticParams params;
  ContactForce evaluate(const ContactKinematics& k, const ContactHistoryState& h) const;
};
struct HertzMindlinLaw {
  HertzMindlinParams params;
  ContactForce evaluate(const ContactKinematics& k, const ContactHistoryState& h) const;
};
struct HystereticLinearLaw {
  HystereticLinearParams params;
  ContactForce evaluate(const ContactKinematics& k, const ContactHistoryState& h) const;
};

using ContactLaw = std::variant<ViscoelasticPlasticLaw, HertzMindlinLaw, HystereticLinearLaw>;

inline ContactForce evaluate_contact(const ContactLaw& law, const ContactKinematics& k,
                                     const ContactHistoryState& h) {
  return std::visit([&](const auto& l) { return l.evaluate(k, h); }, law);
}

// Accept a step: the history becomes the evaluation's next-history.
inline void commit_history(ContactHistoryState& h, const ContactForce& f) { h = f.next; }

// The previous tangential force rotated into the tangent plane of the current normal, keeping its
// magnitude (the usual DEM treatment of a rotating contact frame, e.g. Luding 2008, Granular
// Matter 10:235, sec. 2.2).
core::Vec3 rotate_into_tangent_plane(const core::Vec3& f, const core::Vec3& normal);

// Largest normal stiffness the law presents (N/m), for the stable step: k_ns (or s_c A_max / d_y
// with a yield overlap, A_max the largest contact area the pair can make), K_nu, or the Hertz
// tangent stiffness 2 E* sqrt(R* d) at depth reference_depth_m.
double max_normal_stiffness_n_m(const ContactLaw& law, double effective_radius_m,
                                double reference_depth_m, double max_contact_area_m2 = 0.0);

}  // namespace icesim::ice
