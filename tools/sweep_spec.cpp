#include "tools/sweep_spec.hpp"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/errors.hpp"

namespace icesim::tools {

namespace {

struct Axis {
  std::string name;
  std::string id_prefix;
  // One entry per value: the parameters it sets (name, value text) and the --set overrides.
  std::vector<std::vector<std::pair<std::string, std::string>>> params;
  std::vector<std::vector<std::string>> overrides;
  std::vector<std::string> labels;
};

class Reader {
 public:
  Reader(std::string name) : name_(std::move(name)) {}

  [[noreturn]] void fail(const YAML::Node& n, const std::string& key,
                         const std::string& expected) const {
    std::string where = name_;
    if (n.IsDefined() && n.Mark().line >= 0)
      where += ":" + std::to_string(n.Mark().line + 1) + ":" + std::to_string(n.Mark().column + 1);
    std::string got = "nothing";
    if (n.IsDefined() && n.IsScalar()) got = n.Scalar();
    if (n.IsMap()) got = "a mapping";
    if (n.IsSequence()) got = n.size() == 0 ? "an empty list" : "a list";
    throw core::InputError(where + ": " + key + ": expected " + expected + ", got " + got);
  }

  void only_keys(const YAML::Node& map, const std::string& path,
                 const std::set<std::string>& known) const {
    for (const auto& kv : map) {
      const std::string k = kv.first.Scalar();
      if (!known.count(k))
        fail(kv.first, path + (path.empty() ? "" : ".") + k, "a known key (see docs/sweep.md)");
    }
  }

  std::string scalar(const YAML::Node& n, const std::string& key) const {
    if (!n.IsDefined() || !n.IsScalar() || n.Scalar().empty()) fail(n, key, "a value");
    return n.Scalar();
  }

  // One key path or a list of them (a parameter may drive several keys, e.g. width and length).
  std::vector<std::string> keys(const YAML::Node& n, const std::string& key) const {
    std::vector<std::string> out;
    if (n.IsSequence()) {
      for (std::size_t i = 0; i < n.size(); ++i)
        out.push_back(scalar(n[i], key + "[" + std::to_string(i) + "]"));
      if (out.empty()) fail(n, key, "at least one key path");
    } else {
      out.push_back(scalar(n, key));
    }
    for (const std::string& k : out)
      if (k.find('=') != std::string::npos || k.find(' ') != std::string::npos)
        fail(n, key, "a key path like blocks.ice.field.concentration");
    return out;
  }

