#include "vessel/heading_controller.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"

namespace icesim::vessel {

void HeadingControllerParams::validate() const {
  if (!std::isfinite(set_heading_rad))
    throw core::InputError("heading_control.heading: expected a number");
  if (!(kp_n_m_rad >= 0)) throw core::InputError("heading_control.kp: expected >= 0");
  if (!(ki_n_m_rad_s >= 0)) throw core::InputError("heading_control.ki: expected >= 0");
  if (!(kd_n_m_s_rad >= 0)) throw core::InputError("heading_control.kd: expected >= 0");
  if (!(max_moment_n_m > 0)) throw core::InputError("heading_control.max_moment: expected > 0");
}

double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * M_PI);  // in [-pi, pi]
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

HeadingControlOutput heading_control(const HeadingControllerParams& p, double psi, double psi_d,
                                     double r, double integral) {
  HeadingControlOutput out;
  if (!p.enabled) return out;
  const double e = wrap_angle(psi - psi_d);
  // PID autopilot (Fossen 2011 sec. 12.2): tau_N = -(Kp e + Ki int e + Kd r)
  const double raw = -(p.kp_n_m_rad * e + p.ki_n_m_rad_s * integral + p.kd_n_m_s_rad * r);
  out.yaw_moment_n_m = std::clamp(raw, -p.max_moment_n_m, p.max_moment_n_m);
  // Conditional integration: hold the integral while saturated in the direction of -e.
  const bool winding_up = (raw > p.max_moment_n_m && e < 0) || (raw < -p.max_moment_n_m && e > 0);
  out.integral_rate_rad = winding_up ? 0.0 : e;
  return out;
}

}  // namespace icesim::vessel
