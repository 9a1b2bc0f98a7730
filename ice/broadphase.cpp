#include "ice/broadphase.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace icesim::ice {

namespace {

inline bool overlaps(const SphereSet& s, std::size_t i, std::size_t j) {
  const double dx = s.x[i] - s.x[j], dy = s.y[i] - s.y[j], dz = s.z[i] - s.z[j];
  const double r = s.radius_m[i] + s.radius_m[j];
  return dx * dx + dy * dy + dz * dz <= r * r;
}

}  // namespace

void brute_force_pairs(const SphereSet& s, std::vector<CandidatePair>& out) {
  out.clear();
  const std::size_t n = s.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (overlaps(s, i, j))
        out.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)});
    }
  }
}

void UniformGridBroadphase::find_pairs(const SphereSet& s, std::vector<CandidatePair>& out) {
  out.clear();
  const std::size_t n = s.size();
  if (n < 2) return;
  double xmin = s.x[0], xmax = s.x[0], ymin = s.y[0], ymax = s.y[0], rmax = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    xmin = std::min(xmin, s.x[i]);
    xmax = std::max(xmax, s.x[i]);
    ymin = std::min(ymin, s.y[i]);
    ymax = std::max(ymax, s.y[i]);
    rmax = std::max(rmax, s.radius_m[i]);
  }
  double cell = std::max(2.0 * rmax, 1e-9 * std::max(xmax - xmin, ymax - ymin) + 1e-300);
  double nx = std::floor((xmax - xmin) / cell) + 1.0;
  double ny = std::floor((ymax - ymin) / cell) + 1.0;
  const double max_cells = 2.0 * static_cast<double>(n) + 16.0;
  if (nx * ny > max_cells) {  // sparse field: enlarge the cell (still >= 2 rmax)
    cell *= std::sqrt(nx * ny / max_cells) * 1.01;
    nx = std::floor((xmax - xmin) / cell) + 1.0;
    ny = std::floor((ymax - ymin) / cell) + 1.0;
  }
  const std::size_t cx = static_cast<std::size_t>(nx), cy = static_cast<std::size_t>(ny);
  const double inv = 1.0 / cell;
  cell_of_.resize(n);
  cell_start_.assign(cx * cy + 1, 0);
  items_.resize(n);
  // Counting sort of the bodies by cell (row-major), stable in body index.
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t ix = std::min(cx - 1, static_cast<std::size_t>((s.x[i] - xmin) * inv));
    const std::size_t iy = std::min(cy - 1, static_cast<std::size_t>((s.y[i] - ymin) * inv));
    cell_of_[i] = static_cast<std::uint32_t>(iy * cx + ix);
    ++cell_start_[cell_of_[i] + 1];
  }
  for (std::size_t c = 0; c < cx * cy; ++c) cell_start_[c + 1] += cell_start_[c];
  scratch_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    items_[scratch_[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
  // Sphere data copied in cell order, so each neighbour row below is one contiguous run.
  cx_.resize(n);
  cy_.resize(n);
  cz_.resize(n);
  cr_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t j = items_[k];
    cx_[k] = s.x[j];
    cy_[k] = s.y[j];
    cz_[k] = s.z[j];
    cr_[k] = s.radius_m[j];
  }
  // For each body, partners j > i from the 3 x 3 block of cells, sorted so output is (i, j) order.
  // Cells are row-major, so the three cells of a row are one contiguous range of items_.
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t c = cell_of_[i];
    const std::size_t ix = c % cx, iy = c / cx;
    const std::size_t first = out.size();
    const double xi = s.x[i], yi = s.y[i], zi = s.z[i], ri = s.radius_m[i];
    const std::size_t jx0 = ix > 0 ? ix - 1 : 0, jx1 = std::min(cx - 1, ix + 1);
    for (std::size_t jy = iy > 0 ? iy - 1 : 0; jy <= std::min(cy - 1, iy + 1); ++jy) {
      const std::uint32_t k0 = cell_start_[jy * cx + jx0], k1 = cell_start_[jy * cx + jx1 + 1];
      for (std::uint32_t k = k0; k < k1; ++k) {
        // The same arithmetic as overlaps(), on the cell-ordered copy.
        const double dx = xi - cx_[k], dy = yi - cy_[k], dz = zi - cz_[k];
        const double r = ri + cr_[k];
        if (dx * dx + dy * dy + dz * dz <= r * r) {
          const std::uint32_t j = items_[k];
          if (j > i) out.push_back({static_cast<std::uint32_t>(i), j});
        }
      }
    }
    // Insertion sort of this body's few partners.
    for (std::size_t a = first + 1; a < out.size(); ++a) {
      const CandidatePair p = out[a];
      std::size_t b = a;
      while (b > first && out[b - 1].j > p.j) {
        out[b] = out[b - 1];
        --b;
      }
      out[b] = p;
    }
  }
}

void SweepAndPruneBroadphase::find_pairs(const SphereSet& s, std::vector<CandidatePair>& out) {
  out.clear();
  const std::size_t n = s.size();
  lo_.resize(n);
  for (std::size_t i = 0; i < n; ++i) lo_[i] = s.x[i] - s.radius_m[i];
  const auto less = [&](std::uint32_t a, std::uint32_t b) {
    return lo_[a] < lo_[b] || (lo_[a] == lo_[b] && a < b);
  };
  if (order_.size() != n) {
    order_.resize(n);
    std::iota(order_.begin(), order_.end(), 0u);
    std::sort(order_.begin(), order_.end(), less);
  } else {
    // Temporal coherence: the previous order is nearly sorted (Baraff 1992, sec. 7.2).
    for (std::size_t a = 1; a < n; ++a) {
      const std::uint32_t v = order_[a];
      std::size_t b = a;
      while (b > 0 && less(v, order_[b - 1])) {
        order_[b] = order_[b - 1];
        --b;
      }
      order_[b] = v;
    }
  }
  keys_.clear();
  for (std::size_t a = 0; a < n; ++a) {
    const std::uint32_t i = order_[a];
    const double hi = s.x[i] + s.radius_m[i];
    for (std::size_t b = a + 1; b < n && lo_[order_[b]] <= hi; ++b) {
      const std::uint32_t j = order_[b];
      if (overlaps(s, i, j)) {
        const std::uint64_t lo = std::min(i, j), hj = std::max(i, j);
        keys_.push_back((lo << 32) | hj);
      }
    }
  }
  std::sort(keys_.begin(), keys_.end());
  out.reserve(keys_.size());
  for (std::uint64_t k : keys_) {
    out.push_back(
        {static_cast<std::uint32_t>(k >> 32), static_cast<std::uint32_t>(k & 0xffffffffu)});
  }
}

}  // namespace icesim::ice
