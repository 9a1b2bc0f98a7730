#pragma once
// Reading validated parameters from scenario YAML. Every value a block reads goes through a
// ParamReader, which (1) checks type and range and reports errors as
//   file:line:column: key.path: expected <what>, got <value>
// (2) records the value actually used, defaults included, into the resolved scenario written to
// /meta, and (3) remembers which keys were read so that unknown keys are reported afterwards.
#include <yaml-cpp/yaml.h>

#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace icesim::core {

// What all readers of one document share: the file name, --set overrides, consumed key paths.
struct ParamSource {
  std::string file_name;
  std::map<std::string, std::string> overrides;  // key path -> "--set path=value" text
  std::set<std::string> consumed;                // full key paths that were read
};

class ParamReader {
 public:
  // Reader over the root mapping of a parsed document; `resolved` receives the values used.
  ParamReader(YAML::Node node, std::shared_ptr<ParamSource> source, YAML::Node resolved,
              std::string path = "");

  const std::string& path() const { return path_; }
  std::string key_path(const std::string& key) const;
  bool has(const std::string& key) const;

  // Numbers. `lo`/`hi` bound the value (inclusive); the message says what range was expected.
  double number(const std::string& key) const;
  double number(const std::string& key, double fallback) const;
  double positive(const std::string& key) const;
  double positive(const std::string& key, double fallback) const;
  double non_negative(const std::string& key) const;
  double non_negative(const std::string& key, double fallback) const;
  double in_range(const std::string& key, double lo, double hi) const;
  double in_range(const std::string& key, double lo, double hi, double fallback) const;
  // An angle given in degrees in the file; returned in radians.
  double angle_deg(const std::string& key, double fallback_deg) const;
  long integer(const std::string& key, long lo, long hi) const;
  long integer(const std::string& key, long lo, long hi, long fallback) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string string(const std::string& key) const;
  std::string string(const std::string& key, const std::string& fallback) const;
  std::string choice(const std::string& key, const std::vector<std::string>& options) const;
  std::string choice(const std::string& key, const std::vector<std::string>& options,
                     const std::string& fallback) const;
  Vec3 vec3(const std::string& key) const;
  Vec3 vec3(const std::string& key, const Vec3& fallback) const;
  std::vector<double> numbers(const std::string& key) const;
  std::vector<double> numbers(const std::string& key, const std::vector<double>& fallback) const;

  // Nested mappings and lists of mappings.
  ParamReader child(const std::string& key) const;
  std::optional<ParamReader> optional_child(const std::string& key) const;
  std::vector<ParamReader> list(const std::string& key) const;
  std::vector<ParamReader> optional_list(const std::string& key) const;

  // A raw scalar list element reader, for lists of plain values.
  YAML::Node raw(const std::string& key) const;

  // Throws InputError located at `key` (or at this mapping when key is empty).
  [[noreturn]] void fail(const std::string& key, const std::string& expected) const;
  // Throws InputError located at `key` when the check is false.
  void require(bool ok, const std::string& key, const std::string& expected) const {
    if (!ok) fail(key, expected);
  }
  // After everything is read: the first key nobody read is an error ("unknown key").
  static void check_all_consumed(const YAML::Node& root, const ParamSource& source);

  // Marks a key as known although it was absent (its defaults were used).
  void mark_default(const std::string& key) const { mark(key); }

  // Location prefix "file:line:col" of a node (or "--set ..." for overridden values).
  std::string location(const std::string& key) const;

 private:
  YAML::Node value_node(const std::string& key, const std::string& expected) const;
  double read_number(const std::string& key, const std::optional<double>& fallback, double lo,
                     double hi, const std::string& expected) const;
  void mark(const std::string& key) const;

  YAML::Node node_;
  std::shared_ptr<ParamSource> source_;
  mutable YAML::Node resolved_;  // a handle: writing through it from const readers is the point
  std::string path_;
};

// Describes a YAML value briefly for messages: the scalar text, "a mapping", "a list", "nothing".
std::string describe_yaml(const YAML::Node& n);

}  // namespace icesim::core
