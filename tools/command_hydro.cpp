// icesim hydro fit|strip ...: hydrodynamic databases (see docs/hydro_database.md).
#include "tools/cli.hpp"
#include "tools/command_hydro_fit.hpp"
#include "tools/command_hydro_strip.hpp"

namespace icesim::tools {

int command_hydro(const std::vector<std::string>& args) {
  if (args.empty()) throw UsageError{"expected a subcommand: fit or strip"};
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (args[0] == "fit") return command_hydro_fit(rest);
  if (args[0] == "strip") return command_hydro_strip(rest);
  throw UsageError{"unknown hydro subcommand '" + args[0] + "' (available: fit, strip)"};
}

}  // namespace icesim::tools
