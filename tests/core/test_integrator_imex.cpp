// The IMEX methods: the split (explicit = derivatives() minus the implicit part) reaches the
// methods' theoretical order on a stiff problem with an exact solution, far beyond the explicit
// stability limit, and blocks without an implicit part ride along explicitly.
#include <gtest/gtest.h>

#include <cmath>

#include "core/block.hpp"
#include "core/integrator.hpp"
#include "core/system.hpp"
#include "tests/verification/stiff_relaxation.hpp"

namespace icesim {
namespace {

// The rotation-driven stiff relaxation of tests/verification/stiff_relaxation.hpp, started on
// its slow manifold (no transient): y1 = cos t, y2 = sin t, y3 = (k^2 cos t + k sin t) / (k^2 + 1).
using verification::StiffRelaxation;

// y' = -y, explicit only: its rows of the Newton matrix are identity.
class Decay final : public core::Block {
 public:
  Decay() : Block("decay") { y_ = declare_state("y", 1, "1"); }
  void initial_state(core::StateView x) const override { x[y_][0] = 1.0; }
  void derivatives(const core::StepContext&, core::ConstStateView x,
                   core::StateView dx) const override {
    dx[y_][0] = -x[y_][0];
  }

 private:
  core::StateId y_;
};

// Largest error at T = 2 of the non-stiff components (stiff = false) or of the stiff one.
// deduce: IntegratorSettings::deduce_implicit_rhs; evaluations: the right-hand-side evaluations
// (explicit + implicit) per step, if not null.
double imex_error(const std::string& method, double dt, double k, bool stiff_component,
                  bool deduce = false, double* evaluations = nullptr) {
  core::System sys;
  auto* stiff = new StiffRelaxation(k);
  sys.add(std::unique_ptr<core::Block>(stiff));
  sys.add(std::make_unique<Decay>());
  sys.finalize();
  core::IntegratorSettings s;
  s.method = method;
  s.step_s = dt;
  s.relative_tolerance = 1e-12;  // Newton convergence far below the truncation error
  s.absolute_tolerance = 1e-14;
  s.deduce_implicit_rhs = deduce;
  core::Integrator integ(sys, s);
  std::vector<double> x(sys.state_size());
  sys.initial_state(x);
  integ.start(0, x);
  const double T = 2.0;
  double t = 0;
  while (t < T - 1e-12) t = integ.step(T, x);
  if (evaluations)
    *evaluations = static_cast<double>(integ.stats().rhs_evaluations) /
                   static_cast<double>(integ.stats().steps);
  if (stiff_component) return std::abs(x[2] - stiff->exact(2, T));
  double e = std::abs(x[3] - std::exp(-T));
  for (int i = 0; i < 2; ++i)
    e = std::max(e, std::abs(x[static_cast<std::size_t>(i)] - stiff->exact(i, T)));
  return e;
}

TEST(IntegratorImex, StiffRelaxationConvergesAtTheMethodsOrder) {
  // k dt = 1e3 at the largest step: an explicit method would need dt < ~2.8e-4.
  const double k = 1.0e4;
  for (const auto& [method, order] :
       std::vector<std::pair<std::string, int>>{{"imex_ark324", 3}, {"imex_ark436", 4}}) {
    double e[2][3], o[2][2];
    for (int st = 0; st < 2; ++st) {
      for (int m = 0; m < 3; ++m) e[st][m] = imex_error(method, 0.1 / (1 << m), k, st == 1);
      for (int m = 0; m < 2; ++m) o[st][m] = std::log2(e[st][m] / e[st][m + 1]);
      std::printf("%s, %s components: errors %.3e %.3e %.3e, observed orders %.3f %.3f\n",
                  method.c_str(), st ? "stiff" : "non-stiff", e[st][0], e[st][1], e[st][2],
                  o[st][0], o[st][1]);
    }
    // The non-stiff components converge at the pair's order (measured 3.01 and 4.01).
    EXPECT_NEAR(o[0][0], order, 0.15) << method;
    EXPECT_NEAR(o[0][1], order, 0.15) << method;
    // The stiff component shows the order reduction of stage-order-2 ESDIRKs at k dt >> 1
    // (Kennedy & Carpenter 2003 sec. 2; Hairer & Wanner 1996 sec. IV.15, Prothero-Robinson):
    // measured order 1.96 for ark324, and for ark436 an error that stalls at ~1e-7. Bounded
    // here: second order for ark324 and a small error for both.
    if (order == 3) {
      EXPECT_GT(o[1][1], 1.8) << method;
    }
    EXPECT_LT(e[1][2], 1e-4) << method;
  }
}

TEST(IntegratorImex, DeducedStageDerivativesKeepTheResultsWithFewerEvaluations) {
  // f_I(z_i) = (z_i - a_i) / (h gamma) from the Newton solution instead of one more evaluation
  // per implicit stage: 3 fewer per step for ark324 (3 implicit stages), 5 for ark436.
  const double k = 1.0e4;
  for (const auto& [method, stages] :
       std::vector<std::pair<std::string, int>>{{"imex_ark324", 3}, {"imex_ark436", 5}}) {
    for (int st = 0; st < 2; ++st) {
      double ev = 0.0, ev_deduced = 0.0;
      const double e = imex_error(method, 0.05, k, st == 1, false, &ev);
      const double ed = imex_error(method, 0.05, k, st == 1, true, &ev_deduced);
      std::printf("%s, %s: error %.6e evaluating, %.6e deduced; %.2f vs %.2f evaluations/step\n",
                  method.c_str(), st ? "stiff" : "non-stiff", e, ed, ev, ev_deduced);
      // The stage derivatives differ by the Newton residual (tolerances 1e-12 / 1e-14), far
      // below the truncation error (3e-6 to 2.5e-4 here): the errors agree to 1e-4 of their size
      // (measured: identical to 7 digits, 4e-6 apart for ark436's stiff component).
      EXPECT_NEAR(ed, e, 1e-4 * e) << method;
      EXPECT_NEAR(ev - ev_deduced, stages, 1e-9) << method;
    }
  }
}

// y' = -k y^3, all implicit: y = 1 / sqrt(1 + 2 k t). At k h >> 1 the stage value is far below
// the predicted one and the derivative 3 k y^2 changes by orders of magnitude in between.
class StiffCubic final : public core::Block {
 public:
  explicit StiffCubic(double k) : Block("cubic"), k_(k) { y_ = declare_state("y", 1, "1"); }
  void initial_state(core::StateView x) const override { x[y_][0] = 1.0; }
  void derivatives(const core::StepContext&, core::ConstStateView x,
                   core::StateView dx) const override {
    const double y = x[y_][0];
    dx[y_][0] = -k_ * y * y * y;
  }
  bool has_implicit_part() const override { return true; }
  void implicit_derivatives(double, core::ConstStateView x, core::StateView dx) const override {
    const double y = x[y_][0];
    dx[y_][0] = -k_ * y * y * y;
  }
  std::size_t implicit_bandwidth() const override { return 0; }

