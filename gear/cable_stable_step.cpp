#include "gear/cable_stable_step.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace icesim::gear {

StableStep cable_stable_step(std::span<const double> m, std::span<const double> k,
                             std::span<const double> c, std::span<const double> kb,
                             std::span<const double> cb, std::span<const bool> free) {
  StableStep s;
  double worst = 0.0;
  std::size_t worst_node = 0;
  bool worst_is_damping = false;
  for (std::size_t i = 0; i < m.size(); ++i) {
    if (!free[i]) continue;
    double ks = kb[i], cs = cb[i];
    if (i > 0) {
      ks += 2.0 * k[i - 1];
      cs += 2.0 * c[i - 1];
    }
    if (i < k.size()) {
      ks += 2.0 * k[i];
      cs += 2.0 * c[i];
    }
    const double omega = std::sqrt(ks / m[i]);  // Gershgorin bound on sqrt(eig(M^-1 K))
    const double lambda = cs / m[i];            // Gershgorin bound on eig(M^-1 C)
    if (omega > worst) {
      worst = omega;
      worst_node = i;
      worst_is_damping = false;
    }
    if (lambda > worst) {
      worst = lambda;
      worst_node = i;
      worst_is_damping = true;
    }
    s.omega_max_rad_s = std::fmax(s.omega_max_rad_s, omega);
  }
  if (worst <= 0.0) {
    s.limit_s = std::numeric_limits<double>::infinity();
    s.reason = "no free node";
    return s;
  }
  s.limit_s = 2.0 / worst;
  std::ostringstream r;
  r.precision(4);
  r << (worst_is_damping ? "internal/seabed damping rate " : "axial wave-speed limit, omega_max ")
    << worst << (worst_is_damping ? " 1/s" : " rad/s") << " at node " << worst_node << " (mass "
    << m[worst_node] << " kg): dt < 2/" << (worst_is_damping ? "lambda_max" : "omega_max");
  s.reason = r.str();
  return s;
}

StableStep cable_bending_stable_step(std::span<const double> m, std::span<const double> k,
                                     std::span<const double> l, std::span<const bool> free) {
  StableStep s;
  const std::size_t n = m.size();
  double worst = 0.0;
  std::size_t worst_node = 0;
  for (std::size_t r = 0; r < n; ++r) {
    if (!free[r]) continue;
    double row = 0.0;  // sum over the springs at r - 1, r, r + 1 of k |g(r)| |g|_1
    for (std::size_t i = r == 0 ? 1 : r - 1; i <= r + 1 && i + 1 < n; ++i) {
      if (i == 0 || k[i] == 0.0) continue;
      const double ga = 1.0 / l[i - 1], gb = 1.0 / l[i];
      const double gr = i + 1 == r ? gb : i == r ? ga + gb : ga;  // r = i + 1, i, i - 1
      row += k[i] * gr * 2.0 * (ga + gb);
    }
    const double omega = std::sqrt(row / m[r]);
    if (omega > worst) {
      worst = omega;
      worst_node = r;
    }
  }
  s.omega_max_rad_s = worst;
  if (worst <= 0.0) {
    s.limit_s = std::numeric_limits<double>::infinity();
    s.reason = "no bending stiffness";
    return s;
  }
  s.limit_s = 2.0 / worst;
  std::ostringstream r;
  r.precision(4);
  r << "bending wave limit, omega_max " << worst << " rad/s at node " << worst_node << " (mass "
    << m[worst_node] << " kg): dt < 2/omega_max";
  s.reason = r.str();
  return s;
}

}  // namespace icesim::gear
