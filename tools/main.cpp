// The icesim command-line program: dispatches to the subcommands in tools/.
#include "tools/cli.hpp"

int main(int argc, char** argv) { return icesim::tools::run_cli(argc, argv); }
