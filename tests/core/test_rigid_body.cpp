// Verification of the rigid-body block against exact solutions (issue: foundation).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/errors.hpp"
#include "core/integrator.hpp"
#include "core/rigid_body_block.hpp"
#include "core/system.hpp"
#include "verification/torque_free_body.hpp"

namespace icesim {
namespace {

using core::Vec3;

struct Trajectory {
  std::vector<double> t;
  std::vector<std::vector<double>> x;
};

// Integrates a one-block system and keeps every accepted step.
Trajectory integrate(core::System& sys, const core::IntegratorSettings& s, double duration) {
  core::Integrator integ(sys, s);
  std::vector<double> x(sys.state_size());
  sys.initial_state(x);
  integ.start(0.0, x);
  Trajectory tr;
  double t = 0;
  tr.t.push_back(t);
  tr.x.push_back(x);
  while (t < duration) {
    const double t_prev = t;
    t = integ.step(duration, x);
    bool changed = false, resized = false;
    sys.after_step(t, t_prev, t - t_prev, x, changed, resized);
    if (changed) integ.start(t, x);
    tr.t.push_back(t);
    tr.x.push_back(x);
  }
  return tr;
}

TEST(RigidBody, TorqueFreeConservesEnergyAndMomentumAndFlipsWithTheAnalyticPeriod) {
  const verification::TorqueFreeBody ref{1.0, 2.0, 3.0, 0.05, 2.0, 0.05};
  core::RigidBodyBlock::Params p;
  p.mass_kg = 1.0;
  p.inertia_kg_m2 = Vec3(ref.i1, ref.i2, ref.i3).asDiagonal();
  p.angular_velocity_rad_s = Vec3(ref.w1, ref.w2, ref.w3);
  core::System sys;
  sys.add(std::make_unique<core::RigidBodyBlock>("body", p));
  sys.finalize();
  core::IntegratorSettings s;
  s.method = "fehlberg8";
  // Tighter than 1e-12 only buys round-off noise in the error estimate (and tiny steps).
  s.relative_tolerance = 1e-11;
  s.absolute_tolerance = 1e-14;
  const Trajectory tr = integrate(sys, s, 1000.0);

  const double e0 = ref.energy();
  const core::Vec3 l0 = Vec3(ref.i1 * ref.w1, ref.i2 * ref.w2, ref.i3 * ref.w3);  // q = identity
  double max_de = 0, max_dl = 0;
  std::vector<double> crossings;  // upward zero crossings of w2
  for (std::size_t k = 0; k < tr.t.size(); ++k) {
    const auto& x = tr.x[k];
    const core::Quat q = core::Quat(x[3], x[4], x[5], x[6]).normalized();
    const Vec3 w(x[10], x[11], x[12]);
    const double e =
        0.5 * (ref.i1 * w.x() * w.x() + ref.i2 * w.y() * w.y() + ref.i3 * w.z() * w.z());
    const Vec3 l = q * Vec3(ref.i1 * w.x(), ref.i2 * w.y(), ref.i3 * w.z());
    max_de = std::max(max_de, std::abs(e - e0) / e0);
    max_dl = std::max(max_dl, (l - l0).norm() / l0.norm());
    if (k > 0 && tr.x[k - 1][11] < 0 && w.y() >= 0) {
      // Linear interpolation of the crossing time between steps.
      const double a = tr.x[k - 1][11], b = w.y();
      crossings.push_back(tr.t[k - 1] + (tr.t[k] - tr.t[k - 1]) * (-a) / (b - a));
    }
  }
  std::printf("torque-free, 1000 s: max relative energy error %.3g, momentum error %.3g\n", max_de,
              max_dl);
  // Acceptance of the foundation issue: 1e-9 relative over 1000 s.
  EXPECT_LT(max_de, 1e-9);
  EXPECT_LT(max_dl, 1e-9);
  ASSERT_GE(crossings.size(), 10u);
  const double measured =
      (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  std::printf("flip period: measured %.6f s, analytic %.6f s\n", measured, ref.flip_period());
  EXPECT_NEAR(measured / ref.flip_period(), 1.0, 0.005)
      << "measured " << measured << " s, analytic " << ref.flip_period();
}

TEST(RigidBody, ConstantWrenchMatchesClosedForm) {
  // A constant global force gives uniform acceleration; a constant body moment about a principal
  // axis from rest gives theta = M t^2 / (2 I) about that axis.
  core::RigidBodyBlock::Params p;
  p.mass_kg = 4.0;
  p.inertia_kg_m2 = Vec3(2.0, 3.0, 5.0).asDiagonal();
  p.position_m = Vec3(1, 2, 3);
  p.velocity_m_s = Vec3(0.5, -0.25, 1.0);
  p.constant_force_n = Vec3(8.0, -4.0, 2.0);
  p.constant_moment_n_m = Vec3(0.0, 0.0, 1.5);
  core::System sys;
  sys.add(std::make_unique<core::RigidBodyBlock>("body", p));
  sys.finalize();
  core::IntegratorSettings s;
  s.method = "rk4";
  s.step_s = 1e-3;
  const double T = 3.0;
  const Trajectory tr = integrate(sys, s, T);
  const auto& x = tr.x.back();
  const Vec3 a = p.constant_force_n / p.mass_kg;
  const Vec3 pos = p.position_m + p.velocity_m_s * T + 0.5 * a * T * T;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(x[i], pos[i], 1e-9);
  const double theta = 0.5 * 1.5 / 5.0 * T * T;
  const core::Quat q_exact(Eigen::AngleAxisd(theta, Vec3::UnitZ()));
  const core::Quat q(x[3], x[4], x[5], x[6]);
  EXPECT_LT(q.angularDistance(q_exact), 1e-9);
  EXPECT_NEAR(x[12], 1.5 / 5.0 * T, 1e-12);
  // Body-frame velocity is the global velocity rotated back.
  const Vec3 v_global = q * Vec3(x[7], x[8], x[9]);
  const Vec3 v_exact = p.velocity_m_s + a * T;
  EXPECT_LT((v_global - v_exact).norm(), 1e-9);
}

TEST(RigidBody, QuaternionStaysUnit) {
  core::RigidBodyBlock::Params p;
  p.inertia_kg_m2 = Vec3(1.0, 2.0, 3.0).asDiagonal();
  p.angular_velocity_rad_s = Vec3(1.0, 3.0, -2.0);
  core::System sys;
  sys.add(std::make_unique<core::RigidBodyBlock>("body", p));
  sys.finalize();
  core::IntegratorSettings s;
  s.method = "heun";
  s.step_s = 1e-2;
  const Trajectory tr = integrate(sys, s, 100.0);
  for (const auto& x : tr.x) {
    const double n = std::sqrt(x[3] * x[3] + x[4] * x[4] + x[5] * x[5] + x[6] * x[6]);
    EXPECT_NEAR(n, 1.0, 1.1e-6);
  }
}

TEST(RigidBody, RejectsNonPhysicalInertia) {
  core::RigidBodyBlock::Params p;
  p.inertia_kg_m2 = Vec3(1.0, 1.0, 3.0).asDiagonal();  // 1 + 1 < 3
  EXPECT_THROW(core::RigidBodyBlock("b", p), core::InputError);
  p.inertia_kg_m2 = Vec3(1.0, 1.0, 1.0).asDiagonal();
  p.mass_kg = -1;
  EXPECT_THROW(core::RigidBodyBlock("b", p), core::InputError);
}

}  // namespace
}  // namespace icesim
