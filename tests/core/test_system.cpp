// The system builder: wiring checks, feedthrough ordering, summed wrench inputs, and events that
// change the size of the state vector and restart the integrator.
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.hpp"
#include "core/simulation.hpp"
#include "core/system.hpp"

namespace icesim {
namespace {

// Emits a constant wrench; optionally feedthrough of a scalar input into its output.
class Source final : public core::Block {
 public:
  Source(std::string name, double fx, bool feedthrough) : Block(std::move(name)), fx_(fx) {
    in_ = declare_input("gain", core::PortType::kScalar, "1", /*required=*/false);
    out_ = declare_output("wrench", core::PortType::kWrench, "", feedthrough);
    value_ = declare_output("value", core::PortType::kScalar, "1", feedthrough);
  }
  void initial_state(core::StateView) const override {}
  void outputs(const core::StepContext& c, core::ConstStateView,
               core::OutputView y) const override {
    const double g = 1.0 + c.input_scalar(in_);
    y.set(out_, core::Wrench{core::Vec3(fx_ * g, 0, 0), core::Vec3::Zero()});
    y.set(value_, fx_ * g);
  }
  void derivatives(const core::StepContext&, core::ConstStateView, core::StateView) const override {
  }
  double fx_;
  core::InputId in_;
  core::OutputId out_, value_;
};

// Integrates the x-force it receives: dx/dt = F_x.
class Sink final : public core::Block {
 public:
  explicit Sink(std::string name) : Block(std::move(name)) {
    x_ = declare_state("x", 1, "N s");
    in_ = declare_input("wrench", core::PortType::kWrench);
  }
  void initial_state(core::StateView x) const override { x[x_][0] = 0; }
  void derivatives(const core::StepContext& c, core::ConstStateView,
                   core::StateView dx) const override {
    dx[x_][0] = c.input_wrench(in_).force.x();
  }
  core::StateId x_;
  core::InputId in_;
};

TEST(System, SumsWrenchInputsAndOrdersFeedthrough) {
  core::System sys;
  // b reads a's value through feedthrough: b must be evaluated after a although added first.
  sys.add(std::make_unique<Source>("b", 2.0, true));
  sys.add(std::make_unique<Source>("a", 3.0, false));
  sys.add(std::make_unique<Sink>("sink"));
  sys.connect("a.value", "b.gain");
  sys.connect("a.wrench", "sink.wrench");
  sys.connect("b.wrench", "sink.wrench");
  sys.finalize();
  std::vector<double> x(sys.state_size()), dx(sys.state_size());
  sys.initial_state(x);
  sys.evaluate(0, 0, 0.1, x, dx);
  // a: 3; b: 2 * (1 + 3) = 8; the sink sees 11.
  EXPECT_DOUBLE_EQ(dx[0], 11.0);
}

TEST(System, RefusesBadWiring) {
  {
    core::System sys;
    sys.add(std::make_unique<Sink>("sink"));
    EXPECT_THROW(sys.finalize(), core::InputError);  // required input unconnected
  }
  {
    core::System sys;
    sys.add(std::make_unique<Source>("a", 1, true));
    sys.add(std::make_unique<Source>("b", 1, true));
    sys.connect("a.value", "b.gain");
    sys.connect("b.value", "a.gain");
    try {
      sys.finalize();
      FAIL() << "algebraic loop accepted";
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("algebraic loop"), std::string::npos);
    }
  }
  {
    core::System sys;
    sys.add(std::make_unique<Source>("a", 1, false));
    sys.add(std::make_unique<Source>("b", 1, false));
    sys.connect("a.value", "b.gain");
    sys.connect("a.value", "b.gain");
    EXPECT_THROW(sys.finalize(), core::InputError);  // two sources into a scalar
  }
}

// A block whose state grows by one element every 0.1 s (x_k' = 1 for every element), as a winch
// paying out cable nodes would: tests resizing events and the integrator restart.
class Growing final : public core::Block {
 public:
  Growing() : Block("grow") {
    x_ = declare_state("x", 1, "1", /*recorded=*/false, /*resizable=*/true);
    n_ = declare_output("count", core::PortType::kScalar, "1");
  }
  void initial_state(core::StateView x) const override { x[x_][0] = 0; }
  void outputs(const core::StepContext&, core::ConstStateView x,
               core::OutputView y) const override {
    y.set(n_, static_cast<double>(x[x_].size()));
  }
  void derivatives(const core::StepContext&, core::ConstStateView x,
                   core::StateView dx) const override {
    for (std::size_t i = 0; i < x[x_].size(); ++i) dx[x_][i] = 1.0;
  }
  bool has_events() const override { return true; }
  core::EventResult after_step(const core::StepContext& c, core::StateBuffer& x) override {
    const auto wanted = static_cast<std::size_t>(std::floor(c.time() / 0.1 + 1e-9)) + 1;
    core::EventResult r;
    if (x[x_].size() < wanted) {
      x[x_].push_back(0.0);  // a new element starts at zero
      r.state_changed = true;
    }
    if (c.time() >= 0.95) {
      r.stop = true;
      r.message = "done";
    }
    return r;
  }
  core::StateId x_;
  core::OutputId n_;
};

TEST(System, EventsMayResizeTheStateAndRestartTheIntegrator) {
  core::System sys;
  auto* g = new Growing();
  sys.add(std::unique_ptr<core::Block>(g));
  sys.finalize();
  core::SimulationSettings s;
  s.duration_s = 2.0;
  s.output_interval_s = 0.05;
  s.integrator.method = "rk4";
  s.integrator.step_s = 0.01;
  const core::RunSummary r = core::run_simulation(sys, s, nullptr, nullptr);
  EXPECT_TRUE(r.stopped_early);
  EXPECT_EQ(r.stop_message, "grow: done");
  EXPECT_NEAR(r.end_time_s, 0.95, 1e-9);
  EXPECT_EQ(sys.state_size(), 10u);  // elements added at 0.1, 0.2, ..., 0.9
  EXPECT_GE(r.stats.restarts, 9);
}

TEST(System, RefusesAFixedStepAboveTheStableLimit) {
  class Stiff final : public core::Block {
   public:
    Stiff() : Block("spring") { s_ = declare_state("x", 1, "m"); }
    void initial_state(core::StateView x) const override { x[s_][0] = 1; }
    void derivatives(const core::StepContext&, core::ConstStateView x,
                     core::StateView dx) const override {
      dx[s_][0] = -x[s_][0];
    }
    double stable_step_limit() const override { return 1e-3; }
    std::string stable_step_reason() const override { return "contact stiffness"; }
    core::StateId s_;
  };
  core::System sys;
  sys.add(std::make_unique<Stiff>());
  sys.finalize();
  core::IntegratorSettings s;
  s.method = "rk4";
  s.step_s = 2e-3;
  try {
    core::check_stable_step(sys, s);
    FAIL() << "too large a step accepted";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "exceeds the stable step limit 0.001 s (spring: contact stiffness)"),
              std::string::npos)
        << e.what();
  }
  s.step_s = 1e-3;
  EXPECT_NO_THROW(core::check_stable_step(sys, s));
}

}  // namespace
}  // namespace icesim

