// The strip-theory to HydroDatabase converter and the loading-condition reader.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "core/errors.hpp"
#include "hydro/body_plan.hpp"
#include "hydro/hydro_database_h5.hpp"
#include "hydro/loading_condition_reader.hpp"
#include "hydro/strip_database.hpp"
#include "hydro/strip_theory.hpp"

namespace icesim::hydro {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRho = 1025.0, kG = 9.81;

BodyPlan box_barge(double l, double b, double d, int stations) {
  BodyPlan plan;
  for (int i = 0; i < stations; ++i) {
    Station s;
    s.x_m = l * i / (stations - 1);
    s.z_m = {0.0, 2.0 * d};
    s.y_m = {0.5 * b, 0.5 * b};
    plan.stations.push_back(s);
  }
  return plan;
}

LoadingCondition box_load(double d) {
  LoadingCondition c;
  c.draught_m = d;
  c.kg_m = d;
  c.water_density_kg_m3 = kRho;
  c.gravity_m_s2 = kG;
  return c;
}

std::string write_temp(const std::string& name, const std::string& text) {
  const auto path =
      std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(path) << text;
  return path.string();
}

TEST(StripDatabase, CopiesCoefficientsSortsHeadingsAndKeepsThePhaseConvention) {
  const double l = 60.0, b = 10.0, d = 4.0;
  StripTheoryParams p;
  p.frequencies_rad_s = {0.1, 0.5, 1.0};
  p.headings_rad = {kPi, 0.5 * kPi, 0.0};  // deliberately descending
  const StripTheoryResult r = run_strip_theory(box_barge(l, b, d, 21), box_load(d), p);
  StripDatabaseReport rep;
  const HydroDatabase db = strip_database(r, box_load(d), &rep);
  EXPECT_FALSE(rep.forward_speed);
  EXPECT_EQ(rep.dropped_antisymmetry, 0.0);  // zero-speed strip theory is symmetric by construction
  EXPECT_DOUBLE_EQ(rep.reference_point_m.z(), d);
  EXPECT_EQ(db.rho_kg_m3, kRho);
  EXPECT_EQ(db.g_m_s2, kG);
  ASSERT_EQ(db.num_frequencies(), 3u);
  ASSERT_EQ(db.num_headings(), 3u);
  EXPECT_EQ(db.heading_rad[0], 0.0);
  EXPECT_EQ(db.heading_rad[2], kPi);
  for (std::size_t iw = 0; iw < 3; ++iw) {
    EXPECT_EQ(db.added_mass[iw], r.added_mass[iw]);
    EXPECT_EQ(db.radiation_damping[iw], r.damping[iw]);
    for (int dof = 0; dof < 6; ++dof) {
      // Database column 0 is heading 0, which was the strip result's third heading.
      EXPECT_EQ(db.excitation_at(dof, iw, 0), r.excitation[2](dof, static_cast<Eigen::Index>(iw)));
      EXPECT_EQ(db.excitation_at(dof, iw, 2), r.excitation[0](dof, static_cast<Eigen::Index>(iw)));
    }
  }
  EXPECT_EQ(db.added_mass_inf, r.added_mass_infinite);
  // C33 = rho g L B for the box (exact for the trapezoidal rule on a prism).
  EXPECT_NEAR(db.hydrostatic_stiffness(2, 2), kRho * kG * l * b, 1e-9 * kRho * kG * l * b);
  // Phase convention (database: F = Re{X a e^{iwt}}, elevation a cos(wt) at the origin): in long
  // waves strip theory's heave force tends to the relative-motion form
  // X3 = C33 - w^2 A33(w) + i w B33(w) (STF's Froude-Krylov plus Haskind diffraction as kL, kT
  // -> 0), in phase with the elevation. At w = 0.1 rad/s, kL/2 = 0.031 and kT = 0.004: the
  // sinc(kL/2) e^{-kT} attenuation left out is 0.4 % of C33, so 1 % bounds the difference.
  const std::complex<double> x3 = db.excitation_at(2, 0, 2);
  const double w = db.omega_rad_s[0];
  const std::complex<double> relative(
      db.hydrostatic_stiffness(2, 2) - w * w * db.added_mass[0](2, 2),
      w * db.radiation_damping[0](2, 2));
  EXPECT_LT(std::abs(x3 - relative), 0.01 * db.hydrostatic_stiffness(2, 2))
      << x3 << " vs " << relative;
  EXPECT_GT(x3.real(), 0.9 * db.hydrostatic_stiffness(2, 2));  // a sign or phase flip fails here
}

TEST(StripDatabase, ForwardSpeedKeepsTheNonSymmetricStfMatrices) {
  const double d = 4.0;
  StripTheoryParams p;
  p.forward_speed_m_s = 3.0;
  p.frequencies_rad_s = {0.5, 1.0};
  p.headings_rad = {kPi};
  const StripTheoryResult r = run_strip_theory(box_barge(60.0, 10.0, d, 21), box_load(d), p);
  StripDatabaseReport rep;
  const HydroDatabase db = strip_database(r, box_load(d), &rep);
  EXPECT_TRUE(rep.forward_speed);
  EXPECT_EQ(db.forward_speed_m_s, 3.0);
  // STF: A35 - A53 = -2 U B33^0 / w^2 ... is non-zero at speed and is kept.
  EXPECT_GT(rep.antisymmetry, 1e-3);
  EXPECT_LT(rep.dropped_antisymmetry, 1e-9);  // A(inf) only: symmetric up to round-off
  for (std::size_t iw = 0; iw < 2; ++iw) {
    EXPECT_EQ(db.added_mass[iw], r.added_mass[iw]);
    EXPECT_EQ(db.radiation_damping[iw], r.damping[iw]);
    EXPECT_NE(db.added_mass[iw](2, 4), db.added_mass[iw](4, 2));
  }
  // The non-symmetric database survives the HDF5 round trip with its speed, and validates.
  const std::string path = ::testing::TempDir() + "strip_speed.h5";
  write_hydro_database_h5(db, path);
  const HydroDatabase back = read_hydro_database_h5(path);
  EXPECT_EQ(back.forward_speed_m_s, 3.0);
  EXPECT_EQ(back.added_mass[1], db.added_mass[1]);
  // Without the speed the same matrices are refused as non-symmetric.
  HydroDatabase zero = db;
  zero.forward_speed_m_s = 0.0;
  EXPECT_THROW(zero.validate(), core::InputError);
  // Following seas at speed reach w_e <= 0 (NaN in strip theory): refused, naming the heading.
  p.headings_rad = {0.0};
  p.frequencies_rad_s = {0.5, 4.0};  // w_e = 4 - 16 * 3 / 9.81 = -0.89 rad/s at 4 rad/s
  const StripTheoryResult f = run_strip_theory(box_barge(60.0, 10.0, d, 11), box_load(d), p);
  try {
    strip_database(f, box_load(d));
    FAIL() << "expected an InputError";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("heading 0 deg"), std::string::npos) << e.what();
  }
}

