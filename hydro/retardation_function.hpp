#pragma once
// Retardation (memory) function of the Cummins equation from tabulated radiation damping:
//   K(t) = (2/pi) integral_0^inf B(w) cos(w t) dw          (Ogilvie 1964; Perez & Fossen 2008)
// and Ogilvie's relation back to the added mass:
//   A(w) - A_inf = -(1/w) integral_0^inf K(t) sin(w t) dt  (Ogilvie 1964; Perez & Fossen 2008)
//
// Resampling: B is interpolated on a uniform grid w_k = k dw, k = 0..N, by a monotone cubic
// (Fritsch & Carlson 1980). Below the first tabulated frequency the curve runs to B(0) = 0 unless a
// w = 0 value is tabulated (B vanishes at zero frequency for a body in deep water). Beyond the last
// frequency w_n the tail is B(w) = B(w_n) (w_n / w)^p. The exponent p is fitted by least squares
// of log|B| against log w over the last three points when they share a sign, and clamped to
// [2, 8]; otherwise p = 2. The lower bound 2 is the slowest decay that a finite-order strictly
// proper model has (K(jw) = c1/(jw) + c2/(jw)^2 + ... gives Re K ~ w^-2).
// The grid ends at W = pi / dt; the tail beyond W is added analytically at t = 0 only
// ((2/pi) B(w_n) w_n^p W^(1-p)/(p-1)); at t_k = k dt > 0 the omitted part is O(W^-(p+1) / t^2)
// because sin(W t_k) = 0 there.
//
// Evaluation: with dw = pi / (2 T) (T = duration) and N = 2 T / dt, the trapezoidal rule
//   K(t_k) = (dw/pi) [B_0 + (-1)^k B_N + 2 sum_{m=1}^{N-1} B_m cos(pi m k / N)]
// is exactly FFTW's REDFT00 (DCT-I) of size N + 1 (FFTW manual, "Real even/odd DFTs"). The
// trapezoidal rule aliases K(t) with period 2 pi / dw = 4 T, so K on [0, T] is clean when K has
// decayed by 3T.
#include <span>
#include <vector>

namespace icesim::hydro {

struct RetardationOptions {
  double time_step_s = 0.05;   // dt of the returned K samples; also sets W = pi / dt
  double duration_s = 40.0;    // T: K is returned on [0, T]
  double tail_exponent = 0.0;  // 0: fitted as documented above; otherwise the exponent p (> 1)
  // Throws core::InputError naming "retardation.<key>".
  void validate() const;
};

struct RetardationFunction {
  double time_step_s = 0.0;
  std::vector<double> values;  // K(k dt), k = 0 .. T/dt; units of B per second
  double tail_exponent = 0.0;  // the p that was used
  double time(std::size_t k) const { return static_cast<double>(k) * time_step_s; }
};

// The uniform-grid damping curve that both evaluations integrate (exposed for tests and plots).
struct ResampledDamping {
  double d_omega_rad_s = 0.0;
  std::vector<double> values;  // B(k dw), k = 0 .. N
  double tail_exponent = 0.0;
  double tail_at_zero = 0.0;  // (2/pi) * integral_W^inf tail dw, added to K(0)
};

// Reusable evaluator: holds the FFTW plan and work arrays for one set of options, so that a
// whole database is transformed without re-planning or allocating per curve.
class RetardationTransform {
 public:
  explicit RetardationTransform(const RetardationOptions& options);
  ~RetardationTransform();
  RetardationTransform(const RetardationTransform&) = delete;
  RetardationTransform& operator=(const RetardationTransform&) = delete;

  const RetardationOptions& options() const { return options_; }
  std::size_t grid_size() const { return n_ + 1; }

  // omega ascending (rad/s, >= 0), b the same length. Throws core::InputError on bad input.
  ResampledDamping resample(std::span<const double> omega, std::span<const double> b) const;
  RetardationFunction compute(std::span<const double> omega, std::span<const double> b);

 private:
  RetardationOptions options_;
  std::size_t n_ = 0;  // N: intervals of the uniform frequency grid
  double* in_ = nullptr;
  double* out_ = nullptr;
  void* plan_ = nullptr;  // fftw_plan
};

// Convenience: one curve with a temporary transform.
RetardationFunction retardation_function(std::span<const double> omega, std::span<const double> b,
                                         const RetardationOptions& options = {});

// The same trapezoidal sum evaluated directly (O(N) per time sample): the check of the FFT.
RetardationFunction retardation_function_direct(std::span<const double> omega,
                                                std::span<const double> b,
                                                const RetardationOptions& options = {});

// A(w) - A_inf from K by Ogilvie's relation, integrating the piecewise-linear interpolant of the
// samples exactly against sin(w t) (Filon-type quadrature), for each w > 0.
std::vector<double> added_mass_minus_inf(const RetardationFunction& k,
                                         std::span<const double> omega);
// B(w) = integral_0^inf K(t) cos(w t) dt (the inverse of the transform above), same quadrature.
std::vector<double> damping_from_retardation(const RetardationFunction& k,
                                             std::span<const double> omega);

// A_inf estimated as the mean over the frequencies of A(w) + (1/w) integral K(t) sin(w t) dt
// (Ogilvie's relation solved for A_inf; Perez & Fossen 2008, MIC 29(1)). `spread` receives the
// standard deviation of the per-frequency estimates if non-null (a quality indicator).
double estimate_added_mass_inf(std::span<const double> omega, std::span<const double> a,
                               const RetardationFunction& k, double* spread = nullptr);

}  // namespace icesim::hydro
