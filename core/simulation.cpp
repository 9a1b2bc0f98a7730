#include "core/simulation.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

#include "core/errors.hpp"

namespace icesim::core {

namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// Names the first non-finite state for the divergence message.
void check_finite(const System& system, const std::vector<double>& x, double t) {
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (std::isfinite(x[i])) continue;
    for (std::size_t b = 0; b < system.block_count(); ++b) {
      const std::size_t o = system.state_offset(b);
      const Block& blk = system.block(b);
      if (i < o || i >= o + blk.state_size()) continue;
      for (const auto& s : blk.state_segments()) {
        if (i - o >= s.offset && i - o < s.offset + s.size)
          throw RunError("the run diverged at t = " + fmt(t) + " s: state " + blk.name() + "." +
                         s.name + "[" + std::to_string(i - o - s.offset) +
                         "] is not finite (try a smaller step or check the parameters)");
      }
    }
    throw RunError("the run diverged at t = " + fmt(t) + " s");
  }
}

}  // namespace

void check_stable_step(const System& system, const IntegratorSettings& s) {
  if (!s.fixed_step()) return;
  std::string reason;
  const double limit = system.stable_step_limit(&reason, s.imex());
  if (s.step_s > limit)
    throw InputError("simulation.integrator.step: " + fmt(s.step_s) +
                     " s exceeds the stable step limit " + fmt(limit) + " s (" + reason +
                     "); expected a step <= " + fmt(limit) + " s");
}

RunSummary run_simulation(System& system, const SimulationSettings& settings, Recorder* recorder,
                          ProgressBar* progress) {
  const auto wall_start = std::chrono::steady_clock::now();
  check_stable_step(system, settings.integrator);
  Integrator integrator(system, settings.integrator);
  std::vector<double> x(system.state_size());
  system.initial_state(x);
  check_finite(system, x, 0.0);
  integrator.start(0.0, x);

  const double duration = settings.duration_s;
  const double dt_out = settings.output_interval_s;
  const auto n_out = static_cast<long>(std::floor(duration / dt_out + 1e-9));
  const bool events = system.has_events();
  const bool commits = system.has_commit_step();
  RunSummary summary;

  auto sample = [&](double t) {
    system.evaluate_outputs(t, x);
    for (std::size_t b = 0; b < system.block_count(); ++b)
      for (double v : system.outputs_of(b))
        if (!std::isfinite(v))
          throw RunError("the run diverged at t = " + fmt(t) + " s: an output of block '" +
                         system.block(b).name() + "' is not finite");
    if (recorder) recorder->sample(t, system, x);
  };
  sample(0.0);

  double t = 0.0;
  long k = 1;  // index of the next output time
  while (k <= n_out) {
    const double t_next = static_cast<double>(k) * dt_out;
    const double t_prev = t;
    t = integrator.step(t_next, x);
    check_finite(system, x, t);
    if (commits) system.commit_step(t, t_prev, t - t_prev, x);
    if (events) {
      bool changed = false, resized = false;
      const EventResult r = system.after_step(t, t_prev, t - t_prev, x, changed, resized);
      if (changed) {
        check_finite(system, x, t);
        integrator.start(t, x);
      }
      if (r.stop) {
        summary.stopped_early = true;
        summary.stop_message = r.message;
      }
    }
    if (std::abs(t - t_next) <= 1e-9 * std::max(1.0, t_next)) {
      t = t_next;
      sample(t);
      ++k;
    }
    if (progress) progress->update(t);
    if (summary.stopped_early) break;
  }
  if (progress) progress->finish();
  summary.end_time_s = t;
  summary.stats = integrator.stats();
  summary.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return summary;
}

}  // namespace icesim::core
