#pragma once
// Reads the series the ice-load statistics need from a results file (docs/statistics.md):
// /time, the ice force on the hull (the one dataset whose name ends in `hull_wrench_force`, [n,3]
// N, unless one is named) and every floe-count series `/<block>/floes_in_<region>` [n].
#include <string>

#include "tools/ice_load_statistics.hpp"

namespace icesim::tools {

// `force_dataset` empty: find the one dataset ending in hull_wrench_force. A [n,3] force gives
// |F| per row; a [n] dataset is taken as a magnitude (|value|). Throws core::InputError naming the
// file and dataset when the file cannot be read or a dataset is missing or mis-shaped.
IceLoadSeries read_ice_load_series(const std::string& path, const std::string& force_dataset = "");

}  // namespace icesim::tools
