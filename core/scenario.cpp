#include "core/scenario.hpp"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"

namespace icesim::core {

namespace {

struct PathPart {
  std::string key;
  long index = -1;  // >= 0: a list index after the key
};

bool is_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

// "a.b[0][1].c" -> a, b, [0], [1], c
std::vector<PathPart> parse_path(const std::string& path, const std::string& where) {
  const std::string bad =
      where + ": expected key.path=value (e.g. blocks[0].mass=2), got \"" + path + "\"";
  std::vector<PathPart> parts;
  std::stringstream ss(path);
  std::string item;
  while (std::getline(ss, item, '.')) {
    const auto bracket = item.find('[');
    const std::string key = item.substr(0, bracket);
    if (!is_identifier(key)) throw InputError(bad);
    parts.push_back({key, -1});
    std::size_t pos = bracket;
    while (pos != std::string::npos && pos < item.size()) {
      const auto end = item.find(']', pos);
      if (item[pos] != '[' || end == std::string::npos || end == pos + 1) throw InputError(bad);
      const std::string digits = item.substr(pos + 1, end - pos - 1);
      if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9)
        throw InputError(bad);
      parts.push_back({"", std::stol(digits)});
      pos = end + 1;
    }
  }
  if (parts.empty() || path.back() == '.') throw InputError(bad);
  return parts;
}

}  // namespace

void apply_overrides(YAML::Node& doc, const std::vector<std::string>& overrides,
                     ParamSource& source) {
  for (const std::string& o : overrides) {
    const std::string where = "--set " + o;
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError(where + ": expected key.path=value, got \"" + o + "\"");
    const std::string path = o.substr(0, eq);
    const std::string value = o.substr(eq + 1);
    const std::vector<PathPart> parts = parse_path(path, where);
    YAML::Node value_node;
    try {
      value_node = YAML::Load(value);
    } catch (const YAML::Exception& e) {
      throw InputError(where + ": the value is not valid YAML: " + e.msg);
    }
    YAML::Node cur;
    cur.reset(doc);
    std::string walked;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const bool last = i + 1 == parts.size();
      const PathPart& p = parts[i];
      if (p.index >= 0) {
        if (!cur.IsSequence() || static_cast<std::size_t>(p.index) >= cur.size())
          throw InputError(where + ": " + walked + " has no entry [" + std::to_string(p.index) +
                           "]" +
                           (cur.IsSequence() ? " (it has " + std::to_string(cur.size()) + ")"
                                             : " (it is not a list)"));
        walked += "[" + std::to_string(p.index) + "]";
        if (last) {
          cur[static_cast<std::size_t>(p.index)] = value_node;
        } else {
          YAML::Node next = cur[static_cast<std::size_t>(p.index)];
          cur.reset(next);
        }
      } else if (cur.IsSequence()) {
        // blocks.<name>.key: a list of mappings is addressed by an element's `name:` (a block
        // without one is named after its `type:`, as load_scenario_text names it).
        std::size_t found = cur.size();
        for (std::size_t k = 0; k < cur.size() && found == cur.size(); ++k) {
          const YAML::Node e = cur[k];
          if (!e.IsMap()) continue;
          const YAML::Node n = e["name"] ? e["name"] : e["type"];
          if (n && n.IsScalar() && n.Scalar() == p.key) found = k;
        }
        if (found == cur.size())
          throw InputError(where + ": " + walked + " has no entry named '" + p.key + "'");
        walked += "[" + std::to_string(found) + "]";
        if (last) {
          cur[found] = value_node;
        } else {
          YAML::Node next = cur[found];
          cur.reset(next);
        }
      } else {
        if (cur.IsDefined() && !cur.IsNull() && !cur.IsMap())
          throw InputError(where + ": " + walked + " is not a mapping");
        walked += (walked.empty() ? "" : ".") + p.key;
        if (last) {
          cur[p.key] = value_node;
        } else {
          YAML::Node next = cur[p.key];
          if (!next.IsDefined() || next.IsNull()) {
            cur[p.key] = YAML::Node(YAML::NodeType::Map);
            next = cur[p.key];
          }
          cur.reset(next);
        }
      }
    }
    source.overrides[walked] = where;
  }
}

