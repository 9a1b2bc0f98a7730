#include "gear/seabed_contact.hpp"

#include "core/errors.hpp"

namespace icesim::gear {

void SeabedParams::validate(const std::string& key) const {
  auto bad = [&](const std::string& k, double v, const char* what) {
    throw core::InputError(key + "." + k + ": expected " + what + ", got " + std::to_string(v));
  };
  if (!(stiffness_pa_m >= 0)) bad("stiffness", stiffness_pa_m, "a non-negative number");
  if (!(damping_pa_s_m >= 0)) bad("damping", damping_pa_s_m, "a non-negative number");
  if (!(friction_coefficient >= 0)) bad("friction", friction_coefficient, "a non-negative number");
  if (!(friction_velocity_m_s > 0))
    bad("friction_velocity", friction_velocity_m_s, "a positive number");
}

}  // namespace icesim::gear
