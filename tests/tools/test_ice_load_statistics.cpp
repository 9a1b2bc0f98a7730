// Ice-load statistics on synthetic series with hand-computed peaks (docs/statistics.md).
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.hpp"
#include "tools/ice_load_statistics.hpp"
#include "tools/json_value.hpp"

namespace icesim::tools {
namespace {

// |F| with four contact events separated by zero-force gaps: maxima 7, 3, 12, 2 (N).
const std::vector<double> kForce = {0, 5, 7, 0, 0, 3, 0, 10, 12, 8, 0, 2, 0};

IceLoadSeries series(std::vector<double> f) {
  IceLoadSeries s;
  for (std::size_t i = 0; i < f.size(); ++i) s.time_s.push_back(0.5 * static_cast<double>(i));
  s.force_n = std::move(f);
  s.force_dataset = "/ice/hull_wrench_force";
  return s;
}

TEST(IceLoadStatistics, EventPeaksAreTheMaximaBetweenZeroForceGaps) {
  EXPECT_EQ(find_peaks(kForce, PeakMethod::kEvents, 0.0), (std::vector<double>{7, 3, 12, 2}));
  // A threshold of 4 N drops the two small events.
  EXPECT_EQ(find_peaks(kForce, PeakMethod::kEvents, 4.0), (std::vector<double>{7, 12}));
  // An event still open at the end of the window counts.
  EXPECT_EQ(find_peaks(std::vector<double>{1, 0, 2, 3}, PeakMethod::kEvents, 0.0),
            (std::vector<double>{1, 3}));
}

TEST(IceLoadStatistics, UpcrossingPeaksAreTheMaximaBetweenUpcrossings) {
  // Threshold 4: up-crossings at samples 1 (5 N) and 7 (10 N); intervals [1, 7) and [7, end).
  EXPECT_EQ(find_peaks(kForce, PeakMethod::kUpcrossing, 4.0), (std::vector<double>{7, 12}));
  // Starting above the threshold counts as an up-crossing; a dip that stays above does not.
  EXPECT_EQ(find_peaks(std::vector<double>{6, 9, 5, 8, 1, 7}, PeakMethod::kUpcrossing, 4.0),
            (std::vector<double>{9, 7}));
}

TEST(IceLoadStatistics, SignificantForceIsTheMeanOfTheLargestCeilFraction) {
  const std::vector<double> sorted = {12, 7, 3, 2};
  std::size_t k = 0;
  // ceil(0.3 * 4) = 2: (12 + 7) / 2.
  EXPECT_DOUBLE_EQ(mean_of_largest(sorted, 0.3, &k), 9.5);
  EXPECT_EQ(k, 2u);
  EXPECT_DOUBLE_EQ(mean_of_largest(sorted, 0.75, &k), 22.0 / 3.0);
  EXPECT_DOUBLE_EQ(mean_of_largest(sorted, 1.0, &k), 6.0);
  // 0.3 * 10 is 3.0000000000000004 in doubles: still 3 peaks, not 4.
  const std::vector<double> ten = {10, 9, 8, 7, 6, 5, 4, 3, 2, 1};
  EXPECT_DOUBLE_EQ(mean_of_largest(ten, 0.3, &k), 9.0);
  EXPECT_EQ(k, 3u);
  // One peak is always averaged; none gives zero.
  EXPECT_DOUBLE_EQ(mean_of_largest(ten, 0.01, &k), 10.0);
  EXPECT_EQ(k, 1u);
  EXPECT_DOUBLE_EQ(mean_of_largest({}, 0.3, &k), 0.0);
  EXPECT_EQ(k, 0u);
}

TEST(IceLoadStatistics, MedianOfOddAndEvenCounts) {
  EXPECT_DOUBLE_EQ(median({3, 1, 2}), 2.0);
  EXPECT_DOUBLE_EQ(median({4, 1, 3, 2}), 2.5);
  EXPECT_TRUE(std::isnan(median({})));
}

TEST(IceLoadStatistics, WholeSeriesWithoutTheCutRegion) {
  const IceLoadStatistics st = compute_ice_load_statistics(series(kForce), StatsSettings{});
  EXPECT_FALSE(st.cut_region_found);
  EXPECT_EQ(st.first, 0u);
  EXPECT_EQ(st.last, kForce.size() - 1);
  EXPECT_EQ(st.peaks_n, (std::vector<double>{12, 7, 3, 2}));
  EXPECT_DOUBLE_EQ(st.significant_force_n, 9.5);
  EXPECT_DOUBLE_EQ(st.max_force_n, 12.0);
  EXPECT_DOUBLE_EQ(st.mean_force_n, 47.0 / 13.0);
  // Up-crossing with its default threshold, the window's mean 47/13 = 3.6 N: peaks 7 and 12,
  // ceil(0.3 * 2) = 1 peak averaged.
  StatsSettings up;
  up.method = PeakMethod::kUpcrossing;
  const IceLoadStatistics su = compute_ice_load_statistics(series(kForce), up);
  EXPECT_DOUBLE_EQ(su.threshold_n, 47.0 / 13.0);
  EXPECT_EQ(su.peaks_n, (std::vector<double>{12, 7}));
  EXPECT_DOUBLE_EQ(su.significant_force_n, 12.0);
}

TEST(IceLoadStatistics, CutFromFirstToLastSampleWithFloesInTheRegion) {
  IceLoadSeries s = series(kForce);
  s.floes_in["starboard"] = {0, 0, 1, 2, 2, 0, 1, 0, 0, 0, 0, 0, 0};
  s.floes_in["critical"] = {0, 0, 0, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0};
  const IceLoadStatistics st = compute_ice_load_statistics(s, StatsSettings{});
  // Window: samples 2..6, t = 1.0 .. 3.0 s, |F| = 7, 0, 0, 3, 0: events 7 (cut at the window's
  // start) and 3.
  EXPECT_TRUE(st.cut_region_found);
  EXPECT_EQ(st.first, 2u);
  EXPECT_EQ(st.last, 6u);
  EXPECT_DOUBLE_EQ(st.t0_s, 1.0);
  EXPECT_DOUBLE_EQ(st.t1_s, 3.0);
  EXPECT_EQ(st.peaks_n, (std::vector<double>{7, 3}));
  EXPECT_DOUBLE_EQ(st.significant_force_n, 7.0);
  EXPECT_DOUBLE_EQ(st.max_force_n, 7.0);
  EXPECT_DOUBLE_EQ(st.mean_force_n, 2.0);
  EXPECT_DOUBLE_EQ(st.median_floes.at("starboard"), 1.0);  // of 1, 2, 2, 0, 1
  EXPECT_DOUBLE_EQ(st.median_floes.at("critical"), 0.0);   // of 0, 1, 1, 0, 0
  // Another region decides the window when asked: critical holds floes at samples 3..4.
  StatsSettings crit;
  crit.cut_region = "critical";
  const IceLoadStatistics sc = compute_ice_load_statistics(s, crit);
  EXPECT_EQ(sc.first, 3u);
  EXPECT_EQ(sc.last, 4u);
  EXPECT_TRUE(sc.peaks_n.empty());
  EXPECT_DOUBLE_EQ(sc.significant_force_n, 0.0);
}

TEST(IceLoadStatistics, NoFloeEverEnteringGivesZeroPeaks) {
  IceLoadSeries s = series(kForce);
  s.floes_in["starboard"].assign(kForce.size(), 0.0);
  const IceLoadStatistics st = compute_ice_load_statistics(s, StatsSettings{});
  EXPECT_TRUE(st.window_empty);
  EXPECT_TRUE(st.peaks_n.empty());
  EXPECT_DOUBLE_EQ(st.significant_force_n, 0.0);
  const JsonValue j = statistics_json(st, s, StatsSettings{});
  EXPECT_TRUE(j.find("cut_t0_s")->is_null());
  EXPECT_DOUBLE_EQ(j.find("peak_count")->number, 0.0);
}

TEST(IceLoadStatistics, SettingsAreValidated) {
  StatsSettings s;
  s.top_fraction = 0.0;
  EXPECT_THROW(s.validate(), core::InputError);
  s.top_fraction = 1.5;
  EXPECT_THROW(s.validate(), core::InputError);
  s.top_fraction = 0.3;
  s.threshold_n = -1.0;
  EXPECT_THROW(s.validate(), core::InputError);
}

TEST(JsonValue, RoundTripsObjectsNumbersStringsAndNull) {
  JsonValue j = JsonValue::object();
  j.set("a", JsonValue::of(0.1));
  j.set("s", JsonValue::of(std::string("x \"y\"\n")));
  j.set("n", JsonValue::of(std::nan("")));
  JsonValue inner = JsonValue::object();
  inner.set("b", JsonValue::of_bool(true));
  j.set("o", inner);
  const JsonValue back = parse_json(to_json(j));
  EXPECT_EQ(back.find("a")->number, 0.1);  // 17 digits read back exactly
  EXPECT_EQ(back.find("s")->text, "x \"y\"\n");
  EXPECT_TRUE(back.find("n")->is_null());
  EXPECT_TRUE(back.find("o")->find("b")->boolean);
  EXPECT_THROW(parse_json("{\"a\": 1"), std::runtime_error);
  EXPECT_THROW(parse_json("{\"a\": 1} x"), std::runtime_error);
}

}  // namespace
}  // namespace icesim::tools
