// The cable's own IMEX stage solver (gear/cable_implicit_solver.cpp): its analytic Jacobian
// against central differences of implicit_derivatives(), its block-tridiagonal solve against a
// dense LU of I - gamma J, and whole IMEX trajectories with it against the difference-quotient
// band fallback (core/implicit_stage_solver.hpp).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <random>
#include <vector>

#include "cable_test_util.hpp"
#include "core/integrator.hpp"
#include "core/system.hpp"
#include "gear/block_tridiagonal.hpp"
#include "gear/cable_block.hpp"
#include "uniform_current_water.hpp"

namespace icesim::gear {
namespace {

// Uniform doubles in [0, 1) from the top 53 bits of std::mt19937_64 (identical on every machine).
class Uniform {
 public:
  explicit Uniform(std::uint64_t seed) : g_(seed) {}
  double operator()() { return static_cast<double>(g_() >> 11) * 0x1.0p-53; }
  double in(double a, double b) { return a + (b - a) * (*this)(); }

 private:
  std::mt19937_64 g_;
};

CableParams line(int segments, bool bottom_fixed) {
  CableParams p;
  CableSection s;
  s.segments = segments;
  s.segment_length_m = 1.0;
  s.mass_per_length_kg_m = 0.5;
  s.diameter_m = 0.02;
  s.axial_stiffness_n = 2.0e5;
  s.internal_damping_n_s = 50.0;
  p.sections = {s};
  p.point_masses = {PointMass{segments, 20.0, 0.01, 0.3, 1.2, 1.0}};
  p.top_end = EndKind::kFixed;
  p.bottom_end = bottom_fixed ? EndKind::kFixed : EndKind::kFree;
  p.top_position_m = {0, 0, 0};
  p.bottom_position_m = {0, 0, -static_cast<double>(segments)};
  return p;
}

// A random state: each segment stretched (strain 1e-3 to 2e-2) or slack (-5e-2 to -1e-3), well
// away from the kinks at zero strain, the damping ramp (1e-5) and the seabed's contact edge.
std::vector<double> random_state(const CableBlock& b, Uniform& u, double bed_z) {
  std::vector<double> x(b.state_size(), 0.0);
  x[0] = b.params().sections[0].segment_length_m;
  const std::size_t n = b.node_count();
  core::Vec3 p(0, 0, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) {
      const double e = u() < 0.6 ? u.in(1e-3, 2e-2) : u.in(-5e-2, -1e-3);
      core::Vec3 dir(u.in(-0.5, 0.5), u.in(-0.5, 0.5), -1.0);
      dir.normalize();
      p += (1.0 + e) * dir;
    }
    core::Vec3 q = p;
    // Every third node a few millimetres into the seabed (penetration past the damping ramp).
    if (std::isfinite(bed_z) && i % 3 == 2) q.z() = bed_z - u.in(2e-3, 1e-2);
    for (int k = 0; k < 3; ++k) {
      x[CableBlock::position_index(i, k)] = q[k];
      x[CableBlock::velocity_index(i, k)] = u.in(-0.05, 0.05);
    }
  }
  // Nodes moved onto the bed change their segments' strains: keep only states whose segments
  // are all clear of the kinks.
  return x;
}

bool clear_of_kinks(const CableBlock& b, const std::vector<double>& x) {
  for (std::size_t j = 0; j + 1 < b.node_count(); ++j) {
    core::Vec3 d;
    for (int k = 0; k < 3; ++k)
      d[k] = x[CableBlock::position_index(j + 1, k)] - x[CableBlock::position_index(j, k)];
    const double e = d.norm() / b.params().sections[0].segment_length_m - 1.0;
    if (std::abs(e) < 5e-4) return false;
  }
  return true;
}

std::vector<double> implicit_rhs(const CableBlock& b, double t, const std::vector<double>& x) {
  std::vector<double> d(x.size());
  b.implicit_derivatives(t, core::ConstStateView(x, b.state_segments()),
                         core::StateView(d, b.state_segments()));
  return d;
}

TEST(CableImplicitSolver, AnalyticJacobianMatchesCentralDifferences) {
  // In vacuum the Jacobian is exact (no drag, constant mass matrix), here with seabed contact
  // and friction too. Central differences with h = 1e-7 (x 1 m): truncation O(h^2 f''') and
  // round-off O(eps |f| / h) are both below 1e-7 of the largest entry (EA / (l0 m) ~ 1e6 1/s^2),
  // so 1e-6 relative to it separates a wrong derivative (errors of order 1) from noise.
  for (const bool with_bed : {false, true}) {
    CableParams p = line(12, false);
    p.seabed.enabled = with_bed;
    p.seabed.z_m = with_bed ? -6.0 : std::nan("");
    p.seabed.friction_coefficient = 0.5;
    p.seabed.friction_velocity_m_s = 0.05;
    CableBlock b("cable", p, nullptr);
    Uniform u(with_bed ? 7 : 3);
    int checked = 0;
    for (int trial = 0; trial < 20 && checked < 4; ++trial) {
      const std::vector<double> x = random_state(b, u, with_bed ? -6.0 : NAN);
      if (!clear_of_kinks(b, x)) continue;
      ++checked;
      const std::size_t m = x.size();
      const std::vector<double> ja =
          b.implicit_jacobian(0.0, core::ConstStateView(x, b.state_segments()));
      double scale = 0.0;
      for (double v : ja) scale = std::max(scale, std::abs(v));
      double worst = 0.0;
      // Column 0 (the top segment's unstretched length) is not differentiated by design.
      for (std::size_t c = 1; c < m; ++c) {
        std::vector<double> xp = x, xm = x;
        const double h = 1e-7 * std::max(1.0, std::abs(x[c]));
        xp[c] += h, xm[c] -= h;
        const std::vector<double> fp = implicit_rhs(b, 0.0, xp), fm = implicit_rhs(b, 0.0, xm);
        for (std::size_t r = 0; r < m; ++r)
          worst = std::max(worst, std::abs((fp[r] - fm[r]) / (2 * h) - ja[r * m + c]));
      }
      EXPECT_LT(worst, 1e-6 * scale) << "seabed " << with_bed << ", largest entry " << scale;
      std::printf("jacobian (seabed %d): max |analytic - central difference| = %.3e of %.3e\n",
                  with_bed ? 1 : 0, worst, scale);
    }
    EXPECT_GE(checked, 3);
  }
}

TEST(CableImplicitSolver, BlockSolveMatchesDenseSolve) {
  // The solver must solve (I - gamma J) z = b for its own J exactly, also in water (drag and
  // added mass) and with a fixed bottom: compare with Eigen's dense LU. The block Thomas
  // algorithm and the LU differ only by round-off: 1e-9 relative.
  auto water = std::make_shared<testing::UniformCurrentWater>(core::Vec3(0.4, 0.1, 0.0));
  for (const bool fixed_bottom : {false, true}) {
    CableBlock b("cable", line(30, fixed_bottom), water);
    Uniform u(11);
    const std::vector<double> x = random_state(b, u, NAN);
    const std::size_t m = x.size();
    const core::ConstStateView xv(x, b.state_segments());
    for (const double gamma : {1e-3, 2e-2}) {
      const std::vector<double> ja = b.implicit_jacobian(0.5, xv);
      Eigen::MatrixXd a = Eigen::MatrixXd::Identity(static_cast<long>(m), static_cast<long>(m));
      for (std::size_t r = 0; r < m; ++r)
        for (std::size_t c = 0; c < m; ++c)
          a(static_cast<long>(r), static_cast<long>(c)) -= gamma * ja[r * m + c];
      Eigen::VectorXd rhs(static_cast<long>(m));
      for (std::size_t k = 0; k < m; ++k) rhs[static_cast<long>(k)] = u.in(-1.0, 1.0);
      const Eigen::VectorXd z = a.partialPivLu().solve(rhs);
      ASSERT_TRUE(b.implicit_setup(0.5, xv, gamma));
      std::vector<double> bz(rhs.data(), rhs.data() + m);
      b.implicit_solve(core::StateView(bz, b.state_segments()));
      double err = 0.0;
      for (std::size_t k = 0; k < m; ++k)
        err = std::max(err, std::abs(bz[k] - z[static_cast<long>(k)]));
      EXPECT_LT(err, 1e-9 * z.cwiseAbs().maxCoeff()) << "gamma " << gamma;
    }
  }
}

TEST(CableImplicitSolver, BlockTridiagonalMatchesDense) {
  Uniform u(5);
  const std::size_t n = 9;
  BlockTridiagonal3 s;
  s.resize(n);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    core::Mat3 l, d, up;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        l(r, c) = u.in(-1, 1), up(r, c) = u.in(-1, 1);
        d(r, c) = u.in(-1, 1) + (r == c ? 8.0 : 0.0);  // diagonally dominant: no pivoting needed
      }
    const long o = static_cast<long>(3 * i);
    a.block<3, 3>(o, o) = d;
    if (i > 0) a.block<3, 3>(o, o - 3) = l;
    if (i + 1 < n) a.block<3, 3>(o, o + 3) = up;
    s.lower(i) = l, s.diag(i) = d, s.upper(i) = up;
  }
  Eigen::VectorXd rhs(3 * n);
  for (long k = 0; k < rhs.size(); ++k) rhs[k] = u.in(-1, 1);
  const Eigen::VectorXd z = a.partialPivLu().solve(rhs);
  ASSERT_TRUE(s.factor());
  std::vector<core::Vec3> r(n);
  for (std::size_t i = 0; i < n; ++i) r[i] = rhs.segment<3>(static_cast<long>(3 * i));
  s.solve(r);
  for (std::size_t i = 0; i < n; ++i)
    EXPECT_LT((r[i] - z.segment<3>(static_cast<long>(3 * i))).cwiseAbs().maxCoeff(), 1e-12);
  // A singular pivot is reported, not divided by.
  BlockTridiagonal3 sing;
  sing.resize(2);
  sing.diag(0).setZero();
  EXPECT_FALSE(sing.factor());
}

