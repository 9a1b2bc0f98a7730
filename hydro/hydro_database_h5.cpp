#include "hydro/hydro_database_h5.hpp"

#include <hdf5.h>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "core/errors.hpp"

namespace icesim::hydro {

namespace {

constexpr int kFormatVersion = 1;
constexpr const char* kMixed6x6Mass = "kg (i,j <= 3); kg*m (coupled); kg*m^2 (i,j >= 4)";
constexpr const char* kMixed6x6Damping = "kg/s (i,j <= 3); kg*m/s (coupled); kg*m^2/s (i,j >= 4)";
constexpr const char* kMixed6x6Stiffness = "N/m (i,j <= 3); N (coupled); N*m (i,j >= 4)";
constexpr const char* kExcitation = "N/m (i <= 3); N*m/m (i >= 4): per metre of wave amplitude";

// RAII handle for any HDF5 identifier.
class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0 && close_ != nullptr) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      if (id_ >= 0 && close_ != nullptr) close_(id_);
      id_ = o.id_;
      close_ = o.close_;
      o.id_ = -1;
    }
    return *this;
  }
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

// Silences HDF5's automatic error printing for the lifetime of the object (errors are reported
// through exceptions instead).
class QuietErrors {
 public:
  QuietErrors() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

// ---------------------------------------------------------------- writing
class Writer {
 public:
  explicit Writer(const std::filesystem::path& path) : path_(path) {
    file_ = Handle(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    if (!file_.ok()) fail("cannot create the file");
    lcpl_ = Handle(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
    H5Pset_create_intermediate_group(lcpl_.get(), 1);
  }
  void group(const std::string& name) {
    Handle g(H5Gcreate2(file_.get(), name.c_str(), lcpl_.get(), H5P_DEFAULT, H5P_DEFAULT),
             H5Gclose);
    if (!g.ok()) fail("cannot create group " + name);
  }
  void dataset(const std::string& name, const std::vector<hsize_t>& dims, const double* data,
               const std::string& units) {
    write(name, dims, H5T_NATIVE_DOUBLE, data, units);
  }
  void scalar(const std::string& name, double v, const std::string& units) {
    write(name, {}, H5T_NATIVE_DOUBLE, &v, units);
  }
  void scalar_int(const std::string& name, int v, const std::string& units) {
    write(name, {}, H5T_NATIVE_INT, &v, units);
  }
  void attribute_int(const std::string& object, const std::string& attr, int v) {
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    Handle a(H5Acreate_by_name(file_.get(), object.c_str(), attr.c_str(), H5T_NATIVE_INT,
                               space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
             H5Aclose);
    if (!a.ok() || H5Awrite(a.get(), H5T_NATIVE_INT, &v) < 0) fail("cannot write " + attr);
  }
  void attribute_string(const std::string& object, const std::string& attr,
                        const std::string& text) {
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type.get(), text.empty() ? 1 : text.size());
    H5Tset_strpad(type.get(), H5T_STR_NULLTERM);
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    Handle a(H5Acreate_by_name(file_.get(), object.c_str(), attr.c_str(), type.get(), space.get(),
                               H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
             H5Aclose);
    std::string padded = text;
    padded.resize(text.empty() ? 1 : text.size(), '\0');
    if (!a.ok() || H5Awrite(a.get(), type.get(), padded.data()) < 0) {
      fail("cannot write attribute " + attr + " of " + object);
    }
  }
  void close() {
    if (H5Fflush(file_.get(), H5F_SCOPE_GLOBAL) < 0) fail("flush failed");
    file_ = Handle();
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw core::RunError(path_.string() + ": " + what);
  }

 private:
  void write(const std::string& name, const std::vector<hsize_t>& dims, hid_t type,
             const void* data, const std::string& units) {
    Handle space(dims.empty()
                     ? H5Screate(H5S_SCALAR)
                     : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr),
                 H5Sclose);
    Handle ds(H5Dcreate2(file_.get(), name.c_str(), type, space.get(), lcpl_.get(), H5P_DEFAULT,
                         H5P_DEFAULT),
              H5Dclose);
    if (!ds.ok()) fail("cannot create dataset " + name);
    bool empty = false;
    for (hsize_t d : dims) empty = empty || d == 0;
    if (!empty && H5Dwrite(ds.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) {
      fail("cannot write dataset " + name);
    }
    attribute_string(name, "units", units);
  }

  std::filesystem::path path_;
  Handle file_;
  Handle lcpl_;
};

std::vector<double> stack(const std::vector<core::Mat6>& m) {
  std::vector<double> v;
  v.reserve(m.size() * 36);
  for (const auto& x : m) {
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) v.push_back(x(i, j));  // row-major (C order), as h5py sees it
    }
  }
  return v;
}

std::vector<double> flat(const core::Mat6& m) { return stack(std::vector<core::Mat6>{m}); }

std::string pair_group(int i, int j) {
  std::ostringstream s;
  s << "/hydro_coeffs/radiation_damping/state_space/" << i + 1 << '_' << j + 1;
  return s.str();
}

// ---------------------------------------------------------------- reading
class Reader {
 public:
  explicit Reader(const std::filesystem::path& path) : path_(path) {
    if (!std::filesystem::exists(path)) fail("no such file");
    if (H5Fis_hdf5(path.c_str()) <= 0) fail("not an HDF5 file");
    file_ = Handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    if (!file_.ok()) fail("cannot open the file");
  }
  bool exists(const std::string& name) const {
    // Check each prefix: H5Lexists needs every intermediate link to exist.
    std::size_t pos = 0;
    while ((pos = name.find('/', pos + 1)) != std::string::npos) {
      if (H5Lexists(file_.get(), name.substr(0, pos).c_str(), H5P_DEFAULT) <= 0) return false;
    }
    return H5Lexists(file_.get(), name.c_str(), H5P_DEFAULT) > 0;
  }
  std::vector<hsize_t> shape(const std::string& name) const {
    if (!exists(name)) fail("missing dataset " + name);
    Handle ds(H5Dopen2(file_.get(), name.c_str(), H5P_DEFAULT), H5Dclose);
    if (!ds.ok()) fail(name + " is not a dataset");
    Handle space(H5Dget_space(ds.get()), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
    if (rank > 0) H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
    return dims;
  }
  std::vector<double> doubles(const std::string& name, const std::vector<hsize_t>& expected) {
    const std::vector<hsize_t> dims = shape(name);
    if (dims != expected) fail(name + ": expected shape " + text(expected) + ", got " + text(dims));
    std::size_t n = 1;
    for (hsize_t d : dims) n *= static_cast<std::size_t>(d);
    std::vector<double> v(n);
    Handle ds(H5Dopen2(file_.get(), name.c_str(), H5P_DEFAULT), H5Dclose);
    if (n > 0 &&
        H5Dread(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0) {
      fail("cannot read " + name + " as floating-point numbers");
    }
    return v;
  }
  std::vector<double> vector(const std::string& name) {
    const std::vector<hsize_t> dims = shape(name);
    if (dims.size() != 1) fail(name + ": expected a one-dimensional dataset, got " + text(dims));
    return doubles(name, dims);
  }
  double scalar(const std::string& name) {
    const std::vector<hsize_t> dims = shape(name);
    if (!(dims.empty() || (dims.size() == 1 && dims[0] == 1))) {
      fail(name + ": expected a scalar, got shape " + text(dims));
    }
    return doubles(name, dims)[0];
  }
  core::Mat6 mat6(const std::string& name) {
    const std::vector<double> v = doubles(name, {6, 6});
    core::Mat6 m;
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) m(i, j) = v[static_cast<std::size_t>(i * 6 + j)];
    }
    return m;
  }
  int attribute_int(const std::string& object, const char* attr) {
    if (H5Aexists_by_name(file_.get(), object.c_str(), attr, H5P_DEFAULT) <= 0) {
      fail(object + ": missing attribute " + attr);
    }
    Handle a(H5Aopen_by_name(file_.get(), object.c_str(), attr, H5P_DEFAULT, H5P_DEFAULT),
             H5Aclose);
    int v = 0;
    if (!a.ok() || H5Aread(a.get(), H5T_NATIVE_INT, &v) < 0) fail(object + ": bad " + attr);
    return v;
  }
  std::vector<std::string> children(const std::string& group) {
    std::vector<std::string> names;
    if (!exists(group)) return names;
    Handle g(H5Gopen2(file_.get(), group.c_str(), H5P_DEFAULT), H5Gclose);
    if (!g.ok()) fail(group + " is not a group");
    H5G_info_t info;
    H5Gget_info(g.get(), &info);
    for (hsize_t k = 0; k < info.nlinks; ++k) {
      const ssize_t len =
          H5Lget_name_by_idx(g.get(), ".", H5_INDEX_NAME, H5_ITER_INC, k, nullptr, 0, H5P_DEFAULT);
      std::string s(static_cast<std::size_t>(len) + 1, '\0');
      H5Lget_name_by_idx(g.get(), ".", H5_INDEX_NAME, H5_ITER_INC, k, s.data(), s.size(),
                         H5P_DEFAULT);
      s.resize(static_cast<std::size_t>(len));
      names.push_back(s);
    }
    return names;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw core::InputError(path_.string() + ": " + what);
  }
  static std::string text(const std::vector<hsize_t>& d) {
    std::string s = "(";
    for (std::size_t k = 0; k < d.size(); ++k) s += (k ? ", " : "") + std::to_string(d[k]);
    return s + ")";
  }

