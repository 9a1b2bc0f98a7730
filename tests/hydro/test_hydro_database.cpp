// HydroDatabase::validate: each defect is reported with the key that names it.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/errors.hpp"
#include "hydro/hydro_database.hpp"

namespace icesim::hydro {
namespace {

HydroDatabase small_database() {
  HydroDatabase db;
  db.omega_rad_s = {0.5, 1.0, 1.5};
  for (int k = 0; k < 3; ++k) {
    core::Mat6 a = core::Mat6::Identity() * 1e6;
    a(2, 4) = a(4, 2) = -3e5;
    db.added_mass.push_back(a);
    db.radiation_damping.push_back(core::Mat6::Identity() * 1e5 * (k + 1));
  }
  db.set_headings({0.0, 1.0});
  return db;
}

std::string message_of(const HydroDatabase& db) {
  try {
    db.validate("db");
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(HydroDatabase, ValidDatabasePasses) { EXPECT_NO_THROW(small_database().validate()); }

TEST(HydroDatabase, DefectsAreNamed) {
  HydroDatabase db = small_database();
  db.omega_rad_s[2] = 0.9;
  EXPECT_NE(message_of(db).find("db.w[2]: expected strictly ascending"), std::string::npos)
      << message_of(db);

  db = small_database();
  db.added_mass[1](2, 4) = -2e5;  // asymmetric by 1e5 against sqrt(A33 A55) = 1e6
  EXPECT_NE(message_of(db).find("db.added_mass[1](3,5): expected a symmetric matrix"),
            std::string::npos)
      << message_of(db);

  db = small_database();
  db.radiation_damping[0](1, 1) = NAN;
  EXPECT_NE(message_of(db).find("db.radiation_damping[0](2,2): expected a finite number"),
            std::string::npos)
      << message_of(db);

  db = small_database();
  db.rho_kg_m3 = -1.0;
  EXPECT_NE(message_of(db).find("db.rho: expected a positive number"), std::string::npos);

  db = small_database();
  db.excitation.pop_back();
  EXPECT_NE(message_of(db).find("db.excitation: expected 6 x 3 x 2 values"), std::string::npos);

  db = small_database();
  db.radiation_damping.pop_back();
  EXPECT_NE(message_of(db).find("expected 3 added-mass and damping matrices"), std::string::npos);

  db = small_database();
  RadiationPairModel m;
  m.force_dof = m.velocity_dof = 2;
  m.a = Eigen::MatrixXd::Constant(1, 1, -1.0);
  m.b = Eigen::VectorXd::Ones(1);
  m.c = Eigen::RowVectorXd::Ones(1);
  db.radiation_models = {m, m};
  EXPECT_NE(message_of(db).find("more than one model"), std::string::npos);
  db.radiation_models = {m};
  EXPECT_NO_THROW(db.validate());
}

}  // namespace
}  // namespace icesim::hydro
