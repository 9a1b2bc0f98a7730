#include "gear/block_tridiagonal.hpp"

#include <cmath>

namespace icesim::gear {

void BlockTridiagonal3::resize(std::size_t n) {
  lower_.assign(n, core::Mat3::Zero());
  diag_.assign(n, core::Mat3::Identity());
  upper_.assign(n, core::Mat3::Zero());
}

namespace {
// Inverse of a 3x3 pivot block by cofactors; false if singular relative to its scale.
bool invert(const core::Mat3& a, core::Mat3& inv) {
  const double det = a.determinant();
  const double scale = a.cwiseAbs().maxCoeff();
  if (!std::isfinite(det) || !(std::abs(det) > 1e-14 * scale * scale * scale)) return false;
  inv = a.inverse();
  return inv.allFinite();
}
}  // namespace

bool BlockTridiagonal3::factor() {
  const std::size_t n = diag_.size();
  if (n == 0) return true;
  core::Mat3 inv;
  if (!invert(diag_[0], inv)) return false;
  diag_[0] = inv;
  for (std::size_t i = 1; i < n; ++i) {
    lower_[i] = (lower_[i] * diag_[i - 1]).eval();  // W_i = L_i D'_{i-1}^{-1}
    const core::Mat3 pivot = diag_[i] - lower_[i] * upper_[i - 1];
    if (!invert(pivot, inv)) return false;
    diag_[i] = inv;
  }
  return true;
}

void BlockTridiagonal3::solve(std::span<core::Vec3> r) const {
  const std::size_t n = diag_.size();
  if (n == 0) return;
  for (std::size_t i = 1; i < n; ++i) r[i] -= lower_[i] * r[i - 1];  // forward: y_i
  r[n - 1] = (diag_[n - 1] * r[n - 1]).eval();
  for (std::size_t i = n - 1; i-- > 0;) r[i] = (diag_[i] * (r[i] - upper_[i] * r[i + 1])).eval();
}

}  // namespace icesim::gear
