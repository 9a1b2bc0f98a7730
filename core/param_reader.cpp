#include "core/param_reader.hpp"

#include <cmath>
#include <sstream>

#include "core/errors.hpp"

namespace icesim::core {

namespace {

std::string format_number(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

bool parse_double(const YAML::Node& n, double& out) {
  if (!n.IsScalar()) return false;
  const std::string& text = n.Scalar();
  if (text.empty()) return false;
  // YAML's own spellings of infinity are accepted; "nan" never is.
  if (text == ".inf" || text == ".Inf" || text == "inf") {
    out = std::numeric_limits<double>::infinity();
    return true;
  }
  try {
    std::size_t used = 0;
    out = std::stod(text, &used);
    if (used != text.size()) return false;
    return !std::isnan(out);
  } catch (const std::exception&) {
    return false;
  }
}

std::string range_text(double lo, double hi) {
  const bool has_lo = std::isfinite(lo);
  const bool has_hi = std::isfinite(hi);
  if (has_lo && has_hi) return "a number from " + format_number(lo) + " to " + format_number(hi);
  if (has_lo) return "a number >= " + format_number(lo);
  if (has_hi) return "a number <= " + format_number(hi);
  return "a number";
}

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

std::string describe_yaml(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsMap()) return "a mapping";
  if (n.IsSequence()) return "a list";
  const std::string& s = n.Scalar();
  return s.empty() ? "an empty value" : s;
}

ParamReader::ParamReader(YAML::Node node, std::shared_ptr<ParamSource> source, YAML::Node resolved,
                         std::string path)
    : node_(std::move(node)),
      source_(std::move(source)),
      resolved_(std::move(resolved)),
      path_(std::move(path)) {}

std::string ParamReader::key_path(const std::string& key) const {
  if (key.empty()) return path_;
  if (path_.empty()) return key;
  return path_ + "." + key;
}

bool ParamReader::has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

std::string ParamReader::location(const std::string& key) const {
  const std::string full = key_path(key);
  // A value (or a parent of it) given with --set is located on the command line.
  for (const auto& [p, text] : source_->overrides) {
    if (full == p || full.rfind(p + ".", 0) == 0 || full.rfind(p + "[", 0) == 0) return text;
  }
  YAML::Node n = (!key.empty() && node_.IsMap() && node_[key].IsDefined()) ? node_[key] : node_;
  const YAML::Mark m = n.Mark();
  std::string loc = source_->file_name;
  if (m.line >= 0) loc += ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
  return loc;
}

void ParamReader::fail(const std::string& key, const std::string& expected) const {
  const std::string full = key_path(key);
  std::string got;
  if (!key.empty() && node_.IsMap() && node_[key].IsDefined()) {
    got = ", got " + describe_yaml(node_[key]);
  } else if (!key.empty()) {
    throw InputError(location("") + ": " + full + ": missing required key (expected " + expected +
                     ")");
  }
  throw InputError(location(key) + ": " + (full.empty() ? "(top level)" : full) + ": expected " +
                   expected + got);
}

void ParamReader::mark(const std::string& key) const { source_->consumed.insert(key_path(key)); }

YAML::Node ParamReader::value_node(const std::string& key, const std::string& expected) const {
  if (!node_.IsMap()) fail("", "a mapping");
  YAML::Node n = node_[key];
  if (!n.IsDefined() || n.IsNull()) fail(key, expected);
  mark(key);
  return n;
}

double ParamReader::read_number(const std::string& key, const std::optional<double>& fallback,
                                double lo, double hi, const std::string& expected) const {
  double v = 0.0;
  if (!has(key)) {
    if (!fallback) fail(key, expected);
    mark(key);
    v = *fallback;
  } else {
    YAML::Node n = value_node(key, expected);
    if (!parse_double(n, v) || v < lo || v > hi) fail(key, expected);
  }
  resolved_[key] = v;
  return v;
}

double ParamReader::number(const std::string& key) const {
  return read_number(key, std::nullopt, -kInf, kInf, "a number");
}
double ParamReader::number(const std::string& key, double fallback) const {
  return read_number(key, fallback, -kInf, kInf, "a number");
}
double ParamReader::positive(const std::string& key) const {
  const double v = read_number(key, std::nullopt, 0.0, kInf, "a positive number");
  if (v <= 0.0) fail(key, "a positive number");
  return v;
}
double ParamReader::positive(const std::string& key, double fallback) const {
  const double v = read_number(key, fallback, 0.0, kInf, "a positive number");
  if (v <= 0.0) fail(key, "a positive number");
  return v;
}
double ParamReader::non_negative(const std::string& key) const {
  return read_number(key, std::nullopt, 0.0, kInf, "a number >= 0");
}
double ParamReader::non_negative(const std::string& key, double fallback) const {
  return read_number(key, fallback, 0.0, kInf, "a number >= 0");
}
double ParamReader::in_range(const std::string& key, double lo, double hi) const {
  return read_number(key, std::nullopt, lo, hi, range_text(lo, hi));
}
double ParamReader::in_range(const std::string& key, double lo, double hi, double fallback) const {
  return read_number(key, fallback, lo, hi, range_text(lo, hi));
}
double ParamReader::angle_deg(const std::string& key, double fallback_deg) const {
  return read_number(key, fallback_deg, -kInf, kInf, "an angle in degrees") * M_PI / 180.0;
}

long ParamReader::integer(const std::string& key, long lo, long hi) const {
  const std::string expected =
      "a whole number from " + std::to_string(lo) + " to " + std::to_string(hi);
  YAML::Node n = value_node(key, expected);
  double v = 0.0;
  if (!parse_double(n, v) || v != std::floor(v) || v < static_cast<double>(lo) ||
      v > static_cast<double>(hi))
    fail(key, expected);
  resolved_[key] = static_cast<long>(v);
  return static_cast<long>(v);
}
long ParamReader::integer(const std::string& key, long lo, long hi, long fallback) const {
  if (!has(key)) {
    mark(key);
    resolved_[key] = fallback;
    return fallback;
  }
  return integer(key, lo, hi);
}

bool ParamReader::boolean(const std::string& key, bool fallback) const {
  bool v = fallback;
  if (has(key)) {
    YAML::Node n = value_node(key, "true or false");
    const std::string& s = n.IsScalar() ? n.Scalar() : std::string();
    if (s == "true" || s == "True" || s == "yes") {
      v = true;
    } else if (s == "false" || s == "False" || s == "no") {
      v = false;
    } else {
      fail(key, "true or false");
    }
  } else {
    mark(key);
  }
  resolved_[key] = v;
  return v;
}

std::string ParamReader::string(const std::string& key) const {
  YAML::Node n = value_node(key, "a text value");
  if (!n.IsScalar()) fail(key, "a text value");
  resolved_[key] = n.Scalar();
  return n.Scalar();
}
std::string ParamReader::string(const std::string& key, const std::string& fallback) const {
  if (!has(key)) {
    mark(key);
    resolved_[key] = fallback;
    return fallback;
  }
  return string(key);
}

namespace {
std::string one_of(const std::vector<std::string>& options) {
  std::string s = "one of ";
  for (std::size_t i = 0; i < options.size(); ++i) s += (i ? ", " : "") + options[i];
  return s;
}
}  // namespace

std::string ParamReader::choice(const std::string& key,
                                const std::vector<std::string>& options) const {
  YAML::Node n = value_node(key, one_of(options));
  if (!n.IsScalar()) fail(key, one_of(options));
  for (const auto& o : options) {
    if (n.Scalar() == o) {
      resolved_[key] = o;
      return o;
    }
  }
  fail(key, one_of(options));
}
std::string ParamReader::choice(const std::string& key, const std::vector<std::string>& options,
                                const std::string& fallback) const {
  if (!has(key)) {
    mark(key);
    resolved_[key] = fallback;
    return fallback;
  }
  return choice(key, options);
}

std::vector<double> ParamReader::numbers(const std::string& key) const {
  YAML::Node n = value_node(key, "a list of numbers");
  if (!n.IsSequence()) fail(key, "a list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    double v = 0.0;
    if (!parse_double(n[i], v)) {
      const YAML::Mark m = n[i].Mark();
      throw InputError(source_->file_name + ":" + std::to_string(m.line + 1) + ":" +
                       std::to_string(m.column + 1) + ": " + key_path(key) + "[" +
                       std::to_string(i) + "]: expected a number, got " + describe_yaml(n[i]));
    }
    out.push_back(v);
  }
  YAML::Node r(YAML::NodeType::Sequence);
  for (double v : out) r.push_back(v);
  r.SetStyle(YAML::EmitterStyle::Flow);
  resolved_[key] = r;
  return out;
}
std::vector<double> ParamReader::numbers(const std::string& key,
                                         const std::vector<double>& fallback) const {
  if (!has(key)) {
    mark(key);
    YAML::Node r(YAML::NodeType::Sequence);
    for (double v : fallback) r.push_back(v);
    r.SetStyle(YAML::EmitterStyle::Flow);
    resolved_[key] = r;
    return fallback;
  }
  return numbers(key);
}

Vec3 ParamReader::vec3(const std::string& key) const {
  const std::vector<double> v = numbers(key);
  if (v.size() != 3) fail(key, "a list of 3 numbers [x, y, z]");
  return Vec3(v[0], v[1], v[2]);
}
Vec3 ParamReader::vec3(const std::string& key, const Vec3& fallback) const {
  const std::vector<double> v = numbers(key, {fallback.x(), fallback.y(), fallback.z()});
  if (v.size() != 3) fail(key, "a list of 3 numbers [x, y, z]");
  return Vec3(v[0], v[1], v[2]);
}

ParamReader ParamReader::child(const std::string& key) const {
  YAML::Node n = value_node(key, "a mapping");
  if (!n.IsMap()) fail(key, "a mapping");
  YAML::Node out = resolved_[key];
  if (!out.IsMap()) {
    out = YAML::Node(YAML::NodeType::Map);
    resolved_[key] = out;
  }
  return ParamReader(n, source_, out, key_path(key));
}

std::optional<ParamReader> ParamReader::optional_child(const std::string& key) const {
  if (!has(key)) {
    mark(key);
    return std::nullopt;
  }
  return child(key);
}

std::vector<ParamReader> ParamReader::list(const std::string& key) const {
  YAML::Node n = value_node(key, "a list");
  if (!n.IsSequence()) fail(key, "a list");
  YAML::Node out(YAML::NodeType::Sequence);
  std::vector<ParamReader> items;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string item_path = key_path(key) + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap()) {
      const YAML::Mark m = n[i].Mark();
      throw InputError(source_->file_name + ":" + std::to_string(m.line + 1) + ":" +
                       std::to_string(m.column + 1) + ": " + item_path +
                       ": expected a mapping, got " + describe_yaml(n[i]));
    }
    YAML::Node item_out(YAML::NodeType::Map);
    out.push_back(item_out);
    source_->consumed.insert(item_path);
    items.emplace_back(n[i], source_, out[out.size() - 1], item_path);
  }
  resolved_[key] = out;
  return items;
}