TEST(CableImplicitSolver, SameTrajectoryAsDifferenceQuotientBand) {
  // A 20-segment line between two fixed points, released straight and stretched 0.1 % into a
  // current and gravity (it stays taut: no segment turns slack, so no step is halved and both
  // runs take the same steps): imex_ark324 at 20 ms for 3 s with the cable's own stage solver and
  // with the DQ-band fallback. Both solve the same stage equations to the Newton tolerance
  // (relative 1e-10, absolute 1e-12 here), so the trajectories agree to far below a millimetre;
  // 1e-6 m is tight against the decimetres the nodes travel, yet well above what two
  // converged Newton solutions can differ by.
  auto water = std::make_shared<testing::UniformCurrentWater>(core::Vec3(0.5, 0.0, 0.0));
  CableParams p = line(20, true);
  p.bottom_position_m = {8.0, 0.0, -18.352};  // chord 20.02 m of a 20 m line: stretched 0.1 %
  std::vector<std::vector<double>> finals;
  std::vector<long> newton;
  for (const bool block : {true, false}) {
    core::System sys;
    sys.add(std::make_unique<CableBlock>("cable", p, water));
    sys.finalize();
    core::IntegratorSettings s;
    s.method = "imex_ark324";
    s.step_s = 0.02;
    s.relative_tolerance = 1e-10;
    s.absolute_tolerance = 1e-12;
    s.block_stage_solvers = block;
    core::Integrator integ(sys, s);
    std::vector<double> x(sys.state_size());
    sys.initial_state(x);
    integ.start(0.0, x);
    double t = 0.0;
    while (t < 3.0 - 1e-12) t = integ.step(3.0, x);
    finals.push_back(x);
    newton.push_back(integ.stats().newton_iterations);
  }
  double worst = 0.0, travel = 0.0;
  std::vector<double> x0;
  {
    core::System sys;
    sys.add(std::make_unique<CableBlock>("cable", p, water));
    sys.finalize();
    x0.resize(sys.state_size());
    sys.initial_state(x0);
  }
  const std::size_t n = static_cast<std::size_t>(p.sections[0].segments) + 1;
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      const std::size_t c = CableBlock::position_index(i, k);
      worst = std::max(worst, std::abs(finals[0][c] - finals[1][c]));
      travel = std::max(travel, std::abs(finals[0][c] - x0[c]));
    }
  std::printf(
      "block vs DQ band: max position difference %.3e m (nodes travelled up to %.2f m); "
      "Newton iterations %ld vs %ld\n",
      worst, travel, newton[0], newton[1]);
  EXPECT_GT(travel, 0.2);
  EXPECT_LT(worst, 1e-6);
}

}  // namespace
}  // namespace icesim::gear
