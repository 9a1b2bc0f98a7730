#include "tools/ice_load_series.hpp"

#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <vector>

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

const std::string kForceSuffix = "hull_wrench_force";
const std::string kFloesPrefix = "floes_in_";

herr_t collect_dataset(hid_t group, const char* name, const H5L_info_t*, void* data) {
  const hid_t obj = H5Oopen(group, name, H5P_DEFAULT);
  if (obj < 0) return 0;
  if (H5Iget_type(obj) == H5I_DATASET)
    static_cast<std::vector<std::string>*>(data)->push_back(std::string("/") + name);
  H5Oclose(obj);
  return 0;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// Reads a [n] or [n, w] double dataset; returns n and w (w = 1 for [n]).
std::vector<double> read_dataset(hid_t file, const std::string& file_name, const std::string& name,
                                 std::size_t* rows, std::size_t* width) {
  const Handle ds{H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose};
  if (ds.id < 0) throw core::InputError(file_name + ": no dataset " + name);
  const Handle space{H5Dget_space(ds.id), H5Sclose};
  const int rank = H5Sget_simple_extent_ndims(space.id);
  hsize_t dims[2] = {0, 1};
  if (rank < 1 || rank > 2 || H5Sget_simple_extent_dims(space.id, dims, nullptr) < 0)
    throw core::InputError(file_name + ": " + name + ": expected a [n] or [n, w] dataset");
  *rows = static_cast<std::size_t>(dims[0]);
  *width = rank == 2 ? static_cast<std::size_t>(dims[1]) : 1;
  std::vector<double> v(*rows * *width);
  if (!v.empty() && H5Dread(ds.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    throw core::InputError(file_name + ": " + name + ": cannot be read as numbers");
  return v;
}

}  // namespace

IceLoadSeries read_ice_load_series(const std::string& path, const std::string& force_dataset) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // our messages replace HDF5's error stack
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw core::InputError(path + ": no such results file");
  if (H5Fis_hdf5(path.c_str()) <= 0) throw core::InputError(path + ": not an HDF5 results file");
  const Handle file{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  if (file.id < 0) throw core::InputError(path + ": cannot open the results file");

  std::vector<std::string> names;
  H5Lvisit(file.id, H5_INDEX_NAME, H5_ITER_INC, collect_dataset, &names);

  IceLoadSeries s;
  std::size_t n = 0, w = 0;
  s.time_s = read_dataset(file.id, path, "/time", &n, &w);
  if (w != 1) throw core::InputError(path + ": /time: expected a [n] dataset");

  std::string force = force_dataset;
  if (!force.empty() && force.front() != '/') force = "/" + force;
  if (force.empty()) {
    std::vector<std::string> found;
    for (const std::string& d : names)
      if (ends_with(d, kForceSuffix)) found.push_back(d);
    if (found.empty())
      throw core::InputError(path + ": no dataset whose name ends in " + kForceSuffix +
                             " (name one with --force DATASET)");
    if (found.size() > 1) {
      std::string list;
      for (const std::string& d : found) list += (list.empty() ? "" : ", ") + d;
      throw core::InputError(path + ": several ice-force datasets (" + list +
                             "); choose one with --force DATASET");
    }
    force = found.front();
  }
  std::size_t fn = 0, fw = 0;
  const std::vector<double> f = read_dataset(file.id, path, force, &fn, &fw);
  if (fn != n)
    throw core::InputError(path + ": " + force + ": expected " + std::to_string(n) +
                           " rows like /time, got " + std::to_string(fn));
  if (fw != 1 && fw != 3)
    throw core::InputError(path + ": " + force + ": expected a [n, 3] force or a [n] magnitude");
  s.force_dataset = force;
  s.force_n.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    s.force_n[i] = fw == 3 ? std::sqrt(f[3 * i] * f[3 * i] + f[3 * i + 1] * f[3 * i + 1] +
                                       f[3 * i + 2] * f[3 * i + 2])
                           : std::abs(f[i]);
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(s.force_n[i]))
      throw core::InputError(path + ": " + force + ": non-finite value in row " +
                             std::to_string(i));

  for (const std::string& d : names) {
    const std::string leaf = d.substr(d.rfind('/') + 1);
    if (leaf.rfind(kFloesPrefix, 0) != 0 || leaf.size() == kFloesPrefix.size()) continue;
    const std::string region = leaf.substr(kFloesPrefix.size());
    if (s.floes_in.count(region)) continue;  // the first block's, in name order
    std::size_t cn = 0, cw = 0;
    std::vector<double> c = read_dataset(file.id, path, d, &cn, &cw);
    if (cw != 1 || cn != n)
      throw core::InputError(path + ": " + d + ": expected a [" + std::to_string(n) +
                             "] floe-count series");
    s.floes_in[region] = std::move(c);
  }
  return s;
}

}  // namespace icesim::tools