 private:
  std::filesystem::path path_;
  Handle file_;
};

std::vector<core::Mat6> unstack(const std::vector<double>& v, std::size_t n) {
  std::vector<core::Mat6> m(n);
  for (std::size_t k = 0; k < n; ++k) {
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) m[k](i, j) = v[k * 36 + static_cast<std::size_t>(i * 6 + j)];
    }
  }
  return m;
}

}  // namespace

void write_hydro_database_h5(const HydroDatabase& db, const std::filesystem::path& path) {
  db.validate();
  const std::filesystem::path part = path.string() + ".part";
  QuietErrors quiet;
  try {
    Writer w(part);
    const hsize_t nw = db.num_frequencies();
    const hsize_t nb = db.num_headings();
    w.attribute_string("/", "format", "icesim hydrodynamic database");
    w.attribute_int("/", "format_version", kFormatVersion);
    w.dataset("/simulation_parameters/w", {nw}, db.omega_rad_s.data(), "rad/s");
    std::vector<double> dir_deg(db.heading_rad.size());
    for (std::size_t k = 0; k < dir_deg.size(); ++k) {
      dir_deg[k] = db.heading_rad[k] * 180.0 / std::numbers::pi;
    }
    w.dataset("/simulation_parameters/wave_dir", {nb}, dir_deg.data(), "deg");
    w.scalar("/simulation_parameters/rho", db.rho_kg_m3, "kg/m^3");
    w.scalar("/simulation_parameters/g", db.g_m_s2, "m/s^2");
    w.scalar("/simulation_parameters/water_depth", db.water_depth_m, "m (inf: deep water)");
    w.scalar("/simulation_parameters/L", db.length_scale_m, "m");
    if (db.forward_speed_m_s != 0.0)
      w.scalar("/simulation_parameters/forward_speed", db.forward_speed_m_s, "m/s");
    w.dataset("/hydro_coeffs/added_mass/all", {nw, 6, 6}, stack(db.added_mass).data(),
              kMixed6x6Mass);
    if (db.has_added_mass_inf) {
      w.dataset("/hydro_coeffs/added_mass/inf_freq", {6, 6}, flat(db.added_mass_inf).data(),
                kMixed6x6Mass);
    }
    if (db.has_added_mass_zero) {
      w.dataset("/hydro_coeffs/added_mass/zero_freq", {6, 6}, flat(db.added_mass_zero).data(),
                kMixed6x6Mass);
    }
    w.dataset("/hydro_coeffs/radiation_damping/all", {nw, 6, 6}, stack(db.radiation_damping).data(),
              kMixed6x6Damping);
    if (nb > 0) {
      std::vector<double> re(db.excitation.size()), im(db.excitation.size());
      for (std::size_t k = 0; k < re.size(); ++k) {
        re[k] = db.excitation[k].real();
        im[k] = db.excitation[k].imag();
      }
      w.dataset("/hydro_coeffs/excitation/re", {6, nw, nb}, re.data(), kExcitation);
      w.dataset("/hydro_coeffs/excitation/im", {6, nw, nb}, im.data(), kExcitation);
    }
    if (db.has_hydrostatic_stiffness) {
      w.dataset("/hydro_coeffs/linear_restoring_stiffness", {6, 6},
                flat(db.hydrostatic_stiffness).data(), kMixed6x6Stiffness);
    }
    w.group("/hydro_coeffs/radiation_damping/state_space");
    for (const auto& m : db.radiation_models) {
      const std::string g = pair_group(m.force_dof, m.velocity_dof);
      const hsize_t n = static_cast<hsize_t>(m.order());
      std::vector<double> a(static_cast<std::size_t>(n * n));
      for (hsize_t r = 0; r < n; ++r) {
        for (hsize_t c = 0; c < n; ++c)
          a[r * n + c] = m.a(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c));
      }
      w.dataset(g + "/A", {n, n}, a.data(), "1/s");
      w.dataset(g + "/B", {n, 1}, m.b.data(), "1 (state in m or rad)");
      w.dataset(g + "/C", {1, n}, m.c.data(), "units of K(t): B(w) per second");
      w.scalar(g + "/D", m.d, "units of B(w)");
      w.scalar_int(g + "/order", m.order(), "1");
      w.scalar(g + "/fit_error", m.fit_error, "1 (normalised RMS error of K(t))");
      w.attribute_int(g, "force_dof", m.force_dof + 1);
      w.attribute_int(g, "velocity_dof", m.velocity_dof + 1);
    }
    w.close();
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(part, ec);
    throw;
  }
  std::error_code ec;
  std::filesystem::rename(part, path, ec);
  if (ec) {
    std::filesystem::remove(part, ec);
    throw core::RunError(path.string() + ": cannot rename the finished file into place");
  }
}

