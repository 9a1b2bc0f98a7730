#include "gear/water_entry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.hpp"

namespace icesim::gear {

void WaterEntryTracker::add(double t, const core::Vec3& entry, const core::Vec3& tip,
                            const core::Pose& vessel) {
  const core::Vec3 d = vessel.orientation.conjugate() * (entry - tip);
  t_.push_back(t);
  x_.push_back(d.x());
  y_.push_back(d.y());
}

Histogram2D histogram_2d(const std::vector<double>& x, const std::vector<double>& y, int nx,
                         int ny) {
  if (x.size() != y.size() || x.empty())
    throw core::InputError("histogram: expected equally long, non-empty x and y series");
  if (nx < 1 || ny < 1) throw core::InputError("histogram.bins: expected at least one bin");
  Histogram2D h;
  h.nx = nx;
  h.ny = ny;
  h.x_min = *std::min_element(x.begin(), x.end());
  h.x_max = *std::max_element(x.begin(), x.end());
  h.y_min = *std::min_element(y.begin(), y.end());
  h.y_max = *std::max_element(y.begin(), y.end());
  // A degenerate range gets a nominal width so every point still lands in a bin.
  if (h.x_max <= h.x_min) h.x_max = h.x_min + 1e-9;
  if (h.y_max <= h.y_min) h.y_max = h.y_min + 1e-9;
  h.counts.assign(static_cast<std::size_t>(nx * ny), 0);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const int ix = std::min(nx - 1, static_cast<int>((x[i] - h.x_min) / (h.x_max - h.x_min) * nx));
    const int iy = std::min(ny - 1, static_cast<int>((y[i] - h.y_min) / (h.y_max - h.y_min) * ny));
    ++h.counts[static_cast<std::size_t>(iy * nx + ix)];
  }
  return h;
}

Rectangle smallest_rectangle(const std::vector<double>& x, const std::vector<double>& y,
                             double fraction, int bins) {
  if (!(fraction > 0.0 && fraction <= 1.0))
    throw core::InputError("water_entry.fraction: expected a number in (0, 1], got " +
                           std::to_string(fraction));
  const Histogram2D h = histogram_2d(x, y, bins, bins);
  const long need = static_cast<long>(std::ceil(fraction * static_cast<double>(x.size()) - 1e-9));
  const int n = bins;
  // Column prefix sums over x for each row: row_prefix[iy][ix] = sum of bins [0, ix) in row iy.
  std::vector<long> pre(static_cast<std::size_t>(n * (n + 1)), 0);
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix)
      pre[static_cast<std::size_t>(iy * (n + 1) + ix + 1)] =
          pre[static_cast<std::size_t>(iy * (n + 1) + ix)] + h.at(ix, iy);
  const double bx = (h.x_max - h.x_min) / n, by = (h.y_max - h.y_min) / n;
  Rectangle best;
  double best_area = std::numeric_limits<double>::infinity();
  std::vector<long> row(static_cast<std::size_t>(n));
  for (int x0 = 0; x0 < n; ++x0) {
    for (int x1 = x0 + 1; x1 <= n; ++x1) {
      long total = 0;
      for (int iy = 0; iy < n; ++iy) {
        row[static_cast<std::size_t>(iy)] = pre[static_cast<std::size_t>(iy * (n + 1) + x1)] -
                                            pre[static_cast<std::size_t>(iy * (n + 1) + x0)];
        total += row[static_cast<std::size_t>(iy)];
      }
      if (total < need) continue;
      // Shortest run of rows [y0, y1) holding `need` points: two pointers.
      long sum = 0;
      int y0 = 0;
      for (int y1 = 0; y1 < n; ++y1) {
        sum += row[static_cast<std::size_t>(y1)];
        while (y0 <= y1 && sum - row[static_cast<std::size_t>(y0)] >= need)
          sum -= row[static_cast<std::size_t>(y0++)];
        if (sum >= need) {
          const double area = (x1 - x0) * bx * (y1 + 1 - y0) * by;
          if (area < best_area) {
            best_area = area;
            best = Rectangle{h.x_min + x0 * bx, h.x_min + x1 * bx, h.y_min + y0 * by,
                             h.y_min + (y1 + 1) * by, sum};
          }
        }
      }
    }
  }
  return best;
}

}  // namespace icesim::gear
