#pragma once
// A rectangular box floe (length L along x, width B along y, thickness t, density rho_i) floating
// freely in water of density rho: closed-form hydrostatics and linear Froude-Krylov loads, for
// verifying pressure integration and floe dynamics.
#include <cmath>

namespace icesim::verification {

struct BoxFloe {
  double length_m = 2.0;
  double width_m = 2.0;
  double thickness_m = 0.5;
  double ice_density_kg_m3 = 900.0;
  double water_density_kg_m3 = 1025.0;
  double gravity_m_s2 = 9.80665;

  double waterplane_area_m2() const { return length_m * width_m; }
  double mass_kg() const { return ice_density_kg_m3 * length_m * width_m * thickness_m; }
  // Archimedes: rho A d = rho_i A t.
  double draught_m() const { return ice_density_kg_m3 / water_density_kg_m3 * thickness_m; }
  // Heave restoring coefficient C33 = rho g A_wp of a wall-sided body (e.g. Faltinsen 1990,
  // "Sea Loads on Ships and Offshore Structures", ch. 2), exact for a box while the waterline
  // stays on its sides.
  double heave_stiffness_n_m() const {
    return water_density_kg_m3 * gravity_m_s2 * waterplane_area_m2();
  }
  // Undamped heave natural period T = 2 pi sqrt((m + A33) / C33).
  double heave_period_s(double added_mass_kg) const {
    return 2.0 * M_PI * std::sqrt((mass_kg() + added_mass_kg) / heave_stiffness_n_m());
  }

  // Linear Froude-Krylov heave force amplitude in a deep-water regular wave
  // eta = a cos(k x - w t) travelling along the box's length, box centred at x = 0. Only the
  // bottom (z = -d, normal -z) carries vertical pressure; the Airy dynamic pressure there is
  // rho g a e^{-k d} cos(k x - w t) (DNV-RP-C205 Table 3-1), and
  //   integral over x in [-L/2, L/2] of cos(k x - w t) dx = L sin(k L / 2) / (k L / 2) cos(w t),
  // so F3(t) = rho g a A_wp e^{-k d} sinc(k L / 2) cos(w t), sinc(u) = sin(u) / u.
  double heave_froude_krylov_amplitude_n(double amplitude_m, double k_rad_m) const {
    const double u = 0.5 * k_rad_m * length_m;
    const double sinc = u == 0.0 ? 1.0 : std::sin(u) / u;
    return water_density_kg_m3 * gravity_m_s2 * amplitude_m * waterplane_area_m2() *
           std::exp(-k_rad_m * draught_m()) * sinc;
  }

  // Steady linear heave amplitude (signed: negative = opposite to the force) under a harmonic
  // force of amplitude f_n at frequency w without damping: (C33 - (m + A33) w^2) z = f.
  double heave_response_m(double f_n, double omega_rad_s, double added_mass_kg) const {
    return f_n / (heave_stiffness_n_m() - (mass_kg() + added_mass_kg) * omega_rad_s * omega_rad_s);
  }
};

}  // namespace icesim::verification
