#include "core/implicit_stage_solver.hpp"

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunmatrix/sunmatrix_band.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.hpp"

namespace icesim::core {

// One block's difference-quotient band Jacobian and band LU, on the block's slice only.
struct ImplicitStageSolver::Fallback {
  std::size_t block = 0, offset = 0, n = 0;
  sunindextype bw = 0;
  SUNMatrix a = nullptr;  // I - gamma J, factored in place by SUNLinSolSetup
  SUNLinearSolver ls = nullptr;
  N_Vector xv = nullptr, bv = nullptr;
  std::vector<double> y, f0, f1;

  Fallback(std::size_t b, std::size_t o, std::size_t size, std::size_t bandwidth, SUNContext ctx)
      : block(b), offset(o), n(size) {
    bw = static_cast<sunindextype>(std::min(bandwidth, n - 1));
    const auto sn = static_cast<sunindextype>(n);
    a = SUNBandMatrix(sn, bw, bw, ctx);
    xv = N_VNew_Serial(sn, ctx);
    bv = N_VNew_Serial(sn, ctx);
    if (a && xv) ls = SUNLinSol_Band(xv, a, ctx);
    if (!a || !xv || !bv || !ls) {
      release();
      throw RunError("SUNDIALS band matrix / solver creation failed (out of memory?)");
    }
    y.resize(n);
    f0.resize(n);
    f1.resize(n);
  }
  ~Fallback() { release(); }
  Fallback(const Fallback&) = delete;
  Fallback& operator=(const Fallback&) = delete;
  void release() {
    if (ls) SUNLinSolFree(ls);
    if (a) SUNMatDestroy(a);
    if (xv) N_VDestroy(xv);
    if (bv) N_VDestroy(bv);
    ls = nullptr, a = nullptr, xv = bv = nullptr;
  }
};

ImplicitStageSolver::ImplicitStageSolver(System& system, bool use_block_solvers, SUNContext ctx)
    : system_(system), use_block_solvers_(use_block_solvers), ctx_(ctx) {
  for (std::size_t i = 0; i < system_.block_count(); ++i) {
    const Block& b = system_.block(i);
    if (!b.has_implicit_part() || b.state_size() == 0) continue;
    if (use_block_solvers_ && b.provides_implicit_solver())
      own_.push_back(i);
    else
      fallback_.push_back(std::make_unique<Fallback>(i, system_.state_offset(i), b.state_size(),
                                                     b.implicit_bandwidth(), ctx_));
  }
}

ImplicitStageSolver::~ImplicitStageSolver() = default;

bool ImplicitStageSolver::setup(double t, std::span<const double> x, double gamma,
                                std::span<const double> ewt, double h) {
  ++setups_;
  for (std::size_t i : own_) {
    Block& b = system_.block(i);
    const std::size_t o = system_.state_offset(i);
    if (!b.implicit_setup(t, ConstStateView(x.subspan(o, b.state_size()), b.state_segments()),
                          gamma))
      return false;
  }
  constexpr double uround = std::numeric_limits<double>::epsilon();
  const double srur = std::sqrt(uround);
  for (auto& fp : fallback_) {
    Fallback& f = *fp;
    const Block& b = system_.block(f.block);
    const auto& segs = b.state_segments();
    std::copy(x.begin() + static_cast<long>(f.offset),
              x.begin() + static_cast<long>(f.offset + f.n), f.y.begin());
    b.implicit_derivatives(t, ConstStateView(f.y, segs), StateView(f.f0, segs));
    ++dq_evaluations_;
    // Increments as ARKODE's band difference quotients (arkode_ls.c, arkLsBandDQJac):
    // max(sqrt(u) |y_j|, minInc / ewt_j), minInc = 1000 |h| u N ||f||_WRMS.
    double fnorm = 0.0;
    for (std::size_t k = 0; k < f.n; ++k) {
      const double v = f.f0[k] * ewt[f.offset + k];
      fnorm += v * v;
    }
    fnorm = std::sqrt(fnorm / static_cast<double>(f.n));
    const double min_inc =
        fnorm != 0.0 ? 1000.0 * std::abs(h) * uround * static_cast<double>(f.n) * fnorm : 1.0;
    auto inc_of = [&](std::size_t j) {
      return std::max(srur * std::abs(f.y[j]), min_inc / ewt[f.offset + j]);
    };
    const auto width = static_cast<std::size_t>(2 * f.bw + 1);
    const auto sbw = static_cast<long>(f.bw);
    SUNMatZero(f.a);
    for (std::size_t group = 0; group < std::min(width, f.n); ++group) {
      for (std::size_t j = group; j < f.n; j += width) f.y[j] += inc_of(j);
      b.implicit_derivatives(t, ConstStateView(f.y, segs), StateView(f.f1, segs));
      ++dq_evaluations_;
      for (std::size_t j = group; j < f.n; j += width) {
        f.y[j] = x[f.offset + j];
        const double inv = 1.0 / inc_of(j);
        double* col = SUNBandMatrix_Column(f.a, static_cast<sunindextype>(j));
        const long jl = static_cast<long>(j);
        const long i1 = std::max(0L, jl - sbw), i2 = std::min(jl + sbw, static_cast<long>(f.n) - 1);
        for (long i = i1; i <= i2; ++i)
          SM_COLUMN_ELEMENT_B(col, i, jl) =
              inv * (f.f1[static_cast<std::size_t>(i)] - f.f0[static_cast<std::size_t>(i)]);
      }
    }
    if (SUNMatScaleAddI(-gamma, f.a) != 0) throw RunError("SUNMatScaleAddI failed");
    const int flag = SUNLinSolSetup(f.ls, f.a);
    if (flag > 0) return false;  // singular: recoverable
    if (flag < 0) throw RunError("SUNLinSolSetup_Band failed");
  }
  return true;
}

void ImplicitStageSolver::solve(std::span<double> b) {
  for (std::size_t i : own_) {
    const Block& blk = system_.block(i);
    blk.implicit_solve(
        StateView(b.subspan(system_.state_offset(i), blk.state_size()), blk.state_segments()));
  }
  for (auto& fp : fallback_) {
    Fallback& f = *fp;
    double* bd = N_VGetArrayPointer(f.bv);
    std::copy(b.begin() + static_cast<long>(f.offset),
              b.begin() + static_cast<long>(f.offset + f.n), bd);
    if (SUNLinSolSolve(f.ls, f.a, f.xv, f.bv, 0.0) != 0) throw RunError("SUNLinSolSolve failed");
    const double* xd = N_VGetArrayPointer(f.xv);
    std::copy(xd, xd + f.n, b.begin() + static_cast<long>(f.offset));
  }
}

}  // namespace icesim::core
