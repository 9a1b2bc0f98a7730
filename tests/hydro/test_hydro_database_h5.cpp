// HDF5 database round trip (including state-space radiation models), atomic writing and the
// errors for missing datasets.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/errors.hpp"
#include "hydro/hydro_database_h5.hpp"
#include "hydro/wamit_reader.hpp"

namespace icesim::hydro {
namespace {

namespace fs = std::filesystem;

fs::path data(const char* name) { return fs::path(ICESIM_SOURCE_DIR) / "tests/hydro/data" / name; }

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("icesim_h5_" + std::to_string(::getpid()) + "_" + name);
  fs::create_directories(dir);
  return dir;
}

HydroDatabase sample_with_models() {
  WamitOptions o;
  o.rho_kg_m3 = 1000.0;
  o.g_m_s2 = 9.81;
  o.length_scale_m = 2.0;
  HydroDatabase db = read_wamit({data("sample.1"), data("sample.3"), data("sample.hst")}, o);
  RadiationPairModel heave;
  heave.force_dof = heave.velocity_dof = 2;
  heave.a.resize(2, 2);
  heave.a << -0.5, 1.2, -1.2, -0.5;
  heave.b = Eigen::Vector2d(1.0, -0.25);
  heave.c = Eigen::RowVector2d(3.0e5, 1.0e4);
  heave.fit_error = 0.0123;
  RadiationPairModel coupled;
  coupled.force_dof = 0;
  coupled.velocity_dof = 4;
  coupled.a.resize(3, 3);
  coupled.a << -0.3, 0.9, 0.0, -0.9, -0.3, 0.1, 0.0, 0.0, -2.0;
  coupled.b = Eigen::Vector3d(0.5, 0.1, -1.0);
  coupled.c = Eigen::RowVector3d(-2.0e3, 5.0e2, 7.0);
  coupled.fit_error = 0.004;
  db.radiation_models = {heave, coupled};
  return db;
}

TEST(HydroDatabaseH5, RoundTripIncludingStateSpaceModels) {
  const HydroDatabase db = sample_with_models();
  const fs::path dir = scratch("roundtrip");
  const fs::path file = dir / "ship.h5";
  write_hydro_database_h5(db, file);
  EXPECT_TRUE(fs::exists(file));
  EXPECT_FALSE(fs::exists(dir / "ship.h5.part"));
  const HydroDatabase back = read_hydro_database_h5(file);
  // Binary doubles are stored: the round trip is exact.
  EXPECT_EQ(back.omega_rad_s, db.omega_rad_s);
  EXPECT_EQ(back.rho_kg_m3, db.rho_kg_m3);
  EXPECT_EQ(back.g_m_s2, db.g_m_s2);
  EXPECT_EQ(back.length_scale_m, db.length_scale_m);
  EXPECT_TRUE(std::isinf(back.water_depth_m));
  for (std::size_t k = 0; k < db.num_frequencies(); ++k) {
    EXPECT_EQ(back.added_mass[k], db.added_mass[k]);
    EXPECT_EQ(back.radiation_damping[k], db.radiation_damping[k]);
  }
  EXPECT_TRUE(back.has_added_mass_inf && back.has_added_mass_zero);
  EXPECT_EQ(back.added_mass_inf, db.added_mass_inf);
  EXPECT_EQ(back.added_mass_zero, db.added_mass_zero);
  EXPECT_EQ(back.hydrostatic_stiffness, db.hydrostatic_stiffness);
  ASSERT_EQ(back.num_headings(), 2u);
  // Headings are stored in degrees (as files do) and converted: equal to round-off.
  EXPECT_NEAR(back.heading_rad[1], db.heading_rad[1], 1e-15);
  EXPECT_EQ(back.excitation, db.excitation);
  ASSERT_EQ(back.radiation_models.size(), 2u);
  for (const auto& m : db.radiation_models) {
    const RadiationPairModel* r = back.find_radiation_model(m.force_dof, m.velocity_dof);
    ASSERT_NE(r, nullptr);
    EXPECT_EQ(r->a, m.a);
    EXPECT_EQ(r->b, m.b);
    EXPECT_EQ(r->c, m.c);
    EXPECT_EQ(r->d, m.d);
    EXPECT_EQ(r->fit_error, m.fit_error);
  }
  fs::remove_all(dir);
}

TEST(HydroDatabaseH5, EveryDatasetHasUnits) {
  const fs::path dir = scratch("units");
  const fs::path file = dir / "ship.h5";
  write_hydro_database_h5(sample_with_models(), file);
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  int datasets = 0, with_units = 0;
  struct Count {
    int* datasets;
    int* with_units;
  } count{&datasets, &with_units};
  H5Ovisit(
      f, H5_INDEX_NAME, H5_ITER_INC,
      [](hid_t obj, const char* name, const H5O_info_t* info, void* op) -> herr_t {
        if (info->type == H5O_TYPE_DATASET) {
          auto* c = static_cast<Count*>(op);
          ++*c->datasets;
          if (H5Aexists_by_name(obj, name, "units", H5P_DEFAULT) > 0) ++*c->with_units;
        }
        return 0;
      },
      &count);
  H5Fclose(f);
  EXPECT_GE(datasets, 20);
  EXPECT_EQ(with_units, datasets);
  fs::remove_all(dir);
}

TEST(HydroDatabaseH5, MissingDatasetIsNamed) {
  const fs::path dir = scratch("missing");
  const fs::path file = dir / "ship.h5";
  write_hydro_database_h5(sample_with_models(), file);
  {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    ASSERT_GE(H5Ldelete(f, "/hydro_coeffs/radiation_damping/all", H5P_DEFAULT), 0);
    H5Fclose(f);
  }
  try {
    read_hydro_database_h5(file);
    FAIL() << "expected InputError";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing dataset /hydro_coeffs/radiation_damping/all"),
              std::string::npos)
        << e.what();
  }
  { std::ofstream(dir / "text.h5") << "not hdf5\n"; }
  EXPECT_THROW(read_hydro_database_h5(dir / "text.h5"), core::InputError);
  EXPECT_THROW(read_hydro_database_h5(dir / "absent.h5"), core::InputError);
  fs::remove_all(dir);
}

TEST(HydroDatabaseH5, InvalidDatabaseIsNotWritten) {
  HydroDatabase db = sample_with_models();
  db.radiation_models[0].a(0, 0) = 0.8;  // unstable
  const fs::path dir = scratch("invalid");
  EXPECT_THROW(write_hydro_database_h5(db, dir / "ship.h5"), core::InputError);
  EXPECT_FALSE(fs::exists(dir / "ship.h5"));
  EXPECT_FALSE(fs::exists(dir / "ship.h5.part"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace icesim::hydro
