#pragma once
// A synthetic ship of about 1000 t for the vessel tests: a database whose heave damping has the
// closed-form retardation function of tests/hydro/synthetic_radiation.hpp (so K(t), B(w), A(w)
// are known exactly), a heave excitation of Froude-Krylov form, and a hull in the right range of
// masses and stiffnesses. Not a real hull: each test uses only the parts it needs.
#include <cmath>
#include <memory>

#include "hydro/hydro_database.hpp"
#include "tests/hydro/synthetic_radiation.hpp"
#include "vessel/vessel_params.hpp"

namespace icesim::vessel::testing {

constexpr double kMass = 1.0e6;            // kg
constexpr double kHeaveAddedInf = 0.6e6;   // kg, A33(inf)
constexpr double kHeaveStiffness = 2.0e6;  // N/m, rho g A_wp (A_wp ~ 200 m^2)

// Heave kernel scaled so that the damping ratio near resonance is about 0.07.
inline hydro::testing::SyntheticKernel ship_heave_kernel() {
  return {{{3.0e5, 0.6, 1.1}, {1.2e5, 0.25, 0.5}}};
}

// Heave excitation per metre amplitude: X3 = C33 exp(-k T) (Froude-Krylov of a wall-sided body
// with an effective draught of 2 m; deep water, k = w^2 / g), with a mild phase lag.
inline std::complex<double> heave_excitation(double w, double g) {
  const double k = w * w / g;
  return kHeaveStiffness * std::exp(-k * 2.0) * std::polar(1.0, -0.3 * w);
}

inline std::shared_ptr<hydro::HydroDatabase> synthetic_ship_database() {
  auto db = std::make_shared<hydro::HydroDatabase>();
  const auto kernel = ship_heave_kernel();
  db->omega_rad_s = hydro::testing::frequency_grid(0.05, 6.0, 120);
  db->has_added_mass_inf = true;
  db->added_mass_inf = core::Mat6::Zero();
  // Horizontal and rotational added masses of a slender ship (typical fractions of m and I).
  db->added_mass_inf.diagonal() << 0.05 * kMass, 0.8 * kMass, kHeaveAddedInf, 0.2 * 1.2e7,
      1.0 * 2.0e8, 0.5 * 2.0e8;
  for (double w : db->omega_rad_s) {
    core::Mat6 a = db->added_mass_inf;
    core::Mat6 b = core::Mat6::Zero();
    a(2, 2) += kernel.added_mass_minus_inf(w);
    b(2, 2) = kernel.damping(w);
    db->added_mass.push_back(a);
    db->radiation_damping.push_back(b);
  }
  db->has_hydrostatic_stiffness = true;
  db->hydrostatic_stiffness.diagonal() << 0, 0, kHeaveStiffness, 1.0e7, 5.0e8, 0;
  db->set_headings({0.0, M_PI / 2, M_PI});
  for (std::size_t iw = 0; iw < db->num_frequencies(); ++iw)
    for (std::size_t ib = 0; ib < db->num_headings(); ++ib)
      db->excitation_at(2, iw, ib) = heave_excitation(db->omega_rad_s[iw], db->g_m_s2);
  return db;
}

// Vessel parameters for the synthetic ship: pitch and roll inertia consistent with the added
// masses above, sway and yaw damped so the ship is directionally stable.
inline VesselParams synthetic_ship_params() {
  VesselParams p;
  p.database = synthetic_ship_database();
  p.mass_kg = kMass;
  p.inertia_kg_m2 = core::Vec3(1.2e7, 2.0e8, 2.0e8).asDiagonal();
  p.linear_damping << 2.0e4, 2.0e5, 0.0, 2.0e6, 5.0e7, 5.0e7;
  return p;
}

}  // namespace icesim::vessel::testing
