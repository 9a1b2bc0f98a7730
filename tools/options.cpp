#include "tools/options.hpp"

#include <cmath>

namespace icesim::tools {

Options::Options(const std::vector<std::string>& args, const std::set<std::string>& with_value,
                 const std::set<std::string>& switches)
    : args_(args) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.size() > 1 && a[0] == '-' && !(a.size() > 1 && (std::isdigit(a[1]) || a[1] == '.'))) {
      std::string name = a, val;
      const auto eq = a.find('=');
      const bool inline_value = eq != std::string::npos;
      if (inline_value) {
        name = a.substr(0, eq);
        val = a.substr(eq + 1);
      }
      if (with_value.count(name)) {
        if (!inline_value) {
          if (i + 1 >= args.size()) throw UsageError{name + " needs a value"};
          val = args[++i];
        }
        values_.emplace(name, val);
      } else if (switches.count(name) && !inline_value) {
        switches_.insert(name);
      } else {
        throw UsageError{"unknown option '" + a + "'"};
      }
    } else {
      positional_.push_back(a);
    }
  }
}

std::string Options::value(const std::string& name, const std::string& fallback) const {
  auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  if (values_.count(name) > 1) throw UsageError{name + " given more than once"};
  return it->second;
}

std::vector<std::string> Options::values(const std::string& name) const {
  std::vector<std::string> v;
  auto [a, b] = values_.equal_range(name);
  for (auto it = a; it != b; ++it) v.push_back(it->second);
  return v;
}

double Options::number(const std::string& name, double fallback) const {
  if (!has(name)) return fallback;
  const std::string s = value(name, "");
  try {
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    if (used != s.size() || !std::isfinite(v)) throw std::invalid_argument(s);
    return v;
  } catch (const std::exception&) {
    throw UsageError{name + ": expected a number, got '" + s + "'"};
  }
}

double Options::required_number(const std::string& name) const {
  if (!has(name)) throw UsageError{name + " is required"};
  return number(name, 0.0);
}

long Options::integer(const std::string& name, long fallback) const {
  const double v = number(name, static_cast<double>(fallback));
  if (v != std::floor(v)) throw UsageError{name + ": expected a whole number"};
  // A double outside long's range has no long value: casting it would be undefined behaviour,
  // so it is refused here rather than turning into some other number. -2^63 and 2^63 are exact.
  constexpr double kLimit = 9223372036854775808.0;  // 2^63
  if (!(v >= -kLimit && v < kLimit))
    throw UsageError{name + ": expected a whole number of magnitude below 2^63, got '" +
                     value(name, "") + "'"};
  return static_cast<long>(v);
}

std::string Options::joined() const {
  std::string s;
  for (const auto& a : args_) s += (s.empty() ? "" : " ") + a;
  return s;
}

}  // namespace icesim::tools
