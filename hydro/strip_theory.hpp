#pragma once
// Strip theory with forward speed: Salvesen, Tuck & Faltinsen (1970), "Ship motions and sea loads",
// SNAME Trans. 78 (STF). 2-D sectional coefficients and radiation potentials come from Frank's
// close-fit method (frank_close_fit.hpp) at each station; the hull's 6x6 added mass and damping,
// excitation per heading, hydrostatic restoring and rigid-body mass follow. See
// docs/strip_theory.md for the approximations (surge, infinite-frequency limit, transom terms,
// encounter frequency).
//
// Axes of every 6x6 matrix and 6-vector: origin at the reference point (x_ref on the centreline at
// the local waterline), x forward, y to port, z up; modes 1-3 surge, sway, heave (m), 4-6 roll,
// pitch, yaw (rad) about x, y, z (pitch positive bow down, yaw positive bow to port). Complex
// amplitudes carry exp(+i omega_e t); phases refer to the incident wave crest passing the reference
// point.
#include <Eigen/Core>
#include <complex>
#include <limits>
#include <vector>

#include "core/types.hpp"
#include "hydro/body_plan.hpp"
#include "hydro/frank_close_fit.hpp"
#include "hydro/section_hydrostatics.hpp"

namespace icesim::hydro {

struct StripTheoryParams {
  double forward_speed_m_s = 0.0;
  // Radiation coefficients are given at these frequencies, read as encounter frequencies; the
  // excitation and RAOs at the same values read as wave (absolute) frequencies.
  std::vector<double> frequencies_rad_s;
  // Wave headings (radians): pi = head seas, 0 = following seas, pi/2 = beam seas from starboard
  // (the waves travel towards +y). STF convention.
  std::vector<double> headings_rad;
  FrankParams frank;
  bool transom_terms = true;  // the STF end terms at the aft (and forward) end station
  double reference_x_m = std::numeric_limits<double>::quiet_NaN();  // from AP; NaN: LCG
  void validate() const;  // throws core::InputError naming strip.<key>
};

using ComplexMatrix6X = Eigen::Matrix<std::complex<double>, 6, Eigen::Dynamic>;

struct StripTheoryResult {
  Eigen::VectorXd frequencies_rad_s;            // Nw
  Eigen::VectorXd headings_rad;                 // Nh
  Eigen::MatrixXd encounter_frequencies_rad_s;  // Nw x Nh: w_e = w - k U cos(beta)
  std::vector<core::Mat6> added_mass;  // Nw entries, A(w_e = frequencies[i]) (kg, kg m, kg m^2)
  std::vector<core::Mat6> damping;     // Nw entries, B(w_e = frequencies[i]) (kg/s, ...)
  core::Mat6 added_mass_infinite;      // w_e -> infinity limit
  core::Mat6 damping_infinite;         // speed-dependent damping left at w_e -> infinity
  core::Mat6 restoring;                // C (N/m, N, N m/rad)
  core::Mat6 mass;                     // rigid-body mass about the reference point
  std::vector<ComplexMatrix6X>
      excitation;                    // Nh entries of 6 x Nw: force per wave amplitude (N/m, N m/m)
  std::vector<ComplexMatrix6X> rao;  // Nh entries of 6 x Nw: motion per wave amplitude (m/m, rad/m)
  core::Vec3 reference_point_m =
      core::Vec3::Zero();  // in the body-plan frame (x from AP, z from keel)
  HullHydrostatics hydrostatics;
  double mass_kg = 0.0;
  double forward_speed_m_s = 0.0;             // U of StripTheoryParams
  double surge_added_mass_coefficient = 0.0;  // Lamb's k1 of the equivalent spheroid
};

// Throws core::InputError on invalid input (naming the key), e.g. a finite water depth shallower
// than half the longest wavelength (the Green function is the deep-water one).
StripTheoryResult run_strip_theory(const BodyPlan& plan, const LoadingCondition& load,
                                   const StripTheoryParams& params);

// Lamb (1932, "Hydrodynamics", section 373) longitudinal added-mass coefficient k1 of a prolate
// spheroid with semi-axes a >= b.
double prolate_spheroid_k1(double semi_major_m, double semi_minor_m);

}  // namespace icesim::hydro
