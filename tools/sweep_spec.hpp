#pragma once
// Sweep files (docs/sweep.md): a base scenario, overrides for every case, and axes that are
// combined full-factorially. An axis is either one parameter `{name, key, values}` or a coupled
// set `{name, keys: {param: key.path, ...}, values: [{param: v, ...}, ...]}` whose parameters move
// together. Keys are --set key paths (blocks.<name>.<key> or blocks[i].<key>).
#include <string>
#include <utility>
#include <vector>

#include "tools/ice_load_statistics.hpp"

namespace icesim::tools {

struct SweepCase {
  std::size_t index = 0;  // position in the full-factorial order (first axis slowest)
  std::string id;         // e.g. c030_hs2_u1.0_f10: one part per axis
  std::vector<std::pair<std::string, std::string>> parameters;  // name -> value text, axis order
  std::vector<std::string> overrides;                           // "key.path=value" for `run --set`
};

struct SweepSpec {
  std::string file;
  std::string scenario;                      // the base scenario, resolved against the sweep file
  std::vector<std::string> set;              // the file's `set:` then the command line's --set
  std::vector<std::string> parameter_names;  // every case's parameters, in axis order
  std::vector<SweepCase> cases;
  StatsSettings stats;  // the file's optional `stats:` section
  std::string force_dataset;
};

// Throws core::InputError (file:line:col: key: expected ...) for a malformed file, an axis
// without values, duplicate parameter names or duplicate case ids.
SweepSpec load_sweep(const std::string& path, const std::vector<std::string>& extra_sets = {});
SweepSpec parse_sweep(const std::string& text, const std::string& name, const std::string& base_dir,
                      const std::vector<std::string>& extra_sets = {});

// The case ids of `only` ("id,id,..."), as indices; throws core::InputError for an unknown id.
std::vector<std::size_t> select_cases(const SweepSpec& spec, const std::string& only);

}  // namespace icesim::tools
