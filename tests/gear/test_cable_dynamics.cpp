// Dynamic verification: hanging-chain frequencies (Bessel J0 zeros) and energy conservation.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "gear/cable_block.hpp"
#include "tests/gear/cable_test_util.hpp"
#include "tests/gear/uniform_current_water.hpp"

namespace icesim::gear {
namespace {

TEST(CableDynamics, HangingChainFrequenciesMatchBesselZeros) {
  // Small oscillations of a uniform chain hanging from a point: omega_n = (j_{0,n}/2) sqrt(g/L)
  // (Bernoulli 1732; e.g. Irvine 1981 sec. 1.4). Eigen-analysis of the linearised lumped model.
  const int segs = 40;
  const double length = 10.0, g = 9.80665, mu = 1.0, ea = 1.0e8;
  CableSection s;
  s.segments = segs;
  s.segment_length_m = length / segs;
  s.mass_per_length_kg_m = mu;
  s.axial_stiffness_n = ea;
  CableParams p;
  p.sections = {s};
  p.top_position_m = {0, 0, 0};
  p.bottom_position_m = {0, 0, -length};
  core::System sys;
  sys.add(std::make_unique<CableBlock>("chain", p, nullptr));
  sys.finalize();
  std::vector<double> x(sys.state_size());
  sys.initial_state(x);
  // Static equilibrium: segment j carries the weight of the lumped masses below it.
  const double ls = s.segment_length_m;
  double z = 0.0;
  for (int j = 0; j < segs; ++j) {
    const double tension = g * mu * ls * (segs - j - 0.5);
    z -= ls * (1.0 + tension / ea);
    x[CableBlock::position_index(static_cast<std::size_t>(j) + 1, 2)] = z;
  }
  // Transverse stiffness: K_ik = d a_x(i) / d x(k) over the free nodes, by central differences.
  std::vector<double> dx(x.size());
  Eigen::MatrixXd k(segs, segs);
  const double h = 1e-6;
  for (int c = 0; c < segs; ++c) {
    std::vector<double> xp = x, xm = x;
    xp[CableBlock::position_index(static_cast<std::size_t>(c) + 1, 0)] += h;
    xm[CableBlock::position_index(static_cast<std::size_t>(c) + 1, 0)] -= h;
    std::vector<double> dp(x.size()), dm(x.size());
    sys.evaluate(0.0, 0.0, 0.0, xp, dp);
    sys.evaluate(0.0, 0.0, 0.0, xm, dm);
    for (int r = 0; r < segs; ++r) {
      // x-velocity rate of node r + 1
      const std::size_t iv = CableBlock::velocity_index(static_cast<std::size_t>(r) + 1, 0);
      k(r, c) = (dp[iv] - dm[iv]) / (2 * h);
    }
  }
  Eigen::EigenSolver<Eigen::MatrixXd> es(-k);
  std::vector<double> omega;
  for (int i = 0; i < segs; ++i) omega.push_back(std::sqrt(es.eigenvalues()[i].real()));
  std::sort(omega.begin(), omega.end());
  const double j0[3] = {2.404825557695773, 5.520078110286311, 8.653727912911012};
  for (int m = 0; m < 3; ++m) {
    const double exact = 0.5 * j0[m] * std::sqrt(g / length);
    std::printf("chain mode %d: %.5f vs %.5f rad/s (%.3f %%)\n", m + 1,
                omega[static_cast<std::size_t>(m)], exact,
                100 * (omega[static_cast<std::size_t>(m)] / exact - 1));
    // 2 %: the brief's bound; 40 lumped masses reproduce mode 3 to O((3/40)^2): 1 % measured.
    EXPECT_NEAR(omega[static_cast<std::size_t>(m)], exact, 0.02 * exact);
  }
}

TEST(CableDynamics, SwingingLineKeepsEnergyWithRk4) {
  // No water, no damping: a line released 30 degrees from the vertical swings; kinetic + gravity
  // + strain energy is conserved by the model, and rk4 at 40 % of the stable step loses only
  // what its O(dt^4) error and its damping of the fastest axial modes take.
  CableSection s;
  s.segments = 20;
  s.segment_length_m = 0.5;
  s.mass_per_length_kg_m = 1.0;
  s.axial_stiffness_n = 1.0e5;
  CableParams p;
  p.sections = {s};
  p.top_position_m = {0, 0, 0};
  p.bottom_position_m = {10.0 * std::sin(0.5236), 0, -10.0 * std::cos(0.5236)};
  core::System sys;
  auto& cable = static_cast<CableBlock&>(sys.add(std::make_unique<CableBlock>("line", p, nullptr)));
  sys.finalize();
  std::vector<double> x(sys.state_size());
  sys.initial_state(x);
  sys.evaluate_outputs(0.0, x);
  const double e0 = testing::output(sys, 0, "mechanical_energy")[0];
  // Scale: the potential energy the swing exchanges, m g L (1 - cos 30 deg) / 2.
  const double scale = 10.0 * 9.80665 * 10.0 * (1 - std::cos(0.5236)) / 2;
  double worst = 0.0;
  testing::run_rk4(sys, x, 0.4 * cable.stable_step_limit(), 4.0, [&](double) {
    worst = std::max(worst, std::abs(testing::output(sys, 0, "mechanical_energy")[0] - e0));
  });
  std::printf("energy: worst drift %.3e J of swing energy %.3f J (%.4f %%)\n", worst, scale,
              100 * worst / scale);
  // Measured 0.056 %: rk4's phase error is O((omega dt)^4) for the swing, and it damps the
  // fastest axial modes by ~(omega dt)^6 / 72 per step, which hold little of the energy. The
  // bound leaves a 4x margin over the measurement; a wrong force law drifts by tens of %.
  EXPECT_LT(worst, 0.0025 * scale);
}

TEST(CableDynamics, SwingingLineKeepsEnergyWithImex) {
  // The same swing with imex_ark324 at 20 ms, ~90x the explicit axial limit: the L-stable
  // implicit part damps the axial modes it does not resolve, and the swing (omega dt ~ 0.02)
  // loses energy at the scheme's O((omega dt)^4) dissipation.
  CableSection s;
  s.segments = 20;
  s.segment_length_m = 0.5;
  s.mass_per_length_kg_m = 1.0;
  s.axial_stiffness_n = 1.0e5;
  CableParams p;
  p.sections = {s};
  p.top_position_m = {0, 0, 0};
  p.bottom_position_m = {10.0 * std::sin(0.5236), 0, -10.0 * std::cos(0.5236)};
  core::System sys;
  sys.add(std::make_unique<CableBlock>("line", p, nullptr));
  sys.finalize();
  std::vector<double> x(sys.state_size());
  sys.initial_state(x);
  sys.evaluate_outputs(0.0, x);
  const double e0 = testing::output(sys, 0, "mechanical_energy")[0];
  const double scale = 10.0 * 9.80665 * 10.0 * (1 - std::cos(0.5236)) / 2;
  double worst = 0.0;
  testing::run_fixed(sys, x, "imex_ark324", 0.02, 4.0, [&](double) {
    worst = std::max(worst, std::abs(testing::output(sys, 0, "mechanical_energy")[0] - e0));
  });
  std::printf(
      "energy (imex_ark324, dt 0.02 s): worst drift %.3e J of swing energy %.3f J (%.4f %%)\n",
      worst, scale, 100 * worst / scale);
  EXPECT_LT(worst, 0.01 * scale);
}

TEST(CableDynamics, ImexSplitSumsToTheFullDerivatives) {
  // explicit part + implicit part = derivatives() for a moving line in a current, partly on the
  // seabed, with a winch: the System subtracts the implicit part, so nothing is counted twice.
  CableSection s;
  s.segments = 12;
  s.segment_length_m = 1.0;
  s.mass_per_length_kg_m = 0.5;
  s.diameter_m = 0.02;
  s.axial_stiffness_n = 1.0e5;
  s.internal_damping_n_s = 50.0;
  CableParams p;
  p.sections = {s};
  p.top_position_m = {0, 0, 1};
  p.bottom_position_m = {3, 0, -10.5};
  p.seabed.friction_coefficient = 0.5;
  p.winch.enabled = true;
  p.winch.speed_m_s = 0.3;
  auto water = std::make_shared<testing::UniformCurrentWater>(core::Vec3(0.4, 0.1, 0), 10.0);
  core::System sys;
  auto& cable = static_cast<CableBlock&>(sys.add(std::make_unique<CableBlock>("line", p, water)));
  sys.finalize();
  std::vector<double> x(sys.state_size());
  sys.initial_state(x);
  for (std::size_t i = 0; i < cable.node_count(); ++i)
    for (int k = 0; k < 3; ++k) {
      x[CableBlock::position_index(i, k)] += 0.01 * std::sin(3.0 * i + k);
      x[CableBlock::velocity_index(i, k)] = 0.2 * std::cos(2.0 * i + k);
    }
  std::vector<double> f(x.size()), fe(x.size()), fi(x.size());
  sys.evaluate(1.0, 1.0, 0.0, x, f);
  sys.evaluate_explicit(1.0, 1.0, 0.0, x, fe);
  sys.evaluate_implicit(1.0, x, fi);
  double scale = 0.0, worst = 0.0, stiff = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    scale = std::max(scale, std::abs(f[k]));
    worst = std::max(worst, std::abs(fe[k] + fi[k] - f[k]));
    stiff = std::max(stiff, std::abs(fi[k]));
  }
  // Rounding only (the subtraction of two O(scale) numbers).
  EXPECT_LT(worst, 1e-12 * scale);
  EXPECT_GT(stiff, 0.0);  // the implicit part is not empty
  EXPECT_EQ(sys.implicit_bandwidth(), 12u);
}

}  // namespace
}  // namespace icesim::gear
