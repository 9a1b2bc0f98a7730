#pragma once
// First-order wave excitation of the Cummins equation from the database's force transfer
// functions X_i(w, beta) and the sea state's components (REFERENCES.md sec. 1; Fossen 2011,
// Handbook, sec. 5.4 and 10.x). For component m (amplitude a, frequency w, wavenumber k, travel
// direction theta, phase phi; elevation a cos(k (x cos theta + y sin theta) - w t + phi)):
//   beta_m = theta - psi                            (heading relative to the ship's x axis)
//   w_e,m  = w - k U cos(beta_m)                    (encounter frequency, Fossen 2011 eq. 10.x)
//   F_i    = sum_m Re{ X_i(w_e,m, beta_m) a exp(j (w t - k (x cos theta + y sin theta) - phi)) }
// The phase uses the ship's instantaneous position, so at forward speed the force oscillates at
// the encounter frequency by itself; X is looked up at w_e for a zero-speed database (the usual
// approximation, Fossen 2011 sec. 5.4; for w_e < 0, waves overtaking, X(-w) = conj X(w): a real
// response), and at the wave frequency w for a forward-speed database
// (HydroDatabase::forward_speed_m_s > 0: strip theory at speed U tabulates X(w, beta) by w and
// already contains the speed effects; valid for a ship sailing near that speed). X is interpolated
// linearly in frequency (held at the first tabulated value below it, zero above the last:
// first-order forces of short waves vanish) and linearly in heading (periodic when the headings
// cover the circle; when they lie within [0, pi], a port-starboard symmetric hull is assumed:
// X_i(-beta) = X_i(beta) for surge, heave, pitch and -X_i(beta) for sway, roll, yaw; Faltinsen
// 1990, Sea Loads, ch. 2). Forces are in the seakeeping frame (x forward, y to port, z up; moments
// about the database origin).
#include <complex>
#include <vector>

#include "core/types.hpp"
#include "hydro/hydro_database.hpp"
#include "hydro/wave_components.hpp"

namespace icesim::vessel {

class WaveExcitation {
 public:
  WaveExcitation() = default;
  // Throws core::InputError if the components are not empty and the database has no excitation.
  WaveExcitation(const hydro::HydroDatabase& db, const hydro::WaveComponents& components);

  bool empty() const { return amplitude_.empty(); }
  std::size_t num_components() const { return amplitude_.size(); }

  // Excitation (N, N m) on a ship at (x, y) with heading psi and surge speed u at time t;
  // `elevation` receives the incident elevation at (x, y) (m).
  core::Vec6 force(double t, double x_m, double y_m, double psi_rad, double u_m_s,
                   double* elevation_m) const;

  // Interpolated transfer function of DOF i (per metre of amplitude) at (w, beta).
  std::complex<double> transfer(int dof, double omega_rad_s, double beta_rad) const;

 private:
  struct Bracket {
    std::size_t i0 = 0, i1 = 0, j0 = 0, j1 = 0;
    double fw = 0.0, fb = 0.0;
    bool negative = false, mirrored = false, zero = false;
  };
  Bracket bracket(double omega_rad_s, double beta_rad) const;
  std::complex<double> interpolate(int dof, const Bracket& b) const;

  std::vector<double> omega_table_, heading_table_;
  std::vector<std::complex<double>> x_;  // [dof][iw][ib]
  bool periodic_ = false, symmetric_ = false, by_wave_frequency_ = false;
  std::vector<double> amplitude_, omega_, k_, cos_dir_, sin_dir_, dir_, phase_;
};

}  // namespace icesim::vessel
