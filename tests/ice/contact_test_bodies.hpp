#pragma once
// Test-only block for the contact verification: rigid floes (6-DOF via core::rigid_body_rates, or
// translation only) under gravity and the contact pipeline's loads, plus hulls moving at constant
// velocity. derivatives() calls ContactPipeline::evaluate() at every Runge-Kutta stage with the
// time since the step start; after_step() commits at the accepted state, the protocol the
// ice-field block follows.
#include <functional>
#include <memory>
#include <vector>

#include "core/block.hpp"
#include "core/integrator.hpp"
#include "core/rigid_body_dynamics.hpp"
#include "core/system.hpp"
#include "ice/contact_pipeline.hpp"

namespace icesim::testing {

struct TestFloe {
  core::Vec3 position = core::Vec3::Zero();
  core::Quat orientation = core::Quat::Identity();
  core::Vec3 velocity = core::Vec3::Zero();  // global
  double mass_kg = 1.0;
  core::Mat3 inertia_kg_m2 = core::Mat3::Identity();
};

struct TestHullMotion {
  core::Pose start;
  core::Vec3 velocity = core::Vec3::Zero();  // constant, global
};

class ContactBodiesBlock final : public core::Block {
 public:
  ContactBodiesBlock(ice::ContactPipeline& pipeline, std::vector<TestFloe> floes,
                     std::vector<TestHullMotion> hulls, double gravity_m_s2, bool translate_only)
      : Block("bodies"),
        pipeline_(&pipeline),
        floes_(std::move(floes)),
        hulls_(std::move(hulls)),
        g_(gravity_m_s2),
        translate_only_(translate_only) {
    state_ = declare_state("floes", 13 * floes_.size(), "-");
    for (auto* v : {&x_, &y_, &z_, &qw_, &qx_, &qy_, &qz_, &vx_, &vy_, &vz_, &wx_, &wy_, &wz_})
      v->resize(floes_.size());
    poses_.resize(hulls_.size());
    twists_.resize(hulls_.size());
  }

  // Called after each commit with the time and the committed loads.
  std::function<void(double, const ice::ContactOutput&)> on_commit;

  void initial_state(core::StateView x) const override {
    auto s = x[state_];
    for (std::size_t i = 0; i < floes_.size(); ++i) {
      const TestFloe& f = floes_[i];
      double* p = s.data() + 13 * i;
      const core::Vec3 vb = f.orientation.conjugate() * f.velocity;
      const double v[13] = {f.position.x(),
                            f.position.y(),
                            f.position.z(),
                            f.orientation.w(),
                            f.orientation.x(),
                            f.orientation.y(),
                            f.orientation.z(),
                            vb.x(),
                            vb.y(),
                            vb.z(),
                            0.0,
                            0.0,
                            0.0};
      std::copy(v, v + 13, p);
    }
  }

  void derivatives(const core::StepContext& c, core::ConstStateView x,
                   core::StateView dx) const override {
    load(x[state_], c.time());
    pipeline_->evaluate(soa(), poses_, twists_, c.time() - c.step_start(), out_);
    auto d = dx[state_];
    auto s = x[state_];
    for (std::size_t i = 0; i < floes_.size(); ++i) {
      const double* p = s.data() + 13 * i;
      const Eigen::Vector4d q(p[3], p[4], p[5], p[6]);
      const core::Quat qn = core::Quat(q[0], q[1], q[2], q[3]).normalized();
      const core::Vec3 f(out_.fx[i], out_.fy[i], out_.fz[i] - floes_[i].mass_kg * g_);
      const core::Vec3 m(out_.tx[i], out_.ty[i], out_.tz[i]);
      const core::Mat3& inertia = floes_[i].inertia_kg_m2;
      const core::RigidBodyRates r = core::rigid_body_rates(
          floes_[i].mass_kg, inertia, inertia.inverse(), q, core::Vec3(p[7], p[8], p[9]),
          core::Vec3(p[10], p[11], p[12]), qn.conjugate() * f, qn.conjugate() * m);
      double* o = d.data() + 13 * i;
      for (int k = 0; k < 3; ++k) o[k] = r.dp[k];
      for (int k = 0; k < 4; ++k) o[3 + k] = translate_only_ ? 0.0 : r.dq[k];
      for (int k = 0; k < 3; ++k) o[7 + k] = r.dv[k];
      for (int k = 0; k < 3; ++k) o[10 + k] = translate_only_ ? 0.0 : r.dw[k];
    }
  }

  bool has_events() const override { return true; }
  core::EventResult after_step(const core::StepContext& c, core::StateBuffer& x) override {
    load(x[state_], c.time());
    pipeline_->commit(soa(), poses_, twists_, c.step_size());
    if (on_commit) on_commit(c.time(), pipeline_->committed_output());
    return {};
  }

