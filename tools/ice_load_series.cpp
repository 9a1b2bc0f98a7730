#include "tools/ice_load_series.hpp"

#include <cmath>
#include <filesystem>
#include <vector>

#include "core/errors.hpp"
#include "tools/results_file.hpp"

namespace icesim::tools {

namespace {

const std::string kForceSuffix = "hull_wrench_force";
const std::string kFloesPrefix = "floes_in_";

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

IceLoadSeries read_ice_load_series(const std::string& path, const std::string& force_dataset) {
  const ResultsFile file(path);
  const std::vector<std::string>& names = file.datasets();

  IceLoadSeries s;
  const Dataset time = file.read("/time");
  if (time.width != 1) throw core::InputError(path + ": /time: expected a [n] dataset");
  const std::size_t n = time.rows;
  s.time_s = time.values;

  std::string force = force_dataset;
  if (!force.empty() && force.front() != '/') force = "/" + force;
  if (force.empty()) {
    std::vector<std::string> found;
    for (const std::string& d : names)
      if (ends_with(d, kForceSuffix)) found.push_back(d);
    if (found.empty())
      throw core::InputError(path + ": no dataset whose name ends in " + kForceSuffix +
                             " (name one with --force DATASET)");
    if (found.size() > 1) {
      std::string list;
      for (const std::string& d : found) list += (list.empty() ? "" : ", ") + d;
      throw core::InputError(path + ": several ice-force datasets (" + list +
                             "); choose one with --force DATASET");
    }
    force = found.front();
  }
  const Dataset fd = file.read(force);
  const std::size_t fn = fd.rows, fw = fd.width;
  const std::vector<double>& f = fd.values;
  if (fn != n)
    throw core::InputError(path + ": " + force + ": expected " + std::to_string(n) +
                           " rows like /time, got " + std::to_string(fn));
  if (fw != 1 && fw != 3)
    throw core::InputError(path + ": " + force + ": expected a [n, 3] force or a [n] magnitude");
  s.force_dataset = force;
  s.force_n.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    s.force_n[i] = fw == 3 ? std::sqrt(f[3 * i] * f[3 * i] + f[3 * i + 1] * f[3 * i + 1] +
                                       f[3 * i + 2] * f[3 * i + 2])
                           : std::abs(f[i]);
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(s.force_n[i]))
      throw core::InputError(path + ": " + force + ": non-finite value in row " +
                             std::to_string(i));

  for (const std::string& d : names) {
    const std::string leaf = d.substr(d.rfind('/') + 1);
    if (leaf.rfind(kFloesPrefix, 0) != 0 || leaf.size() == kFloesPrefix.size()) continue;
    const std::string region = leaf.substr(kFloesPrefix.size());
    if (s.floes_in.count(region)) continue;  // the first block's, in name order
    Dataset c = file.read(d);
    if (c.width != 1 || c.rows != n)
      throw core::InputError(path + ": " + d + ": expected a [" + std::to_string(n) +
                             "] floe-count series");
    s.floes_in[region] = std::move(c.values);
  }
  return s;
}

}  // namespace icesim::tools
