#include "core/recorder.hpp"

#include <hdf5.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>

#include "core/errors.hpp"

namespace icesim::core {

namespace {

constexpr std::size_t kBufferRows = 512;

void check(herr_t status, const std::string& what) {
  if (status < 0) throw RunError("HDF5: " + what + " failed");
}
hid_t check_id(hid_t id, const std::string& what) {
  if (id < 0) throw RunError("HDF5: " + what + " failed");
  return id;
}

void write_string_attribute(hid_t obj, const char* name, const std::string& value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.empty() ? 1 : value.size());
  H5Tset_cset(type, H5T_CSET_UTF8);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = check_id(H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT),
                              std::string("attribute ") + name);
  check(H5Awrite(attr, type, value.empty() ? "" : value.c_str()), "attribute write");
  H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
}

// Creates every missing group on the way to `path` (an absolute dataset path).
void ensure_groups(hid_t file, const std::string& path) {
  std::size_t pos = 1;
  while ((pos = path.find('/', pos)) != std::string::npos) {
    const std::string g = path.substr(0, pos);
    if (H5Lexists(file, g.c_str(), H5P_DEFAULT) <= 0) {
      const hid_t id = check_id(H5Gcreate2(file, g.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                                "group " + g);
      H5Gclose(id);
    }
    ++pos;
  }
}

hid_t create_extendible(hid_t file, const std::string& path, std::size_t width) {
  ensure_groups(file, path);
  const int rank = width == 1 ? 1 : 2;
  hsize_t dims[2] = {0, width};
  hsize_t max_dims[2] = {H5S_UNLIMITED, width};
  hsize_t chunk[2] = {std::max<hsize_t>(16, 8192 / std::max<std::size_t>(width, 1)), width};
  const hid_t space = H5Screate_simple(rank, dims, max_dims);
  const hid_t props = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(props, rank, chunk);
  H5Pset_shuffle(props);
  H5Pset_deflate(props, 4);
  const hid_t ds = check_id(
      H5Dcreate2(file, path.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, props, H5P_DEFAULT),
      "dataset " + path);
  H5Pclose(props);
  H5Sclose(space);
  return ds;
}

void append_rows(hid_t ds, std::size_t width, std::size_t old_rows,
                 const std::vector<double>& rows) {
  const std::size_t n = rows.size() / width;
  if (n == 0) return;
  const int rank = width == 1 ? 1 : 2;
  hsize_t new_dims[2] = {old_rows + n, width};
  check(H5Dset_extent(ds, new_dims), "extend dataset");
  const hid_t file_space = H5Dget_space(ds);
  hsize_t start[2] = {old_rows, 0};
  hsize_t count[2] = {n, width};
  H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start, nullptr, count, nullptr);
  const hid_t mem_space = H5Screate_simple(rank, count, nullptr);
  check(H5Dwrite(ds, H5T_NATIVE_DOUBLE, mem_space, file_space, H5P_DEFAULT, rows.data()),
        "write rows");
  H5Sclose(mem_space);
  H5Sclose(file_space);
}

}  // namespace

struct Recorder::Signal {
  std::string path;
  std::size_t width = 1;
  std::size_t block = 0;
  bool is_state = false;
  std::size_t offset = 0;  // in the block's outputs or the global state vector
  hid_t dataset = -1;
  std::vector<double> buffer;
};

Recorder::Recorder(std::string final_path, const System& system, RunMetadata meta)
    : final_path_(std::move(final_path)), meta_(std::move(meta)) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported by icesim, not printed
  temp_path_ = final_path_ + ".tmp-" + std::to_string(::getpid());
  file_ = H5Fcreate(temp_path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) throw RunError("cannot create results file " + temp_path_);
  open_ = true;
  time_dataset_ = create_extendible(file_, "/time", 1);
  write_string_attribute(time_dataset_, "units", "s");

  for (std::size_t b = 0; b < system.block_count(); ++b) {
    const Block& blk = system.block(b);
    const std::string base = "/" + blk.name() + "/";
    for (const PortInfo& p : blk.output_ports()) {
      if (!p.recorded) continue;
      const std::string n = base + p.name;
      switch (p.type) {
        case PortType::kPose:
          create_signal(n + "_position", 3, "m", "x,y,z", b, false, p.offset);
          create_signal(n + "_orientation", 4, "1", "qw,qx,qy,qz", b, false, p.offset + 3);
          break;
        case PortType::kTwist:
          create_signal(n + "_linear", 3, "m/s", "x,y,z", b, false, p.offset);
          create_signal(n + "_angular", 3, "rad/s", "x,y,z", b, false, p.offset + 3);
          break;
        case PortType::kWrench:
          create_signal(n + "_force", 3, "N", "x,y,z", b, false, p.offset);
          create_signal(n + "_moment", 3, "N m", "x,y,z", b, false, p.offset + 3);
          break;
        case PortType::kVector3:
          create_signal(n, 3, p.units, "x,y,z", b, false, p.offset);
          break;
        default:
          create_signal(n, p.width, p.units, "", b, false, p.offset);
      }
    }
    for (const StateSegment& s : blk.state_segments()) {
      if (!s.recorded || s.size == 0) continue;
      create_signal(base + "state/" + s.name, s.size, s.units, "", b, true,
                    system.state_offset(b) + s.offset);
    }
  }
}

