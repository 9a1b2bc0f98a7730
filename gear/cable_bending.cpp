#include "gear/cable_bending.hpp"

#include <cmath>

namespace icesim::gear {

double bending_node_stiffness(double la, double lb, double ei_a, double ei_b) {
  if (!(ei_a > 0.0) || !(ei_b > 0.0)) return 0.0;
  return 2.0 * ei_a * ei_b / (la * ei_b + lb * ei_a);  // 2 / (la / EIa + lb / EIb)
}

double add_bending_forces(std::span<const double> x, std::span<const double> y,
                          std::span<const double> z, std::span<const double> k,
                          std::span<double> fx, std::span<double> fy, std::span<double> fz) {
  const std::size_t n = x.size();
  double energy = 0.0;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double ki = k[i];
    if (ki == 0.0) continue;
    const double ax = x[i] - x[i - 1], ay = y[i] - y[i - 1], az = z[i] - z[i - 1];
    const double bx = x[i + 1] - x[i], by = y[i + 1] - y[i], bz = z[i + 1] - z[i];
    const double la = std::sqrt(ax * ax + ay * ay + az * az);
    const double lb = std::sqrt(bx * bx + by * by + bz * bz);
    if (!(la > 0.0) || !(lb > 0.0)) continue;
    const double ia = 1.0 / la, ib = 1.0 / lb;
    const double uax = ax * ia, uay = ay * ia, uaz = az * ia;
    const double ubx = bx * ib, uby = by * ib, ubz = bz * ib;
    const double c = uax * ubx + uay * uby + uaz * ubz;  // cos theta
    energy += ki * (1.0 - c);
    // dc/da = (ub - c ua) / |a|, dc/db = (ua - c ub) / |b|; E = k (1 - c) and a = x_i - x_{i-1},
    // b = x_{i+1} - x_i give F_{i-1} = -k dc/da, F_{i+1} = k dc/db, F_i = -(F_{i-1} + F_{i+1}).
    const double sa = ki * ia, sb = ki * ib;
    const double f0x = -sa * (ubx - c * uax), f0y = -sa * (uby - c * uay),
                 f0z = -sa * (ubz - c * uaz);
    const double f2x = sb * (uax - c * ubx), f2y = sb * (uay - c * uby), f2z = sb * (uaz - c * ubz);
    fx[i - 1] += f0x, fy[i - 1] += f0y, fz[i - 1] += f0z;
    fx[i + 1] += f2x, fy[i + 1] += f2y, fz[i + 1] += f2z;
    fx[i] -= f0x + f2x, fy[i] -= f0y + f2y, fz[i] -= f0z + f2z;
  }
  return energy;
}

}  // namespace icesim::gear
