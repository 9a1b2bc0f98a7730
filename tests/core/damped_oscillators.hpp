#pragma once
// Verification problem with an exact solution: n independent damped linear oscillators
//   x_i'' + 2 zeta w_i x_i' + w_i^2 x_i = 0,
// as a first-order system with the state laid out [x_0..x_{n-1}, v_0..v_{n-1}].
// Exact underdamped (zeta < 1) solution, the standard result (e.g. Rao, Mechanical Vibrations,
// 5th ed., section 2.6, free vibration with viscous damping):
//   x(t) = e^{-s t} (A cos(wd t) + B sin(wd t)),  s = zeta w,  wd = w sqrt(1 - zeta^2),
//   A = x0,  B = (v0 + s x0) / wd.
// Eigenvalues -s +- i wd, |lambda| = w.
#include <nvector/nvector_serial.h>
#include <sundials/sundials_nvector.h>

#include <cmath>
#include <cstddef>
#include <vector>

namespace icesim::verification {

struct DampedOscillators {
  std::vector<double> omega_rad_s;
  double zeta = 0.05;
  std::vector<double> x0_m;
  std::vector<double> v0_m_s;

  // n oscillators with w spread evenly over [w_min, w_max] and deterministic initial states.
  static DampedOscillators make(std::size_t n, double w_min, double w_max, double zeta) {
    DampedOscillators p;
    p.zeta = zeta;
    for (std::size_t i = 0; i < n; ++i) {
      const double f = n > 1 ? static_cast<double>(i) / static_cast<double>(n - 1) : 0.0;
      p.omega_rad_s.push_back(w_min + (w_max - w_min) * f);
      p.x0_m.push_back(std::cos(static_cast<double>(i)));
      p.v0_m_s.push_back(std::sin(static_cast<double>(i)));
    }
    return p;
  }

  std::size_t oscillators() const { return omega_rad_s.size(); }
  std::size_t states() const { return 2 * omega_rad_s.size(); }
  double max_omega() const {
    double m = 0.0;
    for (double w : omega_rad_s) m = std::fmax(m, w);
    return m;
  }

  void initial(double* y) const {
    const std::size_t n = oscillators();
    for (std::size_t i = 0; i < n; ++i) {
      y[i] = x0_m[i];
      y[n + i] = v0_m_s[i];
    }
  }

  void exact(double t, double* y) const {
    const std::size_t n = oscillators();
    for (std::size_t i = 0; i < n; ++i) {
      const double w = omega_rad_s[i];
      const double s = zeta * w;
      const double wd = w * std::sqrt(1.0 - zeta * zeta);
      const double a = x0_m[i];
      const double b = (v0_m_s[i] + s * a) / wd;
      const double e = std::exp(-s * t);
      const double c = std::cos(wd * t);
      const double sn = std::sin(wd * t);
      y[i] = e * (a * c + b * sn);
      y[n + i] = e * ((-s * a + wd * b) * c + (-s * b - wd * a) * sn);  // d/dt of x(t)
    }
  }

  // Full right-hand side (SUNDIALS ARKRhsFn / CVRhsFn signature); user_data is the problem.
  static int rhs(double, N_Vector y, N_Vector ydot, void* user_data) {
    const auto& p = *static_cast<const DampedOscillators*>(user_data);
    const double* yd = N_VGetArrayPointer(y);
    double* dd = N_VGetArrayPointer(ydot);
    const std::size_t n = p.oscillators();
    for (std::size_t i = 0; i < n; ++i) {
      const double w = p.omega_rad_s[i];
      dd[i] = yd[n + i];
      dd[n + i] = -2.0 * p.zeta * w * yd[n + i] - w * w * yd[i];
    }
    return 0;
  }

  // The split used for multirate tests: slow = damping, fast = spring and kinematics.
  static int rhs_slow(double, N_Vector y, N_Vector ydot, void* user_data) {
    const auto& p = *static_cast<const DampedOscillators*>(user_data);
    const double* yd = N_VGetArrayPointer(y);
    double* dd = N_VGetArrayPointer(ydot);
    const std::size_t n = p.oscillators();
    for (std::size_t i = 0; i < n; ++i) {
      dd[i] = 0.0;
      dd[n + i] = -2.0 * p.zeta * p.omega_rad_s[i] * yd[n + i];
    }
    return 0;
  }
  static int rhs_fast(double, N_Vector y, N_Vector ydot, void* user_data) {
    const auto& p = *static_cast<const DampedOscillators*>(user_data);
    const double* yd = N_VGetArrayPointer(y);
    double* dd = N_VGetArrayPointer(ydot);
    const std::size_t n = p.oscillators();
    for (std::size_t i = 0; i < n; ++i) {
      const double w = p.omega_rad_s[i];
      dd[i] = yd[n + i];
      dd[n + i] = -w * w * yd[i];
    }
    return 0;
  }
};

}  // namespace icesim::verification
