// The cable benchmark's untimed settling phase (gear/cable_benchmark.hpp, settle_s): the timed
// run and the reference start from the settled state and time.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "core/errors.hpp"
#include "gear/cable_benchmark.hpp"

namespace icesim::gear {
namespace {

// The fixed-step imex_ark324 at 50 ms has as its reference imex_ark324 at 6.25 ms with the tight
// Newton tolerances: the settling phase's own settings. So the reference after settling 0.5 s
// continues the settling run, and its samples must be those of one unsettled reference run of
// 1 s at t = 0.6 ... 1.0 s. A state or a time (the waves' phase) handed over wrongly moves them
// (measured: the reference started at t = 0 with the settled state, by 0.09-1.1 %; both runs
// from the straight line at t = 0.5 s, by 16-88 %).
TEST(CableBenchmarkSettle, ReferenceAfterSettlingContinuesTheUnsettledReference) {
  std::ostringstream quiet;
  CableBenchmarkOptions o;
  o.method = "imex_ark324";
  o.step_s = 0.05;
  o.settle_s = 0.0;
  const CableBenchmarkResult whole = run_cable_benchmark(10, 1.0, quiet, o);
  o.settle_s = 0.5;
  const CableBenchmarkResult settled = run_cable_benchmark(10, 0.5, quiet, o);
  EXPECT_NEAR(settled.settle_s, 0.5, 1e-12);
  EXPECT_NEAR(settled.simulated_s, 0.5, 1e-12);
  EXPECT_GT(settled.settle_steps, 0);
  ASSERT_EQ(whole.reference_tension.size(), 10u);
  ASSERT_EQ(settled.reference_tension.size(), 5u);
  ASSERT_EQ(settled.tension.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    // The two differ only by the restart at 0.5 s (a fresh Newton matrix, the water at the nodes
    // evaluated anew), i.e. by the Newton tolerance (1e-9): measured 2.6e-10 to 6.2e-10 relative.
    EXPECT_NEAR(settled.reference_tension[k], whole.reference_tension[k + 5],
                1e-8 * whole.reference_tension[k + 5])
        << "sample " << k;
  }
  // The timed run (50 ms steps) from the settled state follows the reference to its step's
  // error: measured 0.18-0.42 % of the RMS. Had only one of them been handed the settled state,
  // they would differ as the settled and the released line do (16-88 %).
  for (std::size_t k = 0; k < 5; ++k)
    EXPECT_NEAR(settled.tension[k], settled.reference_tension[k],
                0.02 * settled.reference_tension_rms)
        << "sample " << k;
}

TEST(CableBenchmarkSettle, NegativeOrNonFiniteSettleIsAnInputError) {
  std::ostringstream quiet;
  CableBenchmarkOptions o;
  o.reference = false;
  for (const double bad : {-1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    o.settle_s = bad;
    EXPECT_THROW(run_cable_benchmark(10, 0.5, quiet, o), core::InputError) << bad;
  }
}

}  // namespace
}  // namespace icesim::gear
