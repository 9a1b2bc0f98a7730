// The hull mesh the block hands to the contact pipeline: read from OBJ in the body frame, with
// its waterline; the displaced volume of a box hull is exact.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "vessel/hull_geometry.hpp"

namespace icesim::vessel {
namespace {

TEST(HullGeometry, BoxFromObjHasTheExactDisplacedVolume) {
  // Box 60 x 10 x 6 m, keel at z = -4 (draught 4 m below the waterline z = 0).
  const auto path = std::filesystem::temp_directory_path() / "icesim_vessel_box.obj";
  {
    std::ofstream o(path);
    const double x[2] = {-30, 30}, y[2] = {-5, 5}, z[2] = {-4, 2};
    for (int i = 0; i < 8; ++i)
      o << "v " << x[i & 1] << ' ' << y[(i >> 1) & 1] << ' ' << z[i >> 2] << '\n';
    // Faces (1-based), counter-clockwise seen from outside.
    o << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
  }
  const HullGeometry h = HullGeometry::from_file(path, 0.0);
  EXPECT_FALSE(h.empty());
  EXPECT_TRUE(h.mesh().is_closed());
  EXPECT_NEAR(h.mesh().volume_m3(), 60 * 10 * 6, 1e-9);
  EXPECT_NEAR(h.displaced_volume_m3(), 60 * 10 * 4, 1e-9);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace icesim::vessel
