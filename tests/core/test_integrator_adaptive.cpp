// The error-controlled IMEX methods (imex_ark324_adaptive, imex_ark436_adaptive), the dense
// output (Integrator::interpolate) and CVODE with the blocks' implicit-part Newton matrix
// (IntegratorSettings::cvode_implicit_jacobian), on a stiff problem with an exact solution
// that starts with a fast transient and then turns smooth.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/block.hpp"
#include "core/errors.hpp"
#include "core/integrator.hpp"
#include "core/system.hpp"
#include "tests/verification/stiff_relaxation.hpp"

namespace icesim {
namespace {

using verification::StiffRelaxation;

constexpr double kStiffness = 1.0e4;  // 1/k = 0.1 ms; explicit methods: dt < 2.8e-4
constexpr double kEnd_s = 3.0;

struct Outcome {
  double error = 0.0;         // largest error of the non-stiff components at any step end
  double stiff_error = 0.0;   // the same of the stiff component
  double interp_error = 0.0;  // largest error of interpolate() at the steps' midpoints
  double first_step = 0.0, largest_step = 0.0;
  core::IntegratorStats stats;
};

Outcome run(const std::string& method, double tol, bool implicit_jacobian = false,
            int max_order = 0) {
  core::System sys;
  auto* b = new StiffRelaxation(kStiffness, 0.5);
  sys.add(std::unique_ptr<core::Block>(b));
  sys.finalize();
  core::IntegratorSettings s;
  s.method = method;
  s.step_s = 0.0;  // the method's own initial step
  s.relative_tolerance = tol;
  s.absolute_tolerance = tol;
  s.cvode_implicit_jacobian = implicit_jacobian;
  s.max_order = max_order;
  core::Integrator integ(sys, s);
  std::vector<double> x(sys.state_size()), xi;
  sys.initial_state(x);
  integ.start(0, x);
  Outcome r;
  double t = 0;
  while (t < kEnd_s - 1e-12) {
    const double t0 = t;
    t = integ.step(kEnd_s, x);
    const double h = t - t0;
    if (r.first_step == 0.0) r.first_step = h;
    r.largest_step = std::max(r.largest_step, h);
    integ.interpolate(t0 + 0.5 * h, xi);
    for (int i = 0; i < 3; ++i) {
      const auto u = static_cast<std::size_t>(i);
      double& e = i < 2 ? r.error : r.stiff_error;
      e = std::max(e, std::abs(x[u] - b->exact(i, t)));
      r.interp_error = std::max(r.interp_error, std::abs(xi[u] - b->exact(i, t0 + 0.5 * h)));
    }
  }
  r.stats = integ.stats();
  std::printf(
      "%s tol %.0e: error %.3e (stiff %.3e), interpolated %.3e, %ld steps (first %.2e s, largest "
      "%.3f s), "
      "%ld error-test and %ld Newton failures, %ld Newton iterations\n",
      method.c_str(), tol, r.error, r.stiff_error, r.interp_error, r.stats.steps, r.first_step,
      r.largest_step, r.stats.error_test_failures, r.stats.newton_failures,
      r.stats.newton_iterations);
  return r;
}

TEST(IntegratorAdaptive, ImexErrorFollowsTheToleranceAndStepsGrowOnceSmooth) {
  for (const std::string method : {"imex_ark324_adaptive", "imex_ark436_adaptive"}) {
    const bool four = method == "imex_ark436_adaptive";
    const Outcome loose = run(method, 1e-4), mid = run(method, 1e-6), tight = run(method, 1e-8);
    for (const auto& [r, tol] : {std::pair{&loose, 1e-4}, {&mid, 1e-6}, {&tight, 1e-8}}) {
      // The non-stiff components stay within the local tolerance over the whole run (measured
      // 0.89 tol and below).
      EXPECT_LT(r->error, 2.0 * tol) << method << " tol " << tol;
      // The stiff one carries the order reduction of stage-order-2 ESDIRKs at k h >> 1 (Kennedy
      // & Carpenter 2003 sec. 2; Hairer & Wanner 1996 sec. IV.15), which the embedded estimate
      // only partly sees: measured 30-49 tol for ark324; for ark436 2.1 and 14 tol, and 142 tol
      // at 1e-6 from one step (t = 1.71 s, h = 30 ms) whose stiff error the estimate missed.
      EXPECT_LT(r->stiff_error, (four ? 300.0 : 100.0) * tol) << method << " tol " << tol;
      // The dense output between the step ends: measured 0.5 to 3.5 x the step ends' error.
      EXPECT_LT(r->interp_error, 5.0 * std::max(r->error, r->stiff_error)) << method;
    }
    // Tolerance proportionality: both fall by at least 100x per factor 1e4 of the tolerance
    // (measured 1e3 to 2e9).
    EXPECT_GT(loose.error / tight.error, 100.0) << method;
    EXPECT_GT(loose.stiff_error / tight.stiff_error, 100.0) << method;
    // The steps resolve the transient (time scale 1e-4 s) and then grow by orders of magnitude
    // on the smooth part (time scale 1 s), with k h far beyond explicit stability (measured
    // first steps 2e-10 to 2e-6 s, largest 6 ms to 0.14 s, k h up to 1400).
    for (const Outcome* r : {&loose, &mid, &tight}) {
      EXPECT_LT(r->first_step, 1e-4) << method;
      EXPECT_GT(r->largest_step, 1000.0 * r->first_step) << method;
    }
    EXPECT_GT(loose.largest_step, 0.05) << method;
  }
}

TEST(IntegratorAdaptive, CvodeWithTheImplicitPartsNewtonMatrix) {
  // J_I leaves out the coupling dy3/dy1 = k and the rotation (explicit parts): a modified Newton
  // iteration with an inexact matrix, which must still converge and give the accuracy of the
  // dense Jacobian of the whole right-hand side (measured: 3.0e-6 against 2.1e-6).
  const Outcome dense = run("cvode_bdf", 1e-7);
  const Outcome stage = run("cvode_bdf", 1e-7, true);
  const Outcome bdf2 = run("cvode_bdf", 1e-7, true, 2);
  const double dense_error = std::max(dense.error, dense.stiff_error);
  EXPECT_LT(std::max(stage.error, stage.stiff_error), 3.0 * dense_error);
  EXPECT_LT(dense_error, 1e-5);  // BDF's global error over 3 s: measured 21 tol
  // BDF2 (max_order 2): more, smaller steps on this smooth problem, and its larger error
  // constant (measured 2.7e-5 in 967 steps against 3.0e-6 in 143).
  EXPECT_GT(bdf2.stats.steps, 2 * stage.stats.steps);
  EXPECT_LT(std::max(bdf2.error, bdf2.stiff_error), 1e-4);
  for (const Outcome* r : {&dense, &stage, &bdf2}) {
    EXPECT_GT(r->stats.newton_iterations, 0);
    // CVODE's dense output is its Nordsieck polynomial: measured as accurate as the step ends.
    EXPECT_LT(r->interp_error, 3.0 * std::max(r->error, r->stiff_error));
  }
  // The stage solver is set up only when CVODE asks (every 20 steps, after a failure or a large
  // change of gamma): fewer setups than steps.
  EXPECT_GT(stage.stats.linear_setups, 0);
  EXPECT_LT(stage.stats.linear_setups, stage.stats.steps);
}

TEST(IntegratorAdaptive, PerStateAbsoluteTolerancesMustMatchTheStateSize) {
  core::System sys;
  sys.add(std::make_unique<StiffRelaxation>(kStiffness, 0.5));
  sys.finalize();
  core::IntegratorSettings s;
  s.method = "imex_ark324_adaptive";
  s.absolute_tolerances = {1e-6, 1e-6};  // 3 states
  core::Integrator integ(sys, s);
  std::vector<double> x(sys.state_size());
  sys.initial_state(x);
  EXPECT_THROW(integ.start(0, x), core::InputError);
  // One per state: accepted, and a looser tolerance on the stiff state alone takes fewer steps.
  auto steps = [&](double atol_stiff) {
    core::IntegratorSettings v = s;
    v.relative_tolerance = 1e-12;
    v.absolute_tolerances = {1e-8, 1e-8, atol_stiff};
    core::Integrator i(sys, v);
    std::vector<double> y(sys.state_size());
    sys.initial_state(y);
    i.start(0, y);
    double t = 0;
    while (t < 0.01 - 1e-12) t = i.step(0.01, y);
    return i.stats().steps;
  };
  const long tight = steps(1e-8), loose = steps(1e-4);
  std::printf("per-state tolerances: %ld steps with the stiff state at 1e-8, %ld at 1e-4\n", tight,
              loose);
  EXPECT_LT(loose, tight);
}

}  // namespace
}  // namespace icesim
