#include "gear/cable_benchmark.hpp"

#include <chrono>
#include <cmath>
#include <iostream>
#include <string>

#include "core/errors.hpp"
#include "core/integrator.hpp"
#include "core/system.hpp"
#include "gear/cable_block.hpp"

namespace icesim::gear {

namespace {

// A regular deep-water Airy wave plus a uniform current (DNV-RP-C205 sec. 3.2, table 3-1,
// deep water): eta = a cos(kx - wt), u = w a e^{kz} cos(kx - wt), w = w a e^{kz} sin(kx - wt).
class RegularWave final : public core::WaterKinematics {
 public:
  RegularWave(double amplitude_m, double period_s) : a_(amplitude_m), w_(2 * M_PI / period_s) {
    k_ = w_ * w_ / 9.80665;  // deep-water dispersion, w^2 = g k
  }
  void elevation(double t, std::span<const double> x, std::span<const double>,
                 std::span<double> eta) const override {
    for (std::size_t i = 0; i < x.size(); ++i) eta[i] = a_ * std::cos(k_ * x[i] - w_ * t);
  }
  void kinematics(double t, std::span<const double> x, std::span<const double>,
                  std::span<const double> z, std::span<double> u, std::span<double> v,
                  std::span<double> w, std::span<double> ax, std::span<double> ay,
                  std::span<double> az, std::span<double> p) const override {
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double th = k_ * x[i] - w_ * t;
      const double e = std::exp(k_ * std::min(z[i], 0.0));  // no stretching: values at z = 0 above
      const double c = std::cos(th), s = std::sin(th);
      u[i] = w_ * a_ * e * c + 0.3;
      v[i] = 0.0;
      w[i] = w_ * a_ * e * s;
      ax[i] = w_ * w_ * a_ * e * s;
      ay[i] = 0.0;
      az[i] = -w_ * w_ * a_ * e * c;
      p[i] = 1025.0 * 9.80665 * a_ * e * c;
    }
  }
  double water_density() const override { return 1025.0; }
  double gravity() const override { return 9.80665; }
  double water_depth() const override { return std::numeric_limits<double>::infinity(); }
  core::Vec3 current() const override { return {0.3, 0.0, 0.0}; }

 private:
  double a_, w_, k_;
};

}  // namespace

CableBenchmarkResult run_cable_benchmark(int segments, double seconds) {
  return run_cable_benchmark(segments, seconds, std::cout);
}

CableBenchmarkResult run_cable_benchmark(int segments, double seconds, std::ostream& out,
                                         const std::string& method, double step_s) {
  if (segments < 1) throw core::InputError("--nodes: expected at least 1 segment");
  if (!(seconds > 0)) throw core::InputError("--seconds: expected a positive number");
  CableParams p;
  CableSection rope;  // a 14 mm polysteel-like pot rope
  rope.segments = segments;
  rope.segment_length_m = 100.0 / segments;
  rope.mass_per_length_kg_m = 0.2;
  rope.diameter_m = 0.014;
  rope.axial_stiffness_n = 2.0e5;
  rope.internal_damping_n_s = 2.0e2;
  p.sections = {rope};
  p.point_masses = {PointMass{segments, 40.0, 0.01, 0.5, 1.2, 1.0}};  // a pot at the bottom
  p.top_end = EndKind::kFixed;
  p.bottom_end = EndKind::kFree;
  p.top_position_m = {0, 0, 2.0};
  p.bottom_position_m = {0, 0, -98.0};
  auto sea = std::make_shared<RegularWave>(1.5, 8.0);
  core::System sys;
  sys.add(std::make_unique<CableBlock>("cable", p, sea));
  sys.finalize();
  core::IntegratorSettings s;
  s.method = method;
  if (!s.fixed_step()) throw core::InputError("--method: expected a fixed-step method");
  std::string reason;
  const double limit = sys.stable_step_limit(&reason, s.imex());
  s.step_s = step_s > 0 ? step_s
             : s.imex() ? std::min(0.9 * limit, kDefaultImexStep_s)
                        : 0.9 * limit;
  if (s.step_s > limit)
    throw core::InputError("--step: " + std::to_string(s.step_s) + " s exceeds the stable step " +
                           std::to_string(limit) + " s (" + reason + ")");
  core::Integrator integ(sys, s);
  std::vector<double> x(sys.state_size());
  sys.initial_state(x);
  integ.start(0.0, x);
  const auto t0 = std::chrono::steady_clock::now();
  double t = 0.0;
  long steps = 0;
  while (t < seconds - 1e-12) {
    t = integ.step(seconds, x);
    ++steps;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CableBenchmarkResult r;
  r.segments = segments;
  r.nodes = segments + 1;
  r.steps = steps;
  r.method = s.method;
  r.step_s = s.step_s;
  r.simulated_s = t;
  r.wall_s = wall;
  r.node_steps_per_s = static_cast<double>(r.nodes) * static_cast<double>(steps) / wall;
  r.real_time_factor = t / wall;
  out << "cable: " << segments << " segments, " << r.nodes << " nodes, " << s.method << " step "
      << s.step_s << " s (stable step " << limit << " s: " << reason << "), " << steps
      << " steps\n";
  out << "node-steps/s: " << r.node_steps_per_s << "\n";
  out << "real-time factor: " << r.real_time_factor << "\n";
  return r;
}

}  // namespace icesim::gear
