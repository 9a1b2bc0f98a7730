#pragma once
// Minimal, strict option parsing for the subcommands: unknown flags and missing values are usage
// errors (exit 2), so a typo never silently changes a run.
#include <map>
#include <set>
#include <string>
#include <vector>

#include "tools/cli.hpp"

namespace icesim::tools {

class Options {
 public:
  // `with_value`: flags taking a value (--out DIR or --out=DIR); `switches`: plain flags.
  Options(const std::vector<std::string>& args, const std::set<std::string>& with_value,
          const std::set<std::string>& switches);

  const std::vector<std::string>& positional() const { return positional_; }
  bool flag(const std::string& name) const { return switches_.count(name) > 0; }
  bool has(const std::string& name) const { return values_.count(name) > 0; }
  std::string value(const std::string& name, const std::string& fallback) const;
  std::vector<std::string> values(const std::string& name) const;
  // Numeric values, with a usage error naming the flag when the text is not a number.
  double number(const std::string& name, double fallback) const;
  double required_number(const std::string& name) const;
  long integer(const std::string& name, long fallback) const;
  std::string joined() const;

 private:
  std::vector<std::string> args_;
  std::vector<std::string> positional_;
  std::multimap<std::string, std::string> values_;
  std::set<std::string> switches_;
};

}  // namespace icesim::tools