void Recorder::create_signal(const std::string& path, std::size_t width, const std::string& units,
                             const std::string& columns, std::size_t block, bool is_state,
                             std::size_t offset) {
  auto s = std::make_unique<Signal>();
  s->path = path;
  s->width = width;
  s->block = block;
  s->is_state = is_state;
  s->offset = offset;
  s->dataset = create_extendible(file_, path, width);
  write_string_attribute(s->dataset, "units", units.empty() ? "1" : units);
  if (!columns.empty()) write_string_attribute(s->dataset, "columns", columns);
  s->buffer.reserve(kBufferRows * width);
  signals_.push_back(std::move(s));
}

Recorder::~Recorder() {
  if (open_) abandon();
}

void Recorder::sample(double t, const System& system, std::span<const double> x) {
  time_buffer_.push_back(t);
  for (auto& s : signals_) {
    if (s->is_state) {
      s->buffer.insert(s->buffer.end(), x.begin() + static_cast<long>(s->offset),
                       x.begin() + static_cast<long>(s->offset + s->width));
    } else {
      const auto out = system.outputs_of(s->block);
      s->buffer.insert(s->buffer.end(), out.begin() + static_cast<long>(s->offset),
                       out.begin() + static_cast<long>(s->offset + s->width));
    }
  }
  ++rows_;
  if (time_buffer_.size() >= kBufferRows) flush();
}

void Recorder::flush() {
  if (time_buffer_.empty()) return;
  append_rows(time_dataset_, 1, flushed_rows_, time_buffer_);
  for (auto& s : signals_) {
    append_rows(s->dataset, s->width, flushed_rows_, s->buffer);
    s->buffer.clear();
  }
  flushed_rows_ += time_buffer_.size();
  time_buffer_.clear();
}

void Recorder::write_array(const std::string& path, const std::vector<double>& data,
                           const std::vector<std::size_t>& shape, const std::string& units) {
  ensure_groups(file_, path);
  std::vector<hsize_t> dims(shape.begin(), shape.end());
  const hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  const hid_t ds = check_id(H5Dcreate2(file_, path.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT,
                                       H5P_DEFAULT, H5P_DEFAULT),
                            "dataset " + path);
  check(H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), path);
  write_string_attribute(ds, "units", units.empty() ? "1" : units);
  H5Dclose(ds);
  H5Sclose(space);
}

void Recorder::write_scalar(const std::string& path, double value, const std::string& units) {
  ensure_groups(file_, path);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t ds = check_id(H5Dcreate2(file_, path.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT,
                                       H5P_DEFAULT, H5P_DEFAULT),
                            "dataset " + path);
  check(H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &value), path);
  write_string_attribute(ds, "units", units.empty() ? "1" : units);
  H5Dclose(ds);
  H5Sclose(space);
}

void Recorder::write_string(const std::string& path, const std::string& value) {
  ensure_groups(file_, path);
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t ds =
      check_id(H5Dcreate2(file_, path.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
               "dataset " + path);
  const char* p = value.c_str();
  check(H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &p), path);
  H5Dclose(ds);
  H5Sclose(space);
  H5Tclose(type);
}

void Recorder::finish(double wall_time_s, const std::map<std::string, double>& run_statistics) {
  flush();
  write_string("/meta/icesim_version", meta_.icesim_version);
  write_string("/meta/git_hash", meta_.git_hash);
  write_string("/meta/scenario_file", meta_.scenario_file);
  write_string("/meta/scenario", meta_.resolved_scenario);
  write_string("/meta/overrides", meta_.overrides);
  write_string("/meta/command_line", meta_.command_line);
  write_scalar("/meta/seed", static_cast<double>(meta_.seed), "1");
  write_scalar("/meta/wall_time", wall_time_s, "s");
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  write_string("/meta/created_utc", stamp);
  for (const auto& [name, value] : run_statistics) write_scalar("/meta/" + name, value, "");
  // The seed as an exact integer attribute too (a double is exact only up to 2^53).
  {
    const hid_t g = H5Gopen2(file_, "/meta", H5P_DEFAULT);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t attr = H5Acreate2(g, "seed", H5T_NATIVE_UINT64, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(attr, H5T_NATIVE_UINT64, &meta_.seed);
    H5Aclose(attr);
    H5Sclose(space);
    H5Gclose(g);
  }
  for (auto& s : signals_) H5Dclose(s->dataset);
  H5Dclose(time_dataset_);
  signals_.clear();
  check(H5Fclose(file_), "close file");
  open_ = false;
  std::error_code ec;
  std::filesystem::rename(temp_path_, final_path_, ec);
  if (ec)
    throw RunError("cannot rename " + temp_path_ + " to " + final_path_ + ": " + ec.message());
}

void Recorder::abandon() {
  if (!open_) return;
  for (auto& s : signals_) H5Dclose(s->dataset);
  signals_.clear();
  if (time_dataset_ >= 0) H5Dclose(time_dataset_);
  H5Fclose(file_);
  open_ = false;
  std::remove(temp_path_.c_str());
}

}  // namespace icesim::core
