#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/errors.hpp"
#include "core/triangle_mesh.hpp"

namespace icesim::core {
namespace {

// Closed-form values of O(1) m boxes and prisms are reproduced to rounding: 1e-12 relative.
constexpr double kRel = 1e-12;

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::path(::testing::TempDir()) / ("icesim_mesh_" + name);
}

void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary);
  f << text;
}

// Axis-aligned box [x0, x0 + a] x [y0, y0 + b] x [z0, z0 + c], triangles counter-clockwise seen
// from outside.
TriangleMesh box(const Vec3& lo, double a, double b, double c) {
  std::vector<Vec3> v;
  for (int k = 0; k < 8; ++k) {
    v.push_back(lo + Vec3((k & 1) ? a : 0.0, (k & 2) ? b : 0.0, (k & 4) ? c : 0.0));
  }
  // Faces as quads (outward by the right-hand rule), split into two triangles each.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  std::vector<TriangleMesh::Triangle> t;
  for (const auto& q : quads) {
    const auto u = [](int i) { return static_cast<std::uint32_t>(i); };
    t.push_back({u(q[0]), u(q[1]), u(q[2])});
    t.push_back({u(q[0]), u(q[2]), u(q[3])});
  }
  return TriangleMesh(std::move(v), std::move(t));
}

void expect_matrix_near(const Mat3& a, const Mat3& b, double tol) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(a(i, j), b(i, j), tol) << "entry " << i << j;
  }
}

TEST(TriangleMesh, BoxVolumeCentroidInertia) {
  const double a = 2.0, b = 3.0, c = 0.5;
  const TriangleMesh m = box({10.0, -4.0, 1.0}, a, b, c);
  EXPECT_TRUE(m.is_closed());
  const MeshMassProperties mp = m.mass_properties();
  EXPECT_NEAR(mp.volume_m3, a * b * c, kRel * a * b * c);
  EXPECT_NEAR((mp.centroid_m - Vec3(11.0, -2.5, 1.25)).norm(), 0.0, kRel * 10.0);
  // Box about its centre: I_xx = V (b^2 + c^2) / 12 etc. per unit density, no products.
  const double v = a * b * c;
  Mat3 expected = Mat3::Zero();
  expected(0, 0) = v * (b * b + c * c) / 12.0;
  expected(1, 1) = v * (a * a + c * c) / 12.0;
  expected(2, 2) = v * (a * a + b * b) / 12.0;
  expect_matrix_near(mp.inertia_per_density_m5, expected, kRel * 10.0);
  expect_matrix_near(m.inertia_kg_m2(900.0), 900.0 * expected, kRel * 1e4);
  EXPECT_NEAR(m.surface_area_m2(), 2.0 * (a * b + b * c + c * a), kRel * 10.0);
  // Outward normals: each points away from the centre.
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    const auto& tri = m.triangles()[t];
    const Vec3 mid = (m.vertices()[tri[0]] + m.vertices()[tri[1]] + m.vertices()[tri[2]]) / 3.0;
    EXPECT_GT(m.triangle_normal(t).dot(mid - mp.centroid_m), 0.0);
    EXPECT_NEAR(m.triangle_normal(t).norm(), 1.0, kRel);
  }
}

TEST(TriangleMesh, RotatedBoxInertiaTransformsAsATensor) {
  const TriangleMesh m0 = box({-1.0, -1.5, -0.25}, 2.0, 3.0, 0.5);
  const Mat3 r = Eigen::AngleAxisd(0.7, Vec3(1.0, 2.0, -0.5).normalized()).toRotationMatrix();
  std::vector<Vec3> v;
  for (const Vec3& p : m0.vertices()) v.push_back(r * p + Vec3(3, 2, 1));
  const TriangleMesh m(v, m0.triangles());
  // I' = R I R^T: exercises the signs of the products of inertia.
  expect_matrix_near(m.mass_properties().inertia_per_density_m5,
                     r * m0.mass_properties().inertia_per_density_m5 * r.transpose(), kRel * 10.0);
  EXPECT_NEAR((m.centroid_m() - Vec3(3, 2, 1)).norm(), 0.0, kRel * 10.0);
}

TEST(TriangleMesh, RightTrianglePrismAgainstClosedForm) {
  // Prism: right triangle with legs b (x) and h (y) extruded over L in z, corner at the origin.
  const double b = 3.0, h = 2.0, len = 1.5;
  std::vector<Vec3> v{{0, 0, 0}, {b, 0, 0}, {0, h, 0}, {0, 0, len}, {b, 0, len}, {0, h, len}};
  std::vector<TriangleMesh::Triangle> t{{0, 2, 1}, {3, 4, 5}, {0, 1, 4}, {0, 4, 3},
                                        {1, 2, 5}, {1, 5, 4}, {2, 0, 3}, {2, 3, 5}};
  const TriangleMesh m(v, t);
  EXPECT_TRUE(m.is_closed());
  const MeshMassProperties mp = m.mass_properties();
  const double area = 0.5 * b * h;
  EXPECT_NEAR(mp.volume_m3, area * len, kRel * 10.0);
  EXPECT_NEAR((mp.centroid_m - Vec3(b / 3.0, h / 3.0, len / 2.0)).norm(), 0.0, kRel * 10.0);
  // Centroidal area moments of the triangle (Ax = b h^3/36, Ay = h b^3/36, Axy = -b^2 h^2/72)
  // extruded: I_xx = L Ax + A L^3/12, I_yy = L Ay + A L^3/12, I_zz = L (Ax + Ay),
  // I_xy = -L Axy, I_xz = I_yz = 0.
  const double ax = b * h * h * h / 36.0, ay = h * b * b * b / 36.0, axy = -b * b * h * h / 72.0;
  Mat3 e = Mat3::Zero();
  e(0, 0) = len * ax + area * len * len * len / 12.0;
  e(1, 1) = len * ay + area * len * len * len / 12.0;
  e(2, 2) = len * (ax + ay);
  e(0, 1) = e(1, 0) = -len * axy;
  expect_matrix_near(mp.inertia_per_density_m5, e, kRel * 10.0);
}

