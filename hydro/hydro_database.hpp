#pragma once
// Frequency-domain hydrodynamic database of one rigid body at zero forward speed: the input of the
// Cummins equation (REFERENCES.md section 1). All quantities are dimensional SI.
//
// DOFs are indexed 0..5 (surge, sway, heave, roll, pitch, yaw) in memory and 1..6 in files.
// Units of a 6 x 6 coefficient depend on the pair type: for added mass kg
// (translation-translation), kg m (coupled), kg m^2 (rotation-rotation); damping the same per
// second; stiffness N/m, N, N m.
//
// Excitation phase convention (as WAMIT): the force in DOF i for a regular wave of amplitude a,
// frequency w and heading beta, with the incident elevation a cos(w t) at the body origin, is
//   F_i(t) = Re{ X_i(w, beta) a exp(j w t) },
// so X is the complex force per metre of wave amplitude (N/m, N m/m) and its phase leads the wave.
// Headings are in radians here (0 = waves travelling along +x, 90 deg = along +y).
#include <complex>
#include <limits>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "hydro/radiation_state_space.hpp"

namespace icesim::hydro {

struct HydroDatabase {
  // Reference values
  double rho_kg_m3 = 1025.0;
  double g_m_s2 = 9.80665;
  double length_scale_m = 1.0;  // WAMIT's ULEN: the length used to make coefficients dimensionless
  double water_depth_m = std::numeric_limits<double>::infinity();  // infinity = deep water
  // Forward speed of a speed-dependent database (strip theory at U > 0; docs/strip_theory.md):
  // A(w), B(w) are then at the encounter frequency w_e = omega_rad_s[i] and may be non-symmetric
  // (Salvesen, Tuck & Faltinsen 1970, Table 1: A35 != A53, B35 != B53), while the excitation is
  // indexed by the wave frequency. 0: the usual zero-speed database.
  double forward_speed_m_s = 0.0;

  std::vector<double> omega_rad_s;            // strictly ascending, positive, finite
  std::vector<core::Mat6> added_mass;         // A(w), one per frequency
  std::vector<core::Mat6> radiation_damping;  // B(w), one per frequency
  bool has_added_mass_inf = false;
  core::Mat6 added_mass_inf = core::Mat6::Zero();  // A(inf)
  bool has_added_mass_zero = false;
  core::Mat6 added_mass_zero = core::Mat6::Zero();  // A(0)

  std::vector<double> heading_rad;               // strictly ascending excitation headings
  std::vector<std::complex<double>> excitation;  // X(dof, w, beta), see excitation_at()

  bool has_hydrostatic_stiffness = false;
  core::Mat6 hydrostatic_stiffness = core::Mat6::Zero();  // C

  // Optional identified radiation models, at most one per (force_dof, velocity_dof) pair.
  std::vector<RadiationPairModel> radiation_models;

  std::size_t num_frequencies() const { return omega_rad_s.size(); }
  std::size_t num_headings() const { return heading_rad.size(); }
  // Row-major index of the 6 x Nw x Nbeta excitation array.
  std::size_t excitation_index(int dof, std::size_t iw, std::size_t ib) const {
    return (static_cast<std::size_t>(dof) * num_frequencies() + iw) * num_headings() + ib;
  }
  std::complex<double>& excitation_at(int dof, std::size_t iw, std::size_t ib) {
    return excitation[excitation_index(dof, iw, ib)];
  }
  const std::complex<double>& excitation_at(int dof, std::size_t iw, std::size_t ib) const {
    return excitation[excitation_index(dof, iw, ib)];
  }
  // Sets the headings and zero-fills the excitation array (call after omega_rad_s is set).
  void set_headings(std::vector<double> headings_rad);

  std::vector<double> damping_curve(int i, int j) const;     // B_ij(w) over omega_rad_s
  std::vector<double> added_mass_curve(int i, int j) const;  // A_ij(w) over omega_rad_s
  const RadiationPairModel* find_radiation_model(int i, int j) const;

  // Throws core::InputError naming `where` and the offending entry when: reference values are not
  // positive and finite; frequencies are not strictly ascending, positive and finite; array sizes
  // disagree; any value is not finite; A(w) and B(w) (at zero forward speed only), A(0) or A(inf)
  // are not symmetric within
  // symmetry_tolerance (relative to sqrt(|X_ii X_jj|) or the largest entry: zero-speed radiation
  // coefficients are symmetric, Newman 1977, Marine Hydrodynamics, ch. 6); or a radiation model is
  // invalid.
  void validate(const std::string& where = "hydro_database",
                double symmetry_tolerance = 1e-3) const;
};

}  // namespace icesim::hydro
