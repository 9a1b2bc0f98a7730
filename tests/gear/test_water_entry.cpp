// Water-entry point, its tracking in the vessel frame, histogram and critical rectangle.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/errors.hpp"
#include "core/system.hpp"
#include "gear/cable_block.hpp"
#include "gear/water_entry.hpp"
#include "tests/gear/uniform_current_water.hpp"

namespace icesim::gear {
namespace {

double unit(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

TEST(WaterEntry, InterpolatesTheSurfaceCrossingFromTheTop) {
  // Straight line from (0,0,5) to (10,0,-5) in 4 pieces: crossing at x = 5 exactly.
  const std::vector<double> x{0, 2.5, 5.5, 7.5, 10}, y{0, 0.5, 1, 1.5, 2},
      z{5, 2.5, -0.5, -2.5, -5};
  const core::Vec3 p = CableBlock::water_entry_point(x, y, z);
  EXPECT_NEAR(p.x(), 2.5 + (2.5 / 3.0) * 3.0, 1e-12);
  EXPECT_NEAR(p.y(), 0.5 + (2.5 / 3.0) * 0.5, 1e-12);
  EXPECT_EQ(p.z(), 0.0);
  // Submerged top: the top node; never submerged: the bottom node.
  const std::vector<double> zs{-1, -2, -3, -4, -5}, za{5, 4, 3, 2, 1};
  EXPECT_EQ(CableBlock::water_entry_point(x, y, zs).x(), 0.0);
  EXPECT_EQ(CableBlock::water_entry_point(x, y, za).x(), 10.0);
}

TEST(WaterEntry, TensionDirectionAndAlongLineAgreeOnAStraightInclinedLine) {
  // A taut straight line from (0, 0, 5) to (10, 4, -5): both methods find its crossing at
  // (5, 2, 0), the along-line one by interpolating between nodes, the other along the top
  // segment's direction; exact up to rounding.
  for (const auto method : {WaterEntryMethod::kAlongLine, WaterEntryMethod::kTensionDirection}) {
    CableSection s;
    s.segments = 7;                                       // no node at the crossing
    s.segment_length_m = std::sqrt(216.0) / 7.0 * 0.999;  // taut
    CableParams p;
    p.sections = {s};
    p.top_end = EndKind::kFixed;
    p.bottom_end = EndKind::kFixed;
    p.top_position_m = {0, 0, 5};
    p.bottom_position_m = {10, 4, -5};
    p.water_entry = method;
    auto water = std::make_shared<testing::UniformCurrentWater>();
    core::System sys;
    sys.add(std::make_unique<CableBlock>("line", p, water));
    sys.finalize();
    std::vector<double> x(sys.state_size());
    sys.initial_state(x);
    sys.evaluate_outputs(0.0, x);
    const auto& ports = sys.block(0).output_ports();
    std::size_t off = 0;
    for (const auto& port : ports)
      if (port.name == "water_entry") off = port.offset;
    const auto out = sys.outputs_of(0);
    EXPECT_NEAR(out[off], 5.0, 1e-12) << static_cast<int>(method);
    EXPECT_NEAR(out[off + 1], 2.0, 1e-12) << static_cast<int>(method);
    EXPECT_EQ(out[off + 2], 0.0);
  }
  // The direction method falls back when the top is under water.
  const core::Vec3 f(1, 2, 3);
  EXPECT_EQ(CableBlock::water_entry_from_direction({0, 0, -1}, {0, 0, -1}, f), f);
  // And differs from interpolation on a curved line: from (0, 0, 2) along (0.6, 0, -0.8).
  const core::Vec3 q = CableBlock::water_entry_from_direction({0, 0, 2}, {0.6, 0, -0.8}, f);
  EXPECT_NEAR(q.x(), 1.5, 1e-12);
}

TEST(WaterEntry, TrackerExpressesPointsInVesselFrameRelativeToTip) {
  WaterEntryTracker tr;
  core::Pose vessel;
  vessel.orientation = core::Quat(Eigen::AngleAxisd(M_PI / 2, core::Vec3::UnitZ()));  // heading +y
  tr.add(0.0, core::Vec3(10, 3, 0), core::Vec3(10, 1, 7.2), vessel);
  ASSERT_EQ(tr.size(), 1u);
  EXPECT_NEAR(tr.x()[0], 2.0, 1e-12);  // 2 m ahead (global +y is the vessel's x)
  EXPECT_NEAR(tr.y()[0], 0.0, 1e-12);
}

TEST(WaterEntry, HistogramCountsEveryPoint) {
  const std::vector<double> x{0, 1, 2, 3}, y{0, 0, 1, 1};
  const Histogram2D h = histogram_2d(x, y, 2, 2);
  EXPECT_EQ(h.at(0, 0), 2);
  EXPECT_EQ(h.at(1, 1), 2);
  EXPECT_EQ(h.at(1, 0) + h.at(0, 1), 0);
}

TEST(WaterEntry, SmallestRectangleFindsTheDenseRegion) {
  // 950 points uniform in [0,20] x [0,8] and 50 far outliers: the smallest rectangle with 95 %
  // is the inner box, to one bin width of the 250-bin grid on each side.
  std::mt19937_64 g(42);
  std::vector<double> x, y;
  for (int i = 0; i < 950; ++i) {
    x.push_back(20.0 * unit(g));
    y.push_back(8.0 * unit(g));
  }
  for (int i = 0; i < 50; ++i) {
    const double a = 2 * M_PI * unit(g);
    x.push_back(10 + 100 * std::cos(a));
    y.push_back(4 + 100 * std::sin(a));
  }
  const Rectangle r = smallest_rectangle(x, y, 0.95, 250);
  const double bx = 200.0 / 250 + 1e-9;  // bin width, bounded by the outliers' 200 m spread
  EXPECT_GE(r.count, 950);
  EXPECT_NEAR(r.x_min, 0.0, bx);
  EXPECT_NEAR(r.x_max, 20.0, bx);
  EXPECT_NEAR(r.y_min, 0.0, bx);
  EXPECT_NEAR(r.y_max, 8.0, bx);
}

TEST(WaterEntry, RejectsBadFraction) {
  EXPECT_THROW(smallest_rectangle({0, 1}, {0, 1}, 1.5), core::InputError);
}

}  // namespace
}  // namespace icesim::gear
