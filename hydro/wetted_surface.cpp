#include "hydro/wetted_surface.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vector>

namespace icesim::hydro {

namespace {

// Emits the three quadrature points of the flat triangle (p, q, r) (3-point degree-2 rule).
std::size_t emit(const core::Vec3& p, const core::Vec3& q, const core::Vec3& r,
                 const QuadratureSink& s, std::size_t at) {
  const core::Vec3 w = (q - p).cross(r - p) * (0.5 / 3.0);  // vector area / 3
  constexpr double kA = 2.0 / 3.0, kB = 1.0 / 6.0;
  const core::Vec3 pts[3] = {kA * p + kB * q + kB * r, kB * p + kA * q + kB * r,
                             kB * p + kB * q + kA * r};
  for (int i = 0; i < 3; ++i) {
    s.x[at + i] = pts[i].x();
    s.y[at + i] = pts[i].y();
    s.z[at + i] = pts[i].z();
    s.wx[at + i] = w.x();
    s.wy[at + i] = w.y();
    s.wz[at + i] = w.z();
  }
  return 3;
}

// Where the waterline crosses edge a-b (s_a > 0 >= s_b or the reverse).
core::Vec3 crossing(const core::Vec3& a, const core::Vec3& b, double sa, double sb) {
  return a + (b - a) * (sa / (sa - sb));
}

}  // namespace

std::size_t clip_wet_triangle(const core::Vec3& a, const core::Vec3& b, const core::Vec3& c,
                              double sa, double sb, double sc, const QuadratureSink& sink,
                              std::size_t at) {
  const bool wa = sa > 0.0, wb = sb > 0.0, wc = sc > 0.0;
  const int wet = int(wa) + int(wb) + int(wc);
  if (wet == 0) return 0;
  if (wet == 3) return emit(a, b, c, sink, at);
  // Rotate so that the odd vertex (the only wet one, or the only dry one) comes first; the cyclic
  // order, hence the orientation, is kept.
  const core::Vec3* p[3] = {&a, &b, &c};
  double s[3] = {sa, sb, sc};
  const bool w[3] = {wa, wb, wc};
  int odd = 0;
  for (int i = 0; i < 3; ++i)
    if ((wet == 1) == w[i]) odd = i;
  const core::Vec3& p0 = *p[odd];
  const core::Vec3& p1 = *p[(odd + 1) % 3];
  const core::Vec3& p2 = *p[(odd + 2) % 3];
  const double s0 = s[odd], s1 = s[(odd + 1) % 3], s2 = s[(odd + 2) % 3];
  const core::Vec3 x01 = crossing(p0, p1, s0, s1);
  const core::Vec3 x20 = crossing(p2, p0, s2, s0);
  if (wet == 1) return emit(p0, x01, x20, sink, at);
  // p0 dry, p1 and p2 wet: quadrilateral x01 p1 p2 x20.
  std::size_t n = emit(x01, p1, p2, sink, at);
  n += emit(x01, p2, x20, sink, at + n);
  return n;
}

core::TriangleMesh refine_mesh(const core::TriangleMesh& mesh, double max_edge_m) {
  if (!(max_edge_m > 0.0)) return mesh;
  std::vector<core::Vec3> verts;
  std::vector<core::TriangleMesh::Triangle> tris;
  std::map<std::array<double, 3>, std::uint32_t> index;
  const auto vertex = [&](const core::Vec3& v) {
    const std::array<double, 3> key{v.x(), v.y(), v.z()};
    auto [it, inserted] = index.try_emplace(key, static_cast<std::uint32_t>(verts.size()));
    if (inserted) verts.push_back(v);
    return it->second;
  };
  const auto& mv = mesh.vertices();
  // One division count for the whole mesh, so that the two triangles sharing an edge divide it
  // alike (no T-junctions; the mesh stays closed).
  double longest = 0.0;
  for (const auto& t : mesh.triangles())
    for (int e = 0; e < 3; ++e) longest = std::max(longest, (mv[t[(e + 1) % 3]] - mv[t[e]]).norm());
  const int m = std::max(1, static_cast<int>(std::ceil(longest / max_edge_m - 1e-12)));
  for (const auto& t : mesh.triangles()) {
    const core::Vec3 &a = mv[t[0]], &b = mv[t[1]], &c = mv[t[2]];
    // Point with integer barycentric weights (i, j, m - i - j). A zero weight gives an exact
    // (signed) zero that leaves a sum unchanged, and addition is commutative, so a point on an
    // edge comes out bit-identical from both triangles sharing the edge.
    const double inv = 1.0 / m;
    const auto at = [&](int i, int j) {
      const int k = m - i - j;
      return vertex(core::Vec3((a * (i * inv) + b * (j * inv)) + c * (k * inv)));
    };
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < m - i; ++j) {
        // Upward triangle (i, j), (i+1, j), (i, j+1) keeps the orientation of (a, b, c) as
        // (a-weight, b-weight): a at (m,0), b at (0,m), c at (0,0).
        const std::uint32_t v0 = at(i + 1, j), v1 = at(i, j + 1), v2 = at(i, j);
        tris.push_back({v0, v1, v2});
        if (i + j + 2 <= m) {
          const std::uint32_t u0 = at(i + 1, j + 1);
          tris.push_back({v0, u0, v1});
        }
      }
    }
  }
  return core::TriangleMesh(std::move(verts), std::move(tris));
}

SubmergedMoments calm_water_submerged(const core::TriangleMesh& mesh, const core::Pose& pose) {
  SubmergedMoments m;
  double x[6], y[6], z[6], wx[6], wy[6], wz[6];
  const QuadratureSink sink{x, y, z, wx, wy, wz};
  const auto& v = mesh.vertices();
  for (const auto& t : mesh.triangles()) {
    const core::Vec3 a = pose.to_global(v[t[0]]), b = pose.to_global(v[t[1]]),
                     c = pose.to_global(v[t[2]]);
    const std::size_t n = clip_wet_triangle(a, b, c, -a.z(), -b.z(), -c.z(), sink, 0);
    for (std::size_t q = 0; q < n; ++q) {
      // Divergence theorem; the waterplane z = 0 closes the volume and contributes nothing:
      //   V = integral of z n_z dS,   integral of (-z) dV = integral of (-z^2 / 2) n_z dS.
      m.volume_m3 += z[q] * wz[q];
      m.depth_integral_m4 += -0.5 * z[q] * z[q] * wz[q];
    }
  }
  return m;
}

}  // namespace icesim::hydro
