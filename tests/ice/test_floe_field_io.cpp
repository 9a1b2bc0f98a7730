#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/errors.hpp"
#include "ice/floe_field_generator.hpp"
#include "ice/floe_field_io.hpp"

namespace icesim::ice {
namespace {

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::path(::testing::TempDir()) / ("icesim_field_" + name);
}

std::string error_of(const std::string& text) {
  const auto p = temp_file("bad.csv");
  {
    std::ofstream f(p);
    f << text;
  }
  try {
    read_floe_field_csv(p);
  } catch (const core::InputError& e) {
    const std::string m = e.what();
    return m.substr(0, p.string().size()) == p.string() ? "FILE" + m.substr(p.string().size()) : m;
  }
  return "no error";
}

TEST(FloeFieldCsv, RoundTripIsExact) {
  FloeFieldParams p;
  p.width_m = 80.0;
  p.length_m = 60.0;
  p.concentration = 0.7;
  p.seed = 99;
  const FloeField field = generate_floe_field(p).field;
  const auto path = temp_file("roundtrip.csv");
  write_floe_field_csv(path, field);
  const FloeField back = read_floe_field_csv(path);
  EXPECT_TRUE(back == field);  // 17 significant digits give back every double exactly
  std::ifstream f(path);
  std::string header;
  std::getline(f, header);
  EXPECT_EQ(header, "floe_id,thickness,x,y");
}

TEST(FloeFieldCsv, MalformedFilesNameFileLineAndExpectation) {
  const std::string h = "floe_id,thickness,x,y\n";
  EXPECT_EQ(error_of("id,t,x,y\n"),
            "FILE:1: expected the header 'floe_id,thickness,x,y', got 'id,t,x,y'");
  EXPECT_EQ(error_of(h + "0,0.5,0,0\n0,0.5,1,0\n0,0.5,abc,1\n"),
            "FILE:4: x: expected a finite number of metres, got 'abc'");
  EXPECT_EQ(error_of(h + "0,0.5,0,0\n0,0.5,1\n"),
            "FILE:3: expected 4 comma-separated values (floe_id,thickness,x,y), got 3");
  EXPECT_EQ(error_of(h + "a,0.5,0,0\n"),
            "FILE:2: floe_id: expected a non-negative integer, got 'a'");
  EXPECT_EQ(error_of(h + "0,-0.5,0,0\n"),
            "FILE:2: thickness: expected a positive number of metres, got '-0.5'");
  // Clockwise square.
  EXPECT_EQ(
      error_of(h + "0,0.5,0,0\n0,0.5,0,1\n0,0.5,1,1\n0,0.5,1,0\n"),
      "FILE:2: floe 0: expected counter-clockwise vertices (positive signed area), got -1 m2");
  EXPECT_EQ(error_of(h + "0,0.5,0,0\n0,0.5,1,0\n0,0.5,1,1\n0,0.5,0,1\n1,0.5,5,5\n1,0.5,6,5\n"),
            "FILE:6: floe 1: expected at least 3 vertices, got 2");
  EXPECT_EQ(error_of(h + "7,0.5,0,0\n7,0.5,2,0\n7,0.5,2,1\n7,0.5,1,1\n7,0.5,1,2\n7,0.5,0,2\n"),
            "FILE:2: floe 7: expected a convex outline");
  EXPECT_EQ(error_of(h + "0,0.5,0,0\n0,0.5,1,0\n0,0.5,1,1\n1,0.5,5,5\n1,0.5,6,5\n1,0.5,6,6\n"
                         "0,0.5,9,9\n"),
            "FILE:8: floe 0: expected the rows of a floe to be contiguous (it began on line 2)");
  EXPECT_EQ(error_of(h + "0,0.5,0,0\n0,0.6,1,0\n"),
            "FILE:3: floe 0: expected one thickness per floe (line 2 has a different one), got "
            "'0.6'");
  EXPECT_EQ(error_of(h), "FILE:1: expected at least one floe after the header");
  EXPECT_EQ(error_of(h + "0,0.5,0,0\n0,0.5,1,0\n0,0.5,1,1\n"), "no error");  // valid
}

TEST(FloeFieldCsv, AcceptsWindowsLineEndsAndBlankLines) {
  const auto p = temp_file("crlf.csv");
  {
    std::ofstream f(p, std::ios::binary);
    f << "floe_id,thickness,x,y\r\n0,0.5,0,0\r\n0,0.5,1,0\r\n\r\n0,0.5,0,1\r\n";
  }
  const FloeField f = read_floe_field_csv(p);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f.vertex_count(0), 3u);
  EXPECT_DOUBLE_EQ(f.total_area_m2(), 0.5);
}

}  // namespace
}  // namespace icesim::ice