std::vector<ParamReader> ParamReader::optional_list(const std::string& key) const {
  if (!has(key)) {
    mark(key);
    return {};
  }
  return list(key);
}

YAML::Node ParamReader::raw(const std::string& key) const {
  YAML::Node n = value_node(key, "a value");
  resolved_[key] = YAML::Clone(n);
  return n;
}

namespace {
void check_node(const YAML::Node& node, const std::string& path, const ParamSource& source) {
  if (node.IsMap()) {
    for (const auto& kv : node) {
      const std::string key = kv.first.as<std::string>();
      const std::string full = path.empty() ? key : path + "." + key;
      if (!source.consumed.count(full)) {
        std::string loc;
        auto it = std::find_if(source.overrides.begin(), source.overrides.end(),
                               [&](const auto& o) { return o.first == full; });
        if (it != source.overrides.end()) {
          loc = it->second;
        } else {
          const YAML::Mark m = kv.first.Mark();
          loc = source.file_name + ":" + std::to_string(m.line + 1) + ":" +
                std::to_string(m.column + 1);
        }
        throw InputError(loc + ": " + full + ": unknown key (see docs/scenario.md for the keys)");
      }
      check_node(kv.second, full, source);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string item = path + "[" + std::to_string(i) + "]";
      if (source.consumed.count(item)) check_node(node[i], item, source);
    }
  }
}
}  // namespace

void ParamReader::check_all_consumed(const YAML::Node& root, const ParamSource& source) {
  check_node(root, "", source);
}

}  // namespace icesim::core
