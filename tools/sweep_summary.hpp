#pragma once
// The sweep's summary tables, DIR/summary.csv and DIR/summary.h5 (docs/sweep.md): one row per case
// with its parameters and statistics. Both are rewritten atomically (temporary file + rename).
#include <string>
#include <vector>

#include "tools/sweep_case.hpp"
#include "tools/sweep_spec.hpp"

namespace icesim::tools {

struct SummaryTable {
  std::vector<std::string> columns;
  std::vector<bool> numeric;                   // per column: numbers (NaN = empty) or text
  std::vector<std::vector<std::string>> text;  // [row][column], CSV text
  std::vector<std::vector<double>> numbers;    // [row][column], for numeric columns
};

// Columns: case_id, the sweep's parameters, significant_force, peak_count, max_force, mean_force,
// median_floes_<region> for every region any case reported, wall_time_s, status, error.
SummaryTable summary_table(const SweepSpec& spec, const std::vector<CaseOutcome>& outcomes);
void write_summary(const SweepSpec& spec, const std::vector<CaseOutcome>& outcomes,
                   const std::string& out_dir);

}  // namespace icesim::tools
