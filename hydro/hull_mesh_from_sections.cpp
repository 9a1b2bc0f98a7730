#include "hydro/hull_mesh_from_sections.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <tuple>

#include "core/errors.hpp"

namespace icesim::hydro {

void HullMeshParams::validate() const {
  if (intervals_below_waterline < 1)
    throw core::InputError("mesh.intervals_below_waterline: expected an integer >= 1, got " +
                           std::to_string(intervals_below_waterline));
  if (intervals_above_waterline < 1)
    throw core::InputError("mesh.intervals_above_waterline: expected an integer >= 1, got " +
                           std::to_string(intervals_above_waterline));
  if (!origin_m.allFinite()) throw core::InputError("mesh.origin_m: expected three finite numbers");
}

HullMesh hull_mesh_from_sections(const BodyPlan& plan, const LoadingCondition& load,
                                 const HullMeshParams& params) {
  plan.validate();
  load.validate();
  params.validate();
  const double lpp = plan.length_m();
  const int nb = params.intervals_below_waterline, na = params.intervals_above_waterline;
  const int k = nb + na + 1;  // points per side
  const int ring = 2 * k;
  HullMesh mesh;
  std::map<std::tuple<double, double, double>, int> index;
  auto vertex = [&](double x, double y, double z) {
    const Eigen::Vector3d p = Eigen::Vector3d(x, y, z) - params.origin_m;
    const auto key = std::make_tuple(p.x(), p.y(), p.z());
    const auto it = index.find(key);
    if (it != index.end()) return it->second;
    mesh.vertices.push_back(p);
    const int id = static_cast<int>(mesh.vertices.size()) - 1;
    index.emplace(key, id);
    return id;
  };
  const std::size_t ns = plan.stations.size();
  std::vector<std::vector<int>> rings(ns, std::vector<int>(ring));
  std::vector<int> centre(ns);
  for (std::size_t s = 0; s < ns; ++s) {
    const Station& st = plan.stations[s];
    const double wl = load.draught_at(st.x_m, lpp);
    const double zk = st.z_m.front(), zt = st.z_m.back();
    if (zt < wl) {
      char buf[160];
      std::snprintf(
          buf, sizeof buf,
          "body plan: station x = %.6g m: offsets end at z = %.6g m, below the waterline %.6g m",
          st.x_m, zt, wl);
      throw core::InputError(buf);
    }
    const double zw =
        std::max(wl, zk);  // a dry keel collapses the underwater rows to the keel point
    std::vector<double> zs(k);
    for (int i = 0; i <= nb; ++i) zs[i] = zk + (zw - zk) * i / nb;
    for (int i = 1; i <= na; ++i) zs[nb + i] = zw + (zt - zw) * i / na;
    zs[nb] = zw;
    zs[k - 1] = zt;
    double cy = 0.0, cz = 0.0;
    for (int i = 0; i < k; ++i) {
      const double y = st.half_breadth_at(zs[i]);
      rings[s][i] = vertex(st.x_m, y, zs[i]);              // port, keel -> deck
      rings[s][ring - 1 - i] = vertex(st.x_m, -y, zs[i]);  // starboard, deck -> keel
      cz += zs[i];
    }
    centre[s] = -1;
    cy = 0.0;
    cz /= k;
    if (s == 0 || s + 1 == ns) centre[s] = vertex(st.x_m, cy, cz);
  }
  auto add = [&](int a, int b, int c) {
    if (a == b || b == c || a == c) return;
    const Eigen::Vector3d n =
        (mesh.vertices[b] - mesh.vertices[a]).cross(mesh.vertices[c] - mesh.vertices[a]);
    if (n.norm() <= 1e-14 * lpp * lpp) return;
    mesh.triangles.push_back({a, b, c});
  };
  for (std::size_t s = 0; s + 1 < ns; ++s) {
    for (int e = 0; e < ring; ++e) {
      const int a = e, b = (e + 1) % ring;
      add(rings[s][a], rings[s][b], rings[s + 1][b]);
      add(rings[s][a], rings[s + 1][b], rings[s + 1][a]);
    }
  }
  for (int e = 0; e < ring; ++e) {
    const int a = e, b = (e + 1) % ring;
    add(centre[0], rings[0][b], rings[0][a]);
    add(centre[ns - 1], rings[ns - 1][a], rings[ns - 1][b]);
  }
  if (mesh_volume(mesh) < 0.0)
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  return mesh;
}

double mesh_volume(const HullMesh& mesh) {
  double v = 0.0;
  for (const auto& t : mesh.triangles)
    v += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]])) / 6.0;
  return v;
}

double mesh_volume_below(const HullMesh& mesh, double z0, double dz_dx) {
  auto f = [&](const Eigen::Vector3d& p) { return p.z() - (z0 + dz_dx * p.x()); };
  double v = 0.0;
  std::vector<Eigen::Vector3d> poly;
  poly.reserve(4);
  for (const auto& t : mesh.triangles) {
    poly.clear();
    // Sutherland-Hodgman clip of the triangle to f <= 0.
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d& a = mesh.vertices[t[i]];
      const Eigen::Vector3d& b = mesh.vertices[t[(i + 1) % 3]];
      const double fa = f(a), fb = f(b);
      if (fa <= 0.0) poly.push_back(a);
      if ((fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0))
        poly.push_back(a + (b - a) * (fa / (fa - fb)));
    }
    for (std::size_t i = 1; i + 1 < poly.size(); ++i) {
      const Eigen::Vector3d n2 =
          (poly[i] - poly[0]).cross(poly[i + 1] - poly[0]);  // 2 * area vector
      v += 0.5 * n2.z() * (f(poly[0]) + f(poly[i]) + f(poly[i + 1])) / 3.0;
    }
  }
  return v;
}

}  // namespace icesim::hydro
