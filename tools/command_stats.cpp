// icesim stats RESULTS.h5 [--top-fraction F] [--json] [--force DATASET] [--cut-region NAME]
//                         [--peak-method events|upcrossing] [--threshold N]
#include <cmath>
#include <cstdio>

#include "core/errors.hpp"
#include "tools/cli.hpp"
#include "tools/ice_load_series.hpp"
#include "tools/ice_load_statistics.hpp"
#include "tools/options.hpp"

namespace icesim::tools {

StatsSettings stats_settings_from(const Options& opt) {
  StatsSettings s;
  s.top_fraction = opt.number("--top-fraction", s.top_fraction);
  s.cut_region = opt.value("--cut-region", s.cut_region);
  const std::string method = opt.value("--peak-method", "events");
  if (method == "events") {
    s.method = PeakMethod::kEvents;
  } else if (method == "upcrossing") {
    s.method = PeakMethod::kUpcrossing;
  } else {
    throw UsageError{"--peak-method: expected events or upcrossing, got " + method};
  }
  if (opt.has("--threshold")) s.threshold_n = opt.number("--threshold", 0.0);
  s.validate();
  return s;
}

int command_stats(const std::vector<std::string>& args) {
  Options opt(args, {"--top-fraction", "--force", "--cut-region", "--peak-method", "--threshold"},
              {"--json"});
  if (opt.positional().size() != 1) throw UsageError{"expected one RESULTS.h5 file"};
  const std::string file = opt.positional()[0];
  const StatsSettings settings = stats_settings_from(opt);
  const IceLoadSeries series = read_ice_load_series(file, opt.value("--force", ""));
  const IceLoadStatistics st = compute_ice_load_statistics(series, settings);
  if (opt.flag("--json")) {
    JsonValue j = JsonValue::object();
    j.set("file", JsonValue::of(file));
    for (auto& [k, v] : statistics_json(st, series, settings).members) j.set(k, v);
    std::printf("%s\n", to_json(j).c_str());
    return 0;
  }
  std::printf("file:              %s\n", file.c_str());
  std::printf("force dataset:     %s\n", series.force_dataset.c_str());
  if (!st.cut_region_found)
    std::printf("note:              no floes_in_%s dataset: the whole series is used\n",
                settings.cut_region.c_str());
  if (st.window_empty) {
    std::printf("cut window:        none (no floe ever entered region '%s')\n",
                settings.cut_region.c_str());
  } else {
    std::printf("cut window:        [%.6g, %.6g] s (%zu samples, region '%s')\n", st.t0_s, st.t1_s,
                st.last - st.first + 1, settings.cut_region.c_str());
  }
  std::printf("peak method:       %s, threshold %.6g N\n",
              settings.method == PeakMethod::kEvents ? "events" : "upcrossing", st.threshold_n);
  std::printf("significant force: %.6g N (mean of the largest %zu of %zu peaks, top %.3g)\n",
              st.significant_force_n, st.top_count, st.peaks_n.size(), settings.top_fraction);
  std::printf("peak count:        %zu\n", st.peaks_n.size());
  std::printf("max force:         %.6g N\n", st.max_force_n);
  std::printf("mean force:        %.6g N\n", st.mean_force_n);
  for (const auto& [region, m] : st.median_floes)
    std::printf("median floes in %s: %.6g\n", region.c_str(), m);
  return 0;
}

}  // namespace icesim::tools