  // Global position, velocity of floe i from a state vector.
  static core::Vec3 position(const std::vector<double>& x, std::size_t i) {
    return core::Vec3(x[13 * i], x[13 * i + 1], x[13 * i + 2]);
  }
  static core::Quat orientation(const std::vector<double>& x, std::size_t i) {
    return core::Quat(x[13 * i + 3], x[13 * i + 4], x[13 * i + 5], x[13 * i + 6]).normalized();
  }
  static core::Vec3 velocity(const std::vector<double>& x, std::size_t i) {
    return orientation(x, i) * core::Vec3(x[13 * i + 7], x[13 * i + 8], x[13 * i + 9]);
  }
  static core::Vec3 angular_velocity(const std::vector<double>& x, std::size_t i) {
    return orientation(x, i) * core::Vec3(x[13 * i + 10], x[13 * i + 11], x[13 * i + 12]);
  }

 private:
  template <class Span>
  void load(const Span& s, double t) const {
    for (std::size_t i = 0; i < floes_.size(); ++i) {
      const double* p = s.data() + 13 * i;
      x_[i] = p[0];
      y_[i] = p[1];
      z_[i] = p[2];
      qw_[i] = p[3];
      qx_[i] = p[4];
      qy_[i] = p[5];
      qz_[i] = p[6];
      const core::Quat q = core::Quat(p[3], p[4], p[5], p[6]).normalized();
      const core::Vec3 v = q * core::Vec3(p[7], p[8], p[9]);
      const core::Vec3 w = q * core::Vec3(p[10], p[11], p[12]);
      vx_[i] = v.x();
      vy_[i] = v.y();
      vz_[i] = v.z();
      wx_[i] = w.x();
      wy_[i] = w.y();
      wz_[i] = w.z();
    }
    for (std::size_t h = 0; h < hulls_.size(); ++h) {
      poses_[h] = hulls_[h].start;
      poses_[h].position += hulls_[h].velocity * t;
      twists_[h] = core::Twist{hulls_[h].velocity, core::Vec3::Zero()};
    }
  }
  ice::FloeSoA soa() const {
    return ice::FloeSoA{x_, y_, z_, qw_, qx_, qy_, qz_, vx_, vy_, vz_, wx_, wy_, wz_};
  }

  ice::ContactPipeline* pipeline_;
  std::vector<TestFloe> floes_;
  std::vector<TestHullMotion> hulls_;
  double g_;
  bool translate_only_;
  core::StateId state_;
  mutable std::vector<double> x_, y_, z_, qw_, qx_, qy_, qz_, vx_, vy_, vz_, wx_, wy_, wz_;
  mutable std::vector<core::Pose> poses_;
  mutable std::vector<core::Twist> twists_;
  mutable ice::ContactOutput out_;
};

// Runs the system with fixed-step classic RK4 (ARKODE) for `steps` steps of dt, committing after
// every step; `each` sees (t, x) after the commit.
inline std::vector<double> run_rk4(
    core::System& sys, double dt, long steps,
    const std::function<void(double, const std::vector<double>&)>& each = nullptr) {
  core::IntegratorSettings s;
  s.method = "rk4";
  s.step_s = dt;
  core::Integrator integ(sys, s);
  std::vector<double> x(sys.state_size());
  sys.initial_state(x);
  integ.start(0.0, x);
  double t = 0.0;
  for (long k = 1; k <= steps; ++k) {
    const double t_prev = t;
    t = integ.step(static_cast<double>(k) * dt, x);
    bool changed = false, resized = false;
    sys.after_step(t, t_prev, t - t_prev, x, changed, resized);
    if (each) each(t, x);
  }
  return x;
}

// A box floe: prism of side_x by side_y, thickness h, centred on its centre of mass.
inline core::ConvexPolyhedron box_shape(double sx, double sy, double h) {
  return core::ConvexPolyhedron::from_prism(
      {{-sx / 2, -sy / 2}, {sx / 2, -sy / 2}, {sx / 2, sy / 2}, {-sx / 2, sy / 2}}, -h / 2, h / 2);
}
inline core::Mat3 box_inertia(double m, double sx, double sy, double h) {
  // Solid cuboid (e.g. Meriam & Kraige, Engineering Mechanics: Dynamics, table D/4).
  return core::Vec3(m * (sy * sy + h * h) / 12, m * (sx * sx + h * h) / 12,
                    m * (sx * sx + sy * sy) / 12)
      .asDiagonal();
}

}  // namespace icesim::testing