HydroDatabase read_hydro_database_h5(const std::filesystem::path& path) {
  QuietErrors quiet;
  Reader r(path);
  HydroDatabase db;
  db.omega_rad_s = r.vector("/simulation_parameters/w");
  const std::size_t nw = db.omega_rad_s.size();
  const hsize_t hnw = nw;
  std::vector<double> dir = r.vector("/simulation_parameters/wave_dir");
  for (double& d : dir) d *= std::numbers::pi / 180.0;
  db.rho_kg_m3 = r.scalar("/simulation_parameters/rho");
  db.g_m_s2 = r.scalar("/simulation_parameters/g");
  db.water_depth_m = r.scalar("/simulation_parameters/water_depth");
  db.length_scale_m = r.scalar("/simulation_parameters/L");
  if (r.exists("/simulation_parameters/forward_speed"))  // absent: a zero-speed database
    db.forward_speed_m_s = r.scalar("/simulation_parameters/forward_speed");
  db.added_mass = unstack(r.doubles("/hydro_coeffs/added_mass/all", {hnw, 6, 6}), nw);
  db.radiation_damping = unstack(r.doubles("/hydro_coeffs/radiation_damping/all", {hnw, 6, 6}), nw);
  if (r.exists("/hydro_coeffs/added_mass/inf_freq")) {
    db.has_added_mass_inf = true;
    db.added_mass_inf = r.mat6("/hydro_coeffs/added_mass/inf_freq");
  }
  if (r.exists("/hydro_coeffs/added_mass/zero_freq")) {
    db.has_added_mass_zero = true;
    db.added_mass_zero = r.mat6("/hydro_coeffs/added_mass/zero_freq");
  }
  db.set_headings(dir);
  if (!dir.empty()) {
    const hsize_t nb = dir.size();
    const std::vector<double> re = r.doubles("/hydro_coeffs/excitation/re", {6, hnw, nb});
    const std::vector<double> im = r.doubles("/hydro_coeffs/excitation/im", {6, hnw, nb});
    for (std::size_t k = 0; k < re.size(); ++k) db.excitation[k] = {re[k], im[k]};
  }
  if (r.exists("/hydro_coeffs/linear_restoring_stiffness")) {
    db.has_hydrostatic_stiffness = true;
    db.hydrostatic_stiffness = r.mat6("/hydro_coeffs/linear_restoring_stiffness");
  }
  const std::string ss = "/hydro_coeffs/radiation_damping/state_space";
  for (const std::string& name : r.children(ss)) {
    const std::string g = ss + "/" + name;
    RadiationPairModel m;
    m.force_dof = r.attribute_int(g, "force_dof") - 1;
    m.velocity_dof = r.attribute_int(g, "velocity_dof") - 1;
    const double order = r.scalar(g + "/order");
    if (!(order >= 1.0 && order <= 1000.0) || order != std::floor(order)) {
      r.fail(g + "/order: expected a positive integer");
    }
    const hsize_t n = static_cast<hsize_t>(order);
    const std::vector<double> a = r.doubles(g + "/A", {n, n});
    const std::vector<double> b = r.doubles(g + "/B", {n, 1});
    const std::vector<double> c = r.doubles(g + "/C", {1, n});
    const auto ni = static_cast<Eigen::Index>(n);
    m.a.resize(ni, ni);
    m.b.resize(ni);
    m.c.resize(ni);
    for (Eigen::Index i = 0; i < ni; ++i) {
      for (Eigen::Index j = 0; j < ni; ++j) m.a(i, j) = a[static_cast<std::size_t>(i * ni + j)];
      m.b[i] = b[static_cast<std::size_t>(i)];
      m.c[i] = c[static_cast<std::size_t>(i)];
    }
    m.d = r.scalar(g + "/D");
    m.fit_error = r.scalar(g + "/fit_error");
    db.radiation_models.push_back(std::move(m));
  }
  db.validate(path.string());
  return db;
}

}  // namespace icesim::hydro
