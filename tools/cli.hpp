#pragma once
// The icesim command line. run_cli dispatches to one function per subcommand; each returns the
// process exit status: 0 success, 2 invalid input (file, key, value, flag), 1 a failed run.
#include <string>
#include <vector>

#include "core/block_registry.hpp"

namespace icesim::tools {

int run_cli(int argc, char** argv);

// Subcommands: args exclude the program and subcommand names.
int command_run(const std::vector<std::string>& args);
int command_check(const std::vector<std::string>& args);
int command_waves(const std::vector<std::string>& args);
int command_ice_field(const std::vector<std::string>& args);
int command_bench(const std::vector<std::string>& args);
int command_hydro(const std::vector<std::string>& args);
int command_water_entry(const std::vector<std::string>& args);
int command_stats(const std::vector<std::string>& args);
int command_sweep(const std::vector<std::string>& args);

// The registry of every block type of every module.
const core::BlockRegistry& block_catalog();

std::string version_string();
std::string git_hash();

// A usage error: the command prints it with the subcommand's usage and exits 2.
struct UsageError {
  std::string message;
};

}  // namespace icesim::tools