namespace icesim {
namespace {

// Counts commits and checks that each sees the accepted state (x = t for dx/dt = 1).
class Committing final : public core::Block {
 public:
  Committing() : Block("commit") { x_ = declare_state("x", 1, "s"); }
  void initial_state(core::StateView x) const override { x[x_][0] = 0; }
  void derivatives(const core::StepContext&, core::ConstStateView,
                   core::StateView dx) const override {
    dx[x_][0] = 1.0;
  }
  bool has_commit_step() const override { return true; }
  void commit_step(const core::StepContext& c, core::ConstStateView x) override {
    ++commits;
    max_mismatch = std::max(max_mismatch, std::abs(x[x_][0] - c.time()));
    step_sum += c.step_size();
  }
  core::StateId x_;
  int commits = 0;
  double max_mismatch = 0, step_sum = 0;
};

}  // namespace
}  // namespace icesim

namespace icesim {
namespace {

TEST(System, CommitStepRunsOncePerAcceptedStepAtTheAcceptedState) {
  core::System sys;
  auto* b = new Committing();
  sys.add(std::unique_ptr<core::Block>(b));
  sys.finalize();
  core::SimulationSettings s;
  s.duration_s = 1.0;
  s.output_interval_s = 0.1;
  s.integrator.method = "heun";
  s.integrator.step_s = 0.01;
  core::run_simulation(sys, s, nullptr, nullptr);
  EXPECT_EQ(b->commits, 100);
  EXPECT_LT(b->max_mismatch, 1e-12);
  EXPECT_NEAR(b->step_sum, 1.0, 1e-12);
}

}  // namespace
}  // namespace icesim
