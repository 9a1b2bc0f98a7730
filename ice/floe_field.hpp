#pragma once
// A field of floe outlines in global horizontal coordinates, stored as structure of arrays:
// floe i owns vertices vertex_begin()[i] .. vertex_begin()[i + 1] - 1 of x_m() and y_m(),
// counter-clockwise, and has one thickness. Produced by the generator or read from CSV; the
// ice-field block turns each entry into a FloeShape and a pose.
#include <cstddef>
#include <span>
#include <vector>

#include "core/polygon.hpp"

namespace icesim::ice {

class FloeField {
 public:
  FloeField() { vertex_begin_.push_back(0); }

  void reserve(std::size_t floes, std::size_t vertices);
  // Appends a floe; the outline is stored as given (callers pass counter-clockwise outlines).
  void add_floe(std::span<const core::Vec2> outline_m, double thickness_m);

  std::size_t size() const { return thickness_.size(); }
  std::size_t vertex_count(std::size_t i) const { return vertex_begin_[i + 1] - vertex_begin_[i]; }
  double thickness_m(std::size_t i) const { return thickness_[i]; }
  std::span<const double> x_m(std::size_t i) const;
  std::span<const double> y_m(std::size_t i) const;
  // Copies floe i's outline into out (no allocation once out has grown large enough).
  void outline(std::size_t i, core::Polygon2& out) const;
  core::Polygon2 outline(std::size_t i) const;

  const std::vector<std::size_t>& vertex_begin() const { return vertex_begin_; }
  const std::vector<double>& all_x_m() const { return x_; }
  const std::vector<double>& all_y_m() const { return y_; }
  const std::vector<double>& all_thickness_m() const { return thickness_; }

  // Sum of the outline areas (m^2).
  double total_area_m2() const;

  bool operator==(const FloeField&) const = default;

 private:
  std::vector<std::size_t> vertex_begin_;
  std::vector<double> x_;
  std::vector<double> y_;
  std::vector<double> thickness_;
};

}  // namespace icesim::ice
