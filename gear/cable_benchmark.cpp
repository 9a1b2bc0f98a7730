#include "gear/cable_benchmark.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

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
    evaluate(t, x, z, u, v, w, ax, ay, az, p, {});
  }
  // One cos/sin per node for both (the default calls kinematics() and elevation() apart).
  void kinematics_with_elevation(double t, std::span<const double> x, std::span<const double>,
                                 std::span<const double> z, std::span<double> u,
                                 std::span<double> v, std::span<double> w, std::span<double> ax,
                                 std::span<double> ay, std::span<double> az, std::span<double> p,
                                 std::span<double> eta) const override {
    evaluate(t, x, z, u, v, w, ax, ay, az, p, eta);
  }
  double water_density() const override { return 1025.0; }
  double gravity() const override { return 9.80665; }
  double water_depth() const override { return std::numeric_limits<double>::infinity(); }
  core::Vec3 current() const override { return {0.3, 0.0, 0.0}; }

 private:
  // eta empty: no elevation.
  void evaluate(double t, std::span<const double> x, std::span<const double> z, std::span<double> u,
                std::span<double> v, std::span<double> w, std::span<double> ax,
                std::span<double> ay, std::span<double> az, std::span<double> p,
                std::span<double> eta) const {
    const bool with_eta = !eta.empty();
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
      if (with_eta) eta[i] = a_ * c;
    }
  }
  double a_, w_, k_;
};

struct RunOutcome {
  long steps = 0;
  double t = 0.0, wall = 0.0;
  core::IntegratorStats stats;
  std::vector<double> tension;  // top tension every kSampleInterval_s after the start
  std::vector<double> x;        // the state at t
};

// Integrates `sys` from state x at time t0 for `seconds`, through Integrator::start (the path
// every run and restart takes), sampling the top tension at t0 + k kSampleInterval_s.
RunOutcome run_once(core::System& sys, const core::IntegratorSettings& s, double t0,
                    std::vector<double> x, double seconds) {
  if (x.size() != sys.state_size())
    throw core::RunError("cable benchmark: the handed-over state has " + std::to_string(x.size()) +
                         " values, the system " + std::to_string(sys.state_size()));
  core::Integrator integ(sys, s);
  integ.start(t0, x);
  std::size_t port = 0;
  const auto& ports = sys.block(0).output_ports();
  for (std::size_t k = 0; k < ports.size(); ++k)
    if (ports[k].name == "top_tension") port = ports[k].offset;
  RunOutcome r;
  r.t = t0;
  const double t_end = t0 + seconds;
  const auto sample_time = [t0](long k) { return t0 + static_cast<double>(k) * kSampleInterval_s; };
  const auto clock0 = std::chrono::steady_clock::now();
  const auto samples = static_cast<long>(std::floor(seconds / kSampleInterval_s + 1e-9));
  if (!s.fixed_step()) {
    // Adaptive: steps end where the error control puts them (stop time only at the end); the
    // samples come from the dense output (a stop time at every sample would cap the step at
    // kSampleInterval_s and cut the steps that straddle a sample short).
    std::vector<double> xs(x.size());
    long k = 1;
    while (r.t < t_end - 1e-12) {
      r.t = integ.step(t_end, x);
      for (; k <= samples && sample_time(k) <= r.t + 1e-12; ++k) {
        const double ts = std::min(r.t, sample_time(k));
        integ.interpolate(ts, xs);
        sys.evaluate_outputs(ts, xs);
        r.tension.push_back(sys.outputs_of(0)[port]);
      }
    }
    r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock0).count();
    r.stats = integ.stats();
    r.steps = r.stats.steps;
    r.x = std::move(x);
    return r;
  }
  for (long k = 1; k <= samples + 1; ++k) {
    const double t_out = std::min(t_end, sample_time(k));
    while (r.t < t_out - 1e-12) {
      r.t = integ.step(t_out, x);
      ++r.steps;
    }
    if (k <= samples) {
      sys.evaluate_outputs(r.t, x);
      r.tension.push_back(sys.outputs_of(0)[port]);
    }
    if (t_out >= t_end) break;
  }
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock0).count();
  r.stats = integ.stats();
  r.x = std::move(x);
  return r;
}

