#pragma once
// Verification problem: torque-free rotation of an asymmetric rigid body, I1 < I2 < I3.
// Landau & Lifshitz, Mechanics, section 37: with L^2 > 2 E I2 the body-frame angular velocity is
//   w1 = sqrt((2 E I3 - L^2) / (I1 (I3 - I1))) cn(tau),  w2 = sqrt((2 E I3 - L^2) / (I2 (I3 - I2)))
//   sn(tau), w3 = sqrt((L^2 - 2 E I1) / (I3 (I3 - I1))) dn(tau), tau = t sqrt((I3 - I2)(L^2 - 2 E
//   I1) / (I1 I2 I3)), k^2 = (I2 - I1)(2 E I3 - L^2) / ((I3 - I2)(L^2 - 2 E I1)),
// so w2 (the intermediate axis) has period T = 4 K(k) / lambda: the intermediate-axis flip.
#include <cmath>

namespace icesim::verification {

struct TorqueFreeBody {
  double i1, i2, i3;  // principal moments, ascending
  double w1, w2, w3;  // initial body angular velocity

  double energy() const { return 0.5 * (i1 * w1 * w1 + i2 * w2 * w2 + i3 * w3 * w3); }
  double momentum_squared() const {
    return i1 * i1 * w1 * w1 + i2 * i2 * w2 * w2 + i3 * i3 * w3 * w3;
  }
  // Period of the flip (of w2), valid when L^2 > 2 E I2.
  double flip_period() const {
    const double e = energy();
    const double l2 = momentum_squared();
    const double lambda = std::sqrt((i3 - i2) * (l2 - 2 * e * i1) / (i1 * i2 * i3));
    const double k2 = (i2 - i1) * (2 * e * i3 - l2) / ((i3 - i2) * (l2 - 2 * e * i1));
    return 4.0 * std::comp_ellint_1(std::sqrt(k2)) / lambda;
  }
};

}  // namespace icesim::verification
