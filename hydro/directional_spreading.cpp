#include "hydro/directional_spreading.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "core/errors.hpp"
#include "hydro/gauss_legendre.hpp"

namespace icesim::hydro {

namespace {
constexpr std::size_t grid_intervals = 2048;
constexpr double pi = std::numbers::pi;
}  // namespace

DirectionalSpreading::DirectionalSpreading(double mean_direction_rad, double spreading_s)
    : theta0_(mean_direction_rad), s_(spreading_s), long_crested_(std::isinf(spreading_s)) {
  if (!std::isfinite(mean_direction_rad)) {
    std::ostringstream os;
    os << "waves.direction: expected a finite angle, got " << mean_direction_rad;
    throw core::InputError(os.str());
  }
  if (std::isnan(spreading_s) || !(spreading_s > 0.0)) {
    std::ostringstream os;
    os << "waves.spreading_s: expected a positive number (or off for long-crested), got "
       << spreading_s;
    throw core::InputError(os.str());
  }
  if (long_crested_) return;
  // C(s) = Gamma(s+1) / (2 sqrt(pi) Gamma(s+1/2)), Longuet-Higgins et al. (1963) eq. 30; in logs
  // so that large s does not overflow.
  log_norm_ = std::lgamma(s_ + 1.0) - std::lgamma(s_ + 0.5) - std::log(2.0 * std::sqrt(pi));
  grid_.resize(grid_intervals + 1);
  cdf_.resize(grid_intervals + 1);
  const double h = 2.0 * pi / grid_intervals;
  grid_[0] = -pi;
  cdf_[0] = 0.0;
  for (std::size_t j = 1; j <= grid_intervals; ++j) {
    grid_[j] = -pi + static_cast<double>(j) * h;
    cdf_[j] = cdf_[j - 1] + integrate_gl([&](double d) { return density(theta0_ + d); },
                                         grid_[j - 1], grid_[j], 1);
  }
}

double DirectionalSpreading::density(double theta) const {
  // Offset wrapped into [-pi, pi].
  const double d = std::remainder(theta - theta0_, 2.0 * pi);
  if (long_crested_) return d == 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
  const double c = std::cos(0.5 * d);
  if (c <= 0.0) return 0.0;
  return std::exp(log_norm_ + 2.0 * s_ * std::log(c));  // C(s) cos^(2s)(d/2)
}

double DirectionalSpreading::cdf_offset(double delta) const {
  const double h = 2.0 * pi / grid_intervals;
  auto j = static_cast<std::size_t>(std::floor((delta + pi) / h));
  j = std::min(j, grid_intervals - 1);
  return cdf_[j] + integrate_gl([&](double d) { return density(theta0_ + d); }, grid_[j], delta, 1);
}

double DirectionalSpreading::quantile(double u) const {
  if (long_crested_) return theta0_;
  u = std::clamp(u, 0.0, 1.0);
  // Bracket on the tabulated cdf, then Newton on the exact cdf, bisection-safeguarded.
  const auto it = std::upper_bound(cdf_.begin(), cdf_.end(), u * cdf_.back());
  std::size_t j = it == cdf_.begin() ? 0 : static_cast<std::size_t>(it - cdf_.begin()) - 1;
  j = std::min(j, grid_intervals - 1);
  double lo = grid_[j];
  double hi = grid_[j + 1];
  const double target = u * cdf_.back();  // the table total is 1 to quadrature accuracy
  double d = 0.5 * (lo + hi);
  for (int iter = 0; iter < 60; ++iter) {
    const double f = cdf_offset(d) - target;
    if (f > 0.0)
      hi = d;
    else
      lo = d;
    const double df = density(theta0_ + d);
    double dn = df > 0.0 ? d - f / df : 0.5 * (lo + hi);
    if (!(dn > lo && dn < hi)) dn = 0.5 * (lo + hi);
    if (std::abs(dn - d) < 1e-14) {
      d = dn;
      break;
    }
    d = dn;
  }
  return theta0_ + d;
}

std::vector<double> DirectionalSpreading::equal_energy_directions(std::size_t n) const {
  std::vector<double> out(n);
  for (std::size_t j = 0; j < n; ++j)
    out[j] = quantile((static_cast<double>(j) + 0.5) / static_cast<double>(n));
  return out;
}

}  // namespace icesim::hydro