// The accuracy reference (and the settling phase's method): a fixed step with tight Newton
// tolerances, the Newton matrix never refreshed, every implicit stage derivative evaluated.
core::IntegratorSettings reference_settings(core::IntegratorSettings s, std::string method,
                                            double step_s) {
  s.method = std::move(method);
  s.cvode_implicit_jacobian = false;
  s.max_order = 0;
  s.max_step_s = 0.0;
  s.step_s = step_s;
  s.relative_tolerance = 1e-9;
  s.absolute_tolerance = 1e-11;
  s.absolute_tolerances.clear();
  s.deduce_implicit_rhs = false;
  s.jacobian_refresh_iteration = 0;
  return s;
}

double rms(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x * x;
  return v.empty() ? 0.0 : std::sqrt(s / static_cast<double>(v.size()));
}

}  // namespace

CableBenchmarkResult run_cable_benchmark(int segments, double seconds) {
  return run_cable_benchmark(segments, seconds, std::cout);
}

CableBenchmarkResult run_cable_benchmark(int segments, double seconds, std::ostream& out,
                                         const CableBenchmarkOptions& options) {
  if (segments < 1) throw core::InputError("--nodes: expected at least 1 segment");
  if (!(seconds > 0)) throw core::InputError("--seconds: expected a positive number");
  if (!(options.settle_s >= 0 && std::isfinite(options.settle_s)))
    throw core::InputError("--settle: expected a non-negative duration in seconds");
  CableParams p;
  CableSection rope;  // a 14 mm polysteel-like pot rope
  rope.segments = segments;
  rope.segment_length_m = 100.0 / segments;
  rope.mass_per_length_kg_m = 0.2;
  rope.diameter_m = 0.014;
  rope.axial_stiffness_n = 2.0e5;
  rope.internal_damping_n_s = 2.0e2;
  rope.bending_stiffness_n_m2 = options.bending_stiffness_n_m2;
  p.sections = {rope};
  p.point_masses = {PointMass{segments, 40.0, 0.01, 0.5, 1.2, 1.0}};  // a pot at the bottom
  p.top_end = EndKind::kFixed;
  p.bottom_end = EndKind::kFree;
  p.top_position_m = {0, 0, 2.0};
  p.bottom_position_m = {0, 0, -98.0};
  auto sea = std::make_shared<RegularWave>(1.5, 8.0);
  // One system per run: each block sees the handed-over state first, with no per-time
  // workspace (the water at the nodes, CableBlock::load_implicit_nodes) left from another run.
  const auto make_system = [&] {
    auto made = std::make_unique<core::System>();
    made->add(std::make_unique<CableBlock>("cable", p, sea));
    made->finalize();
    return made;
  };
  const auto timed_system = make_system();
  core::System& sys = *timed_system;
  core::IntegratorSettings s;
  s.method = options.method;
  s.block_stage_solvers = options.block_stage_solvers;
  s.deduce_implicit_rhs = options.deduce_implicit_rhs;
  s.jacobian_refresh_iteration = options.jacobian_refresh_iteration;
  const bool adaptive = !s.fixed_step();
  const bool cvode = s.method == "cvode_bdf";
  if (adaptive && !s.imex() && !cvode)
    throw core::InputError(
        "--method: expected a fixed-step method, an adaptive IMEX one or "
        "cvode_bdf");
  // Fixed step: the tolerances are the Newton iteration's only; adaptive: the error test's too,
  // with the node velocities' absolute tolerance apart from the positions'.
  s.relative_tolerance = options.relative_tolerance > 0 ? options.relative_tolerance
                         : adaptive                     ? kAdaptiveRelativeTolerance
                                                        : kFixedRelativeTolerance;
  s.absolute_tolerance = options.absolute_tolerance > 0 ? options.absolute_tolerance
                         : adaptive                     ? kAdaptiveAbsoluteTolerance
                                                        : kFixedAbsoluteTolerance;
  const double atol_velocity = options.velocity_absolute_tolerance > 0
                                   ? options.velocity_absolute_tolerance
                                   : kAdaptiveVelocityTolerance;
  if (adaptive) {
    // States: top_segment_length, then [x y z vx vy vz] per node, then hauled_mass
    // (gear/cable_block.hpp).
    s.absolute_tolerances.assign(sys.state_size(), s.absolute_tolerance);
    for (std::size_t i = 1; i + 1 < sys.state_size(); ++i)
      if ((i - 1) % 6 >= 3) s.absolute_tolerances[i] = atol_velocity;
  }
  // CVODE: the Newton matrix from the cable's implicit part, solved by the cable's own
  // block-tridiagonal solver; BDF at most of order 2 (core::IntegratorSettings::max_order).
  s.cvode_implicit_jacobian = cvode;
  s.max_order = cvode ? (options.max_order > 0 ? options.max_order : kDefaultBdfMaxOrder) : 0;
  std::string reason;
  const double limit = sys.stable_step_limit(&reason, s.imex() || cvode);
  if (adaptive) {
    // The initial step (0: ARKODE's estimate) and the largest: 0.9 x the explicit part's
    // stable step, which the error estimate only finds by rejecting steps.
    s.step_s = options.step_s;
    s.max_step_s = options.max_step_s > 0 ? options.max_step_s : cvode ? 0.0 : 0.9 * limit;
    if (!cvode && s.max_step_s > limit)
      throw core::InputError("--max-step: " + std::to_string(s.max_step_s) +
                             " s exceeds the stable step " + std::to_string(limit) + " s (" +
                             reason + ")");
  } else {
    s.step_s = options.step_s > 0 ? options.step_s
               : s.imex()         ? std::min(0.9 * limit, kDefaultImexStep_s)
                                  : 0.9 * limit;
    if (s.step_s > limit)
      throw core::InputError("--step: " + std::to_string(s.step_s) + " s exceeds the stable step " +
                             std::to_string(limit) + " s (" + reason + ")");
  }
  // The settling phase (untimed): from the straight, unstretched line at t = 0 for settle_s
  // with the reference's method (below) at the adaptive runs' reference step, so the settled
  // state is the same whatever the timed method. Its end state and time are where the timed
  // run and the reference start.
  std::vector<double> x0(sys.state_size());
  sys.initial_state(x0);
  double t0 = 0.0;
  long settle_steps = 0;
  core::IntegratorSettings ss = reference_settings(
      s, "imex_ark324",
      std::min(0.9 * sys.stable_step_limit(nullptr, true), kDefaultImexStep_s) / 8);
  ss.block_stage_solvers = true;
  if (options.settle_s > 0) {
    const auto settle_system = make_system();
    RunOutcome settled = run_once(*settle_system, ss, 0.0, std::move(x0), options.settle_s);
    t0 = settled.t;
    settle_steps = settled.steps;
    x0 = std::move(settled.x);
  }
  const RunOutcome run = run_once(sys, s, t0, x0, seconds);
  CableBenchmarkResult r;
  r.segments = segments;
  r.nodes = segments + 1;
  r.steps = run.steps;
  r.method = s.method;
  r.step_s = s.step_s;
  r.settle_s = t0;
  r.settle_steps = settle_steps;
  r.simulated_s = run.t - t0;
  r.wall_s = run.wall;
  r.node_steps_per_s = static_cast<double>(r.nodes) * static_cast<double>(run.steps) / run.wall;
  r.real_time_factor = r.simulated_s / run.wall;
  r.newton_per_step = static_cast<double>(run.stats.newton_iterations) /
                      static_cast<double>(std::max(1L, run.stats.steps));
  r.newton_failures = run.stats.newton_failures;
  r.linear_setups = run.stats.linear_setups;
  r.tension_rms = rms(run.tension);
  r.tension = run.tension;
  out << "cable: " << segments << " segments, " << r.nodes << " nodes, EI "
      << options.bending_stiffness_n_m2 << " N m^2, " << s.method;
  if (cvode) out << " (max order " << s.max_order << ")";
  if (adaptive)
    out << " rtol " << s.relative_tolerance << " atol " << s.absolute_tolerance << " (velocities "
        << atol_velocity << ") max step " << s.max_step_s << " s";
  else
    out << " step " << s.step_s << " s";
  out << " (stable step " << limit << " s: " << reason << "), " << run.steps << " steps";
  if (adaptive)
    out << " (mean " << r.simulated_s / static_cast<double>(std::max(1L, run.steps)) << " s)";
  if (t0 > 0)
    out << ", timed from t = " << t0 << " s: settled " << options.settle_s << " s untimed ("
        << ss.method << " step " << ss.step_s << " s, " << settle_steps << " steps)";
  else
    out << ", not settled (from the straight, unstretched line at t = 0)";
  out << "\n";
  out << "node-steps/s: " << r.node_steps_per_s << "\n";
  out << "real-time factor: " << r.real_time_factor << "\n";
  if (s.imex() || cvode)
    out << "newton iterations per step: " << r.newton_per_step << " (" << r.linear_setups
        << " Jacobian setups, " << r.newton_failures << " convergence failures, "
        << (s.block_stage_solvers && sys.block(0).provides_implicit_solver()
                ? "block stage solvers"
                : "difference-quotient band")
        << ")\n";
  if (adaptive) out << "error test failures: " << run.stats.error_test_failures << "\n";
  out << "right-hand-side evaluations per step (explicit + implicit): "
      << static_cast<double>(run.stats.rhs_evaluations) /
             static_cast<double>(std::max(1L, run.stats.steps))
      << "\n";
  if (options.reference) {
    // Independent of the run's own method and tolerances: imex_ark324 at a fixed step of 1/8 of
    // the fixed step (adaptive runs: of kDefaultImexStep_s) with tight Newton tolerances.
    // From the same settled state and time as the timed run, on a system of its own.
    const core::IntegratorSettings sr =
        reference_settings(s, adaptive ? "imex_ark324" : s.method,
                           (adaptive ? std::min(0.9 * limit, kDefaultImexStep_s) : s.step_s) / 8);
    r.reference_step_s = sr.step_s;
    const auto reference_system = make_system();
    const RunOutcome ref = run_once(*reference_system, sr, t0, x0, seconds);
    r.reference_tension_rms = rms(ref.tension);
    r.reference_tension = ref.tension;
    r.rms_relative_error =
        std::abs(r.tension_rms - r.reference_tension_rms) / r.reference_tension_rms;
    const std::size_t m = std::min(ref.tension.size(), run.tension.size());
    for (std::size_t k = 0; k < m; ++k)
      if (const double e = std::abs(run.tension[k] - ref.tension[k]) / r.reference_tension_rms;
          e > r.max_relative_error) {
        r.max_relative_error = e;
        r.max_error_time_s = t0 + static_cast<double>(k + 1) * kSampleInterval_s;
      }
    out << "top tension rms: " << r.tension_rms << " N, reference (" << sr.method << " step "
        << sr.step_s << " s, Newton tolerances 1e-9/1e-11): " << r.reference_tension_rms
        << " N, rms error " << r.rms_relative_error << ", max error " << r.max_relative_error
        << " of the rms (at t = " << r.max_error_time_s << " s)\n";
  }
  return r;
}

}  // namespace icesim::gear
