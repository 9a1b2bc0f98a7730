// icesim hydro fit|strip ...: hydrodynamic databases (see docs/hydro_database.md).
#include "tools/cli.hpp"
#include "tools/command_hydro_fit.hpp"

namespace icesim::tools {

int command_hydro(const std::vector<std::string>& args) {
  if (args.empty()) throw UsageError{"expected a subcommand: fit"};
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (args[0] == "fit") return command_hydro_fit(rest);
  throw UsageError{"unknown hydro subcommand '" + args[0] + "' (available: fit)"};
}

}  // namespace icesim::tools
