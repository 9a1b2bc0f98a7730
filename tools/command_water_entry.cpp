// icesim water-entry RESULTS.h5 [--cable NAME] [--after T] [--fraction F] [--bins N] [--json]
// The water-entry distribution of a run (REFERENCES.md sec. 5): the gear's water-entry point in
// the vessel's horizontal frame relative to the crane tip, its 2-D extent, and the smallest
// rectangle holding the fraction F of the samples (gear/water_entry.hpp). That rectangle, moved
// by the crane tip's position in the vessel frame, is the `critical` detection region of the
// crab-pot scenario (docs/crab_pot.md).
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>

#include "core/errors.hpp"
#include "core/types.hpp"
#include "gear/water_entry.hpp"
#include "tools/cli.hpp"
#include "tools/json_value.hpp"
#include "tools/options.hpp"
#include "tools/results_file.hpp"

namespace icesim::tools {

namespace {

struct GearLink {
  std::string cable;
  std::string vessel;  // the block whose pose carries the cable's top
  core::Vec3 attachment = core::Vec3::Zero();
};

// The cable block (named, or the only cable) and, from the recorded scenario, its attachment
// point and the block that carries it (the `from` of the connection into <cable>.top_pose).
GearLink find_gear(const ResultsFile& f, const std::string& wanted) {
  const YAML::Node sc = YAML::Load(f.read_string("/meta/scenario"));
  GearLink g;
  for (const YAML::Node& b : sc["blocks"]) {
    if (!b["type"] || b["type"].as<std::string>() != "cable") continue;
    const std::string name = b["name"] ? b["name"].as<std::string>() : "cable";
    if (!wanted.empty() && name != wanted) continue;
    if (!g.cable.empty())
      throw core::InputError(f.path() + ": several cable blocks; choose one with --cable NAME");
    g.cable = name;
    const YAML::Node top = b["top"];
    if (!top || !top["end"] || top["end"].as<std::string>() != "attached")
      throw core::InputError(f.path() + ": cable '" + name +
                             "' is not attached to a vessel (top.end: attached)");
    const auto a = top["attachment_point"].as<std::vector<double>>();
    g.attachment = core::Vec3(a.at(0), a.at(1), a.at(2));
  }
  if (g.cable.empty())
    throw core::InputError(f.path() + ": no cable block" +
                           (wanted.empty() ? std::string() : " named '" + wanted + "'"));
  for (const YAML::Node& c : sc["connections"]) {
    const std::string to = c["to"].as<std::string>();
    if (to == g.cable + ".top_pose") {
      const std::string from = c["from"].as<std::string>();
      g.vessel = from.substr(0, from.find('.'));
    }
  }
  if (g.vessel.empty())
    throw core::InputError(f.path() + ": nothing is connected to " + g.cable + ".top_pose");
  return g;
}

}  // namespace

int command_water_entry(const std::vector<std::string>& args) {
  Options opt(args, {"--cable", "--after", "--fraction", "--bins"}, {"--json"});
  if (opt.positional().size() != 1) throw UsageError{"expected one RESULTS.h5 file"};
  const double after = opt.number("--after", 0.0);
  const double fraction = opt.number("--fraction", 0.95);
  const long bins = opt.integer("--bins", 200);
  if (!(fraction > 0.0 && fraction <= 1.0))
    throw UsageError{"--fraction: expected a number in (0, 1]"};
  if (bins < 2 || bins > 2000) throw UsageError{"--bins: expected a whole number in 2..2000"};
  const ResultsFile f(opt.positional()[0]);
  const GearLink g = find_gear(f, opt.value("--cable", ""));
  const Dataset t = f.read("/time");
  const Dataset entry = f.read("/" + g.cable + "/water_entry");
  const Dataset pos = f.read("/" + g.vessel + "/pose_position");
  const Dataset att = f.read("/" + g.vessel + "/pose_orientation");
  if (entry.width != 3 || pos.width != 3 || att.width != 4 || entry.rows != t.rows ||
      pos.rows != t.rows || att.rows != t.rows)
    throw core::InputError(f.path() + ": water_entry, pose_position, pose_orientation: expected " +
                           std::to_string(t.rows) + " rows of 3, 3 and 4 values");
  gear::WaterEntryTracker track;
  for (std::size_t i = 0; i < t.rows; ++i) {
    if (t.values[i] < after) continue;
    const core::Quat q(att.values[4 * i], att.values[4 * i + 1], att.values[4 * i + 2],
                       att.values[4 * i + 3]);
    // The horizontal vessel frame (yaw only), as the detection regions use (ice/detection_regions).
    const core::Vec3 ex = q.normalized() * core::Vec3::UnitX();
    const core::Pose level{
        core::Vec3(pos.values[3 * i], pos.values[3 * i + 1], pos.values[3 * i + 2]),
        core::Quat(Eigen::AngleAxisd(std::atan2(ex.y(), ex.x()), core::Vec3::UnitZ()))};
    const core::Pose body{level.position, q.normalized()};
    const core::Vec3 tip = body.to_global(g.attachment);
    track.add(t.values[i],
              core::Vec3(entry.values[3 * i], entry.values[3 * i + 1], entry.values[3 * i + 2]),
              tip, level);
  }
  if (track.size() == 0)
    throw core::InputError(f.path() + ": no samples at or after --after " + std::to_string(after));
  const gear::Rectangle r =
      gear::smallest_rectangle(track.x(), track.y(), fraction, static_cast<int>(bins));
  const gear::Histogram2D h = gear::histogram_2d(track.x(), track.y(), 1, 1);
  // The region in the vessel frame: the rectangle moved by the crane tip's horizontal offset.
  const double ox = g.attachment.x(), oy = g.attachment.y();
  if (opt.flag("--json")) {
    JsonValue j = JsonValue::object();
    j.set("file", JsonValue::of(f.path()));
    j.set("cable", JsonValue::of(g.cable));
    j.set("vessel", JsonValue::of(g.vessel));
    j.set("samples", JsonValue::of(static_cast<double>(track.size())));
    j.set("fraction", JsonValue::of(fraction));
    j.set("inside", JsonValue::of(static_cast<double>(r.count)));
    for (const auto& [k, v] : {std::pair{"tip_x_min", r.x_min},
                               {"tip_x_max", r.x_max},
                               {"tip_y_min", r.y_min},
                               {"tip_y_max", r.y_max},
                               {"vessel_x_min", r.x_min + ox},
                               {"vessel_x_max", r.x_max + ox},
                               {"vessel_y_min", r.y_min + oy},
                               {"vessel_y_max", r.y_max + oy}})
      j.set(k, JsonValue::of(v));
    std::printf("%s\n", to_json(j).c_str());
    return 0;
  }
  std::printf("file:          %s\n", f.path().c_str());
  std::printf("gear:          %s on %s, crane tip [%.3g, %.3g, %.3g] m (vessel frame)\n",
              g.cable.c_str(), g.vessel.c_str(), g.attachment.x(), g.attachment.y(),
              g.attachment.z());
  std::printf("samples:       %zu (t >= %.6g s)\n", track.size(), after);
  std::printf("extent:        x [%.3f, %.3f] m, y [%.3f, %.3f] m from the crane tip\n", h.x_min,
              h.x_max, h.y_min, h.y_max);
  std::printf(
      "%.3g rectangle: x [%.3f, %.3f] m, y [%.3f, %.3f] m from the crane tip (%.3f m x "
      "%.3f m, %ld samples)\n",
      fraction, r.x_min, r.x_max, r.y_min, r.y_max, r.x_max - r.x_min, r.y_max - r.y_min, r.count);
  std::printf("region:        {name: critical, x: [%.2f, %.2f], y: [%.2f, %.2f]}  # vessel frame\n",
              r.x_min + ox, r.x_max + ox, r.y_min + oy, r.y_max + oy);
  return 0;
}

}  // namespace icesim::tools
