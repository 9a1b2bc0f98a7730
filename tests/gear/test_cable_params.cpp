// Parameter validation, YAML reading through the registry, and the stable-step refusal.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "core/errors.hpp"
#include "core/simulation.hpp"
#include "gear/cable_block.hpp"
#include "gear/register_gear_blocks.hpp"

namespace icesim::gear {
namespace {

TEST(CableParams, ValidationNamesTheKey) {
  CableParams p;
  p.sections[0].axial_stiffness_n = -1.0;
  try {
    p.validate();
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sections[0].ea"), std::string::npos) << e.what();
  }
  CableParams q;
  q.bottom_end = EndKind::kAttached;
  EXPECT_THROW(q.validate(), core::InputError);
}

TEST(CableParams, RegistryBuildsACableFromYaml) {
  core::BlockRegistry reg;
  register_gear_blocks(reg);
  ASSERT_NE(reg.find("cable"), nullptr);
  const YAML::Node doc = YAML::Load(R"(
sections:
  - {segments: 8, segment_length: 1.0, mass_per_length: 0.5, diameter: 0.02, ea: 1.0e5}
  - {segments: 2, segment_length: 0.5, mass_per_length: 20.0, diameter: 0.3, ea: 1.0e6}
top: {end: fixed, position: [0, 0, 2]}
bottom: {end: free, position: [0, 0, -8]}
winch: {speed: 0.5}
)");
  auto src = std::make_shared<core::ParamSource>();
  core::ParamReader r(doc, src, YAML::Node(YAML::NodeType::Map));
  core::BuildContext ctx;
  auto block = (*reg.find("cable"))("pot_line", r, ctx);
  auto& cable = dynamic_cast<CableBlock&>(*block);
  EXPECT_EQ(cable.node_count(), 11u);
  EXPECT_TRUE(cable.has_events());
  EXPECT_NO_THROW(core::ParamReader::check_all_consumed(doc, *src));
}

TEST(CableParams, FrameworkRefusesAStepAboveTheAxialLimit) {
  CableParams p;
  p.sections[0].segments = 10;
  p.sections[0].segment_length_m = 1.0;
  p.sections[0].mass_per_length_kg_m = 1.0;
  p.sections[0].axial_stiffness_n = 1.0e6;
  core::System sys;
  auto& cable = static_cast<CableBlock&>(sys.add(std::make_unique<CableBlock>("c", p, nullptr)));
  sys.finalize();
  // Bottom node: m = 0.5 kg, one spring of 1e6 N/m: omega = sqrt(2e6 / 0.5) = 2000 rad/s, the
  // Gershgorin bound being largest there (interior: sqrt(4e6 / 1) = 2000 rad/s as well).
  EXPECT_NEAR(cable.stable_step_limit(), 2.0 / 2000.0, 1e-12);
  core::IntegratorSettings s;
  s.method = "rk4";
  s.step_s = 1.1e-3;
  EXPECT_THROW(core::check_stable_step(sys, s), core::InputError);
  s.step_s = 0.9e-3;
  EXPECT_NO_THROW(core::check_stable_step(sys, s));
}

}  // namespace
}  // namespace icesim::gear

namespace icesim::gear {
namespace {

TEST(CableParams, ExampleScenarioBuildsAndItsStepIsStable) {
  const YAML::Node doc =
      YAML::LoadFile(std::string(ICESIM_SOURCE_DIR) + "/scenarios/examples/cable_hanging.yaml");
  const YAML::Node block = doc["blocks"][0];
  ASSERT_EQ(block["type"].as<std::string>(), "cable");
  core::BlockRegistry reg;
  register_gear_blocks(reg);
  auto src = std::make_shared<core::ParamSource>();
  core::ParamReader r(block, src, YAML::Node(YAML::NodeType::Map));
  core::BuildContext ctx;
  core::System sys;
  sys.add((*reg.find("cable"))(block["name"].as<std::string>(), r, ctx));
  sys.finalize();
  core::IntegratorSettings s;
  s.method = doc["simulation"]["integrator"]["method"].as<std::string>();
  s.step_s = doc["simulation"]["integrator"]["step"].as<double>();
  std::string reason;
  EXPECT_NO_THROW(core::check_stable_step(sys, s)) << sys.stable_step_limit(&reason) << reason;
}

}  // namespace
}  // namespace icesim::gear
