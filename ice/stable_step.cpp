#include "ice/stable_step.hpp"

#include <cmath>
#include <cstdio>

#include "core/errors.hpp"

namespace icesim::ice {

void StableStepParams::validate(const std::string& key) const {
  if (!(safety_factor > 0.0 && safety_factor <= 1.0)) {
    throw core::InputError(key + ".safety_factor: expected a number in (0, 1], got " +
                           std::to_string(safety_factor));
  }
}

double critical_time_step_s(double stiffness_n_m, double effective_mass_kg, double damping_n_s_m) {
  if (!(stiffness_n_m > 0.0) || !(effective_mass_kg > 0.0) || !(damping_n_s_m >= 0.0)) {
    throw core::InputError("contact: stable step needs positive stiffness and mass, got k = " +
                           std::to_string(stiffness_n_m) +
                           " N/m, m = " + std::to_string(effective_mass_kg) + " kg");
  }
  const double wn = std::sqrt(stiffness_n_m / effective_mass_kg);  // w_n = sqrt(k/m_eff)
  const double zeta = damping_n_s_m / (2.0 * std::sqrt(stiffness_n_m * effective_mass_kg));
  // Belytschko, Liu & Moran (2000) sec. 6.2, damped central difference
  return (2.0 / wn) * (std::sqrt(1.0 + zeta * zeta) - zeta);
}

double stable_time_step_s(double stiffness_n_m, double lightest_floe_mass_kg, double damping_n_s_m,
                          const StableStepParams& params) {
  params.validate();
  return params.safety_factor *
         critical_time_step_s(stiffness_n_m, 0.5 * lightest_floe_mass_kg, damping_n_s_m);
}

void require_stable_step(double step_s, double limit_s, const std::string& key) {
  if (!(step_s > 0.0) || step_s > limit_s) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "%s: fixed step %.6g s exceeds the stable contact step %.6g s (set by the "
                  "contact stiffness and the lightest floe); use a step <= %.6g s",
                  key.c_str(), step_s, limit_s, limit_s);
    throw core::InputError(buf);
  }
}

}  // namespace icesim::ice
