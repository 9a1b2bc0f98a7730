#pragma once
// Read access to an icesim results file (docs/results.md) for the commands that post-process
// runs (stats, water-entry): dataset listing, numeric [n] / [n, w] datasets and scalar strings.
// Every failure is a core::InputError naming the file and the dataset.
#include <hdf5.h>

#include <string>
#include <vector>

namespace icesim::tools {

struct Dataset {
  std::vector<double> values;  // row-major
  std::size_t rows = 0;
  std::size_t width = 1;  // 1 for a [n] dataset
};

class ResultsFile {
 public:
  explicit ResultsFile(const std::string& path);  // throws if missing or not HDF5
  ~ResultsFile();
  ResultsFile(const ResultsFile&) = delete;
  ResultsFile& operator=(const ResultsFile&) = delete;

  const std::string& path() const { return path_; }
  // Every dataset's absolute path, in HDF5 name order.
  const std::vector<std::string>& datasets() const { return names_; }
  bool has(const std::string& name) const;
  Dataset read(const std::string& name) const;             // a [n] or [n, w] dataset of numbers
  std::string read_string(const std::string& name) const;  // a scalar string (e.g. /meta/scenario)

 private:
  std::string path_;
  hid_t file_ = -1;
  std::vector<std::string> names_;
};

}  // namespace icesim::tools
