#pragma once
// The explicit-integration stability limit of a lumped-mass cable. The axial chain's largest
// eigenvalue of M^-1 K is bounded by Gershgorin's theorem: per node
//   omega^2 <= (2 (k_left + k_right) + k_bed) / m,   k = EA / l0
// and likewise for the damping rates, lambda <= (2 (c_left + c_right) + c_bed) / m, c = C_int / l0.
// An explicit Runge-Kutta step is then kept inside its stability region with
//   dt < 2 / max(omega_max, lambda_max)
// (the axial wave-speed limit, cf. Hall & Goupee 2015 sec. 2: the time step must resolve the
// axial wave travel time over the shortest segment).
#include <span>
#include <string>

namespace icesim::gear {

struct StableStep {
  double limit_s = 0.0;
  double omega_max_rad_s = 0.0;
  std::string reason;
};

// Per node i: mass m[i]; per segment j joining nodes j and j+1: stiffness k[j] (N/m) and damping
// c[j] (N s/m); per node extra contact stiffness kb[i] and damping cb[i]. Nodes whose motion is
// prescribed (fixed or attached ends) are skipped through `free[i] == false`.
StableStep cable_stable_step(std::span<const double> m, std::span<const double> k,
                             std::span<const double> c, std::span<const double> kb,
                             std::span<const double> cb, std::span<const bool> free);

// The bending limit (gear/cable_bending.hpp): near the straight line node i's spring
// k_i (1 - cos theta) ~ k_i theta^2 / 2, theta ~ g.w with the lateral offsets w of nodes i-1, i,
// i+1 and g = (1/la, -(1/la + 1/lb), 1/lb), has the lateral Hessian k_i g g^T. Gershgorin per
// free node r: omega_r^2 <= sum_i k_i |g_i(r)| |g_i|_1 / m_r. On a uniform line (k = EI / l,
// m = mu l) this is 16 EI / (mu l^4): omega_max = (4 / l^2) sqrt(EI / mu), the highest mode of
// the lumped beam, whose stiffness stencil (EI / l^3)(1, -4, 6, -4, 1) has the eigenvalues
// (EI / l^3)(2 sin(k l / 2))^4 <= 16 EI / l^3 (the Euler-Bernoulli w'''' by central
// differences); then dt < 2 / omega_max as for the axial chain.
// m: per node; k: per node (ends ignored); l: per segment (the shortest the winch allows).
StableStep cable_bending_stable_step(std::span<const double> m, std::span<const double> k,
                                     std::span<const double> l, std::span<const bool> free);

}  // namespace icesim::gear
