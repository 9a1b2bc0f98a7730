#pragma once
// Runs a system with the project's integrator and calls back after every accepted step (with
// events applied), for the vessel tests.
#include <functional>
#include <vector>

#include "core/integrator.hpp"
#include "core/system.hpp"

namespace icesim::vessel::testing {

inline void run_system(core::System& sys, const core::IntegratorSettings& s, double duration,
                       const std::function<void(double, const std::vector<double>&)>& on_step) {
  core::Integrator integ(sys, s);
  std::vector<double> x(sys.state_size());
  sys.initial_state(x);
  integ.start(0.0, x);
  double t = 0.0;
  on_step(t, x);
  while (t < duration - 1e-12) {
    const double t_prev = t;
    t = integ.step(duration, x);
    bool changed = false, resized = false;
    sys.after_step(t, t_prev, t - t_prev, x, changed, resized);
    if (changed) integ.start(t, x);
    on_step(t, x);
  }
}

inline core::IntegratorSettings rk4(double dt) {
  core::IntegratorSettings s;
  s.method = "rk4";
  s.step_s = dt;
  return s;
}

}  // namespace icesim::vessel::testing
