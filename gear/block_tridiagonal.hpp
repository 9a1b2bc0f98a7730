#pragma once
// A block-tridiagonal linear system with 3x3 blocks, solved by the block Thomas algorithm
// (block LU without pivoting; Golub & Van Loan, Matrix Computations, 4th ed., sec. 4.5.1). The
// cable's Newton stage systems have this form (gear/cable_block.hpp). No pivoting is needed for
// M - gamma C - gamma^2 K when M dominates or -C and -K are positive semidefinite (the elastic
// parts of a taut line), which is what the stage systems are; a singular pivot block is reported.
// Storage is sized by resize() only: factor() and solve() allocate nothing.
#include <cstddef>
#include <span>
#include <vector>

#include "core/types.hpp"

namespace icesim::gear {

class BlockTridiagonal3 {
 public:
  void resize(std::size_t n);
  std::size_t size() const { return diag_.size(); }
  // Row i: lower(i) x_{i-1} + diag(i) x_i + upper(i) x_{i+1} = r_i (lower(0), upper(n-1) unused).
  core::Mat3& lower(std::size_t i) { return lower_[i]; }
  core::Mat3& diag(std::size_t i) { return diag_[i]; }
  core::Mat3& upper(std::size_t i) { return upper_[i]; }
  // Factors in place; false if a pivot block is singular or not finite.
  bool factor();
  // Solves with the factors: r (3 n values, node after node) in, x out.
  void solve(std::span<core::Vec3> r_in_x_out) const;
  // The factors, for callers that fuse solve()'s two sweeps with their own passes: the forward
  // sweep is r_i -= multiplier(i) r_{i-1} (i >= 1), the backward one
  // x_{n-1} = pivot_inverse(n-1) r_{n-1}, x_i = pivot_inverse(i) (r_i - upper(i) x_{i+1}).
  const core::Mat3& multiplier(std::size_t i) const { return lower_[i]; }
  const core::Mat3& pivot_inverse(std::size_t i) const { return diag_[i]; }
  const core::Mat3& upper_factor(std::size_t i) const { return upper_[i]; }

 private:
  // After factor(): lower_ holds the multipliers L_i D'_{i-1}^{-1}, diag_ the inverses of the
  // pivot blocks D'_i = D_i - W_i U_{i-1}.
  std::vector<core::Mat3> lower_, diag_, upper_;
};

}  // namespace icesim::gear
