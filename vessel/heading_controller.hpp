#pragma once
// PID heading autopilot with moment limit and anti-windup (Fossen 2011, Handbook, sec. 12.2.x,
// the PID autopilot tau_N = -Kp e - Kd r - Ki int e, with e = psi - psi_d wrapped to (-pi, pi]).
// The derivative acts on the measured yaw rate (no derivative kick on set-point steps).
namespace icesim::vessel {

struct HeadingControllerParams {
  bool enabled = false;
  double set_heading_rad = 0.0;  // used when no waypoints are given
  double kp_n_m_rad = 1.0e7;     // N m per rad
  double ki_n_m_rad_s = 1.0e5;   // N m per (rad s)
  double kd_n_m_s_rad = 1.0e8;   // N m per (rad/s)
  double max_moment_n_m = 1.0e7;
  void validate() const;  // throws core::InputError naming heading_control.<key>
};

struct HeadingControlOutput {
  double yaw_moment_n_m = 0.0;
  double integral_rate_rad = 0.0;  // d(int e)/dt
};

// Wraps an angle to (-pi, pi].
double wrap_angle(double a_rad);

HeadingControlOutput heading_control(const HeadingControllerParams& p, double psi_rad,
                                     double psi_desired_rad, double yaw_rate_rad_s,
                                     double integral_rad_s);

}  // namespace icesim::vessel
