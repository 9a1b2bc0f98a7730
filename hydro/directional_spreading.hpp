#pragma once
// Cos-2s directional spreading (Longuet-Higgins, Cartwright & Smith 1963, eq. 30; used in
// DNV-RP-C205 sec. 3.5.8 as the "cos-2s" alternative to cos^n):
//   D(theta) = C(s) cos^(2s)((theta - theta0) / 2),  |theta - theta0| <= pi,
//   C(s) = Gamma(s + 1) / (2 sqrt(pi) Gamma(s + 1/2)),  so that int D d theta = 1.
// s = +infinity means long-crested waves (all energy at theta0).
#include <cstddef>
#include <vector>

namespace icesim::hydro {

class DirectionalSpreading {
 public:
  // mean_direction_rad: direction the waves travel towards, from +x counter-clockwise.
  // spreading_s > 0, or +infinity for long-crested. Throws core::InputError (key
  // waves.spreading_s) otherwise.
  DirectionalSpreading(double mean_direction_rad, double spreading_s);

  bool long_crested() const { return long_crested_; }
  double mean_direction_rad() const { return theta0_; }
  double spreading_s() const { return s_; }

  // D(theta) in 1/rad (a delta function when long-crested: returns 0 off the mean, inf on it).
  double density(double theta_rad) const;
  // Inverse of the cumulative distribution over (theta0 - pi, theta0 + pi]: the direction below
  // which a fraction u in [0, 1] of the energy travels. Returns theta0 when long-crested.
  double quantile(double u) const;
  // n directions carrying equal energy: quantile((j + 1/2) / n), j = 0..n-1.
  std::vector<double> equal_energy_directions(std::size_t n) const;

 private:
  double cdf_offset(double delta) const;  // int_{-pi}^{delta} D, delta = theta - theta0

  double theta0_;
  double s_;
  bool long_crested_;
  double log_norm_ = 0.0;     // log C(s)
  std::vector<double> cdf_;   // cdf at grid_[j]
  std::vector<double> grid_;  // offsets from -pi to pi
};

}  // namespace icesim::hydro