TEST(LoadingConditionReader, ReadsEveryKeyAndNamesErrors) {
  const std::string ok = write_temp("cond-ok",
                                    "draught_m: 3.8\ntrim_m: 0.1\nmass_kg: 1.7e6\nlcg_m: 25\n"
                                    "kg_m: 4.2\nroll_radius_of_gyration_m: 4.5\n"
                                    "pitch_radius_of_gyration_m: 15\nyaw_radius_of_gyration_m: 16\n"
                                    "water_depth_m: .inf\nwater_density_kg_m3: 1000\n"
                                    "gravity_m_s2: 9.80665\n");
  const LoadingCondition c = load_loading_condition(ok);
  EXPECT_EQ(c.draught_m, 3.8);
  EXPECT_EQ(c.trim_m, 0.1);
  EXPECT_EQ(c.mass_kg, 1.7e6);
  EXPECT_EQ(c.lcg_m, 25.0);
  EXPECT_EQ(c.kg_m, 4.2);
  EXPECT_EQ(c.roll_radius_of_gyration_m, 4.5);
  EXPECT_EQ(c.pitch_radius_of_gyration_m, 15.0);
  EXPECT_EQ(c.yaw_radius_of_gyration_m, 16.0);
  EXPECT_TRUE(std::isinf(c.water_depth_m));
  EXPECT_EQ(c.water_density_kg_m3, 1000.0);
  EXPECT_EQ(c.gravity_m_s2, 9.80665);
  const std::string defaults = write_temp("cond-def", "draught_m: 2\nkg_m: 3\n");
  EXPECT_TRUE(std::isnan(load_loading_condition(defaults).lcg_m));

  const std::pair<std::string, std::string> bad[] = {
      {"draught_m: 3.8\nkg_m: 4\ndraft_m: 3\n", ":3:1: loading.draft_m: unknown key"},
      {"draught_m: 3.8\n", "loading.kg_m: missing required key"},
      {"draught_m: 3.8\nkg_m: four\n", ":2:7: loading.kg_m: expected a number, got 'four'"},
      {"draught_m: -1\nkg_m: 4\n", "loading.draught_m: expected a positive number"},
      {"draught_m: 3\nkg_m: 4\nmass_kg: .inf\n", "loading.mass_kg: expected a finite number"},
      {"draught_m: [3\n", "YAML syntax error"},
      {"- 1\n", "expected a map"}};
  for (const auto& [text, message] : bad) {
    const std::string path = write_temp("cond-bad", text);
    try {
      load_loading_condition(path);
      ADD_FAILURE() << "no error for " << text;
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos)
          << "got: " << e.what() << "\nexpected: " << message;
      EXPECT_EQ(std::string(e.what()).rfind(path, 0), 0u) << e.what();  // names the file first
    }
  }
  EXPECT_THROW(load_loading_condition("/nonexistent/condition.yaml"), core::InputError);
}

}  // namespace
}  // namespace icesim::hydro
