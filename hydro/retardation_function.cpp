#include "hydro/retardation_function.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <numbers>
#include <sstream>

#include "core/errors.hpp"

namespace icesim::hydro {

namespace {

constexpr double kPi = std::numbers::pi;

// The FFTW planner is not thread-safe (FFTW manual, "Thread safety"): serialise planning.
std::mutex& fftw_planner_mutex() {
  static std::mutex m;
  return m;
}

std::size_t grid_intervals(const RetardationOptions& o) {
  return std::max<std::size_t>(
      8, static_cast<std::size_t>(std::llround(2.0 * o.duration_s / o.time_step_s)));
}

std::size_t num_time_samples(const RetardationOptions& o) {
  return static_cast<std::size_t>(std::floor(o.duration_s / o.time_step_s + 1e-9)) + 1;
}

void check_curve(std::span<const double> omega, std::span<const double> b) {
  if (omega.size() != b.size()) {
    throw core::InputError("retardation: expected as many damping values as frequencies, got " +
                           std::to_string(b.size()) + " and " + std::to_string(omega.size()));
  }
  if (omega.size() < 2) {
    throw core::InputError("retardation: expected at least 2 tabulated frequencies, got " +
                           std::to_string(omega.size()));
  }
  for (std::size_t k = 0; k < omega.size(); ++k) {
    if (!std::isfinite(omega[k]) || !std::isfinite(b[k]) || omega[k] < 0.0 ||
        (k > 0 && !(omega[k] > omega[k - 1]))) {
      std::ostringstream s;
      s << "retardation: expected finite, non-negative, strictly ascending frequencies and finite "
           "damping; entry "
        << k << " is w = " << omega[k] << ", B = " << b[k];
      throw core::InputError(s.str());
    }
  }
}

// Monotone piecewise-cubic Hermite slopes (Fritsch & Carlson 1980; end slopes by the
// shape-preserving three-point formula of Moler, Numerical Computing with MATLAB, ch. 3, pchip).
std::vector<double> pchip_slopes(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  std::vector<double> h(n - 1), delta(n - 1), d(n, 0.0);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    h[k] = x[k + 1] - x[k];
    delta[k] = (y[k + 1] - y[k]) / h[k];
  }
  if (n == 2) {
    d[0] = d[1] = delta[0];
    return d;
  }
  for (std::size_t k = 1; k + 1 < n; ++k) {
    if (delta[k - 1] * delta[k] > 0.0) {
      const double w1 = 2.0 * h[k] + h[k - 1];
      const double w2 = h[k] + 2.0 * h[k - 1];
      d[k] = (w1 + w2) / (w1 / delta[k - 1] + w2 / delta[k]);
    }
  }
  auto end_slope = [](double h0, double h1, double d0, double d1) {
    double s = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
    if (s * d0 <= 0.0) {
      s = 0.0;
    } else if (d0 * d1 <= 0.0 && std::abs(s) > std::abs(3.0 * d0)) {
      s = 3.0 * d0;
    }
    return s;
  };
  d[0] = end_slope(h[0], h[1], delta[0], delta[1]);
  d[n - 1] = end_slope(h[n - 2], h[n - 3], delta[n - 2], delta[n - 3]);
  return d;
}

// Filon-type integrals of the piecewise-linear interpolant of K against cos and sin(w t).
void filon(const RetardationFunction& k, double w, double& cos_part, double& sin_part) {
  const std::size_t n = k.values.size();
  const double h = k.time_step_s;
  double c = 0.0;
  double s = 0.0;
  double t0 = 0.0;
  double cos0 = 1.0;
  double sin0 = 0.0;
  for (std::size_t m = 0; m + 1 < n; ++m) {
    const double t1 = static_cast<double>(m + 1) * h;
    const double cos1 = std::cos(w * t1);
    const double sin1 = std::sin(w * t1);
    const double f0 = k.values[m];
    const double f1 = k.values[m + 1];
    const double slope = (f1 - f0) / h;
    // int f cos = [f sin/w] + (slope/w^2)[cos];  int f sin = [-f cos/w] + (slope/w^2)[sin]
    c += (f1 * sin1 - f0 * sin0) / w + slope * (cos1 - cos0) / (w * w);
    s += -(f1 * cos1 - f0 * cos0) / w + slope * (sin1 - sin0) / (w * w);
    t0 = t1;
    cos0 = cos1;
    sin0 = sin1;
  }
  (void)t0;
  cos_part = c;
  sin_part = s;
}

}  // namespace