namespace {

SimulationSettings read_simulation(const ParamReader& r) {
  SimulationSettings s;
  s.duration_s = r.positive("duration");
  s.output_interval_s = r.positive("output_interval", 0.1);
  s.seed = static_cast<std::uint64_t>(r.integer("seed", 0, 4294967295L, 1));
  if (const auto ir = r.optional_child("integrator")) {
    s.integrator.method = ir->choice("method", integrator_methods(), "rk4");
    const bool fixed = s.integrator.fixed_step();
    s.integrator.step_s = fixed ? ir->positive("step", 1e-3) : ir->non_negative("step", 0.0);
    if (!fixed) {
      s.integrator.relative_tolerance = ir->in_range("relative_tolerance", 1e-14, 1e-1, 1e-6);
      s.integrator.absolute_tolerance = ir->in_range("absolute_tolerance", 1e-16, 1.0, 1e-9);
      s.integrator.max_step_s = ir->non_negative("max_step", 0.0);
    }
    if (fixed) {
      const double ratio = s.output_interval_s / s.integrator.step_s;
      if (std::abs(ratio - std::round(ratio)) > 1e-6 * ratio || ratio < 1 - 1e-9)
        r.fail("output_interval", "a whole multiple of simulation.integrator.step");
    }
  } else {
    r.mark_default("integrator");
  }
  if (s.output_interval_s > s.duration_s) r.fail("output_interval", "at most the duration");
  return s;
}

}  // namespace

Scenario load_scenario_text(const std::string& text, const std::string& name,
                            const std::vector<std::string>& overrides,
                            const BlockRegistry& registry, const std::string& base_dir) {
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(name + ":" + std::to_string(e.mark.line + 1) + ":" +
                     std::to_string(e.mark.column + 1) + ": not valid YAML: " + e.msg);
  }
  if (!doc.IsMap())
    throw InputError(name + ": expected a mapping with 'simulation' and 'blocks', got " +
                     describe_yaml(doc));
  auto source = std::make_shared<ParamSource>();
  source->file_name = name;
  apply_overrides(doc, overrides, *source);

  YAML::Node resolved(YAML::NodeType::Map);
  const ParamReader root(doc, source, resolved);
  Scenario sc;
  sc.file = name;
  sc.description = root.string("description", "");
  sc.settings = read_simulation(root.child("simulation"));
  sc.context.seed = sc.settings.seed;
  sc.context.scenario_dir = base_dir;
  sc.context.duration_s = sc.settings.duration_s;
  sc.context.step_s = sc.settings.integrator.fixed_step() ? sc.settings.integrator.step_s : 0.0;

  const auto env = root.optional_child("environment");
  if (registry.environment()) {
    sc.context.water = registry.environment()(env ? &*env : nullptr, sc.context);
  } else if (env) {
    root.fail("environment", "no environment section (this build has no water model)");
  }

  sc.system = std::make_unique<System>();
  std::vector<std::string> type_names = registry.types();
  for (const ParamReader& b : root.list("blocks")) {
    const std::string type = b.choice("type", type_names);
    const std::string block_name = b.string("name", type);
    if (sc.system->find(block_name) >= 0)
      b.fail("name", "a name no other block has (two blocks are named '" + block_name + "')");
    std::unique_ptr<Block> block;
    try {
      block = (*registry.find(type))(block_name, b, sc.context);
    } catch (const InputError& e) {
      const std::string msg = e.what();
      // Messages from a block's validate() name only the key: locate them at the block.
      if (msg.find(": ") != std::string::npos && msg.find(name) == 0) throw;
      if (msg.find("--set ") == 0) throw;
      throw InputError(b.location("") + ": " + b.path() + "." + msg);
    }
    sc.system->add(std::move(block));
  }
  for (const ParamReader& c : root.optional_list("connections")) {
    const std::string from = c.string("from");
    const std::string to = c.string("to");
    sc.system->connect(from, to, c.location("") + ": " + c.path());
  }
  ParamReader::check_all_consumed(doc, *source);
  sc.system->finalize();

  YAML::Emitter out;
  out << resolved;
  sc.resolved_yaml = out.c_str();
  for (const std::string& o : overrides) sc.overrides_text += o + "\n";
  return sc;
}

Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides,
                       const BlockRegistry& registry) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the scenario file");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string dir = std::filesystem::path(path).parent_path().string();
  // A pointer file holds only `use: other.yaml` (scenarios/quickstart.yaml is one).
  try {
    const YAML::Node doc = YAML::Load(ss.str());
    if (doc.IsMap() && doc.size() == 1 && doc["use"] && doc["use"].IsScalar()) {
      const std::string target =
          (std::filesystem::path(dir) / doc["use"].Scalar()).lexically_normal().string();
      if (target == path) throw InputError(path + ": 'use' points at itself");
      return load_scenario(target, overrides, registry);
    }
  } catch (const YAML::Exception&) {
    // Reported with its location by load_scenario_text below.
  }
  return load_scenario_text(ss.str(), path, overrides, registry, dir);
}

}  // namespace icesim::core
