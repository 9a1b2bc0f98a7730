// The shipped crab vessel (scenarios/vessels/crab_vessel): its sections give the study's
// displacement, its mesh encloses the same volume, and its database is what strip theory gives
// from the shipped sections and condition (so the committed files cannot drift apart).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "hydro/body_plan.hpp"
#include "hydro/hull_mesh_from_sections.hpp"
#include "hydro/hydro_database_h5.hpp"
#include "hydro/loading_condition_reader.hpp"
#include "hydro/section_hydrostatics.hpp"
#include "hydro/strip_database.hpp"
#include "hydro/strip_theory.hpp"

namespace icesim::hydro {
namespace {

const std::string kDir = std::string(ICESIM_SOURCE_DIR) + "/scenarios/vessels/crab_vessel/";

TEST(CrabVessel, SectionsGiveTheStudyDimensionsAnd1700Tonnes) {
  const BodyPlan plan = load_body_plan(kDir + "sections.yaml");
  const LoadingCondition load = load_loading_condition(kDir + "condition.yaml");
  // REFERENCES.md section 1: 21 sections at 3 m spacing from 3 m aft of the AP.
  ASSERT_EQ(plan.stations.size(), 21u);
  for (std::size_t i = 0; i < plan.stations.size(); ++i)
    EXPECT_DOUBLE_EQ(plan.stations[i].x_m, -3.0 + 3.0 * static_cast<double>(i));
  EXPECT_EQ(load.draught_m, 3.8);
  EXPECT_EQ(load.mass_kg, 1.7e6);
  const HullHydrostatics hs = hull_hydrostatics(plan, load);
  EXPECT_NEAR(2.0 * hs.max_half_breadth_m, 11.2, 1e-9);
  // The study's displacement at 3.8 m, rho 1025, within the 1 % the issue asks for (the generator
  // solves it to 0.01 %).
  EXPECT_NEAR(load.water_density_kg_m3 * hs.volume_m3, 1.7e6, 0.01 * 1.7e6);
  // Even keel: the LCG in the condition file is the LCB (rounded to 1 cm).
  EXPECT_NEAR(load.lcg_m, hs.lcb_m, 0.006);
  // Initial stability of a working vessel: GM_T positive, below 1.5 m.
  const double gmt = hs.kb_m + hs.bmt_m - load.kg_m;
  EXPECT_GT(gmt, 0.3);
  EXPECT_LT(gmt, 1.5);
}

TEST(CrabVessel, MeshEnclosesTheDisplacedVolume) {
  const BodyPlan plan = load_body_plan(kDir + "sections.yaml");
  const LoadingCondition load = load_loading_condition(kDir + "condition.yaml");
  const HullHydrostatics hs = hull_hydrostatics(plan, load);
  const HullMesh mesh = hull_mesh_from_sections(plan, load);
  const double below = mesh_volume_below(mesh, load.draught_m, 0.0);
  // The mesh is ruled between stations, the hydrostatics use the trapezoidal rule: they differ at
  // O(h^2) where the sections change along x (the entrance and the run); 0.3 %, as for a Wigley
  // hull with 41 stations (docs/strip_theory.md), bounds it.
  EXPECT_NEAR(below / hs.volume_m3, 1.0, 0.003);  // measured -0.12 %
  EXPECT_GT(mesh_volume(mesh), below);            // the closed mesh goes on up to the deck
}

// Largest |a - b| relative to the largest |b| over the same DOF pair (so small couplings are
// judged on the scale of the curve they belong to).
template <class Get>
double worst_relative(std::size_t n, Get get) {
  double worst = 0.0;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      double scale = 0.0, diff = 0.0;
      for (std::size_t k = 0; k < n; ++k) {
        const auto [a, b] = get(i, j, k);
        scale = std::max(scale, std::abs(b));
        diff = std::max(diff, std::abs(a - b));
      }
      if (scale > 0.0)
        worst = std::max(worst, diff / scale);
      else
        worst = std::max(worst, diff);
    }
  }
  return worst;
}

