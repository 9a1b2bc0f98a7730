// Scenario loading and validation: every kind of bad input names file, line, column and key.
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "core/scenario.hpp"

namespace icesim {
namespace {

core::BlockRegistry registry() {
  core::BlockRegistry r;
  core::register_core_blocks(r);
  return r;
}

const char* kGood = R"(simulation:
  duration: 2
  output_interval: 0.1
  integrator:
    method: rk4
    step: 0.01
blocks:
  - type: rigid_body
    name: body
    mass: 2
    inertia: [1, 2, 3]
)";

std::string error_of(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    core::load_scenario_text(text, "test.yaml", sets, registry());
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, GoodScenarioLoadsAndResolvesDefaults) {
  const core::Scenario sc = core::load_scenario_text(kGood, "test.yaml", {}, registry());
  EXPECT_EQ(sc.system->block_count(), 1u);
  EXPECT_EQ(sc.system->state_size(), 13u);
  EXPECT_DOUBLE_EQ(sc.settings.duration_s, 2.0);
  // Defaults appear in the resolved text.
  EXPECT_NE(sc.resolved_yaml.find("gravity: false"), std::string::npos);
  EXPECT_NE(sc.resolved_yaml.find("seed: 1"), std::string::npos);
}

TEST(Scenario, OutOfRangeValueNamesFileLineColumnAndKey) {
  std::string text = kGood;
  text.replace(text.find("mass: 2"), 7, "mass: -3");
  EXPECT_EQ(error_of(text), "test.yaml:10:11: blocks[0].mass: expected a positive number, got -3");
}

TEST(Scenario, UnknownKeyIsAnError) {
  std::string text = std::string(kGood) + "    colour: red\n";
  EXPECT_EQ(error_of(text),
            "test.yaml:12:5: blocks[0].colour: unknown key (see docs/scenario.md for the keys)");
  EXPECT_NE(error_of(std::string(kGood) + "extra: 1\n").find("test.yaml:12:1: extra: unknown key"),
            std::string::npos);
}

TEST(Scenario, WrongTypeIsAnError) {
  std::string text = kGood;
  text.replace(text.find("[1, 2, 3]"), 9, "heavy");
  EXPECT_EQ(error_of(text),
            "test.yaml:11:14: blocks[0].inertia: expected a list of numbers, got heavy");
}

TEST(Scenario, MissingRequiredKeyNamesTheMapping) {
  std::string text = kGood;
  text.replace(text.find("    mass: 2\n"), 12, "");
  EXPECT_EQ(error_of(text),
            "test.yaml:8:5: blocks[0].mass: missing required key (expected a positive number)");
}

TEST(Scenario, UnknownBlockTypeListsTheChoices) {
  std::string text = kGood;
  text.replace(text.find("rigid_body"), 10, "rigid_bod");
  EXPECT_EQ(error_of(text),
            "test.yaml:8:11: blocks[0].type: expected one of prescribed_motion, rigid_body, got "
            "rigid_bod");
}

TEST(Scenario, YamlSyntaxErrorIsLocated) {
  EXPECT_EQ(error_of("simulation: [1, 2\n").rfind("test.yaml:", 0), 0u);
}

TEST(Scenario, OverridesApplyAndAreChecked) {
  const core::Scenario sc = core::load_scenario_text(
      kGood, "test.yaml", {"blocks[0].mass=5", "simulation.duration=3"}, registry());
  EXPECT_DOUBLE_EQ(sc.settings.duration_s, 3.0);
  EXPECT_NE(sc.resolved_yaml.find("mass: 5"), std::string::npos);
  EXPECT_EQ(sc.overrides_text, "blocks[0].mass=5\nsimulation.duration=3\n");
  EXPECT_EQ(error_of(kGood, {"blocks[0].mass=-1"}),
            "--set blocks[0].mass=-1: blocks[0].mass: expected a positive number, got -1");
  EXPECT_EQ(error_of(kGood, {"blocks[3].mass=1"}),
            "--set blocks[3].mass=1: blocks has no entry [3] (it has 1)");
  EXPECT_EQ(error_of(kGood, {"nonsense"}),
            "--set nonsense: expected key.path=value, got \"nonsense\"");
  EXPECT_EQ(
      error_of(kGood, {"blocks[0].size=1"}),
      "--set blocks[0].size=1: blocks[0].size: unknown key (see docs/scenario.md for the keys)");
}

TEST(Scenario, OverridesAddressListEntriesByName) {
  // blocks.<name>.key resolves the block by its `name:`; errors are reported at the index path.
  const core::Scenario sc =
      core::load_scenario_text(kGood, "test.yaml", {"blocks.body.mass=7"}, registry());
  EXPECT_NE(sc.resolved_yaml.find("mass: 7"), std::string::npos);
  EXPECT_EQ(error_of(kGood, {"blocks.body.mass=-1"}),
            "--set blocks.body.mass=-1: blocks[0].mass: expected a positive number, got -1");
  EXPECT_EQ(error_of(kGood, {"blocks.hull.mass=1"}),
            "--set blocks.hull.mass=1: blocks has no entry named 'hull'");
  // A block without `name:` is named after its type.
  std::string unnamed = kGood;
  unnamed.replace(unnamed.find("    name: body\n"), 15, "");
  const core::Scenario su =
      core::load_scenario_text(unnamed, "test.yaml", {"blocks.rigid_body.mass=4"}, registry());
  EXPECT_NE(su.resolved_yaml.find("mass: 4"), std::string::npos);
}

TEST(Scenario, OutputIntervalMustBeAMultipleOfTheFixedStep) {
  std::string text = kGood;
  text.replace(text.find("output_interval: 0.1"), 20, "output_interval: 0.015");
  EXPECT_NE(error_of(text).find("simulation.output_interval: expected a whole multiple"),
            std::string::npos);
}

TEST(Scenario, ConnectionsAreCheckedByName) {
  std::string text = std::string(kGood) + "connections:\n  - {from: body.pose, to: body.nothing}\n";
  EXPECT_NE(error_of(text).find("block 'body' has no input 'nothing' (inputs: external_wrench)"),
            std::string::npos);
  text = std::string(kGood) + "connections:\n  - {from: body.pose, to: body.external_wrench}\n";
  EXPECT_NE(error_of(text).find("cannot connect body.pose (pose) to body.external_wrench (wrench)"),
            std::string::npos);
}

}  // namespace
}  // namespace icesim
