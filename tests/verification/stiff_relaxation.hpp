#pragma once
// A stiff problem with an exact solution for the implicit and IMEX integrators
// (tests/core/test_integrator_imex.cpp, tests/core/test_integrator_adaptive.cpp).
#include <cmath>
#include <cstddef>

#include "core/block.hpp"

namespace icesim::verification {

// A rotation y1' = -y2, y2' = y1 (explicit) driving a stiff relaxation y3' = -k (y3 - y1)
// (implicit), started off its slow manifold by d: y3 = (k^2 cos t + k sin t) / (k^2 + 1)
// + d e^{-kt} (the forced linear ODE's particular solution plus the homogeneous one; the
// Prothero-Robinson type of test, Hairer & Wanner 1996 sec. IV.15). The transient lasts ~1/k,
// then everything varies on the time scale 1.
class StiffRelaxation final : public core::Block {
 public:
  // d = 0: on the slow manifold from the start (no transient).
  explicit StiffRelaxation(double k, double d = 0.0) : Block("stiff"), k_(k), d_(d) {
    y_ = declare_state("y", 3, "1");
  }
  void initial_state(core::StateView x) const override {
    for (int i = 0; i < 3; ++i) x[y_][static_cast<std::size_t>(i)] = exact(i, 0.0);
  }
  void derivatives(const core::StepContext&, core::ConstStateView x,
                   core::StateView dx) const override {
    const auto y = x[y_];
    dx[y_][0] = -y[1];
    dx[y_][1] = y[0];
    dx[y_][2] = -k_ * (y[2] - y[0]);
  }
  bool has_implicit_part() const override { return true; }
  void implicit_derivatives(double, core::ConstStateView x, core::StateView dx) const override {
    const auto y = x[y_];
    dx[y_][0] = 0.0;
    dx[y_][1] = 0.0;
    dx[y_][2] = -k_ * (y[2] - y[0]);
  }
  std::size_t implicit_bandwidth() const override { return 2; }
  double exact(int i, double t) const {
    if (i == 0) return std::cos(t);
    if (i == 1) return std::sin(t);
    return (k_ * k_ * std::cos(t) + k_ * std::sin(t)) / (k_ * k_ + 1.0) + d_ * std::exp(-k_ * t);
  }

 private:
  double k_, d_;
  core::StateId y_;
};

}  // namespace icesim::verification
