#pragma once
// Ice-load statistics of one run (docs/statistics.md; REFERENCES.md section 5, the crab-vessel
// study): the series is cut to the time floes are in a detection region, the peaks of the ice-force
// magnitude are extracted and sorted, and the significant force is the mean of the largest
// fraction of them; the median floe count per region is reported beside it.
#include <cstddef>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tools/json_value.hpp"

namespace icesim::tools {

enum class PeakMethod {
  kEvents,     // the maximum of each maximal run of samples with |F| > threshold
  kUpcrossing  // the maximum between successive up-crossings of the threshold
};

struct StatsSettings {
  double top_fraction = 0.3;  // the study's "largest 30 %"
  PeakMethod method = PeakMethod::kEvents;
  std::optional<double> threshold_n;  // unset: 0 N (events) or mean |F| of the window (upcrossing)
  std::string cut_region = "starboard";  // floes_in_<cut_region> decides the window
  void validate() const;                 // throws core::InputError naming the option
};

// The inputs, already read from a results file (tools/ice_load_series.hpp).
struct IceLoadSeries {
  std::vector<double> time_s;
  std::vector<double> force_n;                          // |F| per sample
  std::map<std::string, std::vector<double>> floes_in;  // region -> floe count per sample
  std::string force_dataset;                            // where force_n came from (for reports)
};

struct IceLoadStatistics {
  bool cut_region_found = false;    // floes_in_<cut_region> existed; otherwise the whole series
  bool window_empty = false;        // the region never held a floe: no window, zero peaks
  std::size_t first = 0, last = 0;  // the window's sample indices, inclusive
  double t0_s = 0.0, t1_s = 0.0;
  double threshold_n = 0.0;
  std::vector<double> peaks_n;  // sorted, largest first
  std::size_t top_count = 0;    // ceil(top_fraction * peaks), the peaks averaged
  double significant_force_n = 0.0;
  double max_force_n = 0.0;
  double mean_force_n = 0.0;
  std::map<std::string, double> median_floes;  // per region, over the window
};

// Peaks of f (one per event or per up-crossing interval), in time order.
std::vector<double> find_peaks(std::span<const double> f, PeakMethod method, double threshold);
// Mean of the largest ceil(fraction * n) values of `sorted_desc` (0 when empty); `count` receives
// how many were averaged. The product is rounded up after removing round-off (1e-9), so 0.3 * 10
// averages 3 peaks, not 4.
double mean_of_largest(std::span<const double> sorted_desc, double fraction, std::size_t* count);
// The median (mean of the two middle values for an even count); NaN when empty.
double median(std::vector<double> v);

IceLoadStatistics compute_ice_load_statistics(const IceLoadSeries& s, const StatsSettings& opt);

// The statistics as one JSON object (field names in docs/statistics.md).
JsonValue statistics_json(const IceLoadStatistics& st, const IceLoadSeries& s,
                          const StatsSettings& opt);

}  // namespace icesim::tools
