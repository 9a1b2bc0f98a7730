#include "ice/floe_shape.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "core/errors.hpp"

namespace icesim::ice {

FloeShape::FloeShape(std::span<const core::Vec2> outline_m, double thickness_m,
                     double density_kg_m3)
    : outline_(outline_m.begin(), outline_m.end()),
      thickness_(thickness_m),
      density_(density_kg_m3) {
  if (!(thickness_m > 0.0) || !std::isfinite(thickness_m)) {
    throw core::InputError("ice floe: thickness: expected a positive number, got " +
                           std::to_string(thickness_m));
  }
  if (!(density_kg_m3 > 0.0) || !std::isfinite(density_kg_m3)) {
    throw core::InputError("ice floe: density: expected a positive number, got " +
                           std::to_string(density_kg_m3));
  }
  if (outline_.size() < 3) {
    throw core::InputError("ice floe: outline: expected at least 3 vertices, got " +
                           std::to_string(outline_.size()));
  }
  core::make_counter_clockwise(outline_);
  if (!core::is_convex(outline_) || !(core::signed_area(outline_) > 0.0)) {
    throw core::InputError("ice floe: outline: expected a convex polygon with positive area");
  }
  centroid_ = core::centroid(outline_);
  for (core::Vec2& v : outline_) v -= centroid_;
  moments_ = core::area_moments(outline_);
}

double FloeShape::equivalent_diameter_m() const {
  return std::sqrt(4.0 * moments_.area_m2 / std::numbers::pi);
}

core::Mat3 FloeShape::inertia_kg_m2() const {
  // Prism of area A, thickness h, density rho, outline moments Ixx = int y^2 dA etc.:
  // I_xx = rho (h Ixx + A h^3 / 12), I_yy = rho (h Iyy + A h^3 / 12), I_zz = rho h (Ixx + Iyy),
  // I_xy = -rho h Ixy, I_xz = I_yz = 0 by symmetry about mid-thickness (integrating
  // rho (y^2 + z^2) etc. over A x [-h/2, h/2]; e.g. Meriam & Kraige, Dynamics, appendix B).
  const double h = thickness_;
  const double a = moments_.area_m2;
  core::Mat3 j = core::Mat3::Zero();
  j(0, 0) = density_ * (h * moments_.ixx_m4 + a * h * h * h / 12.0);
  j(1, 1) = density_ * (h * moments_.iyy_m4 + a * h * h * h / 12.0);
  j(2, 2) = density_ * h * (moments_.ixx_m4 + moments_.iyy_m4);
  j(0, 1) = j(1, 0) = -density_ * h * moments_.ixy_m4;
  return j;
}

core::TriangleMesh FloeShape::mesh() const {
  const std::size_t n = outline_.size();
  const double half = 0.5 * thickness_;
  std::vector<core::Vec3> v;
  v.reserve(2 * n);
  for (const core::Vec2& p : outline_) v.emplace_back(p.x(), p.y(), -half);
  for (const core::Vec2& p : outline_) v.emplace_back(p.x(), p.y(), half);
  std::vector<core::TriangleMesh::Triangle> t;
  t.reserve(4 * n - 4);
  const auto u = [](std::size_t i) { return static_cast<std::uint32_t>(i); };
  for (std::size_t k = 1; k + 1 < n; ++k) {
    t.push_back({u(0), u(k + 1), u(k)});          // bottom cap, normal -z
    t.push_back({u(n), u(n + k), u(n + k + 1)});  // top cap, normal +z
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    // Side quad b_i b_j t_j t_i: (b_j - b_i) x (t_j - b_i) points to the right of the CCW edge,
    // i.e. outwards.
    t.push_back({u(i), u(j), u(n + j)});
    t.push_back({u(i), u(n + j), u(n + i)});
  }
  return core::TriangleMesh(std::move(v), std::move(t));
}

}  // namespace icesim::ice
