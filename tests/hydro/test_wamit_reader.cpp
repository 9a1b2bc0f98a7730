// WAMIT-format reading (hand-written sample files in tests/hydro/data), writing and round trip,
// and the errors for malformed files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

#include "core/errors.hpp"
#include "hydro/wamit_reader.hpp"

namespace icesim::hydro {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

fs::path data(const char* name) { return fs::path(ICESIM_SOURCE_DIR) / "tests/hydro/data" / name; }

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("icesim_wamit_" + std::to_string(::getpid()) + "_" + name);
  fs::create_directories(dir);
  return dir;
}

WamitOptions sample_options() {
  WamitOptions o;
  o.rho_kg_m3 = 1000.0;
  o.g_m_s2 = 9.81;
  o.length_scale_m = 2.0;
  return o;
}

TEST(WamitReader, ReadsSampleFilesDimensionally) {
  WamitFiles f{data("sample.1"), data("sample.3"), data("sample.hst")};
  const HydroDatabase db = read_wamit(f, sample_options());
  ASSERT_EQ(db.num_frequencies(), 3u);
  // Periods 12, 8, 5 s -> ascending w = 2 pi / T.
  EXPECT_DOUBLE_EQ(db.omega_rad_s[0], 2 * kPi / 12.0);
  EXPECT_DOUBLE_EQ(db.omega_rad_s[1], 2 * kPi / 8.0);
  EXPECT_DOUBLE_EQ(db.omega_rad_s[2], 2 * kPi / 5.0);
  const double w8 = 2 * kPi / 8.0;
  // A = Abar rho L^k, B = Bbar rho w L^k with k = 3 (1,1), 4 (1,5), 5 (5,5)
  EXPECT_DOUBLE_EQ(db.added_mass[1](2, 2), 1.5 * 1000 * 8);
  EXPECT_DOUBLE_EQ(db.added_mass[1](0, 4), 0.03 * 1000 * 16);
  EXPECT_DOUBLE_EQ(db.added_mass[1](4, 4), 0.5 * 1000 * 32);
  EXPECT_NEAR(db.radiation_damping[1](2, 2), 0.2 * 1000 * w8 * 8, 1e-9);
  EXPECT_NEAR(db.radiation_damping[1](4, 0), 0.004 * 1000 * w8 * 16, 1e-9);
  EXPECT_EQ(db.added_mass[1](1, 1), 0.0);  // DOF 2 absent
  ASSERT_TRUE(db.has_added_mass_zero && db.has_added_mass_inf);
  EXPECT_DOUBLE_EQ(db.added_mass_zero(2, 2), 1.8 * 1000 * 8);
  EXPECT_DOUBLE_EQ(db.added_mass_inf(4, 4), 0.4 * 1000 * 32);
  // X = Xbar rho g L^m, m = 2 forces, 3 moments; headings 0 and 90 deg
  ASSERT_EQ(db.num_headings(), 2u);
  EXPECT_DOUBLE_EQ(db.heading_rad[1], kPi / 2);
  const std::complex<double> x = db.excitation_at(2, 1, 0);
  EXPECT_NEAR(x.real(), 0.6 * 1000 * 9.81 * 4, 1e-9);
  EXPECT_NEAR(x.imag(), -0.8 * 1000 * 9.81 * 4, 1e-9);
  EXPECT_NEAR(db.excitation_at(4, 2, 0).real(), -0.1 * 1000 * 9.81 * 8, 1e-9);
  EXPECT_EQ(db.excitation_at(0, 1, 1), std::complex<double>(0.0, 0.0));  // absent row
  // C = Cbar rho g L^k, k = 2 (3,3), 3 (3,5), 4 (5,5)
  ASSERT_TRUE(db.has_hydrostatic_stiffness);
  EXPECT_NEAR(db.hydrostatic_stiffness(2, 2), 2.5 * 1000 * 9.81 * 4, 1e-9);
  EXPECT_NEAR(db.hydrostatic_stiffness(2, 4), -0.1 * 1000 * 9.81 * 8, 1e-9);
  EXPECT_NEAR(db.hydrostatic_stiffness(4, 4), 1.2 * 1000 * 9.81 * 16, 1e-9);
}

TEST(WamitReader, RootHelperFindsExistingFiles) {
  const WamitFiles f = WamitFiles::from_root(data("sample"), true);
  EXPECT_EQ(f.excitation, data("sample.3"));
  EXPECT_EQ(f.hydrostatics, data("sample.hst"));
  const WamitFiles g = WamitFiles::from_root(data("bad_dof"), true);
  EXPECT_TRUE(g.excitation.empty());
}

// 53-bit doubles in [0, 1) from the raw 64-bit output (portable, unlike the std distributions).
double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

