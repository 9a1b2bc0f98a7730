#pragma once
// icesim hydro fit (--wamit ROOT | --database FILE) [--out FILE] [--max-order N]
//                  [--tolerance E] [--rho RHO] [--ulen L]
// Identifies the state-space radiation models of a hydrodynamic database (hydro::radiation_fit),
// prints for every DOF pair with non-negligible damping its order and fit error, and writes the
// database with the models as HDF5 (default: the input name with "_fitted.h5").
// Bad flags throw tools::UsageError (exit 2); bad files core::InputError (exit 2); a pair that
// no order fits core::RunError (exit 1).
#include <string>
#include <vector>

namespace icesim::tools {

int command_hydro_fit(const std::vector<std::string>& args);

}  // namespace icesim::tools
