#include "tools/ice_load_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>

#include "core/errors.hpp"

namespace icesim::tools {

void StatsSettings::validate() const {
  if (!(top_fraction > 0.0 && top_fraction <= 1.0))
    throw core::InputError("--top-fraction: expected a number in (0, 1], got " +
                           std::to_string(top_fraction));
  if (threshold_n && !(std::isfinite(*threshold_n) && *threshold_n >= 0.0))
    throw core::InputError("--threshold: expected a non-negative force in N, got " +
                           std::to_string(*threshold_n));
  if (cut_region.empty()) throw core::InputError("--cut-region: expected a region name, got \"\"");
}

std::vector<double> find_peaks(std::span<const double> f, PeakMethod method, double threshold) {
  std::vector<double> peaks;
  bool inside = false;
  double best = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const bool above = f[i] > threshold;
    if (method == PeakMethod::kEvents) {
      // An event is a maximal run of samples above the threshold; it closes at the first sample
      // at or below it.
      if (above) {
        best = inside ? std::max(best, f[i]) : f[i];
        inside = true;
      } else if (inside) {
        peaks.push_back(best);
        inside = false;
      }
    } else {
      // An up-crossing is a sample above the threshold whose predecessor is not (or the first
      // sample, when the window starts above it); each one closes the previous interval.
      const bool up = above && (i == 0 || !(f[i - 1] > threshold));
      if (up) {
        if (inside) peaks.push_back(best);
        best = f[i];
        inside = true;
      } else if (inside) {
        best = std::max(best, f[i]);
      }
    }
  }
  if (inside) peaks.push_back(best);
  return peaks;
}

double mean_of_largest(std::span<const double> sorted_desc, double fraction, std::size_t* count) {
  const std::size_t n = sorted_desc.size();
  std::size_t k = 0;
  if (n > 0) {
    k = static_cast<std::size_t>(std::ceil(fraction * static_cast<double>(n) - 1e-9));
    k = std::clamp<std::size_t>(k, 1, n);
  }
  if (count) *count = k;
  if (k == 0) return 0.0;
  return std::accumulate(sorted_desc.begin(), sorted_desc.begin() + static_cast<long>(k), 0.0) /
         static_cast<double>(k);
}

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(mid), v.end());
  const double upper = v[mid];
  if (v.size() % 2 == 1) return upper;
  const double lower = *std::max_element(v.begin(), v.begin() + static_cast<long>(mid));
  return 0.5 * (lower + upper);
}

IceLoadStatistics compute_ice_load_statistics(const IceLoadSeries& s, const StatsSettings& opt) {
  IceLoadStatistics st;
  const std::size_t n = s.force_n.size();
  st.threshold_n = opt.threshold_n.value_or(0.0);
  if (n == 0 || s.time_s.size() != n) {
    st.window_empty = true;
    return st;
  }
  // The window: first to last sample with floes in the cut region (REFERENCES.md section 5:
  // "from the first floe entering the starboard region to the last leaving it").
  st.first = 0;
  st.last = n - 1;
  const auto region = s.floes_in.find(opt.cut_region);
  st.cut_region_found = region != s.floes_in.end();
  if (st.cut_region_found) {
    const std::vector<double>& c = region->second;
    std::size_t first = n, last = 0;
    for (std::size_t i = 0; i < std::min(n, c.size()); ++i)
      if (c[i] > 0.0) {
        first = std::min(first, i);
        last = i;
      }
    if (first == n) {
      st.window_empty = true;
      for (const auto& [name, counts] : s.floes_in) st.median_floes[name] = 0.0;
      return st;
    }
    st.first = first;
    st.last = last;
  }
  st.t0_s = s.time_s[st.first];
  st.t1_s = s.time_s[st.last];
  const std::span<const double> w(s.force_n.data() + st.first, st.last - st.first + 1);
  st.mean_force_n = std::accumulate(w.begin(), w.end(), 0.0) / static_cast<double>(w.size());
  st.max_force_n = *std::max_element(w.begin(), w.end());
  if (!opt.threshold_n && opt.method == PeakMethod::kUpcrossing) st.threshold_n = st.mean_force_n;
  st.peaks_n = find_peaks(w, opt.method, st.threshold_n);
  std::sort(st.peaks_n.begin(), st.peaks_n.end(), std::greater<>());
  st.significant_force_n = mean_of_largest(st.peaks_n, opt.top_fraction, &st.top_count);
  for (const auto& [name, counts] : s.floes_in) {
    const std::size_t end = std::min(counts.size(), st.last + 1);
    std::vector<double> part;
    if (end > st.first)
      part.assign(counts.begin() + static_cast<long>(st.first),
                  counts.begin() + static_cast<long>(end));
    st.median_floes[name] = median(std::move(part));
  }
  return st;
}

JsonValue statistics_json(const IceLoadStatistics& st, const IceLoadSeries& s,
                          const StatsSettings& opt) {
  JsonValue j = JsonValue::object();
  j.set("force_dataset", JsonValue::of(s.force_dataset));
  j.set("cut_region", JsonValue::of(opt.cut_region));
  j.set("cut_region_found", JsonValue::of_bool(st.cut_region_found));
  const bool has_window = !st.window_empty;
  j.set("cut_t0_s", has_window ? JsonValue::of(st.t0_s) : JsonValue::null());
  j.set("cut_t1_s", has_window ? JsonValue::of(st.t1_s) : JsonValue::null());
  j.set("window_samples",
        JsonValue::of(has_window ? static_cast<double>(st.last - st.first + 1) : 0.0));
  j.set("peak_method",
        JsonValue::of(std::string(opt.method == PeakMethod::kEvents ? "events" : "upcrossing")));
  j.set("threshold_n", JsonValue::of(st.threshold_n));
  j.set("top_fraction", JsonValue::of(opt.top_fraction));
  j.set("top_count", JsonValue::of(static_cast<double>(st.top_count)));
  j.set("significant_force_n", JsonValue::of(st.significant_force_n));
  j.set("peak_count", JsonValue::of(static_cast<double>(st.peaks_n.size())));
  j.set("max_force_n", JsonValue::of(st.max_force_n));
  j.set("mean_force_n", JsonValue::of(st.mean_force_n));
  JsonValue med = JsonValue::object();
  for (const auto& [name, m] : st.median_floes) med.set(name, JsonValue::of(m));
  j.set("median_floes", std::move(med));
  return j;
}

}  // namespace icesim::tools
