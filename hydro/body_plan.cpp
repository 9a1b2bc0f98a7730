#include "hydro/body_plan.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"

namespace icesim::hydro {
namespace {

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string where(const std::string& file, const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return file;
  return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

double yaml_number(const std::string& file, const YAML::Node& n, const std::string& key) {
  if (!n || !n.IsScalar())
    throw core::InputError(where(file, n) + ": " + key + ": expected a number");
  try {
    const double v = n.as<double>();
    if (!std::isfinite(v)) throw YAML::BadConversion(n.Mark());
    return v;
  } catch (const YAML::Exception&) {
    throw core::InputError(where(file, n) + ": " + key + ": expected a number, got '" + n.Scalar() +
                           "'");
  }
}

}  // namespace

double Station::half_breadth_at(double z) const {
  if (z_m.empty() || z < z_m.front() - 1e-12 || z > z_m.back() + 1e-12)
    throw core::InputError("station x = " + num(x_m) + " m: height " + num(z) +
                           " m is outside its offsets");
  for (std::size_t i = 1; i < z_m.size(); ++i) {
    if (z <= z_m[i]) {
      const double t = (z - z_m[i - 1]) / (z_m[i] - z_m[i - 1]);
      return y_m[i - 1] + t * (y_m[i] - y_m[i - 1]);
    }
  }
  return y_m.back();
}

double BodyPlan::length_m() const {
  if (lpp_m > 0.0) return lpp_m;
  return stations.empty() ? 0.0 : stations.back().x_m - stations.front().x_m;
}

void BodyPlan::validate(const std::string& source) const {
  if (stations.size() < 2)
    throw core::InputError(source + ": stations: expected at least two stations, got " +
                           std::to_string(stations.size()));
  for (std::size_t s = 0; s < stations.size(); ++s) {
    const Station& st = stations[s];
    const std::string name =
        source + ": stations[" + std::to_string(s) + "] (x = " + num(st.x_m) + " m)";
    if (s > 0 && !(st.x_m > stations[s - 1].x_m))
      throw core::InputError(name + ": x_m: expected stations in strictly increasing x");
    if (st.z_m.size() != st.y_m.size() || st.z_m.size() < 2)
      throw core::InputError(name + ": offsets: expected at least two (z, y) pairs");
    for (std::size_t i = 0; i < st.z_m.size(); ++i) {
      if (!std::isfinite(st.z_m[i]) || !std::isfinite(st.y_m[i]) || st.y_m[i] < 0.0)
        throw core::InputError(name + ": offsets[" + std::to_string(i) +
                               "]: expected finite z and a half-breadth y >= 0");
      if (i > 0 && !(st.z_m[i] > st.z_m[i - 1]))
        throw core::InputError(name + ": offsets[" + std::to_string(i) +
                               "]: expected z strictly increasing from the keel upwards");
    }
  }
  if (!(length_m() > 0.0)) throw core::InputError(source + ": lpp_m: expected a positive length");
}

BodyPlan load_body_plan(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  if (ext == "yaml" || ext == "yml") return load_body_plan_yaml(path);
  if (ext == "csv") return load_body_plan_csv(path);
  throw core::InputError(path + ": expected a body plan file ending in .yaml, .yml or .csv");
}

BodyPlan load_body_plan_yaml(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw core::InputError(path + ": cannot open the body plan file");
  } catch (const YAML::ParserException& e) {
    throw core::InputError(path + ":" + std::to_string(e.mark.line + 1) + ":" +
                           std::to_string(e.mark.column + 1) + ": YAML syntax error: " + e.msg);
  }
  if (!root.IsMap()) throw core::InputError(path + ": expected a map with key 'stations'");
  BodyPlan plan;
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (key == "lpp_m") {
      plan.lpp_m = yaml_number(path, kv.second, "lpp_m");
    } else if (key != "stations") {
      throw core::InputError(where(path, kv.first) + ": " + key +
                             ": unknown key (expected 'stations' or 'lpp_m')");
    }
  }
  const YAML::Node st = root["stations"];
  if (!st || !st.IsSequence())
    throw core::InputError(where(path, root) + ": stations: expected a list of stations");
  for (std::size_t s = 0; s < st.size(); ++s) {
    const YAML::Node n = st[s];
    const std::string key = "stations[" + std::to_string(s) + "]";
    if (!n.IsMap())
      throw core::InputError(where(path, n) + ": " + key + ": expected a map with x_m and offsets");
    for (const auto& kv : n) {
      const std::string k = kv.first.as<std::string>();
      if (k != "x_m" && k != "offsets")
        throw core::InputError(where(path, kv.first) + ": " + key + "." + k +
                               ": unknown key (expected x_m or offsets)");
    }
    Station station;
    if (!n["x_m"])
      throw core::InputError(where(path, n) + ": " + key + ".x_m: missing required key");
    station.x_m = yaml_number(path, n["x_m"], key + ".x_m");
    const YAML::Node off = n["offsets"];
    if (!off || !off.IsSequence())
      throw core::InputError(where(path, n) + ": " + key +
                             ".offsets: expected a list of [z_m, y_m] pairs");
    for (std::size_t i = 0; i < off.size(); ++i) {
      const std::string k = key + ".offsets[" + std::to_string(i) + "]";
      if (!off[i].IsSequence() || off[i].size() != 2)
        throw core::InputError(where(path, off[i]) + ": " + k + ": expected a pair [z_m, y_m]");
      station.z_m.push_back(yaml_number(path, off[i][0], k + "[0] (z_m)"));
      station.y_m.push_back(yaml_number(path, off[i][1], k + "[1] (y_m)"));
    }
    plan.stations.push_back(std::move(station));
  }
  plan.validate(path);
  return plan;
}

