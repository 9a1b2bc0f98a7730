// The vessel block's radiation path against a closed-form retardation function
// (tests/hydro/synthetic_radiation.hpp): the models the block identifies reproduce K(t), B(w) and
// A(w) - A_inf, and a heave free decay through the block agrees with a direct convolution of the
// exact K(t).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "run_system.hpp"
#include "synthetic_ship.hpp"
#include "vessel/cummins_vessel_block.hpp"

namespace icesim::vessel {
namespace {

using testing::ship_heave_kernel;

const hydro::RadiationPairModel& heave_model(const CumminsVesselBlock& b) {
  for (const auto& m : b.radiation_models())
    if (m.force_dof == 2 && m.velocity_dof == 2) return m;
  throw std::runtime_error("no heave model");
}

TEST(CumminsRadiation, IdentifiedModelReproducesKernelDampingAndAddedMass) {
  const CumminsVesselBlock block("ship", testing::synthetic_ship_params());
  ASSERT_EQ(block.radiation_models().size(), 1u);  // only heave has damping
  const auto kernel = ship_heave_kernel();
  const hydro::RadiationPairModel& m = heave_model(block);

  // K(t) from the block's stacked radiation states: a unit velocity impulse in heave sets
  // z(0+) = B; then z' = A z with zero velocity, mu = C z (RK4 at dt = 0.01 s, error ~1e-8).
  const hydro::RadiationStateSpace& rs = block.radiation();
  std::vector<double> z(rs.state_size(), 0.0), k1(z.size()), k2(z.size()), k3(z.size()),
      k4(z.size()), tmp(z.size());
  for (int i = 0; i < m.order(); ++i) z[rs.offset(0) + static_cast<std::size_t>(i)] = m.b[i];
  const core::Vec6 zero = core::Vec6::Zero();
  const double dt = 0.01;
  double num = 0, den = 0;
  for (int n = 0; n <= 4000; ++n) {
    const double t = n * dt;
    const double e = rs.output(z)[2] - kernel.k(t);
    num += e * e;
    den += kernel.k(t) * kernel.k(t);
    auto rhs = [&](const std::vector<double>& zz, std::vector<double>& dz) {
      rs.derivatives(zz, zero, dz);
    };
    rhs(z, k1);
    for (std::size_t i = 0; i < z.size(); ++i) tmp[i] = z[i] + 0.5 * dt * k1[i];
    rhs(tmp, k2);
    for (std::size_t i = 0; i < z.size(); ++i) tmp[i] = z[i] + 0.5 * dt * k2[i];
    rhs(tmp, k3);
    for (std::size_t i = 0; i < z.size(); ++i) tmp[i] = z[i] + dt * k3[i];
    rhs(tmp, k4);
    for (std::size_t i = 0; i < z.size(); ++i)
      z[i] += dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
  const double k_error = std::sqrt(num / den);
  std::printf("heave model order %d, K(t) normalised RMS error %.4f\n", m.order(), k_error);
  EXPECT_LT(k_error, 0.02);  // issue 5: within 2 %

  // B(w) and A(w) - A_inf from the model's frequency response, errors relative to the peaks.
  double b_peak = 0, a_peak = 0, b_err = 0, a_err = 0;
  for (double w = 0.05; w <= 6.0; w += 0.01) {
    const std::complex<double> h = m.frequency_response(w);
    b_peak = std::max(b_peak, std::abs(kernel.damping(w)));
    a_peak = std::max(a_peak, std::abs(kernel.added_mass_minus_inf(w)));
    b_err = std::max(b_err, std::abs(h.real() - kernel.damping(w)));
    a_err = std::max(a_err, std::abs(h.imag() / w - kernel.added_mass_minus_inf(w)));
  }
  std::printf("max error B %.4f, A - A_inf %.4f (relative to peak)\n", b_err / b_peak,
              a_err / a_peak);
  EXPECT_LT(b_err / b_peak, 0.02);
  EXPECT_LT(a_err / a_peak, 0.02);
}

// (M + A_inf) z'' + int_0^t K(t - s) z'(s) ds + C z = 0 by Heun's method with the trapezoidal
// convolution of the exact K: second order, O(n^2) work.
std::vector<double> direct_convolution_decay(double z0, double dt, int n) {
  const auto kernel = ship_heave_kernel();
  const double mass = testing::kMass + testing::kHeaveAddedInf, c = testing::kHeaveStiffness;
  std::vector<double> kk(static_cast<std::size_t>(n) + 2), v(static_cast<std::size_t>(n) + 2);
  for (std::size_t i = 0; i < kk.size(); ++i) kk[i] = kernel.k(static_cast<double>(i) * dt);
  std::vector<double> z(static_cast<std::size_t>(n) + 1);
  auto memory = [&](std::size_t m) {  // mu(t_m) with v[0..m]
    if (m == 0) return 0.0;
    double s = 0.5 * (kk[m] * v[0] + kk[0] * v[m]);
    for (std::size_t k = 1; k < m; ++k) s += kk[m - k] * v[k];
    return s * dt;
  };
  z[0] = z0;
  v[0] = 0.0;
  for (std::size_t m = 0; m < static_cast<std::size_t>(n); ++m) {
    const double a = (-memory(m) - c * z[m]) / mass;
    const double zp = z[m] + dt * v[m];
    v[m + 1] = v[m] + dt * a;  // predictor
    const double ap = (-memory(m + 1) - c * zp) / mass;
    z[m + 1] = z[m] + 0.5 * dt * (v[m] + v[m + 1]);
    v[m + 1] = v[m] + 0.5 * dt * (a + ap);
  }
  return z;
}

TEST(CumminsRadiation, HeaveFreeDecayMatchesDirectConvolutionOverTenPeriods) {
  VesselParams p = testing::synthetic_ship_params();
  const double z0 = 0.5;
  p.position_m = core::Vec3(0, 0, z0);
  core::System sys;
  auto& block =
      static_cast<CumminsVesselBlock&>(sys.add(std::make_unique<CumminsVesselBlock>("ship", p)));
  sys.finalize();
  // Undamped natural period with A_inf: 2 pi sqrt((m + A_inf)/C) = 5.6 s; 10 periods ~ 56 s.
  const double duration = 60.0, dt_ref = 0.005;
  const int n_ref = static_cast<int>(std::lround(duration / dt_ref));
  const std::vector<double> ref = direct_convolution_decay(z0, dt_ref, n_ref);
  const std::size_t heave = 2;  // position[2] is the first segment's third entry
  ASSERT_EQ(block.state_segments()[0].name, "position");
  double max_err = 0;
  int crossings = 0;
  double prev = z0;
  testing::run_system(sys, testing::rk4(0.02), duration,
                      [&](double t, const std::vector<double>& x) {
                        const auto i = static_cast<std::size_t>(std::lround(t / dt_ref));
                        max_err = std::max(max_err, std::abs(x[heave] - ref[i]));
                        if ((prev > 0) != (x[heave] > 0)) ++crossings;
                        prev = x[heave];
                      });
  std::printf("free decay: max |z - z_conv| = %.2e m (%.3f %% of z0), %d zero crossings\n", max_err,
              100 * max_err / z0, crossings);
  EXPECT_GE(crossings, 20);  // ten periods were simulated
  // Tolerance 1 % of z0 (issue 5); the reference's own error at dt = 5 ms is ~1e-5 z0.
  EXPECT_LT(max_err, 0.01 * z0);
}

}  // namespace
}  // namespace icesim::vessel