 private:
  double k_;
  core::StateId y_;
};

TEST(IntegratorImex, JacobianRefreshRescuesSlowNewtonIterations) {
  const double k = 1.0e4, T = 0.2;
  auto run = [&](int refresh, core::IntegratorStats& stats) {
    core::System sys;
    sys.add(std::make_unique<StiffCubic>(k));
    sys.finalize();
    core::IntegratorSettings s;
    s.method = "imex_ark324";
    s.step_s = 0.01;
    s.relative_tolerance = 1e-8;
    s.absolute_tolerance = 1e-10;
    s.jacobian_refresh_iteration = refresh;
    core::Integrator integ(sys, s);
    std::vector<double> x(sys.state_size());
    sys.initial_state(x);
    integ.start(0, x);
    double t = 0;
    while (t < T - 1e-12) t = integ.step(T, x);
    stats = integ.stats();
    return x[0];
  };
  core::IntegratorStats plain, refreshed;
  const double y_plain = run(0, plain), y_refreshed = run(3, refreshed);
  const double exact = 1.0 / std::sqrt(1.0 + 2.0 * k * T);
  std::printf(
      "y(T) %.9f plain (%ld steps, %ld Newton, %ld failures), %.9f refreshed (%ld, %ld, "
      "%ld), exact %.9f\n",
      y_plain, plain.steps, plain.newton_iterations, plain.newton_failures, y_refreshed,
      refreshed.steps, refreshed.newton_iterations, refreshed.newton_failures, exact);
  // Measured: 926 Newton iterations and 9 failures (step halvings) without, 475 and 7 with the
  // refresh before each stage's 3rd solve.
  EXPECT_LT(refreshed.newton_failures, plain.newton_failures);
  EXPECT_LT(refreshed.newton_iterations, 0.7 * static_cast<double>(plain.newton_iterations));
  // Both solve the same stage equations (to the Newton tolerance); they differ only through
  // their step-halving histories: 1.6e-4 from the exact value, 2e-5 apart (bounds 1e-3, 1e-4).
  EXPECT_NEAR(y_refreshed, exact, 1e-3 * exact);
  EXPECT_NEAR(y_plain, exact, 1e-3 * exact);
  EXPECT_NEAR(y_refreshed, y_plain, 1e-4 * exact);
}

TEST(IntegratorImex, SplitSumsToTheFullRightHandSide) {
  core::System sys;
  sys.add(std::make_unique<StiffRelaxation>(50.0));
  sys.add(std::make_unique<Decay>());
  sys.finalize();
  const std::vector<double> x = {0.3, -0.7, 0.9, 0.4};
  std::vector<double> f(4), fe(4), fi(4);
  sys.evaluate(0.5, 0.5, 0.1, x, f);
  sys.evaluate_explicit(0.5, 0.5, 0.1, x, fe);
  sys.evaluate_implicit(0.5, x, fi);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(fe[i] + fi[i], f[i]) << i;
  EXPECT_EQ(fi[0], 0.0);
  EXPECT_EQ(fi[3], 0.0);  // the block without an implicit part
  EXPECT_EQ(sys.implicit_bandwidth(), 2u);
  EXPECT_TRUE(sys.has_implicit_part());
}

}  // namespace
}  // namespace icesim
