#include "hydro/loading_condition_reader.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>
#include <map>

#include "core/errors.hpp"

namespace icesim::hydro {
namespace {

std::string where(const std::string& file, const YAML::Mark& m) {
  if (m.line < 0) return file;
  return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

double number(const std::string& file, const YAML::Node& n, const std::string& key,
              bool allow_infinity) {
  if (!n.IsScalar())
    throw core::InputError(where(file, n.Mark()) + ": loading." + key + ": expected a number");
  double v = std::numeric_limits<double>::quiet_NaN();
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    throw core::InputError(where(file, n.Mark()) + ": loading." + key +
                           ": expected a number, got '" + n.Scalar() + "'");
  }
  if (std::isnan(v) || (!allow_infinity && !std::isfinite(v)))
    throw core::InputError(where(file, n.Mark()) + ": loading." + key +
                           ": expected a finite number, got '" + n.Scalar() + "'");
  return v;
}

}  // namespace

LoadingCondition load_loading_condition(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw core::InputError(path + ": cannot open the loading condition file");
  } catch (const YAML::ParserException& e) {
    throw core::InputError(where(path, e.mark) + ": YAML syntax error: " + e.msg);
  }
  if (!root.IsMap())
    throw core::InputError(path + ": expected a map with at least draught_m and kg_m");
  LoadingCondition c;
  const std::map<std::string, double*> keys = {
      {"draught_m", &c.draught_m},
      {"trim_m", &c.trim_m},
      {"mass_kg", &c.mass_kg},
      {"lcg_m", &c.lcg_m},
      {"kg_m", &c.kg_m},
      {"roll_radius_of_gyration_m", &c.roll_radius_of_gyration_m},
      {"pitch_radius_of_gyration_m", &c.pitch_radius_of_gyration_m},
      {"yaw_radius_of_gyration_m", &c.yaw_radius_of_gyration_m},
      {"water_depth_m", &c.water_depth_m},
      {"water_density_kg_m3", &c.water_density_kg_m3},
      {"gravity_m_s2", &c.gravity_m_s2}};
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    const auto it = keys.find(key);
    if (it == keys.end())
      throw core::InputError(where(path, kv.first.Mark()) + ": loading." + key +
                             ": unknown key (see docs/strip_theory.md, \"Loading condition\")");
    *it->second = number(path, kv.second, key, key == "water_depth_m");
  }
  for (const char* required : {"draught_m", "kg_m"})
    if (!root[required])
      throw core::InputError(path + ": loading." + required + ": missing required key");
  try {
    c.validate();
  } catch (const core::InputError& e) {
    throw core::InputError(path + ": " + e.what());
  }
  return c;
}

}  // namespace icesim::hydro
