#pragma once
// Calm-water resistance R(U) >= 0 opposing the surge speed: either a speed-resistance table
// (linear interpolation, quadratic extrapolation beyond the last entry) or the ITTC 1957
// model-ship correlation line with a form factor (ITTC 1957; Fossen 2011, Handbook, sec. 6.4.1):
//   R = 0.5 rho S U^2 (1 + k) C_F,   C_F = 0.075 / (log10 Re - 2)^2,   Re = U L / nu.
#include <string>
#include <vector>

namespace icesim::vessel {

struct CalmWaterResistanceParams {
  std::string model = "none";                 // none | table | ittc57
  std::vector<double> table_speed_m_s;        // table: ascending, >= 0
  std::vector<double> table_resistance_n;     // table: same length, >= 0
  double wetted_surface_m2 = 0.0;             // ittc57: S
  double waterline_length_m = 0.0;            // ittc57: L
  double form_factor = 0.0;                   // ittc57: k
  double kinematic_viscosity_m2_s = 1.19e-6;  // ittc57: nu (sea water, 15 degC; ITTC 7.5-02-01-03)
  double density_kg_m3 = 1025.0;
  void validate() const;  // throws core::InputError naming resistance.<key>
};

class CalmWaterResistance {
 public:
  CalmWaterResistance() = default;
  explicit CalmWaterResistance(CalmWaterResistanceParams p);
  // Resistance magnitude (N) at speed |u|; the force on the hull is -sign(u) R(|u|).
  double resistance_n(double speed_m_s) const;
  // Surge force on the hull (N) at surge velocity u (m/s).
  double surge_force_n(double u_m_s) const;
  const CalmWaterResistanceParams& params() const { return p_; }

 private:
  CalmWaterResistanceParams p_;
};

// ITTC 1957 friction line C_F(Re) (ITTC 1957): 0.075 / (log10 Re - 2)^2.
double ittc57_friction_coefficient(double reynolds_number);

}  // namespace icesim::vessel
