#pragma once
// Verification problem: the undamped harmonic oscillator x'' = -w^2 x, exact solution
// x = x0 cos(w t) + (v0 / w) sin(w t). A test-only block, used for convergence orders.
#include <cmath>

#include "core/block.hpp"

namespace icesim::verification {

class HarmonicOscillator final : public core::Block {
 public:
  HarmonicOscillator(double omega, double x0, double v0)
      : Block("oscillator"), omega_(omega), x0_(x0), v0_(v0) {
    state_ = declare_state("xv", 2, "m");
  }
  void initial_state(core::StateView x) const override {
    x[state_][0] = x0_;
    x[state_][1] = v0_;
  }
  void derivatives(const core::StepContext&, core::ConstStateView x,
                   core::StateView dx) const override {
    dx[state_][0] = x[state_][1];
    dx[state_][1] = -omega_ * omega_ * x[state_][0];
  }
  double exact(double t) const {
    return x0_ * std::cos(omega_ * t) + v0_ / omega_ * std::sin(omega_ * t);
  }

 private:
  double omega_, x0_, v0_;
  core::StateId state_;
};

}  // namespace icesim::verification
