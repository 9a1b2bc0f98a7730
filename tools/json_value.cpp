#include "tools/json_value.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <utility>

namespace icesim::tools {

JsonValue JsonValue::of(double v) {
  JsonValue j;
  if (std::isfinite(v)) {
    j.kind = Kind::kNumber;
    j.number = v;
  }
  return j;
}

JsonValue JsonValue::of(const std::string& s) {
  JsonValue j;
  j.kind = Kind::kString;
  j.text = s;
  return j;
}

JsonValue JsonValue::of_bool(bool b) {
  JsonValue j;
  j.kind = Kind::kBool;
  j.boolean = b;
  return j;
}

JsonValue& JsonValue::set(const std::string& key, JsonValue value) {
  kind = Kind::kObject;
  for (auto& [k, v] : members)
    if (k == key) {
      v = std::move(value);
      return v;
    }
  members.push_back(JsonMember{key, std::move(value)});
  return members.back().value;
}

const JsonValue* JsonValue::find(const std::string& key) const {
  for (const auto& [k, v] : members)
    if (k == key) return &v;
  return nullptr;
}

namespace {

void write_string(const std::string& s, std::string& out) {
  out += '"';
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (u < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", u);
      out += buf;
    } else {
      out += c;
    }
  }
  out += '"';
}

void write(const JsonValue& v, std::string& out) {
  switch (v.kind) {
    case JsonValue::Kind::kNull:
      out += "null";
      break;
    case JsonValue::Kind::kBool:
      out += v.boolean ? "true" : "false";
      break;
    case JsonValue::Kind::kNumber: {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.17g", v.number);
      out += buf;
      break;
    }
    case JsonValue::Kind::kString:
      write_string(v.text, out);
      break;
    case JsonValue::Kind::kObject: {
      out += '{';
      bool first = true;
      for (const auto& [k, m] : v.members) {
        if (!first) out += ", ";
        first = false;
        write_string(k, out);
        out += ": ";
        write(m, out);
      }
      out += '}';
      break;
    }
  }
}

class Parser {
 public:
  explicit Parser(const std::string& t) : t_(t) {}

  JsonValue document() {
    JsonValue v = value();
    skip();
    if (p_ != t_.size()) fail("trailing characters");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("invalid JSON at offset " + std::to_string(p_) + ": " + what);
  }
  void skip() {
    while (p_ < t_.size() && (t_[p_] == ' ' || t_[p_] == '\n' || t_[p_] == '\t' || t_[p_] == '\r'))
      ++p_;
  }
  bool literal(const char* word) {
    const std::string w(word);
    if (t_.compare(p_, w.size(), w) != 0) return false;
    p_ += w.size();
    return true;
  }
  std::string string() {
    if (p_ >= t_.size() || t_[p_] != '"') fail("expected a string");
    ++p_;
    std::string s;
    while (true) {
      if (p_ >= t_.size()) fail("unterminated string");
      const char c = t_[p_++];
      if (c == '"') return s;
      if (c != '\\') {
        s += c;
        continue;
      }
      if (p_ >= t_.size()) fail("unterminated escape");
      const char e = t_[p_++];
      switch (e) {
        case 'n':
          s += '\n';
          break;
        case 't':
          s += '\t';
          break;
        case 'r':
          s += '\r';
          break;
        case 'u': {
          if (p_ + 4 > t_.size()) fail("short \\u escape");
          const long code = std::strtol(t_.substr(p_, 4).c_str(), nullptr, 16);
          p_ += 4;
          if (code >= 0x80) fail("only ASCII \\u escapes are supported");
          s += static_cast<char>(code);
          break;
        }
        default:
          s += e;  // \" \\ \/
      }
    }
  }
  JsonValue value() {
    skip();
    if (p_ >= t_.size()) fail("unexpected end");
    const char c = t_[p_];
    if (c == '{') return object();
    if (c == '"') return JsonValue::of(string());
    if (literal("null")) return JsonValue::null();
    if (literal("true")) return JsonValue::of_bool(true);
    if (literal("false")) return JsonValue::of_bool(false);
    const char* begin = t_.c_str() + p_;
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    if (end == begin) fail("expected a value");
    p_ += static_cast<std::size_t>(end - begin);
    JsonValue j;
    j.kind = JsonValue::Kind::kNumber;
    j.number = v;
    return j;
  }
  JsonValue object() {
    ++p_;  // {
    JsonValue o = JsonValue::object();
    skip();
    if (p_ < t_.size() && t_[p_] == '}') {
      ++p_;
      return o;
    }
    while (true) {
      skip();
      const std::string key = string();
      skip();
      if (p_ >= t_.size() || t_[p_] != ':') fail("expected ':'");
      ++p_;
      o.set(key, value());
      skip();
      if (p_ < t_.size() && t_[p_] == ',') {
        ++p_;
        continue;
      }
      if (p_ < t_.size() && t_[p_] == '}') {
        ++p_;
        return o;
      }
      fail("expected ',' or '}'");
    }
  }

  const std::string& t_;
  std::size_t p_ = 0;
};

}  // namespace

std::string to_json(const JsonValue& v) {
  std::string out;
  write(v, out);
  return out;
}

JsonValue parse_json(const std::string& text) { return Parser(text).document(); }

}  // namespace icesim::tools
