#include "hydro/dispersion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/errors.hpp"

namespace icesim::hydro {

namespace {

// Beyond k h = 20, tanh(k h) = 1 - 8e-18 rounds to 1: the deep-water relation is exact in double.
constexpr double deep_kh = 20.0;

void check(double value, const char* what, bool allow_zero) {
  if (std::isnan(value) || value < 0.0 || (!allow_zero && value == 0.0)) {
    std::ostringstream os;
    os << "dispersion: " << what << ": expected a " << (allow_zero ? "non-negative" : "positive")
       << " number, got " << value;
    throw core::InputError(os.str());
  }
}

}  // namespace

double wave_number(double omega, double h, double g) {
  check(omega, "omega", true);
  check(h, "depth", false);
  check(g, "gravity", false);
  if (omega == 0.0) return 0.0;
  const double k_deep = omega * omega / g;  // deep-water limit k0 = omega^2/g
  if (std::isinf(h) || k_deep * h > deep_kh) return k_deep;
  // Solve f(x) = x tanh(x) - y = 0 for x = k h, y = omega^2 h / g.
  const double y = k_deep * h;
  // Bracket: the root exceeds y (tanh x < 1) and sqrt(y) (tanh x < x); the upper end is grown
  // until f changes sign.
  double lo = std::max(y, std::sqrt(y));
  double hi = lo + 1.0;
  while (hi * std::tanh(hi) - y < 0.0) hi *= 2.0;
  // Start: Fenton & McKee (1990) explicit approximation, x ~ y coth(y^(3/4))^(2/3).
  double x = y * std::pow(1.0 / std::tanh(std::pow(y, 0.75)), 2.0 / 3.0);
  if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
  for (int it = 0; it < 100; ++it) {
    const double t = std::tanh(x);
    const double f = x * t - y;
    if (f == 0.0) break;
    if (f > 0.0)
      hi = x;
    else
      lo = x;
    const double df = t + x * (1.0 - t * t);  // d/dx (x tanh x)
    double xn = x - f / df;
    if (!(xn > lo && xn < hi)) xn = 0.5 * (lo + hi);  // safeguard: bisect when Newton leaves
    if (std::abs(xn - x) <= 1e-15 * x) {
      x = xn;
      break;
    }
    x = xn;
  }
  return x / h;
}

double angular_frequency(double k, double h, double g) {
  check(k, "k", true);
  check(h, "depth", false);
  check(g, "gravity", false);
  const double t = std::isinf(h) ? 1.0 : std::tanh(k * h);
  return std::sqrt(g * k * t);  // omega^2 = g k tanh(k h)
}

double group_velocity(double k, double h, double g) {
  const double omega = angular_frequency(k, h, g);
  if (k == 0.0) return std::isinf(h) ? std::numeric_limits<double>::infinity() : std::sqrt(g * h);
  const double kh2 = 2.0 * k * h;
  // c_g = (omega/2k)(1 + 2kh/sinh 2kh); the second term vanishes in deep water.
  const double ratio = (std::isinf(h) || kh2 > 2.0 * deep_kh) ? 0.0 : kh2 / std::sinh(kh2);
  return 0.5 * omega / k * (1.0 + ratio);
}

}  // namespace icesim::hydro
