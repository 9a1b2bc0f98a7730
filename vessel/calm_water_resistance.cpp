#include "vessel/calm_water_resistance.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"

namespace icesim::vessel {

void CalmWaterResistanceParams::validate() const {
  if (model != "none" && model != "table" && model != "ittc57")
    throw core::InputError("resistance.model: expected none, table or ittc57, got " + model);
  if (model == "table") {
    if (table_speed_m_s.size() < 2 || table_speed_m_s.size() != table_resistance_n.size())
      throw core::InputError(
          "resistance.table: expected at least two [speed, resistance] rows of equal length");
    for (std::size_t i = 0; i < table_speed_m_s.size(); ++i) {
      if (!(table_speed_m_s[i] >= 0) || (i > 0 && !(table_speed_m_s[i] > table_speed_m_s[i - 1])))
        throw core::InputError("resistance.table: speeds must be >= 0 and strictly ascending");
      if (!(table_resistance_n[i] >= 0) || !std::isfinite(table_resistance_n[i]))
        throw core::InputError("resistance.table: resistances must be finite and >= 0");
    }
  }
  if (model == "ittc57") {
    if (!(wetted_surface_m2 > 0))
      throw core::InputError("resistance.wetted_surface: expected a positive number");
    if (!(waterline_length_m > 0))
      throw core::InputError("resistance.length: expected a positive number");
    if (!(form_factor >= 0)) throw core::InputError("resistance.form_factor: expected >= 0");
    if (!(kinematic_viscosity_m2_s > 0))
      throw core::InputError("resistance.kinematic_viscosity: expected a positive number");
  }
  if (!(density_kg_m3 > 0)) throw core::InputError("resistance.density: expected > 0");
}

double ittc57_friction_coefficient(double re) {
  const double l = std::log10(re) - 2.0;
  return 0.075 / (l * l);  // ITTC 1957 model-ship correlation line
}

CalmWaterResistance::CalmWaterResistance(CalmWaterResistanceParams p) : p_(std::move(p)) {
  p_.validate();
}

double CalmWaterResistance::resistance_n(double speed) const {
  const double u = std::abs(speed);
  if (p_.model == "table") {
    const auto& s = p_.table_speed_m_s;
    const auto& r = p_.table_resistance_n;
    if (u >= s.back()) {
      // Beyond the table: R ~ U^2 (the friction-dominated trend, Fossen 2011 sec. 6.4.1).
      return r.back() * (u / s.back()) * (u / s.back());
    }
    if (u <= s.front()) return s.front() > 0 ? r.front() * (u / s.front()) : r.front();
    const auto it = std::upper_bound(s.begin(), s.end(), u);
    const std::size_t i = static_cast<std::size_t>(it - s.begin()) - 1;
    const double f = (u - s[i]) / (s[i + 1] - s[i]);
    return r[i] + f * (r[i + 1] - r[i]);
  }
  if (p_.model == "ittc57") {
    const double re = u * p_.waterline_length_m / p_.kinematic_viscosity_m2_s;
    if (re < 1e3) return 0.0;  // below any meaningful Re the line is undefined (log10 Re -> 2)
    // ITTC 1957 with form factor (1 + k) (Hughes-Prohaska; Fossen 2011 eq. 6.72-6.75)
    return 0.5 * p_.density_kg_m3 * p_.wetted_surface_m2 * u * u * (1.0 + p_.form_factor) *
           ittc57_friction_coefficient(re);
  }
  return 0.0;
}

double CalmWaterResistance::surge_force_n(double u) const {
  return u >= 0 ? -resistance_n(u) : resistance_n(u);
}

}  // namespace icesim::vessel