TEST(CrabVessel, ShippedDatabaseIsWhatStripTheoryGivesFromTheShippedFiles) {
  const BodyPlan plan = load_body_plan(kDir + "sections.yaml");
  const LoadingCondition load = load_loading_condition(kDir + "condition.yaml");
  const HydroDatabase shipped = read_hydro_database_h5(kDir + "database.h5");
  // The README's command: zero speed, default Frank parameters, the shipped headings. To keep the
  // test fast every third shipped frequency is recomputed (each frequency is an independent
  // solve, and any change of hull, condition or method moves all of them).
  StripTheoryParams p;
  std::vector<std::size_t> picked;
  for (std::size_t k = 0; k < shipped.num_frequencies(); k += 3) {
    picked.push_back(k);
    p.frequencies_rad_s.push_back(shipped.omega_rad_s[k]);
  }
  p.headings_rad = shipped.heading_rad;
  ASSERT_GE(picked.size(), 10u);
  const StripTheoryResult r = run_strip_theory(plan, load, p);
  const HydroDatabase db = strip_database(r, load);
  ASSERT_EQ(db.num_headings(), shipped.num_headings());
  // Same code and inputs: only floating-point reassociation (compiler, libm, FMA) can differ; the
  // Frank systems are well conditioned with the lid, so 1e-7 of each curve's scale is far above
  // round-off yet far below any change of the hull or the method.
  const double tol = 1e-7;
  const std::size_t nw = picked.size(), nh = db.num_headings();
  EXPECT_LT(worst_relative(
                nw,
                [&](int i, int j, std::size_t k) {
                  return std::pair{db.added_mass[k](i, j), shipped.added_mass[picked[k]](i, j)};
                }),
            tol);
  EXPECT_LT(worst_relative(nw,
                           [&](int i, int j, std::size_t k) {
                             return std::pair{db.radiation_damping[k](i, j),
                                              shipped.radiation_damping[picked[k]](i, j)};
                           }),
            tol);
  EXPECT_LT(
      worst_relative(1,
                     [&](int i, int j, std::size_t) {
                       return std::pair{db.added_mass_inf(i, j), shipped.added_mass_inf(i, j)};
                     }),
      tol);
  EXPECT_LT(
      worst_relative(
          1,
          [&](int i, int j, std::size_t) {
            return std::pair{db.hydrostatic_stiffness(i, j), shipped.hydrostatic_stiffness(i, j)};
          }),
      tol);
  for (int dof = 0; dof < 6; ++dof) {
    double scale = 0.0, diff = 0.0;
    for (std::size_t iw = 0; iw < nw; ++iw)
      for (std::size_t ih = 0; ih < nh; ++ih) {
        const std::complex<double> ref = shipped.excitation_at(dof, picked[iw], ih);
        scale = std::max(scale, std::abs(ref));
        diff = std::max(diff, std::abs(db.excitation_at(dof, iw, ih) - ref));
      }
    EXPECT_LE(diff, tol * scale) << "excitation dof " << dof + 1;
  }
  // The shipped set is the README's: 30 frequencies 0.2..3.0 rad/s, headings 0..180 deg.
  ASSERT_EQ(shipped.num_frequencies(), 30u);
  EXPECT_NEAR(shipped.omega_rad_s.front(), 0.2, 1e-12);
  EXPECT_NEAR(shipped.omega_rad_s.back(), 3.0, 1e-12);
  EXPECT_EQ(shipped.num_headings(), 6u);
  EXPECT_EQ(shipped.rho_kg_m3, load.water_density_kg_m3);
  EXPECT_EQ(shipped.g_m_s2, load.gravity_m_s2);
  // Heave restoring of the shipped hull: rho g Awp, Awp from the sections.
  const HullHydrostatics hs = hull_hydrostatics(plan, load);
  EXPECT_NEAR(shipped.hydrostatic_stiffness(2, 2),
              load.water_density_kg_m3 * load.gravity_m_s2 * hs.waterplane_area_m2,
              1e-9 * shipped.hydrostatic_stiffness(2, 2));
}

}  // namespace
}  // namespace icesim::hydro