 private:
  std::string name_;
};

// Readable id parts: letters, digits, '.', '+', '-' kept; anything else becomes '-'.
std::string sanitise(const std::string& s) {
  std::string out;
  for (char c : s)
    out +=
        (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '+' || c == '-') ? c : '-';
  return out;
}

// A value as --set takes it: scalars as written, lists and mappings as flow YAML ([1, 0, 0]).
std::string value_text(const Reader& r, const YAML::Node& v, const std::string& key) {
  if (!v.IsDefined() || v.IsNull()) r.fail(v, key, "a value");
  if (v.IsScalar()) return v.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << v;
  return e.c_str();
}

Axis read_axis(const Reader& r, const YAML::Node& a, const std::string& path) {
  if (!a.IsMap()) r.fail(a, path, "a mapping with name, key (or keys) and values");
  r.only_keys(a, path, {"name", "key", "keys", "values", "id", "labels"});
  Axis axis;
  axis.name = r.scalar(a["name"], path + ".name");
  axis.id_prefix = a["id"] ? sanitise(r.scalar(a["id"], path + ".id")) : sanitise(axis.name);
  const YAML::Node values = a["values"];
  if (!values.IsSequence() || values.size() == 0)
    r.fail(values, path + ".values", "a non-empty list");
  if (a["key"] && a["keys"]) r.fail(a["keys"], path + ".keys", "either key or keys, not both");
  if (a["key"]) {
    const std::vector<std::string> keys = r.keys(a["key"], path + ".key");
    for (std::size_t i = 0; i < values.size(); ++i) {
      const std::string v = value_text(r, values[i], path + ".values[" + std::to_string(i) + "]");
      axis.params.push_back({{axis.name, v}});
      std::vector<std::string> o;
      for (const std::string& k : keys) o.push_back(k + "=" + v);
      axis.overrides.push_back(o);
      axis.labels.push_back(sanitise(v));
    }
  } else if (a["keys"]) {
    const YAML::Node km = a["keys"];
    if (!km.IsMap() || km.size() == 0) r.fail(km, path + ".keys", "a mapping param_name: key.path");
    std::vector<std::pair<std::string, std::vector<std::string>>> params;
    for (const auto& kv : km)
      params.emplace_back(kv.first.Scalar(),
                          r.keys(kv.second, path + ".keys." + kv.first.Scalar()));
    for (std::size_t i = 0; i < values.size(); ++i) {
      const std::string vp = path + ".values[" + std::to_string(i) + "]";
      const YAML::Node v = values[i];
      if (!v.IsMap()) r.fail(v, vp, "a mapping with a value for every parameter in keys");
      std::set<std::string> names;
      for (const auto& [n, k] : params) names.insert(n);
      r.only_keys(v, vp, names);
      std::vector<std::pair<std::string, std::string>> pv;
      std::vector<std::string> o;
      for (const auto& [n, ks] : params) {
        if (!v[n]) r.fail(v, vp + "." + n, "a value (every parameter in keys needs one)");
        const std::string text = value_text(r, v[n], vp + "." + n);
        pv.emplace_back(n, text);
        for (const std::string& k : ks) o.push_back(k + "=" + text);
      }
      axis.labels.push_back(sanitise(pv.front().second));
      axis.params.push_back(pv);
      axis.overrides.push_back(o);
    }
  } else {
    r.fail(a, path + ".key", "a key path (or keys: for a coupled axis)");
  }
  if (a["labels"]) {
    const YAML::Node l = a["labels"];
    if (!l.IsSequence() || l.size() != values.size())
      r.fail(l, path + ".labels",
             "a list with one label per value (" + std::to_string(values.size()) + ")");
    for (std::size_t i = 0; i < l.size(); ++i)
      axis.labels[i] = sanitise(r.scalar(l[i], path + ".labels[" + std::to_string(i) + "]"));
  }
  return axis;
}

}  // namespace

SweepSpec parse_sweep(const std::string& text, const std::string& name, const std::string& base_dir,
                      const std::vector<std::string>& extra_sets) {
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw core::InputError(name + ":" + std::to_string(e.mark.line + 1) + ":" +
                           std::to_string(e.mark.column + 1) + ": not valid YAML: " + e.msg);
  }
  const Reader r(name);
  if (!doc.IsMap()) r.fail(doc, "sweep", "a mapping with scenario and axes");
  r.only_keys(doc, "", {"description", "scenario", "set", "axes", "stats"});
  SweepSpec spec;
  spec.file = name;
  spec.scenario = (std::filesystem::path(base_dir) / r.scalar(doc["scenario"], "scenario"))
                      .lexically_normal()
                      .string();
  if (const YAML::Node s = doc["set"]) {
    if (!s.IsMap()) r.fail(s, "set", "a mapping key.path: value");
    for (const auto& kv : s)
      spec.set.push_back(kv.first.Scalar() + "=" +
                         value_text(r, kv.second, "set." + kv.first.Scalar()));
  }
  for (const std::string& s : extra_sets) spec.set.push_back(s);
  if (const YAML::Node st = doc["stats"]) {
    if (!st.IsMap()) r.fail(st, "stats", "a mapping");
    r.only_keys(st, "stats", {"force", "top_fraction", "cut_region", "peak_method", "threshold"});
    if (st["force"]) spec.force_dataset = r.scalar(st["force"], "stats.force");
    try {
      if (st["top_fraction"]) spec.stats.top_fraction = st["top_fraction"].as<double>();
      if (st["threshold"]) spec.stats.threshold_n = st["threshold"].as<double>();
    } catch (const YAML::Exception&) {
      r.fail(st["top_fraction"] ? st["top_fraction"] : st["threshold"], "stats", "a number");
    }
    if (st["cut_region"]) spec.stats.cut_region = r.scalar(st["cut_region"], "stats.cut_region");
    if (st["peak_method"]) {
      const std::string m = r.scalar(st["peak_method"], "stats.peak_method");
      if (m != "events" && m != "upcrossing")
        r.fail(st["peak_method"], "stats.peak_method", "events or upcrossing");
      spec.stats.method = m == "events" ? PeakMethod::kEvents : PeakMethod::kUpcrossing;
    }
    try {
      spec.stats.validate();
    } catch (const core::InputError& e) {
      throw core::InputError(name + ": stats: " + e.what());
    }
  }
  const YAML::Node axes_node = doc["axes"];
  if (!axes_node.IsSequence() || axes_node.size() == 0)
    r.fail(axes_node, "axes", "a non-empty list");
  std::vector<Axis> axes;
  std::set<std::string> param_names;
  for (std::size_t i = 0; i < axes_node.size(); ++i) {
    const std::string path = "axes[" + std::to_string(i) + "]";
    axes.push_back(read_axis(r, axes_node[i], path));
    for (const auto& [n, v] : axes.back().params.front()) {
      if (!param_names.insert(n).second)
        r.fail(axes_node[i], path, "parameter names no other axis uses ('" + n + "' repeats)");
      spec.parameter_names.push_back(n);
    }
  }
  // Full factorial, first axis slowest: the index is a mixed-radix number over the axes.
  std::size_t total = 1;
  for (const Axis& a : axes) total *= a.params.size();
  std::map<std::string, std::size_t> seen;
  for (std::size_t c = 0; c < total; ++c) {
    SweepCase sc;
    sc.index = c;
    std::size_t rest = c;
    std::vector<std::size_t> pick(axes.size());
    for (std::size_t k = axes.size(); k-- > 0;) {
      pick[k] = rest % axes[k].params.size();
      rest /= axes[k].params.size();
    }
    for (std::size_t k = 0; k < axes.size(); ++k) {
      const Axis& a = axes[k];
      if (k) sc.id += '_';
      sc.id += a.id_prefix + a.labels[pick[k]];
      for (const auto& p : a.params[pick[k]]) sc.parameters.push_back(p);
      for (const auto& o : a.overrides[pick[k]]) sc.overrides.push_back(o);
    }
    if (const auto it = seen.find(sc.id); it != seen.end())
      throw core::InputError(name + ": axes: cases " + std::to_string(it->second) + " and " +
                             std::to_string(c) + " have the same id '" + sc.id +
                             "' (give the axes distinct id: prefixes or labels:)");
    seen[sc.id] = c;
    spec.cases.push_back(std::move(sc));
  }
  return spec;
}

SweepSpec load_sweep(const std::string& path, const std::vector<std::string>& extra_sets) {
  std::ifstream in(path);
  if (!in) throw core::InputError(path + ": cannot open the sweep file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_sweep(ss.str(), path, std::filesystem::path(path).parent_path().string(),
                     extra_sets);
}

std::vector<std::size_t> select_cases(const SweepSpec& spec, const std::string& only) {
  std::vector<std::size_t> out;
  std::stringstream ss(only);
  std::string id;
  while (std::getline(ss, id, ',')) {
    if (id.empty()) continue;
    std::size_t found = spec.cases.size();
    for (const SweepCase& c : spec.cases)
      if (c.id == id) found = c.index;
    if (found == spec.cases.size())
      throw core::InputError("--only: no case '" + id + "' in " + spec.file +
                             " (icesim sweep FILE --list shows them)");
    out.push_back(found);
  }
  if (out.empty()) throw core::InputError("--only: expected case ids separated by commas");
  return out;
}

}  // namespace icesim::tools
