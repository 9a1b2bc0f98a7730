#pragma once
// Water-entry statistics (the crab-vessel study, REFERENCES.md sec. 5): the water-entry point is
// tracked in the vessel frame relative to the crane tip; from the series come a 2-D histogram
// and the smallest axis-aligned rectangle that holds a given fraction of the points (the
// "critical region", 20 m x 8 m in the study).
#include <cstddef>
#include <vector>

#include "core/types.hpp"

namespace icesim::gear {

// Entry points (x forward, y to port in the vessel frame) relative to the crane tip.
class WaterEntryTracker {
 public:
  // entry: global water-entry point; tip: global crane-tip position; vessel: the vessel's pose
  // (its orientation turns global offsets into the vessel frame).
  void add(double t, const core::Vec3& entry, const core::Vec3& tip, const core::Pose& vessel);
  const std::vector<double>& times() const { return t_; }
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }
  std::size_t size() const { return t_.size(); }

 private:
  std::vector<double> t_, x_, y_;
};

struct Histogram2D {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
  int nx = 0, ny = 0;
  std::vector<long> counts;  // row-major: counts[iy * nx + ix]
  long at(int ix, int iy) const { return counts[static_cast<std::size_t>(iy * nx + ix)]; }
};

// Histogram over the points' bounding box (points on the upper edge go to the last bin).
Histogram2D histogram_2d(const std::vector<double>& x, const std::vector<double>& y, int nx,
                         int ny);

struct Rectangle {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
  long count = 0;  // points inside
  double area() const { return (x_max - x_min) * (y_max - y_min); }
};

// The smallest-area axis-aligned rectangle holding at least `fraction` of the points, with edges
// on the bin edges of a bins x bins histogram (so it is exact to one bin width: it never holds
// fewer than the fraction, and is at most one bin wider on each side than the exact optimum).
// O(bins^3) with prefix sums and two pointers.
Rectangle smallest_rectangle(const std::vector<double>& x, const std::vector<double>& y,
                             double fraction = 0.95, int bins = 200);

}  // namespace icesim::gear
