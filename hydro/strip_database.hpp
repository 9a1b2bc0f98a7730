#pragma once
// A HydroDatabase (hydro/hydro_database.hpp) from a strip-theory result (hydro/strip_theory.hpp),
// so that hull sections feed the same Cummins-equation pipeline as a WAMIT run.
//
// Conventions of the database written (docs/strip_theory.md, "Database from strip theory"):
//  * origin: the strip-theory reference point, on the centreline at the local waterline above
//    x_ref (the LCG unless StripTheoryParams::reference_x_m is set); it is not stored in the
//    database, so every consumer must place the body origin there (StripDatabaseReport gives it in
//    the body-plan frame: x from the AP, z from the keel);
//  * axes x forward, y to port, z up; pitch positive bow down, yaw bow to port (as strip theory);
//  * headings: STF and WAMIT agree (0 = waves travelling along +x, i.e. following seas; 90 deg =
//    travelling along +y; 180 deg = head seas); they are sorted ascending in the database;
//  * phase: F_i(t) = Re{X_i a exp(i w t)} for the incident elevation a cos(w t) at the origin (the
//    strip-theory exp(+i w t) convention is WAMIT's);
//  * rho and g are the loading condition's; A(0) is not given; C is the strip-theory restoring.
// Forward speed U > 0: A(w) and B(w) are at the ENCOUNTER frequency w_e = omega_rad_s[i] while the
// excitation X(w, beta) is indexed by the WAVE frequency w = omega_rad_s[i] and acts at
// w_e = w - (w^2/g) U cos(beta) (Salvesen, Tuck & Faltinsen 1970); HydroDatabase::forward_speed_m_s
// is set to U. The full non-symmetric A(w), B(w) are stored (STF Table 1: the U/w^2 speed
// couplings of A35, A53, B35, B53 and the U^2/w^2 terms of A55, B55); A(inf) is symmetrised (its
// speed terms vanish); the constant speed-dependent damping StripTheoryResult::damping_infinite
// is dropped and its size reported.
#include "core/types.hpp"
#include "hydro/body_plan.hpp"
#include "hydro/hydro_database.hpp"
#include "hydro/strip_theory.hpp"

namespace icesim::hydro {

struct StripDatabaseReport {
  core::Vec3 reference_point_m = core::Vec3::Zero();  // database origin in the body-plan frame
  bool forward_speed = false;  // some encounter frequency differs from its wave frequency
  // Largest |X_ij - X_ji| / (2 sqrt(|X_ii X_jj|)): over what symmetrisation dropped (A(w), B(w)
  // at zero speed, round-off; A(inf) always), and over the kept A(w), B(w) at forward speed.
  double dropped_antisymmetry = 0.0;
  double antisymmetry = 0.0;
  double dropped_damping_infinite_max = 0.0;  // largest |damping_infinite| entry (kg/s ...)
};

// Throws core::InputError when the result has NaN excitation (following seas at speed where
// w_e <= 0; STF do not handle them), repeated headings, or the database fails validation.
HydroDatabase strip_database(const StripTheoryResult& result, const LoadingCondition& load,
                             StripDatabaseReport* report = nullptr);

}  // namespace icesim::hydro