TEST(TriangleMesh, InvalidIndicesAreRejected) {
  EXPECT_THROW(TriangleMesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 3}}), InputError);
  EXPECT_THROW(TriangleMesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 1}}), InputError);
  const TriangleMesh open({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}});
  EXPECT_FALSE(open.is_closed());
}

void expect_same_mesh(const TriangleMesh& a, const TriangleMesh& b, double tol) {
  ASSERT_EQ(a.vertex_count(), b.vertex_count());
  ASSERT_EQ(a.triangle_count(), b.triangle_count());
  for (std::size_t t = 0; t < a.triangle_count(); ++t) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE((a.vertices()[a.triangles()[t][k]] - b.vertices()[b.triangles()[t][k]]).norm(),
                tol);
    }
  }
  EXPECT_NEAR(a.volume_m3(), b.volume_m3(), tol * 100.0);
}

TEST(TriangleMesh, StlAndObjRoundTrip) {
  // Coordinates such as 0.1 are not exact in float: binary STL keeps 24-bit mantissas, so allow
  // 1e-6 relative there; the text formats write 17 digits and come back bit for bit.
  const TriangleMesh m = box({0.1, -0.3, 0.7}, 2.0, 3.0, 0.5);
  const auto ascii = temp_file("box_ascii.stl");
  const auto binary = temp_file("box_binary.stl");
  const auto obj = temp_file("box.obj");
  write_stl_ascii(ascii, m);
  write_stl_binary(binary, m);
  write_obj(obj, m);
  const TriangleMesh a = read_stl(ascii);
  const TriangleMesh b = read_mesh(binary);
  const TriangleMesh o = read_mesh(obj);
  EXPECT_TRUE(a.is_closed());
  EXPECT_TRUE(b.is_closed());  // exact welding recovers the shared vertices
  EXPECT_EQ(std::filesystem::file_size(binary), 84u + 50u * 12u);
  expect_same_mesh(m, a, 0.0);
  expect_same_mesh(m, o, 0.0);
  expect_same_mesh(m, b, 1e-6 * 4.0);
}

std::string error_of(const std::filesystem::path& p) {
  try {
    read_mesh(p);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(TriangleMesh, MalformedFilesNameFileAndLine) {
  const auto p = temp_file("bad.stl");
  write_text(p,
             "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n"
             "  endloop\n endfacet\nendsolid x\n");
  EXPECT_EQ(error_of(p), p.string() + ":6: expected 'vertex x y z', got '  endloop'");
  write_text(p,
             "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 zero 0\n");
  EXPECT_NE(error_of(p).find(p.string() + ":5: expected 'vertex x y z' with three finite numbers"),
            std::string::npos);
  write_text(p,
             "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n"
             "   vertex 0 1 0\n  endloop\n endfacet\n");
  EXPECT_NE(error_of(p).find("unexpected end of file (expected 'endsolid')"), std::string::npos);
  write_text(p, std::string(100, '\0'));
  EXPECT_NE(error_of(p).find("not an STL file"), std::string::npos);

  const auto q = temp_file("bad.obj");
  write_text(q, "# comment\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n");
  EXPECT_EQ(error_of(q), q.string() +
                             ":5: expected indices of vertices defined above (3 so far), got "
                             "'f 1 2 4'");
  write_text(q, "v 0 0 0\nv 1 0 x\n");
  EXPECT_NE(error_of(q).find(q.string() + ":2: expected 'v x y z' with three finite numbers"),
            std::string::npos);
  write_text(q, "v 0 0 0\n");
  EXPECT_NE(error_of(q).find("no faces"), std::string::npos);
  EXPECT_NE(error_of(temp_file("missing.obj")).find("cannot open"), std::string::npos);
  EXPECT_NE(error_of(temp_file("mesh.ply")).find("unknown mesh format"), std::string::npos);
}

TEST(TriangleMesh, ObjPolygonFacesAndSlashIndices) {
  const auto q = temp_file("quad.obj");
  // A unit cube written with quads and v/vt/vn references and a negative index.
  write_text(q,
             "o cube\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 0 0 1\nv 1 0 1\nv 0 1 1\nv 1 1 1\n"
             "vn 0 0 1\nf 1//1 3//1 4//1 2//1\nf 5/1/1 6/1/1 8/1/1 7/1/1\nf 1 2 6 5\nf 3 7 8 4\n"
             "f 1 5 7 3\nf 2 4 8 -3\n");
  const TriangleMesh m = read_obj(q);
  EXPECT_EQ(m.triangle_count(), 12u);
  EXPECT_TRUE(m.is_closed());
  EXPECT_NEAR(m.volume_m3(), 1.0, kRel);
}

}  // namespace
}  // namespace icesim::core
