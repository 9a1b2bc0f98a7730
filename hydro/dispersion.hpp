#pragma once
// Linear dispersion relation omega^2 = g k tanh(k h) (Airy; DNV-RP-C205 sec. 3.2.2), any depth.
namespace icesim::hydro {

// Wave number k [rad/m] for angular frequency omega [rad/s], depth h [m] (+infinity for deep
// water) and gravity g [m/s^2]. Relative accuracy ~1e-15. Throws core::InputError for omega < 0,
// h <= 0 or g <= 0.
double wave_number(double omega_rad_s, double depth_m, double g_m_s2);

// The inverse: omega = sqrt(g k tanh(k h)).
double angular_frequency(double k_rad_m, double depth_m, double g_m_s2);

// Group velocity c_g = d omega / d k = (omega / 2k) (1 + 2kh / sinh(2kh)) [m/s].
double group_velocity(double k_rad_m, double depth_m, double g_m_s2);

}  // namespace icesim::hydro
