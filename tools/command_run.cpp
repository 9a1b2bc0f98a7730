// icesim run FILE [--out DIR] [--set key.path=value]... [--quiet]
#include <cstdio>
#include <filesystem>

#include "core/errors.hpp"
#include "core/scenario.hpp"
#include "tools/cli.hpp"
#include "tools/options.hpp"

namespace icesim::tools {

int command_run(const std::vector<std::string>& args) {
  Options opt(args, {"--out", "--set"}, {"--quiet"});
  if (opt.positional().size() != 1) throw UsageError{"expected one scenario FILE"};
  const std::string file = opt.positional()[0];
  const std::vector<std::string> sets = opt.values("--set");
  const bool quiet = opt.flag("--quiet");
  const std::filesystem::path stem = std::filesystem::path(file).stem();
  const std::string out_dir =
      opt.value("--out", (std::filesystem::path("icesim-out") / stem).string());

  // Everything is validated before anything is written.
  core::Scenario sc = core::load_scenario(file, sets, block_catalog());
  core::check_stable_step(*sc.system, sc.settings.integrator);

  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw core::RunError("cannot create output directory " + out_dir + ": " + ec.message());
  const std::string results = (std::filesystem::path(out_dir) / "results.h5").string();

  core::RunMetadata meta;
  meta.icesim_version = version_string();
  meta.git_hash = git_hash();
  meta.scenario_file = file;
  meta.resolved_scenario = sc.resolved_yaml;
  meta.overrides = sc.overrides_text;
  meta.seed = sc.settings.seed;
  meta.command_line = "icesim run " + opt.joined();
  core::Recorder recorder(results, *sc.system, meta);
  core::ProgressBar bar(sc.settings.duration_s, "icesim", !quiet);
  const core::RunSummary s = core::run_simulation(*sc.system, sc.settings, &recorder, &bar);
  for (std::size_t b = 0; b < sc.system->block_count(); ++b)
    for (const core::FinalDataset& d : sc.system->block(b).final_datasets())
      recorder.write_array("/" + sc.system->block(b).name() + "/" + d.name, d.data, d.shape,
                           d.units);
  recorder.finish(s.wall_time_s, {{"integrator_steps", static_cast<double>(s.stats.steps)},
                                  {"rhs_evaluations", static_cast<double>(s.stats.rhs_evaluations)},
                                  {"end_time", s.end_time_s}});
  if (!quiet) {
    std::printf("simulated %.3f s in %.2f s wall time (%.1fx real time), %ld steps\n", s.end_time_s,
                s.wall_time_s, s.wall_time_s > 0 ? s.end_time_s / s.wall_time_s : 0.0,
                s.stats.steps);
    if (s.stopped_early) std::printf("stopped early: %s\n", s.stop_message.c_str());
  }
  std::printf("results: %s\n", results.c_str());
  return 0;
}

int command_check(const std::vector<std::string>& args) {
  Options opt(args, {"--set"}, {});
  if (opt.positional().size() != 1) throw UsageError{"expected one scenario FILE"};
  const std::string file = opt.positional()[0];
  core::Scenario sc = core::load_scenario(file, opt.values("--set"), block_catalog());
  core::check_stable_step(*sc.system, sc.settings.integrator);
  std::printf("# %s: valid (%zu blocks, %zu states)\n%s\n", file.c_str(), sc.system->block_count(),
              sc.system->state_size(), sc.resolved_yaml.c_str());
  return 0;
}

}  // namespace icesim::tools
