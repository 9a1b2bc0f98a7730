#include "hydro/radiation_state_space.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>
#include <unsupported/Eigen/MatrixFunctions>

#include "core/errors.hpp"

namespace icesim::hydro {

void RadiationPairModel::validate(const std::string& where) const {
  auto fail = [&](const std::string& what) { throw core::InputError(where + ": " + what); };
  if (force_dof < 0 || force_dof > 5 || velocity_dof < 0 || velocity_dof > 5) {
    fail("DOF indices must be 1..6, got (" + std::to_string(force_dof + 1) + ", " +
         std::to_string(velocity_dof + 1) + ")");
  }
  const auto n = a.rows();
  if (n < 1 || a.cols() != n || b.size() != n || c.size() != n) {
    std::ostringstream s;
    s << "expected A n x n, B n x 1, C 1 x n with n >= 1, got A " << a.rows() << " x " << a.cols()
      << ", B " << b.size() << ", C " << c.size();
    fail(s.str());
  }
  if (!a.allFinite() || !b.allFinite() || !c.allFinite() || !std::isfinite(d) ||
      !std::isfinite(fit_error)) {
    fail("non-finite entries");
  }
  const Eigen::VectorXcd ev = a.eigenvalues();
  for (Eigen::Index k = 0; k < ev.size(); ++k) {
    if (!(ev[k].real() < 0.0)) {
      std::ostringstream s;
      s << "unstable model: eigenvalue " << ev[k].real() << (ev[k].imag() < 0 ? " - " : " + ")
        << std::abs(ev[k].imag()) << "j has a non-negative real part";
      fail(s.str());
    }
  }
}

std::complex<double> RadiationPairModel::frequency_response(double omega_rad_s) const {
  // K(jw) = C (jw I - A)^-1 B + D   (Perez & Fossen 2008, MIC 29(1))
  const auto n = a.rows();
  Eigen::MatrixXcd m = -a.cast<std::complex<double>>();
  m.diagonal().array() += std::complex<double>(0.0, omega_rad_s);
  const Eigen::VectorXcd x = m.partialPivLu().solve(b.cast<std::complex<double>>());
  std::complex<double> y = d;
  for (Eigen::Index k = 0; k < n; ++k) y += c[k] * x[k];
  return y;
}

std::vector<double> RadiationPairModel::impulse_response(double time_step_s, std::size_t n) const {
  // h(t_k) = C Phi^k B with Phi = exp(A dt): exact samples of C exp(A t) B.
  const Eigen::MatrixXd phi = (a * time_step_s).exp();
  Eigen::VectorXd x = b;
  Eigen::VectorXd next(x.size());
  std::vector<double> h(n);
  for (std::size_t k = 0; k < n; ++k) {
    h[k] = c.dot(x);
    next.noalias() = phi * x;
    x.swap(next);
  }
  return h;
}

RadiationStateSpace::RadiationStateSpace(const std::vector<RadiationPairModel>& pairs) {
  std::size_t a_size = 0;
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const auto& m = pairs[p];
    m.validate("radiation model (" + std::to_string(m.force_dof + 1) + ", " +
               std::to_string(m.velocity_dof + 1) + ")");
    force_dof_.push_back(m.force_dof);
    velocity_dof_.push_back(m.velocity_dof);
    order_.push_back(m.order());
    offset_.push_back(state_size_);
    a_offset_.push_back(a_size);
    state_size_ += static_cast<std::size_t>(m.order());
    a_size += static_cast<std::size_t>(m.order() * m.order());
  }
  a_.reserve(a_size);
  b_.reserve(state_size_);
  c_.reserve(state_size_);
  for (const auto& m : pairs) {
    for (int r = 0; r < m.order(); ++r) {
      for (int k = 0; k < m.order(); ++k) a_.push_back(m.a(r, k));
      b_.push_back(m.b[r]);
      c_.push_back(m.c[r]);
    }
  }
}

void RadiationStateSpace::derivatives(std::span<const double> z, const core::Vec6& velocity,
                                      std::span<double> dz) const {
  for (std::size_t p = 0; p < order_.size(); ++p) {
    const std::size_t n = static_cast<std::size_t>(order_[p]);
    const double* zp = z.data() + offset_[p];
    double* dzp = dz.data() + offset_[p];
    const double* ap = a_.data() + a_offset_[p];
    const double* bp = b_.data() + offset_[p];
    const double u = velocity[velocity_dof_[p]];
    for (std::size_t r = 0; r < n; ++r) {
      double s = bp[r] * u;  // z' = A z + B u   (Perez & Fossen 2008, MIC 29(1))
      const double* row = ap + r * n;
      for (std::size_t k = 0; k < n; ++k) s += row[k] * zp[k];
      dzp[r] = s;
    }
  }
}

core::Vec6 RadiationStateSpace::output(std::span<const double> z) const {
  core::Vec6 mu = core::Vec6::Zero();
  for (std::size_t p = 0; p < order_.size(); ++p) {
    const std::size_t n = static_cast<std::size_t>(order_[p]);
    const double* zp = z.data() + offset_[p];
    const double* cp = c_.data() + offset_[p];
    double s = 0.0;  // mu_ij = C z   (D = 0)
    for (std::size_t k = 0; k < n; ++k) s += cp[k] * zp[k];
    mu[force_dof_[p]] += s;
  }
  return mu;
}

}  // namespace icesim::hydro
