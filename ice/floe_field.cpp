#include "ice/floe_field.hpp"

namespace icesim::ice {

void FloeField::reserve(std::size_t floes, std::size_t vertices) {
  vertex_begin_.reserve(floes + 1);
  thickness_.reserve(floes);
  x_.reserve(vertices);
  y_.reserve(vertices);
}

void FloeField::add_floe(std::span<const core::Vec2> outline_m, double thickness_m) {
  for (const core::Vec2& v : outline_m) {
    x_.push_back(v.x());
    y_.push_back(v.y());
  }
  vertex_begin_.push_back(x_.size());
  thickness_.push_back(thickness_m);
}

std::span<const double> FloeField::x_m(std::size_t i) const {
  return std::span<const double>(x_).subspan(vertex_begin_[i], vertex_count(i));
}

std::span<const double> FloeField::y_m(std::size_t i) const {
  return std::span<const double>(y_).subspan(vertex_begin_[i], vertex_count(i));
}

void FloeField::outline(std::size_t i, core::Polygon2& out) const {
  out.clear();
  for (std::size_t k = vertex_begin_[i]; k < vertex_begin_[i + 1]; ++k)
    out.emplace_back(x_[k], y_[k]);
}

core::Polygon2 FloeField::outline(std::size_t i) const {
  core::Polygon2 out;
  outline(i, out);
  return out;
}

double FloeField::total_area_m2() const {
  double a = 0.0;
  core::Polygon2 p;
  for (std::size_t i = 0; i < size(); ++i) {
    outline(i, p);
    a += core::signed_area(p);
  }
  return a;
}

}  // namespace icesim::ice
