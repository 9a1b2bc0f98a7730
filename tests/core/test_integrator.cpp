// The SUNDIALS adapter: every method reaches its theoretical order; adaptive methods meet their
// tolerance; failures in the right-hand side surface as errors.
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.hpp"
#include "core/integrator.hpp"
#include "core/system.hpp"
#include "verification/harmonic_oscillator.hpp"

namespace icesim {
namespace {

double final_error(const std::string& method, double dt) {
  core::System sys;
  auto* osc = new verification::HarmonicOscillator(2.0, 1.0, 0.5);
  sys.add(std::unique_ptr<core::Block>(osc));
  sys.finalize();
  core::IntegratorSettings s;
  s.method = method;
  s.step_s = dt;
  core::Integrator integ(sys, s);
  std::vector<double> x(2);
  sys.initial_state(x);
  integ.start(0, x);
  const double T = 2.0;
  double t = 0;
  while (t < T - 1e-12) t = integ.step(T, x);
  return std::abs(x[0] - osc->exact(T));
}

TEST(Integrator, FixedStepMethodsShowTheirTheoreticalOrder) {
  for (const auto& [method, order] : std::vector<std::pair<std::string, int>>{
           {"euler", 1}, {"heun", 2}, {"rk3", 3}, {"rk4", 4}}) {
    // Steps small enough for the asymptotic regime, large enough to stay above round-off.
    const double dt = order == 1 ? 1e-3 : (order == 4 ? 2e-2 : 1e-2);
    const double e1 = final_error(method, dt);
    const double e2 = final_error(method, dt / 2);
    const double observed = std::log2(e1 / e2);
    EXPECT_NEAR(observed, order, 0.15) << method << ": errors " << e1 << ", " << e2;
  }
}

TEST(Integrator, AdaptiveMethodsMeetTheirTolerance) {
  for (const std::string method : {"dopri5", "verner6", "fehlberg8", "cvode_bdf", "cvode_adams"}) {
    core::System sys;
    auto* osc = new verification::HarmonicOscillator(2.0, 1.0, 0.5);
    sys.add(std::unique_ptr<core::Block>(osc));
    sys.finalize();
    core::IntegratorSettings s;
    s.method = method;
    s.step_s = 0;
    s.relative_tolerance = 1e-9;
    s.absolute_tolerance = 1e-11;
    core::Integrator integ(sys, s);
    std::vector<double> x(2);
    sys.initial_state(x);
    integ.start(0, x);
    double t = 0;
    while (t < 10.0 - 1e-12) t = integ.step(10.0, x);
    // Global error grows over ~3 periods; 1e-6 is three orders above the local tolerance.
    EXPECT_NEAR(x[0], osc->exact(10.0), 1e-6) << method;
    EXPECT_GT(integ.stats().steps, 0);
  }
}

class Throwing final : public core::Block {
 public:
  Throwing() : Block("bad") { s_ = declare_state("x", 1, "1"); }
  void initial_state(core::StateView x) const override { x[s_][0] = 1; }
  void derivatives(const core::StepContext& c, core::ConstStateView,
                   core::StateView dx) const override {
    if (c.time() > 0.5) throw core::RunError("model failure inside the right-hand side");
    dx[s_][0] = 1;
  }
  core::StateId s_;
};

TEST(Integrator, ErrorsInTheRightHandSideAreRethrown) {
  core::System sys;
  sys.add(std::make_unique<Throwing>());
  sys.finalize();
  core::IntegratorSettings s;
  s.method = "rk4";
  s.step_s = 0.1;
  core::Integrator integ(sys, s);
  std::vector<double> x(1);
  sys.initial_state(x);
  integ.start(0, x);
  double t = 0;
  EXPECT_THROW(
      {
        while (t < 1.0) t = integ.step(1.0, x);
      },
      core::RunError);
}

TEST(Integrator, UnknownMethodIsAnInputError) {
  core::System sys;
  sys.add(std::make_unique<Throwing>());
  sys.finalize();
  core::IntegratorSettings s;
  s.method = "rk7";
  EXPECT_THROW(core::Integrator(sys, s), core::InputError);
}

}  // namespace
}  // namespace icesim
