// icesim ice-field --width W --length L --concentration C --size S [--size-spread F]
//                  --thickness T [--thickness-spread F] [--seed N] --out FILE
// Generates a broken-ice field and writes it: FILE.csv one row per vertex (floe_id,thickness,x,y,
// counter-clockwise), any other name an HDF5 file with the same columns under /ice.
#include <cstdio>
#include <filesystem>

#include "core/errors.hpp"
#include "core/recorder.hpp"
#include "ice/floe_field_generator.hpp"
#include "ice/floe_field_io.hpp"
#include "tools/cli.hpp"
#include "tools/options.hpp"

namespace icesim::tools {

int command_ice_field(const std::vector<std::string>& args) {
  Options opt(args,
              {"--width", "--length", "--concentration", "--size", "--size-spread", "--thickness",
               "--thickness-spread", "--seed", "--out"},
              {});
  if (!opt.positional().empty())
    throw UsageError{"unexpected argument '" + opt.positional()[0] + "'"};
  ice::FloeFieldParams p;
  p.width_m = opt.required_number("--width");
  p.length_m = opt.required_number("--length");
  p.concentration = opt.required_number("--concentration");
  p.floe_size_m = opt.required_number("--size");
  p.size_spread = opt.number("--size-spread", 0.2);
  p.thickness_m = opt.required_number("--thickness");
  p.thickness_spread = opt.number("--thickness-spread", 0.2);
  const long seed = opt.integer("--seed", 1);
  if (seed < 0) throw UsageError{"--seed: expected a whole number >= 0"};
  p.seed = static_cast<std::uint64_t>(seed);
  if (!opt.has("--out")) throw UsageError{"--out FILE is required"};
  const std::string out = opt.value("--out", "");
  try {
    p.validate();
  } catch (const core::InputError& e) {
    // ice.field.<key> names map to the flags one to one.
    throw UsageError{e.what()};
  }
  const ice::GeneratedFloeField g = ice::generate_floe_field(p);
  const ice::FloeField& f = g.field;
  if (out.size() > 4 && out.substr(out.size() - 4) == ".csv") {
    ice::write_floe_field_csv(out, f);
  } else {
    core::System empty;
    empty.finalize();
    core::RunMetadata meta;
    meta.icesim_version = version_string();
    meta.git_hash = git_hash();
    meta.command_line = "icesim ice-field " + opt.joined();
    meta.seed = p.seed;
    core::Recorder rec(out, empty, meta);
    std::vector<double> id, thickness;
    for (std::size_t i = 0; i < f.size(); ++i)
      for (std::size_t k = 0; k < f.vertex_count(i); ++k) {
        id.push_back(static_cast<double>(i));
        thickness.push_back(f.thickness_m(i));
      }
    rec.write_array("/ice/floe_id", id, {id.size()}, "1");
    rec.write_array("/ice/thickness", thickness, {thickness.size()}, "m");
    rec.write_array("/ice/x", f.all_x_m(), {f.all_x_m().size()}, "m");
    rec.write_array("/ice/y", f.all_y_m(), {f.all_y_m().size()}, "m");
    rec.write_scalar("/ice/achieved_concentration", g.stats.achieved_concentration, "1");
    rec.finish(0.0);
  }
  const auto& s = g.stats;
  std::printf("wrote %zu floes to %s\n", s.floe_count, out.c_str());
  std::printf("concentration: target %.4f, achieved %.4f\n", s.target_concentration,
              s.achieved_concentration);
  std::printf("floe size (equivalent diameter): mean %.3f m, std %.3f m, range %.3f .. %.3f m\n",
              s.mean_size_m, s.std_size_m, s.min_size_m, s.max_size_m);
  std::printf("thickness: mean %.3f m\n", s.mean_thickness_m);
  if (s.undersized_count > 0)
    std::printf("note: %zu floes came out smaller than sampled\n", s.undersized_count);
  return 0;
}

}  // namespace icesim::tools