BodyPlan load_body_plan_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw core::InputError(path + ": cannot open the body plan file");
  BodyPlan plan;
  std::string line;
  int lineno = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto hash = line.find('#');
    if (hash != std::string::npos) line = line.substr(0, hash);
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      const auto a = cell.find_first_not_of(" \t"), b = cell.find_last_not_of(" \t");
      cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
    }
    const std::string at = path + ":" + std::to_string(lineno);
    if (!header) {
      if (cells.size() != 3 || cells[0] != "x_m" || cells[1] != "z_m" || cells[2] != "y_m")
        throw core::InputError(at + ": expected the header 'x_m,z_m,y_m'");
      header = true;
      continue;
    }
    if (cells.size() != 3)
      throw core::InputError(at + ": expected three numbers x_m,z_m,y_m, got " +
                             std::to_string(cells.size()) + " fields");
    double v[3];
    const char* names[3] = {"x_m", "z_m", "y_m"};
    for (int c = 0; c < 3; ++c) {
      char* end = nullptr;
      v[c] = std::strtod(cells[c].c_str(), &end);
      if (cells[c].empty() || *end != '\0' || !std::isfinite(v[c]))
        throw core::InputError(at + ": " + names[c] + ": expected a number, got '" + cells[c] +
                               "'");
    }
    if (plan.stations.empty() || v[0] != plan.stations.back().x_m) {
      if (!plan.stations.empty() && v[0] < plan.stations.back().x_m)
        throw core::InputError(at + ": x_m: expected stations in increasing x, got " + num(v[0]) +
                               " after " + num(plan.stations.back().x_m));
      plan.stations.push_back(Station{v[0], {}, {}});
    }
    Station& st = plan.stations.back();
    if (!st.z_m.empty() && !(v[1] > st.z_m.back()))
      throw core::InputError(at + ": z_m: expected z strictly increasing within station x = " +
                             num(v[0]) + ", got " + num(v[1]) + " after " + num(st.z_m.back()));
    if (v[2] < 0.0)
      throw core::InputError(at + ": y_m: expected a half-breadth >= 0, got " + num(v[2]));
    st.z_m.push_back(v[1]);
    st.y_m.push_back(v[2]);
  }
  if (!header) throw core::InputError(path + ": empty file, expected the header 'x_m,z_m,y_m'");
  plan.validate(path);
  return plan;
}

void LoadingCondition::validate() const {
  auto bad = [](const std::string& key, const std::string& what, double v) {
    throw core::InputError("loading." + key + ": expected " + what + ", got " + num(v));
  };
  if (!(draught_m > 0.0) || !std::isfinite(draught_m))
    bad("draught_m", "a positive number", draught_m);
  if (!std::isfinite(trim_m)) bad("trim_m", "a finite number", trim_m);
  if (!(mass_kg >= 0.0) || !std::isfinite(mass_kg))
    bad("mass_kg", "a number >= 0 (0: displacement)", mass_kg);
  if (!std::isnan(lcg_m) && !std::isfinite(lcg_m)) bad("lcg_m", "a finite number", lcg_m);
  if (!(kg_m > 0.0) || !std::isfinite(kg_m)) bad("kg_m", "a positive number", kg_m);
  for (auto [key, v] : {std::pair{"roll_radius_of_gyration_m", roll_radius_of_gyration_m},
                        std::pair{"pitch_radius_of_gyration_m", pitch_radius_of_gyration_m},
                        std::pair{"yaw_radius_of_gyration_m", yaw_radius_of_gyration_m}}) {
    if (!std::isnan(v) && !(v > 0.0 && std::isfinite(v))) bad(key, "a positive number", v);
  }
  if (!(water_depth_m > 0.0))
    bad("water_depth_m", "a positive number (or infinity)", water_depth_m);
  if (!(water_density_kg_m3 > 0.0) || !std::isfinite(water_density_kg_m3))
    bad("water_density_kg_m3", "a positive number", water_density_kg_m3);
  if (!(gravity_m_s2 > 0.0) || !std::isfinite(gravity_m_s2))
    bad("gravity_m_s2", "a positive number", gravity_m_s2);
}

}  // namespace icesim::hydro
