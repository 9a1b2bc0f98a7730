#include "hydro/green_function_2d.hpp"

#include <cmath>
#include <numbers>

namespace icesim::hydro {

std::complex<double> exp_e1(std::complex<double> w) {
  using C = std::complex<double>;
  const double a = std::abs(w);
  if (a <= 20.0) {
    // A&S 5.1.11: E1(w) = -gamma - ln w - sum_{n>=1} (-w)^n / (n n!)
    C sum = 0.0;
    C term = 1.0;
    for (int n = 1; n < 400; ++n) {
      term *= -w / static_cast<double>(n);
      const C add = term / static_cast<double>(n);
      sum += add;
      if (n > a && std::abs(add) <= 1e-17 * std::abs(sum)) break;
    }
    const C e1 = -std::numbers::egamma - std::log(w) - sum;
    return std::exp(w) * e1;
  }
  // A&S 5.1.22: exp(w) E1(w) = 1/(w+1- 1/(w+3- 4/(w+5- ...))), evaluated by the modified Lentz
  // algorithm (Press et al., Numerical Recipes 3rd ed., section 5.2).
  const double tiny = 1e-300;
  C b = w + 1.0;
  C c = 1.0 / tiny;
  C d = 1.0 / b;
  C h = d;
  for (int i = 1; i < 20000; ++i) {
    const double an = -static_cast<double>(i) * i;
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const C del = c * d;
    h *= del;
    if (std::abs(del - 1.0) < 1e-15) break;
  }
  return h;
}

RegularWavePart regular_wave_part(double y, double z, double nu) {
  using C = std::complex<double>;
  const double ay = std::abs(y);
  const double r = std::hypot(y, z);
  RegularWavePart out;
  if (r * nu < 1e-14) {
    // S -> Re{exp(w)(E1+i pi) + ln w} - ln nu -> -gamma - ln nu as w -> 0 (A&S 5.1.11).
    out.s = -std::numbers::egamma - std::log(nu);
    return out;
  }
  const C w = nu * C(z, ay);
  // g(w) = exp(w) (E1(w) + i pi); F = Re g; dg/dw = g - 1/w.
  const C g = exp_e1(w) + C(0.0, std::numbers::pi) * std::exp(w);
  out.s = g.real() + std::log(r);
  // d(F + ln r')/dZ = nu Re(g' + 1/w) = nu Re g; d/dY = -nu Im g (for Y >= 0).
  out.s_z = nu * g.real();
  const double sign = y >= 0.0 ? 1.0 : -1.0;
  out.s_y = -nu * g.imag() * sign;
  // Second derivatives: d/dY g = i nu g', d/dZ g = nu g' (chain rule), g' = g - 1/w.
  const C gp = g - 1.0 / w;
  out.s_yy = -nu * nu * gp.real();
  out.s_yz = -nu * nu * gp.imag() * sign;
  return out;
}

}  // namespace icesim::hydro
