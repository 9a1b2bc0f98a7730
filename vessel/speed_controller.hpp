#pragma once
// PI surge-speed controller with thrust limits and anti-windup by conditional integration (the
// integrator stops while the output saturates in the direction the error pushes; Astrom & Murray
// 2008, Feedback Systems, sec. 10.4), with optional feedforward of the calm-water resistance at
// the set speed (Fossen 2011, Handbook, sec. 12.x: feedforward + PI).
//   T = clamp(T_ff + Kp e + Ki I, T_min, T_max),  e = u_ref - u,  dI/dt = e (unless winding up)
namespace icesim::vessel {

struct SpeedControllerParams {
  bool enabled = false;
  double set_speed_m_s = 0.0;
  double kp_n_s_m = 1.0e5;  // N per m/s
  double ki_n_m = 1.0e4;    // N per m
  double max_thrust_n = 1.0e6;
  double min_thrust_n = -5.0e5;
  bool feedforward = true;
  void validate() const;  // throws core::InputError naming speed_control.<key>
};

struct SpeedControlOutput {
  double thrust_n = 0.0;
  double integral_rate_m_s = 0.0;  // dI/dt
};

SpeedControlOutput speed_control(const SpeedControllerParams& p, double u_m_s, double integral_m,
                                 double feedforward_n);

}  // namespace icesim::vessel
