// tools/options: whole numbers, and a whole number too large for a long (once cast without a
// check, which is undefined behaviour).
#include <gtest/gtest.h>

#include <string>

#include "tools/options.hpp"

namespace icesim::tools {
namespace {

long integer_of(const std::string& text) {
  const Options opt({"--n", text}, {"--n"}, {});
  return opt.integer("--n", 0);
}

std::string usage_error_of(const std::string& text) {
  try {
    integer_of(text);
  } catch (const UsageError& e) {
    return e.message;
  }
  return "";
}

TEST(Options, IntegerTakesWholeNumbersInLongRange) {
  EXPECT_EQ(integer_of("42"), 42);
  EXPECT_EQ(integer_of("-7"), -7);
  EXPECT_EQ(integer_of("1e3"), 1000);
  EXPECT_EQ(integer_of("-9223372036854775808"), -9223372036854775807L - 1);  // -2^63, exact
  const Options none({}, {"--n"}, {});
  EXPECT_EQ(none.integer("--n", 5), 5);
}

TEST(Options, IntegerRefusesFractionsAndValuesBeyondLong) {
  EXPECT_NE(usage_error_of("2.5").find("--n: expected a whole number"), std::string::npos);
  for (const std::string big : {"1e30", "-1e30", "9223372036854775808"}) {
    const std::string m = usage_error_of(big);
    EXPECT_NE(m.find("--n: expected a whole number of magnitude below 2^63, got '" + big + "'"),
              std::string::npos)
        << big << ": " << m;
  }
}

}  // namespace
}  // namespace icesim::tools
