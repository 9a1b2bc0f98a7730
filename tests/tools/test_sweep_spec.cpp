// Sweep files: full-factorial and coupled axes, case ids, overrides, and errors that name the key.
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "tools/sweep_spec.hpp"

namespace icesim::tools {
namespace {

const char* kCrabLike = R"(scenario: crab.yaml
set:
  simulation.duration: 60
axes:
  - name: concentration
    key: blocks.ice.field.concentration
    id: c
    labels: ["030", "050"]
    values: [0.3, 0.5]
  - {name: speed, key: blocks.vessel.speed, id: u, values: [1.0, 2.5]}
  - name: floe
    id: f
    keys:
      floe_size: blocks.ice.field.floe_size
      field_size: [blocks.ice.field.width, blocks.ice.field.length]
    values:
      - {floe_size: 10, field_size: 300}
      - {floe_size: 20, field_size: 600}
)";

std::string error_of(const std::string& text) {
  try {
    parse_sweep(text, "s.yaml", "dir");
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SweepSpec, FullFactorialWithACoupledAxisFirstAxisSlowest) {
  const SweepSpec s = parse_sweep(kCrabLike, "s.yaml", "dir", {"blocks.vessel.mass=5"});
  EXPECT_EQ(s.scenario, "dir/crab.yaml");
  EXPECT_EQ(s.set, (std::vector<std::string>{"simulation.duration=60", "blocks.vessel.mass=5"}));
  EXPECT_EQ(s.parameter_names,
            (std::vector<std::string>{"concentration", "speed", "floe_size", "field_size"}));
  ASSERT_EQ(s.cases.size(), 8u);
  EXPECT_EQ(s.cases[0].id, "c030_u1.0_f10");
  EXPECT_EQ(s.cases[1].id, "c030_u1.0_f20");
  EXPECT_EQ(s.cases[2].id, "c030_u2.5_f10");
  EXPECT_EQ(s.cases[7].id, "c050_u2.5_f20");
  EXPECT_EQ(s.cases[7].index, 7u);
  EXPECT_EQ(
      s.cases[1].overrides,
      (std::vector<std::string>{"blocks.ice.field.concentration=0.3", "blocks.vessel.speed=1.0",
                                "blocks.ice.field.floe_size=20", "blocks.ice.field.width=600",
                                "blocks.ice.field.length=600"}));
  EXPECT_EQ(s.cases[1].parameters[3], (std::pair<std::string, std::string>{"field_size", "600"}));
  EXPECT_EQ(select_cases(s, "c050_u2.5_f20,c030_u1.0_f10"), (std::vector<std::size_t>{7, 0}));
  EXPECT_THROW(select_cases(s, "nope"), core::InputError);
}

TEST(SweepSpec, ErrorsNameTheFileLineAndKey) {
  EXPECT_EQ(error_of("scenario: a.yaml\naxes: []\n"),
            "s.yaml:2:7: axes: expected a non-empty list, got an empty list");
  EXPECT_EQ(error_of("scenario: a.yaml\naxes:\n  - {name: x, key: a.b, values: []}\n"),
            "s.yaml:3:33: axes[0].values: expected a non-empty list, got an empty list");
  EXPECT_EQ(error_of("scenario: a.yaml\naxes:\n  - {name: x, kee: a.b, values: [1]}\n"),
            "s.yaml:3:15: axes[0].kee: expected a known key (see docs/sweep.md), got kee");
  EXPECT_EQ(error_of("scenario: a.yaml\naxes:\n  - {name: x, key: a.b, values: [1]}\n"
                     "  - {name: x, key: a.c, values: [2]}\n"),
            "s.yaml:4:5: axes[1]: expected parameter names no other axis uses ('x' repeats), got "
            "a mapping");
  // Labels that collide make duplicate ids.
  EXPECT_NE(error_of("scenario: a.yaml\naxes:\n  - {name: x, key: a.b, values: [1, 2], labels: "
                     "[a, a]}\n")
                .find("cases 0 and 1 have the same id 'xa'"),
            std::string::npos);
  EXPECT_NE(error_of("scenario: a.yaml\naxes:\n  - name: f\n    keys: {s: a.b, t: a.c}\n"
                     "    values: [{s: 1}]\n")
                .find("axes[0].values[0].t: expected a value"),
            std::string::npos);
  EXPECT_NE(
      error_of("axes:\n  - {name: x, key: a.b, values: [1]}\n").find("scenario: expected a value"),
      std::string::npos);
}

}  // namespace
}  // namespace icesim::tools
