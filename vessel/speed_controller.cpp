#include "vessel/speed_controller.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"

namespace icesim::vessel {

void SpeedControllerParams::validate() const {
  if (!std::isfinite(set_speed_m_s))
    throw core::InputError("speed_control.speed: expected a number");
  if (!(kp_n_s_m >= 0)) throw core::InputError("speed_control.kp: expected >= 0");
  if (!(ki_n_m >= 0)) throw core::InputError("speed_control.ki: expected >= 0");
  if (!(max_thrust_n > min_thrust_n))
    throw core::InputError("speed_control.max_thrust: expected above speed_control.min_thrust");
}

SpeedControlOutput speed_control(const SpeedControllerParams& p, double u, double integral,
                                 double feedforward) {
  SpeedControlOutput out;
  if (!p.enabled) return out;
  const double e = p.set_speed_m_s - u;
  const double raw = (p.feedforward ? feedforward : 0.0) + p.kp_n_s_m * e + p.ki_n_m * integral;
  out.thrust_n = std::clamp(raw, p.min_thrust_n, p.max_thrust_n);
  // Conditional integration (anti-windup, Astrom & Murray 2008 sec. 10.4).
  const bool winding_up = (raw > p.max_thrust_n && e > 0) || (raw < p.min_thrust_n && e < 0);
  out.integral_rate_m_s = winding_up ? 0.0 : e;
  return out;
}

}  // namespace icesim::vessel
