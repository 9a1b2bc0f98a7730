#pragma once
// A small JSON value (objects, strings, numbers, booleans, null; no arrays) with a writer and a
// strict parser: enough for the stats.json files the sweep writes and reads back on --resume.
#include <string>
#include <vector>

namespace icesim::tools {

struct JsonMember;

struct JsonValue {
  enum class Kind { kNull, kBool, kNumber, kString, kObject };
  Kind kind = Kind::kNull;
  bool boolean = false;
  double number = 0.0;
  std::string text;
  // In insertion order. A vector of a type completed below (allowed for std::vector since
  // C++17); a std::pair holding the incomplete JsonValue here is not, and clang refuses it.
  std::vector<JsonMember> members;

  static JsonValue null();
  // Non-finite numbers become null: JSON has no NaN.
  static JsonValue of(double v);
  static JsonValue of(const std::string& s);
  static JsonValue of_bool(bool b);
  static JsonValue object();

  JsonValue& set(const std::string& key, JsonValue value);  // appends or replaces
  const JsonValue* find(const std::string& key) const;      // nullptr when absent
  bool is_null() const { return kind == Kind::kNull; }
};

struct JsonMember {
  std::string key;
  JsonValue value;
};

inline JsonValue JsonValue::null() { return {}; }
inline JsonValue JsonValue::object() {
  JsonValue v;
  v.kind = Kind::kObject;
  return v;
}

// Compact one-line text (numbers with 17 significant digits, so they read back exactly).
std::string to_json(const JsonValue& v);
// Throws std::runtime_error with the offset on malformed text or trailing characters.
JsonValue parse_json(const std::string& text);

}  // namespace icesim::tools