void RetardationOptions::validate() const {
  if (!std::isfinite(time_step_s) || !(time_step_s > 0.0)) {
    throw core::InputError("retardation.time_step_s: expected a positive number, got " +
                           std::to_string(time_step_s));
  }
  if (!std::isfinite(duration_s) || !(duration_s >= 4.0 * time_step_s)) {
    throw core::InputError(
        "retardation.duration_s: expected a number of at least 4 time steps, got " +
        std::to_string(duration_s));
  }
  if (duration_s / time_step_s > 1e7) {
    throw core::InputError("retardation.duration_s: more than 1e7 samples requested");
  }
  if (!std::isfinite(tail_exponent) || (tail_exponent != 0.0 && !(tail_exponent > 1.0))) {
    throw core::InputError("retardation.tail_exponent: expected 0 (fit) or a number above 1, got " +
                           std::to_string(tail_exponent));
  }
}

RetardationTransform::RetardationTransform(const RetardationOptions& options) : options_(options) {
  options_.validate();
  n_ = grid_intervals(options_);
  in_ = fftw_alloc_real(n_ + 1);
  out_ = fftw_alloc_real(n_ + 1);
  if (in_ == nullptr || out_ == nullptr) {
    fftw_free(in_);
    fftw_free(out_);
    throw core::RunError("retardation: could not allocate FFTW work arrays");
  }
  std::lock_guard<std::mutex> lock(fftw_planner_mutex());
  plan_ = fftw_plan_r2r_1d(static_cast<int>(n_ + 1), in_, out_, FFTW_REDFT00, FFTW_ESTIMATE);
  if (plan_ == nullptr) {
    fftw_free(in_);
    fftw_free(out_);
    throw core::RunError("retardation: FFTW could not plan a DCT-I of size " +
                         std::to_string(n_ + 1));
  }
}

RetardationTransform::~RetardationTransform() {
  {
    std::lock_guard<std::mutex> lock(fftw_planner_mutex());
    fftw_destroy_plan(static_cast<fftw_plan>(plan_));
  }
  fftw_free(in_);
  fftw_free(out_);
}

ResampledDamping RetardationTransform::resample(std::span<const double> omega,
                                                std::span<const double> b) const {
  check_curve(omega, b);
  const double w_max = kPi / options_.time_step_s;  // W = N dw
  if (!(omega.back() < w_max)) {
    std::ostringstream s;
    s << "retardation.time_step_s: the highest tabulated frequency " << omega.back()
      << " rad/s must lie below pi/dt = " << w_max << " rad/s; reduce the time step";
    throw core::InputError(s.str());
  }
  // Nodes: the data, preceded by B(0) = 0 if w = 0 is not tabulated.
  std::vector<double> x, y;
  if (omega.front() > 0.0) {
    x.push_back(0.0);
    y.push_back(0.0);
  }
  x.insert(x.end(), omega.begin(), omega.end());
  y.insert(y.end(), b.begin(), b.end());
  const std::vector<double> d = pchip_slopes(x, y);

  ResampledDamping r;
  // Tail exponent: least squares of log|B| on log w over the last three points, clamped [2, 8].
  double p = options_.tail_exponent;
  if (p == 0.0) {
    p = 2.0;
    const std::size_t n = omega.size();
    if (n >= 3) {
      const double s0 = b[n - 1];
      bool same_sign = true;
      for (std::size_t k = n - 3; k < n; ++k) same_sign = same_sign && (b[k] * s0 > 0.0);
      if (same_sign && omega[n - 3] > 0.0) {
        double mx = 0, my = 0;
        for (std::size_t k = n - 3; k < n; ++k) {
          mx += std::log(omega[k]) / 3.0;
          my += std::log(std::abs(b[k])) / 3.0;
        }
        double sxy = 0, sxx = 0;
        for (std::size_t k = n - 3; k < n; ++k) {
          sxy += (std::log(omega[k]) - mx) * (std::log(std::abs(b[k])) - my);
          sxx += (std::log(omega[k]) - mx) * (std::log(omega[k]) - mx);
        }
        p = std::clamp(-sxy / sxx, 2.0, 8.0);
      }
    }
  }
  r.tail_exponent = p;
  r.d_omega_rad_s = w_max / static_cast<double>(n_);
  r.values.resize(n_ + 1);
  const double w_last = omega.back();
  const double b_last = b.back();
  std::size_t seg = 0;
  for (std::size_t m = 0; m <= n_; ++m) {
    const double w = static_cast<double>(m) * r.d_omega_rad_s;
    if (w <= w_last) {
      while (seg + 2 < x.size() && w > x[seg + 1]) ++seg;
      // Cubic Hermite on [x_seg, x_seg+1]
      const double h = x[seg + 1] - x[seg];
      const double t = (w - x[seg]) / h;
      const double h00 = (1 + 2 * t) * (1 - t) * (1 - t);
      const double h10 = t * (1 - t) * (1 - t);
      const double h01 = t * t * (3 - 2 * t);
      const double h11 = t * t * (t - 1);
      r.values[m] = h00 * y[seg] + h10 * h * d[seg] + h01 * y[seg + 1] + h11 * h * d[seg + 1];
    } else {
      r.values[m] = b_last * std::pow(w_last / w, p);  // tail B(w_n) (w_n/w)^p
    }
  }
  // (2/pi) integral_W^inf B(w_n) (w_n/w)^p dw = (2/pi) B(w_n) w_n^p W^(1-p) / (p - 1)
  r.tail_at_zero = (2.0 / kPi) * b_last * std::pow(w_last, p) * std::pow(w_max, 1.0 - p) / (p - 1);
  return r;
}

