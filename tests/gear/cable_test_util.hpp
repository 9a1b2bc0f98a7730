#pragma once
// Helpers for the cable tests: reading a named output and stepping a system.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "core/integrator.hpp"
#include "core/system.hpp"

namespace icesim::gear::testing {

inline std::span<const double> output(const core::System& sys, std::size_t block,
                                      const std::string& name) {
  for (const auto& p : sys.block(block).output_ports())
    if (p.name == name) return sys.outputs_of(block).subspan(p.offset, p.width);
  ADD_FAILURE() << "no output " << name;
  return {};
}

// Runs to t_end with a fixed-step method through the framework, applying after_step events
// like core::run_simulation does; `each` is called after every accepted step (outputs
// evaluated). The step must respect the stable step the method is limited by.
template <class F>
void run_fixed(core::System& sys, std::vector<double>& x, const std::string& method, double dt,
               double t_end, F&& each) {
  core::IntegratorSettings s;
  s.method = method;
  s.step_s = dt;
  std::string reason;
  ASSERT_LE(dt, sys.stable_step_limit(&reason, s.imex())) << reason;
  core::Integrator integ(sys, s);
  integ.start(0.0, x);
  double t = 0.0;
  while (t < t_end - 1e-12) {
    const double t_prev = t;
    t = integ.step(t_end, x);
    if (sys.has_events()) {
      bool changed = false, resized = false;
      sys.after_step(t, t_prev, t - t_prev, x, changed, resized);
      if (changed) integ.start(t, x);
    }
    sys.evaluate_outputs(t, x);
    each(t);
  }
}

template <class F>
void run_rk4(core::System& sys, std::vector<double>& x, double dt, double t_end, F&& each) {
  run_fixed(sys, x, "rk4", dt, t_end, std::forward<F>(each));
}

}  // namespace icesim::gear::testing
