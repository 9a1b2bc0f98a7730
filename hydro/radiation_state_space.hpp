#pragma once
// Linear state-space replacement of the Cummins radiation convolution
//   mu_i(t) = sum_j integral_0^t K_ij(t - s) xdot_j(s) ds          (Cummins 1962)
// by one single-input single-output model per DOF pair (i, j):
//   z' = A z + B xdot_j,   mu_ij = C z + D xdot_j,   D = 0            (Perez & Fossen 2008, MIC
//   29(1))
// whose impulse response C exp(A t) B approximates K_ij(t).
#include <Eigen/Core>
#include <complex>
#include <span>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace icesim::hydro {

// One identified radiation model. DOF indices are 0-based here (surge 0 .. yaw 5) and 1-based in
// every file and message. Units: the state z has units of the input velocity times time (m or rad),
// so A is 1/s, B is dimensionless and C has the units of K_ij (kg/s^2, kg m/s^2, kg m^2/s^2).
struct RadiationPairModel {
  int force_dof = 0;       // i: the DOF whose force mu_i receives this output
  int velocity_dof = 0;    // j: the DOF whose velocity drives it
  Eigen::MatrixXd a;       // n x n
  Eigen::VectorXd b;       // n
  Eigen::RowVectorXd c;    // n
  double d = 0.0;          // always 0: K(t) is finite at t = 0 (strictly proper model)
  double fit_error = 0.0;  // normalised RMS error of the impulse response against K(t) (see fit)

  int order() const { return static_cast<int>(a.rows()); }
  // Shapes, finite entries and stability (every eigenvalue of A with negative real part);
  // throws core::InputError naming `where`.
  void validate(const std::string& where) const;
  // K(jw) = C (jw I - A)^-1 B + D  =  B_ij(w) + j w (A_ij(w) - A_inf,ij)
  // (Perez & Fossen 2008, MIC 29(1))
  std::complex<double> frequency_response(double omega_rad_s) const;
  // Impulse response C exp(A k dt) B for k = 0 .. n-1 (the model's K(t)).
  std::vector<double> impulse_response(double time_step_s, std::size_t n) const;
};

// Evaluates all pair models of one body together. The states of all pairs are stacked into one
// contiguous vector (pair p owns [offset(p), offset(p) + order(p))), stored structure-of-arrays so
// that derivatives() and output() allocate nothing and touch contiguous memory.
class RadiationStateSpace {
 public:
  RadiationStateSpace() = default;
  explicit RadiationStateSpace(const std::vector<RadiationPairModel>& pairs);

  std::size_t state_size() const { return state_size_; }
  std::size_t num_pairs() const { return order_.size(); }
  std::size_t offset(std::size_t pair) const { return offset_[pair]; }

  // dz = A z + B xdot_j for every pair. velocity: generalized velocity (m/s, rad/s) in the frame
  // the hydrodynamic coefficients refer to. z and dz have state_size() entries.
  void derivatives(std::span<const double> z, const core::Vec6& velocity,
                   std::span<double> dz) const;
  // mu_i = sum over pairs (i, j) of C z (N, N m): the radiation memory force of the Cummins
  // equation.
  core::Vec6 output(std::span<const double> z) const;

 private:
  std::size_t state_size_ = 0;
  std::vector<int> force_dof_, velocity_dof_, order_;
  std::vector<std::size_t> offset_, a_offset_;  // a_offset_: start of pair's row-major A in a_
  std::vector<double> a_, b_, c_;               // b_ and c_ share offset_ with the state
};

}  // namespace icesim::hydro
