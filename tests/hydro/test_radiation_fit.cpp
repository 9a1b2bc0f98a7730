// Verification of the Kung/Hankel-SVD radiation state-space identification against the closed-form
// kernel of synthetic_radiation.hpp, and of the fitted model in a Cummins free-decay simulation.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/errors.hpp"
#include "hydro/radiation_fit.hpp"
#include "hydro/radiation_state_space.hpp"
#include "hydro/retardation_function.hpp"
#include "synthetic_radiation.hpp"

namespace icesim::hydro {
namespace {

using testing::frequency_grid;
using testing::heave_kernel;

// The pipeline as the lead will run it: tabulated B(w) (what a WAMIT file gives) -> K(t) -> model.
RadiationPairModel fit_heave(const testing::SyntheticKernel& kern, RadiationFitOptions o = {}) {
  const std::vector<double> w = frequency_grid(0.05, 6.0, 120);
  std::vector<double> b;
  for (double x : w) b.push_back(kern.damping(x));
  const RetardationFunction k = retardation_function(w, b, o.retardation);
  return fit_radiation_pair(k, 2, 2, true, o);
}

TEST(RadiationFit, ReproducesClosedFormKernelDampingAndAddedMass) {
  const auto kern = heave_kernel();
  const RadiationPairModel m = fit_heave(kern);
  std::printf("order %d, fit error %.3e\n", m.order(), m.fit_error);
  EXPECT_LE(m.fit_error, 0.02);
  EXPECT_LE(m.order(), 12);
  EXPECT_NO_THROW(m.validate("fit"));
  EXPECT_DOUBLE_EQ(m.d, 0.0);

  // K(t) against the closed form, over [0, 40 s].
  const std::vector<double> h = m.impulse_response(0.05, 801);
  double num = 0, den = 0, peak_k = 0, err_k = 0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const double ref = kern.k(0.05 * static_cast<double>(i));
    num += (h[i] - ref) * (h[i] - ref);
    den += ref * ref;
    peak_k = std::max(peak_k, std::abs(ref));
    err_k = std::max(err_k, std::abs(h[i] - ref));
  }
  // B(w) and A(w) - A_inf from K(jw) of the model, on a grid denser than the data.
  double peak_b = 0, err_b = 0, peak_a = 0, err_a = 0;
  for (double w : frequency_grid(0.05, 6.0, 400)) {
    const std::complex<double> r = m.frequency_response(w);
    peak_b = std::max(peak_b, std::abs(kern.damping(w)));
    err_b = std::max(err_b, std::abs(r.real() - kern.damping(w)));
    peak_a = std::max(peak_a, std::abs(kern.added_mass_minus_inf(w)));
    err_a = std::max(err_a, std::abs(r.imag() / w - kern.added_mass_minus_inf(w)));
  }
  std::printf("K: rms %.3e, max/peak %.3e; B max/peak %.3e; A-Ainf max/peak %.3e\n",
              std::sqrt(num / den), err_k / peak_k, err_b / peak_b, err_a / peak_a);
  // The brief's criterion: within 2 %, measured against the peak of each curve (pointwise
  // relative errors are meaningless where a curve crosses zero).
  EXPECT_LT(std::sqrt(num / den), 0.02);
  EXPECT_LT(err_k, 0.02 * peak_k);
  EXPECT_LT(err_b, 0.02 * peak_b);
  EXPECT_LT(err_a, 0.02 * peak_a);
}

TEST(RadiationFit, ExactSamplesGiveTheTrueOrderAndTighterToleranceRaisesOrder) {
  // With exact samples of an order-4 kernel, Kung's realisation is exact at order 4 (the Hankel
  // matrix has rank 4): the error is round-off plus the Hankel window truncation.
  const auto kern = heave_kernel();
  RetardationFunction k;
  k.time_step_s = 0.05;
  for (int i = 0; i <= 800; ++i) k.values.push_back(kern.k(0.05 * i));
  RadiationFitOptions tight;
  tight.tolerance = 1e-6;
  const RadiationPairModel exact = fit_radiation_pair(k, 2, 2, true, tight);
  RadiationFitOptions loose;
  loose.min_order = 1;
  loose.tolerance = 0.6;
  const RadiationPairModel rough = fit_radiation_pair(k, 2, 2, true, loose);
  std::printf("exact samples: tolerance 1e-6 -> order %d error %.3e; 0.6 -> order %d error %.3e\n",
              exact.order(), exact.fit_error, rough.order(), rough.fit_error);
  EXPECT_EQ(exact.order(), 4);
  EXPECT_LE(exact.fit_error, 1e-6);
  EXPECT_LT(rough.order(), exact.order());
  EXPECT_GT(rough.fit_error, exact.fit_error);
  // The poles are those of the kernel: -a +- j sqrt(... ) -> real parts -0.6 and -0.25.
  const Eigen::VectorXcd ev = exact.a.eigenvalues();
  std::vector<double> re;
  for (Eigen::Index i = 0; i < ev.size(); ++i) re.push_back(ev[i].real());
  std::sort(re.begin(), re.end());
  EXPECT_NEAR(re[0], -0.6, 1e-6);
  EXPECT_NEAR(re[3], -0.25, 1e-6);
}

TEST(RadiationFit, PassivityCheckRejectsNonPassiveDiagonalFits) {
  // The order-2 truncation of the order-4 heave kernel has Re K(jw) < 0 somewhere: accepted as an
  // off-diagonal pair (no passivity requirement), refused as a diagonal one.
  const auto kern = heave_kernel();
  RetardationFunction k;
  k.time_step_s = 0.05;
  for (int i = 0; i <= 800; ++i) k.values.push_back(kern.k(0.05 * i));
  RadiationFitOptions o;
  o.min_order = o.max_order = 2;
  o.tolerance = 0.5;
  const RadiationPairModel off = fit_radiation_pair(k, 2, 4, false, o);
  double min_re = 0.0;
  for (double w : frequency_grid(0.0, 20.0, 2001)) {
    min_re = std::min(min_re, off.frequency_response(w).real());
  }
  EXPECT_LT(min_re, 0.0);
  try {
    fit_radiation_pair(k, 2, 2, true, o);
    FAIL() << "expected RunError";
  } catch (const core::RunError& e) {
    EXPECT_NE(std::string(e.what()).find("1 were not passive"), std::string::npos) << e.what();
  }
}

TEST(RadiationFit, RefusesGrowingKernel) {
  // K(t) = exp(+0.05 t) cos t grows: every realisation is unstable, so the fit must be refused.
  RetardationFunction k;
  k.time_step_s = 0.05;
  for (int i = 0; i <= 800; ++i) k.values.push_back(std::exp(0.05 * 0.05 * i) * std::cos(0.05 * i));
  try {
    fit_radiation_pair(k, 2, 2, true);
    FAIL() << "expected RunError";
  } catch (const core::RunError& e) {
    EXPECT_NE(std::string(e.what()).find("(3,3)"), std::string::npos) << e.what();
  }
}

TEST(RadiationFit, ModelValidationRejectsUnstableModels) {
  RadiationPairModel m;
  m.a = Eigen::MatrixXd::Identity(2, 2) * 0.1;
  m.b = Eigen::VectorXd::Ones(2);
  m.c = Eigen::RowVectorXd::Ones(2);
  try {
    m.validate("state_space(3,3)");
    FAIL() << "expected InputError";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unstable"), std::string::npos);
  }
  m.a(0, 0) = m.a(1, 1) = -0.1;
  EXPECT_NO_THROW(m.validate("ok"));
  m.b = Eigen::VectorXd::Ones(3);
  EXPECT_THROW(m.validate("shape"), core::InputError);
}

// Cummins free decay in heave: (M + A_inf) x'' + mu + C x = 0, x(0) = 1 m, x'(0) = 0.
constexpr double kMassTotal = 2.0e7;  // M + A_inf, kg
constexpr double kStiffness = 2.0e7;  // C, N/m: natural frequency 1 rad/s (near the damping peak)
constexpr double kPeriod = 2.0 * 3.14159265358979323846;

// Reference: the convolution of the closed-form K with trapezoidal quadrature and Newmark's
// average-acceleration scheme (both second order), dt = 0.01 s.
std::vector<double> decay_by_convolution(const testing::SyntheticKernel& kern, double dt,
                                         std::size_t n) {
  std::vector<double> kk(n + 1), x(n + 1), v(n + 1), a(n + 1);
  for (std::size_t i = 0; i <= n; ++i) kk[i] = kern.k(dt * static_cast<double>(i));
  x[0] = 1.0;
  v[0] = 0.0;
  a[0] = -kStiffness * x[0] / kMassTotal;
  for (std::size_t s = 0; s < n; ++s) {
    // mu_(s+1) = dt [K_0 v_(s+1)/2 + sum_(k=1..s) K_(s+1-k) v_k + K_(s+1) v_0 / 2]
    double tail = 0.5 * kk[s + 1] * v[0];
    for (std::size_t k = 1; k <= s; ++k) tail += kk[s + 1 - k] * v[k];
    tail *= dt;
    const double vp = v[s] + 0.5 * dt * a[s];                    // v_(s+1) = vp + dt/2 a_(s+1)
    const double xp = x[s] + dt * v[s] + 0.25 * dt * dt * a[s];  // x_(s+1) = xp + dt^2/4 a_(s+1)
    const double lhs = kMassTotal + 0.25 * dt * dt * kk[0] + 0.25 * dt * dt * kStiffness;
    a[s + 1] = -(0.5 * dt * kk[0] * vp + tail + kStiffness * xp) / lhs;
    v[s + 1] = vp + 0.5 * dt * a[s + 1];
    x[s + 1] = xp + 0.25 * dt * dt * a[s + 1];
  }
  return x;
}

// The same with the fitted state-space model and classical RK4 on [x, v, z].
std::vector<double> decay_by_state_space(const RadiationPairModel& m, double dt, std::size_t n) {
  const std::size_t nz = static_cast<std::size_t>(m.order());
  RadiationStateSpace ss({m});
  std::vector<double> y(2 + nz, 0.0), k1(y.size()), k2(y.size()), k3(y.size()), k4(y.size()),
      tmp(y.size());
  y[0] = 1.0;
  auto rhs = [&](const std::vector<double>& s, std::vector<double>& d) {
    core::Vec6 vel = core::Vec6::Zero();
    vel[2] = s[1];
    const std::span<const double> z(s.data() + 2, nz);
    const double mu = ss.output(z)[2];
    d[0] = s[1];
    d[1] = -(mu + kStiffness * s[0]) / kMassTotal;
    ss.derivatives(z, vel, std::span<double>(d.data() + 2, nz));
  };
  std::vector<double> x(n + 1);
  x[0] = y[0];
  for (std::size_t s = 0; s < n; ++s) {
    rhs(y, k1);
    for (std::size_t i = 0; i < y.size(); ++i) tmp[i] = y[i] + 0.5 * dt * k1[i];
    rhs(tmp, k2);
    for (std::size_t i = 0; i < y.size(); ++i) tmp[i] = y[i] + 0.5 * dt * k2[i];
    rhs(tmp, k3);
    for (std::size_t i = 0; i < y.size(); ++i) tmp[i] = y[i] + dt * k3[i];
    rhs(tmp, k4);
    for (std::size_t i = 0; i < y.size(); ++i) {
      y[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    x[s + 1] = y[0];
  }
  return x;
}

TEST(RadiationFit, HeaveFreeDecayMatchesDirectConvolution) {
  const auto kern = heave_kernel();
  const RadiationPairModel m = fit_heave(kern);
  const double dt = 0.01;
  const std::size_t n = static_cast<std::size_t>(std::ceil(10.0 * kPeriod / dt));
  const std::vector<double> ref = decay_by_convolution(kern, dt, n);
  const std::vector<double> ss = decay_by_state_space(m, dt, n);
  double err = 0.0;
  for (std::size_t i = 0; i <= n; ++i) err = std::max(err, std::abs(ss[i] - ref[i]));
  std::printf("free decay over 10 periods: max |x_ss - x_conv| / x0 = %.3e (x(end) = %.3e m)\n",
              err, ref[n]);
  // Both schemes are second order or better at w dt = 0.01 (phase error ~ 1e-5 per radian, 6e-4
  // over 63 rad); the rest is the fit. The brief's bound: 1 % of the initial displacement.
  EXPECT_LT(err, 0.01);
  // The decay must be real (memory damping acts): amplitude falls well below x0 in 10 periods.
  EXPECT_LT(std::abs(ref[n]), 0.5);
}

TEST(RadiationFit, DatabaseFitEstimatesAinfAndCopiesSymmetricPairs) {
  const auto heave = heave_kernel();
  const testing::SyntheticKernel pitch{{{4.0e8, 0.7, 1.3}}};
  const testing::SyntheticKernel coupling{{{-3.0e6, 0.6, 1.2}}};
  HydroDatabase db;
  db.omega_rad_s = frequency_grid(0.05, 6.0, 120);
  core::Mat6 a_inf = core::Mat6::Zero();
  a_inf(2, 2) = 1.0e6;
  a_inf(4, 4) = 5.0e8;
  a_inf(2, 4) = a_inf(4, 2) = -2.0e6;
  for (double w : db.omega_rad_s) {
    core::Mat6 a = a_inf, b = core::Mat6::Zero();
    b(2, 2) = heave.damping(w);
    b(4, 4) = pitch.damping(w);
    b(2, 4) = b(4, 2) = coupling.damping(w);
    a(2, 2) += heave.added_mass_minus_inf(w);
    a(4, 4) += pitch.added_mass_minus_inf(w);
    a(2, 4) = a(4, 2) = a_inf(2, 4) + coupling.added_mass_minus_inf(w);
    db.added_mass.push_back(a);
    db.radiation_damping.push_back(b);
  }
  db.set_headings({});
  const auto models = fit_radiation_models(db);
  ASSERT_EQ(models.size(), 4u);  // (3,3), (3,5), (5,3), (5,5)
  ASSERT_NE(db.find_radiation_model(2, 4), nullptr);
  ASSERT_NE(db.find_radiation_model(4, 2), nullptr);
  EXPECT_EQ(db.find_radiation_model(0, 0), nullptr);
  EXPECT_TRUE(db.find_radiation_model(2, 4)->a.isApprox(db.find_radiation_model(4, 2)->a));
  EXPECT_TRUE(db.has_added_mass_inf);
  // A_inf from Ogilvie's relation within 1 % of the peak of A(w) - A_inf of each pair.
  EXPECT_NEAR(db.added_mass_inf(2, 2), a_inf(2, 2), 0.01 * 2.2e6);
  EXPECT_NEAR(db.added_mass_inf(4, 4), a_inf(4, 4), 0.01 * 2.2e8);
  EXPECT_NEAR(db.added_mass_inf(2, 4), a_inf(2, 4), 0.01 * 1.7e6);
  for (const auto& m : models) EXPECT_LE(m.fit_error, 0.02);

  // The stacked evaluator equals the sum of the pair models.
  RadiationStateSpace ss(models);
  std::vector<double> z(ss.state_size()), dz(ss.state_size());
  for (std::size_t i = 0; i < z.size(); ++i) z[i] = std::sin(1.0 + static_cast<double>(i));
  core::Vec6 vel;
  vel << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6;
  ss.derivatives(z, vel, dz);
  const core::Vec6 mu = ss.output(z);
  core::Vec6 expect = core::Vec6::Zero();
  for (std::size_t p = 0; p < models.size(); ++p) {
    const auto& m = models[p];
    const Eigen::Map<const Eigen::VectorXd> zp(z.data() + ss.offset(p), m.order());
    const Eigen::Map<const Eigen::VectorXd> dzp(dz.data() + ss.offset(p), m.order());
    expect[m.force_dof] += m.c.dot(zp);
    EXPECT_TRUE(dzp.isApprox(m.a * zp + m.b * vel[m.velocity_dof], 1e-12));
  }
  EXPECT_TRUE(mu.isApprox(expect, 1e-12));
}

}  // namespace
}  // namespace icesim::hydro
