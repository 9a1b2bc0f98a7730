#pragma once
// Reading and writing WAMIT-format output files (WAMIT User Manual, "Description of output"):
//   ROOT.1   rows  PER I J Abar [Bbar]       Abar = A / (rho L^k), Bbar = B / (rho w L^k)
//   ROOT.3   rows  PER BETA I |X| phase Re Im   Xbar = X / (rho g L^m)  (per unit wave amplitude)
//   ROOT.hst rows  I J Cbar                  Cbar = C / (rho g L^k)
// with k = 3, 4, 5 (added mass, damping) and 2, 3, 4 (stiffness) for translation-translation,
// coupled and rotation-rotation pairs, m = 2 for forces (I <= 3) and 3 for moments (I >= 4).
// PER = -1 is w = 0 and PER = 0 is w = inf (A only: 4 columns, a fifth is accepted and ignored).
// BETA is in degrees, phase in degrees; Re and Im are used, |X| and phase are only parsed.
// The first column is the wave period in seconds (WAMIT's default output, IPEROUT = 1); files
// written with IPEROUT = 2 (radian frequency) or 3 (frequency in Hz) are read by setting
// `first_column`; the limits -1 and 0 keep their meaning (w = 0 and w = inf) in every mode (an
// assumption: check one's own files). Any subset of DOFs 1..6 and of headings may be present;
// absent entries are zero. Blank lines and lines starting with '#' or '%' are skipped.
#include <filesystem>
#include <limits>
#include <string>

#include "hydro/hydro_database.hpp"

namespace icesim::hydro {

enum class WamitFirstColumn { period_s, angular_frequency_rad_s, frequency_hz };

struct WamitOptions {
  double rho_kg_m3 = 1025.0;
  double g_m_s2 = 9.80665;
  double length_scale_m = 1.0;  // WAMIT's ULEN
  double water_depth_m = std::numeric_limits<double>::infinity();
  WamitFirstColumn first_column = WamitFirstColumn::period_s;
  // Throws core::InputError naming "wamit.<key>".
  void validate() const;
};

// Paths of the three files; an empty path is not read (or not written).
struct WamitFiles {
  std::filesystem::path added_mass_damping;  // ROOT.1
  std::filesystem::path excitation;          // ROOT.3
  std::filesystem::path hydrostatics;        // ROOT.hst
  // ROOT.1, plus ROOT.3 and ROOT.hst where they exist (for reading) or always (for writing).
  static WamitFiles from_root(const std::filesystem::path& root, bool only_existing);
};

// Reads the files into a dimensional database and validates it. Throws core::InputError naming
// "file:line: what was expected, got what" for malformed rows, and the file for I/O failures.
// ROOT.1 is required; the frequencies of ROOT.3 must be those of ROOT.1.
HydroDatabase read_wamit(const WamitFiles& files, const WamitOptions& options = {});

// Writes the database in WAMIT format (non-dimensionalised with the database's rho, g and L,
// 17 significant digits so that a round trip is exact to round-off). Entries that are exactly zero
// in both A and B (or X, or C) are omitted, as WAMIT does for absent modes. Throws core::RunError
// on I/O failure.
void write_wamit(const HydroDatabase& db, const WamitFiles& files,
                 WamitFirstColumn first_column = WamitFirstColumn::period_s);

}  // namespace icesim::hydro
