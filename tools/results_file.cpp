#include "tools/results_file.hpp"

#include <algorithm>
#include <filesystem>

#include "core/errors.hpp"

namespace icesim::tools {

namespace {

// Closes an HDF5 handle on scope exit.
struct Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Handle() {
    if (id >= 0) close(id);
  }
};

herr_t collect_dataset(hid_t group, const char* name, const H5L_info_t*, void* data) {
  const hid_t obj = H5Oopen(group, name, H5P_DEFAULT);
  if (obj < 0) return 0;
  if (H5Iget_type(obj) == H5I_DATASET)
    static_cast<std::vector<std::string>*>(data)->push_back(std::string("/") + name);
  H5Oclose(obj);
  return 0;
}

}  // namespace

ResultsFile::ResultsFile(const std::string& path) : path_(path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // our messages replace HDF5's error stack
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw core::InputError(path + ": no such results file");
  if (H5Fis_hdf5(path.c_str()) <= 0) throw core::InputError(path + ": not an HDF5 results file");
  file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file_ < 0) throw core::InputError(path + ": cannot open the results file");
  H5Lvisit(file_, H5_INDEX_NAME, H5_ITER_INC, collect_dataset, &names_);
}

ResultsFile::~ResultsFile() {
  if (file_ >= 0) H5Fclose(file_);
}

bool ResultsFile::has(const std::string& name) const {
  return std::find(names_.begin(), names_.end(), name) != names_.end();
}

Dataset ResultsFile::read(const std::string& name) const {
  const Handle ds{H5Dopen2(file_, name.c_str(), H5P_DEFAULT), H5Dclose};
  if (ds.id < 0) throw core::InputError(path_ + ": no dataset " + name);
  const Handle space{H5Dget_space(ds.id), H5Sclose};
  const int rank = H5Sget_simple_extent_ndims(space.id);
  hsize_t dims[2] = {0, 1};
  if (rank < 1 || rank > 2 || H5Sget_simple_extent_dims(space.id, dims, nullptr) < 0)
    throw core::InputError(path_ + ": " + name + ": expected a [n] or [n, w] dataset");
  Dataset d;
  d.rows = static_cast<std::size_t>(dims[0]);
  d.width = rank == 2 ? static_cast<std::size_t>(dims[1]) : 1;
  d.values.resize(d.rows * d.width);
  if (!d.values.empty() &&
      H5Dread(ds.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, d.values.data()) < 0)
    throw core::InputError(path_ + ": " + name + ": cannot be read as numbers");
  return d;
}

std::string ResultsFile::read_string(const std::string& name) const {
  const Handle ds{H5Dopen2(file_, name.c_str(), H5P_DEFAULT), H5Dclose};
  if (ds.id < 0) throw core::InputError(path_ + ": no dataset " + name);
  const Handle type{H5Dget_type(ds.id), H5Tclose};
  if (H5Tget_class(type.id) != H5T_STRING)
    throw core::InputError(path_ + ": " + name + ": expected a string");
  if (H5Tis_variable_str(type.id) > 0) {
    char* text = nullptr;  // read with the file's own type: no character-set conversion
    if (H5Dread(ds.id, type.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, &text) < 0 || text == nullptr)
      throw core::InputError(path_ + ": " + name + ": cannot be read as a string");
    std::string s(text);
    H5free_memory(text);
    return s;
  }
  const std::size_t size = H5Tget_size(type.id);
  std::string s(size, '\0');
  if (H5Dread(ds.id, type.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, s.data()) < 0)
    throw core::InputError(path_ + ": " + name + ": cannot be read as a string");
  s.resize(std::min(s.size(), s.find('\0')));
  return s;
}

}  // namespace icesim::tools
