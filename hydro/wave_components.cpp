#include "hydro/wave_components.hpp"

#include <cmath>
#include <string>

#include "core/errors.hpp"

namespace icesim::hydro {

void WaveComponents::validate() const {
  const std::size_t n = amplitude_m.size();
  if (omega_rad_s.size() != n || k_rad_m.size() != n || direction_rad.size() != n ||
      phase_rad.size() != n || (!lattice_index.empty() && lattice_index.size() != n))
    throw core::InputError("waves.components: component arrays differ in length");
  for (std::size_t i = 0; i < n; ++i) {
    const std::string at = "waves.components[" + std::to_string(i) + "]";
    if (!(amplitude_m[i] >= 0.0) || !std::isfinite(amplitude_m[i]))
      throw core::InputError(at + ".amplitude: expected a non-negative number, got " +
                             std::to_string(amplitude_m[i]));
    if (!(omega_rad_s[i] > 0.0) || !std::isfinite(omega_rad_s[i]))
      throw core::InputError(at + ".omega: expected a positive number, got " +
                             std::to_string(omega_rad_s[i]));
    if (!(k_rad_m[i] > 0.0) || !std::isfinite(k_rad_m[i]))
      throw core::InputError(at + ".k: expected a positive number, got " +
                             std::to_string(k_rad_m[i]));
    if (!std::isfinite(direction_rad[i]) || !std::isfinite(phase_rad[i]))
      throw core::InputError(at + ": direction and phase must be finite");
  }
}

}  // namespace icesim::hydro
