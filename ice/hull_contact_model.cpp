#include "ice/hull_contact_model.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"

namespace icesim::ice {

using core::Vec3;

HullContactModel::HullContactModel(core::TriangleMesh mesh, double target_triangles_per_cell)
    : mesh_(std::move(mesh)) {
  const std::size_t nt = mesh_.triangle_count();
  if (nt == 0) throw core::InputError("hull mesh: expected at least one triangle, got none");
  // Bounding sphere about the box centre of the vertices (not minimal, but cheap and safe).
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const Vec3& v : mesh_.vertices()) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  centre_ = 0.5 * (lo + hi);
  for (const Vec3& v : mesh_.vertices()) radius_m_ = std::max(radius_m_, (v - centre_).norm());

  box_lo_.resize(3 * nt);
  box_hi_.resize(3 * nt);
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& tri = mesh_.triangles()[t];
    Vec3 a = mesh_.vertices()[tri[0]], b = a;
    for (int k = 1; k < 3; ++k) {
      a = a.cwiseMin(mesh_.vertices()[tri[k]]);
      b = b.cwiseMax(mesh_.vertices()[tri[k]]);
    }
    for (int d = 0; d < 3; ++d) {
      box_lo_[3 * t + d] = a[d];
      box_hi_[3 * t + d] = b[d];
    }
  }
  // Cubic cells sized so the grid has about nt / target cells over the mesh box.
  const Vec3 ext = (hi - lo).cwiseMax(Vec3::Constant(1e-9));
  const double cells = std::max(1.0, static_cast<double>(nt) / target_triangles_per_cell);
  cell_m_ = std::cbrt(ext.prod() / cells);
  // A flat mesh has zero volume: fall back to the largest face of the box.
  const double flat = std::max({ext.x() * ext.y(), ext.y() * ext.z(), ext.x() * ext.z()});
  cell_m_ = std::max({cell_m_, std::sqrt(flat / cells), 1e-6});
  grid_lo_ = lo;
  nx_ = std::max(1, static_cast<int>(std::ceil(ext.x() / cell_m_)));
  ny_ = std::max(1, static_cast<int>(std::ceil(ext.y() / cell_m_)));
  nz_ = std::max(1, static_cast<int>(std::ceil(ext.z() / cell_m_)));
  auto clampi = [](int v, int n) { return std::min(std::max(v, 0), n - 1); };
  auto cell_range = [&](std::size_t t, int d, int n) {
    const int a =
        clampi(static_cast<int>(std::floor((box_lo_[3 * t + d] - grid_lo_[d]) / cell_m_)), n);
    const int b =
        clampi(static_cast<int>(std::floor((box_hi_[3 * t + d] - grid_lo_[d]) / cell_m_)), n);
    return std::pair<int, int>{a, b};
  };
  // Counting sort of (cell, triangle) entries: cell_items_ lists each cell's triangles ascending.
  cell_start_.assign(static_cast<std::size_t>(nx_) * ny_ * nz_ + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<std::uint32_t> fill;
    if (pass == 1) {
      for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
      cell_items_.resize(cell_start_.back());
      fill.assign(cell_start_.begin(), cell_start_.end() - 1);
    }
    for (std::size_t t = 0; t < nt; ++t) {
      const auto [x0, x1] = cell_range(t, 0, nx_);
      const auto [y0, y1] = cell_range(t, 1, ny_);
      const auto [z0, z1] = cell_range(t, 2, nz_);
      for (int iz = z0; iz <= z1; ++iz)
        for (int iy = y0; iy <= y1; ++iy)
          for (int ix = x0; ix <= x1; ++ix) {
            const int c = cell_index(ix, iy, iz);
            if (pass == 0)
              ++cell_start_[c + 1];
            else
              cell_items_[fill[c]++] = static_cast<std::uint32_t>(t);
          }
    }
  }
  loads_.assign(nt, PanelLoads{});
}

void HullContactModel::query(const Vec3& lo, const Vec3& hi, std::vector<std::uint32_t>& out,
                             std::vector<std::uint32_t>& stamp, std::uint32_t stamp_value) const {
  const std::size_t first = out.size();
  int r0[3], r1[3];
  const int n[3] = {nx_, ny_, nz_};
  for (int d = 0; d < 3; ++d) {
    const double a = std::floor((lo[d] - grid_lo_[d]) / cell_m_);
    const double b = std::floor((hi[d] - grid_lo_[d]) / cell_m_);
    if (b < 0.0 || a > n[d] - 1) return;  // the box misses the grid
    r0[d] = static_cast<int>(std::max(a, 0.0));
    r1[d] = static_cast<int>(std::min(b, static_cast<double>(n[d] - 1)));
  }
  for (int iz = r0[2]; iz <= r1[2]; ++iz)
    for (int iy = r0[1]; iy <= r1[1]; ++iy)
      for (int ix = r0[0]; ix <= r1[0]; ++ix) {
        const int c = cell_index(ix, iy, iz);
        for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
          const std::uint32_t t = cell_items_[k];
          if (stamp[t] == stamp_value) continue;
          stamp[t] = stamp_value;
          bool overlap = true;
          for (int d = 0; d < 3 && overlap; ++d)
            overlap = box_lo_[3 * t + d] <= hi[d] && box_hi_[3 * t + d] >= lo[d];
          if (overlap) out.push_back(t);
        }
      }
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
}

}  // namespace icesim::ice