RetardationFunction RetardationTransform::compute(std::span<const double> omega,
                                                  std::span<const double> b) {
  const ResampledDamping r = resample(omega, b);
  std::copy(r.values.begin(), r.values.end(), in_);
  fftw_execute(static_cast<fftw_plan>(plan_));
  RetardationFunction k;
  k.time_step_s = options_.time_step_s;
  k.tail_exponent = r.tail_exponent;
  k.values.resize(num_time_samples(options_));
  // K(t_k) = (2/pi) (dw/2) DCT-I(B)_k: the trapezoidal rule (see header)
  for (std::size_t m = 0; m < k.values.size(); ++m) {
    k.values[m] = r.d_omega_rad_s / kPi * out_[m];
  }
  k.values[0] += r.tail_at_zero;
  return k;
}

RetardationFunction retardation_function(std::span<const double> omega, std::span<const double> b,
                                         const RetardationOptions& options) {
  RetardationTransform t(options);
  return t.compute(omega, b);
}

RetardationFunction retardation_function_direct(std::span<const double> omega,
                                                std::span<const double> b,
                                                const RetardationOptions& options) {
  RetardationTransform t(options);
  const ResampledDamping r = t.resample(omega, b);
  const std::size_t n = r.values.size() - 1;
  RetardationFunction k;
  k.time_step_s = options.time_step_s;
  k.tail_exponent = r.tail_exponent;
  k.values.resize(num_time_samples(options));
  for (std::size_t m = 0; m < k.values.size(); ++m) {
    const double tm = static_cast<double>(m) * options.time_step_s;
    // trapezoidal rule of (2/pi) integral_0^W B cos(w t) dw
    double sum =
        0.5 * (r.values[0] + r.values[n] * std::cos(static_cast<double>(n) * r.d_omega_rad_s * tm));
    for (std::size_t j = 1; j < n; ++j) {
      sum += r.values[j] * std::cos(static_cast<double>(j) * r.d_omega_rad_s * tm);
    }
    k.values[m] = (2.0 / kPi) * r.d_omega_rad_s * sum;
  }
  k.values[0] += r.tail_at_zero;
  return k;
}

std::vector<double> added_mass_minus_inf(const RetardationFunction& k,
                                         std::span<const double> omega) {
  std::vector<double> out(omega.size());
  for (std::size_t i = 0; i < omega.size(); ++i) {
    if (!(omega[i] > 0.0)) {
      throw core::InputError("added_mass_minus_inf: frequencies must be positive");
    }
    double c = 0, s = 0;
    filon(k, omega[i], c, s);
    out[i] = -s / omega[i];  // A(w) - A_inf = -(1/w) int K sin   (Ogilvie 1964)
  }
  return out;
}

std::vector<double> damping_from_retardation(const RetardationFunction& k,
                                             std::span<const double> omega) {
  std::vector<double> out(omega.size());
  for (std::size_t i = 0; i < omega.size(); ++i) {
    if (!(omega[i] > 0.0)) {
      throw core::InputError("damping_from_retardation: frequencies must be positive");
    }
    double c = 0, s = 0;
    filon(k, omega[i], c, s);
    out[i] = c;  // B(w) = int_0^inf K(t) cos(w t) dt   (Ogilvie 1964)
  }
  return out;
}

double estimate_added_mass_inf(std::span<const double> omega, std::span<const double> a,
                               const RetardationFunction& k, double* spread) {
  if (omega.size() != a.size() || omega.empty()) {
    throw core::InputError("estimate_added_mass_inf: expected equal, non-empty curves");
  }
  const std::vector<double> diff = added_mass_minus_inf(k, omega);
  double mean = 0.0;
  for (std::size_t i = 0; i < omega.size(); ++i) mean += (a[i] - diff[i]);
  mean /= static_cast<double>(omega.size());
  if (spread != nullptr) {
    double var = 0.0;
    for (std::size_t i = 0; i < omega.size(); ++i) {
      const double e = a[i] - diff[i] - mean;
      var += e * e;
    }
    *spread = std::sqrt(var / static_cast<double>(omega.size()));
  }
  return mean;
}

}  // namespace icesim::hydro
