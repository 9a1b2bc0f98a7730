#pragma once
// icesim hydro strip: a hydrodynamic database from hull sections by strip theory.
//
//   icesim hydro strip --sections FILE --condition FILE [--speed U] [--headings DEG,DEG,...]
//                      [--frequencies W0:W1:N] [--panels N] [--wamit ROOT] [--mesh FILE]
//                      --out FILE
//
// Writes icesim's HDF5 database (hydro/hydro_database_h5.hpp) to --out, WAMIT-format ROOT.1,
// ROOT.3, ROOT.hst with --wamit (ULEN = 1 m), the closed hull mesh (.stl binary or .obj, origin at
// the database reference point) with --mesh, and prints a summary (hydrostatics, reference point,
// natural periods). Defaults: --speed 0, --headings 0,45,90,135,152,180, --frequencies
// 0.2:3.0:30 (N equally spaced rad/s), --panels 32 (Frank close-fit panels per half section).
// Bad flags are tools::UsageError, bad files core::InputError (both exit 2 from run_cli).
#include <string>
#include <vector>

namespace icesim::tools {

int command_hydro_strip(const std::vector<std::string>& args);

// The usage text (for the lead's `icesim hydro` help).
const char* hydro_strip_usage();

}  // namespace icesim::tools