HydroDatabase random_database() {
  std::mt19937_64 rng(20261214);
  HydroDatabase db;
  db.rho_kg_m3 = 1025.0;
  db.g_m_s2 = 9.80665;
  db.length_scale_m = 3.5;
  for (int k = 0; k < 7; ++k) db.omega_rad_s.push_back(0.2 + 0.4 * k + 0.1 * uniform(rng));
  auto sym = [&](double scale) {
    core::Mat6 m;
    for (int i = 0; i < 6; ++i) {
      for (int j = i; j < 6; ++j) m(i, j) = m(j, i) = scale * (uniform(rng) - 0.3);
    }
    m(1, 3) = m(3, 1) = 0.0;  // an absent pair must stay absent
    return m;
  };
  for (std::size_t k = 0; k < db.num_frequencies(); ++k) {
    db.added_mass.push_back(sym(1e6));
    db.radiation_damping.push_back(sym(1e5));
  }
  db.has_added_mass_inf = true;
  db.added_mass_inf = sym(1e6);
  db.has_added_mass_zero = true;
  db.added_mass_zero = sym(2e6);
  db.set_headings({-kPi / 4, 0.0, 0.5, kPi});
  for (auto& x : db.excitation) x = {1e5 * (uniform(rng) - 0.5), 1e5 * (uniform(rng) - 0.5)};
  db.has_hydrostatic_stiffness = true;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) db.hydrostatic_stiffness(i, j) = 1e7 * uniform(rng);
  }
  return db;
}

void expect_close(const core::Mat6& a, const core::Mat6& b, const char* what) {
  // Round trip: divide by rho L^k (w), print 17 digits, parse, multiply back: a few ulps.
  const double scale = a.cwiseAbs().maxCoeff();
  EXPECT_LE((a - b).cwiseAbs().maxCoeff(), 1e-14 * scale) << what;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      if (a(i, j) == 0.0) {
        EXPECT_EQ(b(i, j), 0.0) << what;
      }
    }
  }
}

TEST(WamitReader, RoundTripIsExactToRoundOff) {
  const HydroDatabase db = random_database();
  for (WamitFirstColumn mode :
       {WamitFirstColumn::period_s, WamitFirstColumn::angular_frequency_rad_s,
        WamitFirstColumn::frequency_hz}) {
    const fs::path dir = scratch("roundtrip" + std::to_string(static_cast<int>(mode)));
    const WamitFiles f = WamitFiles::from_root(dir / "ship", false);
    write_wamit(db, f, mode);
    WamitOptions o;
    o.rho_kg_m3 = db.rho_kg_m3;
    o.g_m_s2 = db.g_m_s2;
    o.length_scale_m = db.length_scale_m;
    o.first_column = mode;
    const HydroDatabase back = read_wamit(f, o);
    ASSERT_EQ(back.num_frequencies(), db.num_frequencies());
    for (std::size_t k = 0; k < db.num_frequencies(); ++k) {
      EXPECT_NEAR(back.omega_rad_s[k], db.omega_rad_s[k], 1e-15 * db.omega_rad_s[k] * 4);
      expect_close(db.added_mass[k], back.added_mass[k], "A(w)");
      expect_close(db.radiation_damping[k], back.radiation_damping[k], "B(w)");
    }
    expect_close(db.added_mass_inf, back.added_mass_inf, "A_inf");
    expect_close(db.added_mass_zero, back.added_mass_zero, "A_0");
    expect_close(db.hydrostatic_stiffness, back.hydrostatic_stiffness, "C");
    ASSERT_EQ(back.num_headings(), db.num_headings());
    for (std::size_t b = 0; b < db.num_headings(); ++b) {
      EXPECT_NEAR(back.heading_rad[b], db.heading_rad[b], 1e-15);
    }
    for (std::size_t k = 0; k < db.excitation.size(); ++k) {
      EXPECT_LE(std::abs(back.excitation[k] - db.excitation[k]), 1e-14 * 1e5);
    }
    fs::remove_all(dir);
  }
}

void expect_error(const WamitFiles& f, const std::string& place, const std::string& what) {
  try {
    read_wamit(f, sample_options());
    FAIL() << "expected InputError mentioning " << place;
  } catch (const core::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(place), std::string::npos) << m;
    EXPECT_NE(m.find(what), std::string::npos) << m;
  }
}

TEST(WamitReader, MalformedFilesNameFileAndLine) {
  expect_error({data("bad_columns.1"), {}, {}}, "bad_columns.1:3:", "expected 5 columns");
  expect_error({data("non_numeric.1"), {}, {}},
               "non_numeric.1:2:", "column 4 (Abar): expected a finite number, got '1.65000xE+00'");
  expect_error({data("bad_dof.1"), {}, {}}, "bad_dof.1:4:", "expected a DOF index 1..6, got '7'");
  expect_error({data("sample.1"), data("bad_columns.3"), {}},
               "bad_columns.3:1:", "expected 7 columns");
  expect_error({data("no_such_file.1"), {}, {}}, "no_such_file.1", "cannot open");
}

TEST(WamitReader, ExcitationAtUnknownPeriodIsAnError) {
  const fs::path dir = scratch("unknown_period");
  {
    std::ofstream out(dir / "x.3");
    out << "  7.0  0.0  3  1.0  0.0  1.0  0.0\n";
  }
  expect_error({data("sample.1"), dir / "x.3", {}}, "x.3:1:", "not among the frequencies");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace icesim::hydro
