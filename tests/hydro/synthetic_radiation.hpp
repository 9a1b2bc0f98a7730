#pragma once
// A radiation kernel with a closed form, for verification (reusable by every test that needs one).
//   K(t)  = sum_m alpha_m exp(-a_m t) (cos(b_m t) - (a_m / b_m) sin(b_m t))
//   K(jw) = integral_0^inf K(t) exp(-j w t) dt = sum_m alpha_m j w / ((a_m + j w)^2 + b_m^2)
// (Laplace transform tables: L{e^-at cos bt} = (s+a)/((s+a)^2+b^2), L{e^-at sin bt} =
// b/((s+a)^2+b^2), at s = j w). So B(w) = Re K(jw) = sum 2 alpha a w^2 / |(a+jw)^2+b^2|^2 >= 0
// (passive for alpha, a > 0), B(0) = 0, B ~ w^-2 at high frequency, and A(w) - A_inf = Im K(jw) / w
// (Perez & Fossen 2008, MIC 29(1)). It is the impulse response of an exact order-2M model.
#include <cmath>
#include <complex>
#include <vector>

namespace icesim::hydro::testing {

struct KernelTerm {
  double alpha;  // K(0) contribution (units of K)
  double a;      // decay rate, 1/s
  double b;      // oscillation frequency, rad/s
};

struct SyntheticKernel {
  std::vector<KernelTerm> terms;

  double k(double t) const {
    double s = 0.0;
    for (const auto& m : terms) {
      s += m.alpha * std::exp(-m.a * t) * (std::cos(m.b * t) - m.a / m.b * std::sin(m.b * t));
    }
    return s;
  }
  std::complex<double> response(double w) const {
    std::complex<double> s = 0.0;
    const std::complex<double> jw(0.0, w);
    for (const auto& m : terms) {
      const std::complex<double> p = m.a + jw;
      s += m.alpha * jw / (p * p + m.b * m.b);
    }
    return s;
  }
  double damping(double w) const { return response(w).real(); }
  double added_mass_minus_inf(double w) const { return response(w).imag() / w; }
};

// Heave-like kernel of a ship of about 1000 t: damping peak near 1 rad/s.
inline SyntheticKernel heave_kernel() { return {{{3.0e6, 0.6, 1.1}, {1.2e6, 0.25, 0.5}}}; }

// n frequencies uniformly spaced from w0 to w1 (rad/s), like a potential-flow run.
inline std::vector<double> frequency_grid(double w0, double w1, int n) {
  std::vector<double> w(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) w[static_cast<std::size_t>(k)] = w0 + (w1 - w0) * k / (n - 1);
  return w;
}

}  // namespace icesim::hydro::testing
