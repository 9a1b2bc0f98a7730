// The vessel through the scenario file: the shipped example database equals the synthetic ship
// of the tests, `type: vessel` parameters are read and validated with the key named, and the
// example scenario builds and runs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "core/errors.hpp"
#include "core/scenario.hpp"
#include "hydro/sea_state_reader.hpp"
#include "hydro/wamit_reader.hpp"
#include "run_system.hpp"
#include "synthetic_ship.hpp"
#include "vessel/cummins_vessel_block.hpp"
#include "vessel/register_vessel_blocks.hpp"

namespace icesim::vessel {
namespace {

const std::string kData =
    std::string(ICESIM_SOURCE_DIR) + "/scenarios/examples/data/synthetic_ship";

core::BlockRegistry registry() {
  core::BlockRegistry r;
  core::register_core_blocks(r);
  register_vessel_blocks(r);
  r.set_environment(hydro::make_environment);
  return r;
}

TEST(VesselScenario, ShippedDatabaseIsTheSyntheticShip) {
  const auto db = testing::synthetic_ship_database();
  // ICESIM_WRITE_EXAMPLE_DATA=1 regenerates the files from synthetic_ship.hpp.
  if (std::getenv("ICESIM_WRITE_EXAMPLE_DATA"))
    hydro::write_wamit(*db, hydro::WamitFiles::from_root(kData, false));
  const hydro::HydroDatabase shipped = hydro::read_wamit(hydro::WamitFiles::from_root(kData, true));
  ASSERT_EQ(shipped.num_frequencies(), db->num_frequencies());
  // 17 significant digits in the files (and a period round trip): agreement to ~1e-12.
  for (std::size_t k = 0; k < db->num_frequencies(); ++k) {
    EXPECT_NEAR(shipped.omega_rad_s[k], db->omega_rad_s[k], 1e-12 * db->omega_rad_s[k]);
    EXPECT_NEAR(shipped.radiation_damping[k](2, 2), db->radiation_damping[k](2, 2), 1e-6);
    EXPECT_NEAR(shipped.added_mass[k](2, 2), db->added_mass[k](2, 2), 1e-4);
    EXPECT_NEAR(std::abs(shipped.excitation_at(2, k, 0) - db->excitation_at(2, k, 0)), 0, 1e-4);
  }
  EXPECT_NEAR(shipped.hydrostatic_stiffness(2, 2), testing::kHeaveStiffness, 1e-3);
}

TEST(VesselScenario, ExampleBuildsAndRuns) {
  core::Scenario sc = core::load_scenario(
      std::string(ICESIM_SOURCE_DIR) + "/scenarios/examples/vessel_in_waves.yaml",
      {"simulation.duration=30"}, registry());
  core::System& sys = *sc.system;
  ASSERT_EQ(sys.block_count(), 1u);
  const auto& ship = static_cast<const CumminsVesselBlock&>(sys.block(0));
  EXPECT_EQ(ship.wave_excitation().num_components(), 100u);
  std::vector<double> last;
  double max_heave = 0;
  testing::run_system(sys, sc.settings.integrator, 30.0, [&](double, const std::vector<double>& x) {
    last = x;
    max_heave = std::max(max_heave, std::abs(x[2]));
  });
  for (double v : last) EXPECT_TRUE(std::isfinite(v));
  EXPECT_GT(last[0], 100.0);   // about 4 m/s for 30 s along +x
  EXPECT_GT(max_heave, 0.05);  // the sea moves the ship (Hs 2 m)
  EXPECT_LT(max_heave, 3.0);
}

TEST(VesselScenario, BadValuesNameTheKey) {
  const std::string base =
      "simulation: {duration: 1, integrator: {method: rk4, step: 0.1}}\n"
      "blocks:\n  - type: vessel\n    name: ship\n    database: " +
      kData + "\n    inertia: [1e7, 2e8, 2e8]\n";
  EXPECT_NO_THROW(core::load_scenario_text(base + "    mass: 1.0e6\n", "t.yaml", {}, registry()));
  try {
    core::load_scenario_text(base + "    mass: -1\n", "t.yaml", {}, registry());
    FAIL() << "negative mass accepted";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mass"), std::string::npos) << e.what();
  }
  try {
    core::load_scenario_text(base + "    mass: 1.0e6\n    resistance: {model: magic}\n", "t.yaml",
                             {}, registry());
    FAIL() << "unknown resistance model accepted";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("resistance.model"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace icesim::vessel
