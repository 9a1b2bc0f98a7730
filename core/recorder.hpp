#pragma once
// HDF5 results recorder. Layout (docs/results.md):
//   /time                          [n] s
//   /<block>/<output>              [n] or [n, width], attribute `units` (and `columns`)
//     pose outputs:   <output>_position [n,3] m, <output>_orientation [n,4] (quaternion w,x,y,z)
//     twist outputs:  <output>_linear [n,3] m/s, <output>_angular [n,3] rad/s
//     wrench outputs: <output>_force [n,3] N, <output>_moment [n,3] N m
//   /<block>/state/<segment>       [n] or [n, size] with the segment's units
//   /meta/...                      icesim_version, git_hash, scenario (resolved YAML), seed, ...
// Datasets are chunked and deflate-compressed. The file is written under a temporary name in the
// same directory and renamed to its final name only by finish(): a killed run never leaves a file
// that looks complete.
#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/system.hpp"

namespace icesim::core {

struct RunMetadata {
  std::string icesim_version;
  std::string git_hash;
  std::string scenario_file;
  std::string resolved_scenario;  // the fully resolved YAML text, defaults included
  std::string overrides;          // the --set overrides, one per line
  std::string command_line;
  std::uint64_t seed = 0;
};

class Recorder {
 public:
  Recorder(std::string final_path, const System& system, RunMetadata meta);
  ~Recorder();  // abandons (deletes the temporary file) unless finish() was called
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Appends one row: time and every recorded signal. Call after System::evaluate_outputs(t, x).
  void sample(double t, const System& system, std::span<const double> x);
  // Adds a dataset outside the time series (e.g. a histogram computed after the run).
  void write_array(const std::string& path, const std::vector<double>& data,
                   const std::vector<std::size_t>& shape, const std::string& units);
  void write_scalar(const std::string& path, double value, const std::string& units);
  void write_string(const std::string& path, const std::string& value);
  // Flushes, writes /meta (with wall time and statistics), closes and renames into place.
  void finish(double wall_time_s, const std::map<std::string, double>& run_statistics = {});
  // Closes and deletes the temporary file.
  void abandon();

  const std::string& final_path() const { return final_path_; }
  std::size_t rows() const { return rows_; }

 private:
  struct Signal;
  void flush();
  void create_signal(const std::string& path, std::size_t width, const std::string& units,
                     const std::string& columns, std::size_t block, bool is_state,
                     std::size_t offset);

  std::string final_path_;
  std::string temp_path_;
  RunMetadata meta_;
  std::int64_t file_ = -1;  // hid_t
  std::vector<std::unique_ptr<Signal>> signals_;
  std::vector<double> time_buffer_;
  std::int64_t time_dataset_ = -1;
  std::size_t rows_ = 0;
  std::size_t flushed_rows_ = 0;
  bool open_ = false;
};

}  // namespace icesim::core
