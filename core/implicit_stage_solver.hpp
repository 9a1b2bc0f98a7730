#pragma once
// The linear solver of the IMEX methods' Newton iterations: (I - gamma J_I) z = b, J_I the
// Jacobian of the System's implicit part (Block::implicit_derivatives).
//
// Each block's implicit part depends on its own states only (core/block.hpp), so I - gamma J_I is
// block diagonal over blocks: every block's slice is solved on its own. A block that provides its
// own solver (Block::provides_implicit_solver) is set up and solved through it; any other block
// with an implicit part gets a difference-quotient band Jacobian of its slice (half-bandwidth
// Block::implicit_bandwidth(); the increments of ARKODE's own band difference quotients,
// SUNDIALS 6.4 arkode_ls.c, arkLsBandDQJac) and a band LU (SUNLinSol_Band) of its slice only.
// States of blocks without an implicit part have identity rows: z = b there.
#include <memory>
#include <span>
#include <vector>

#include "core/system.hpp"

struct _SUNContext;  // SUNDIALS' SUNContext, kept out of this header

namespace icesim::core {

class ImplicitStageSolver {
 public:
  // use_block_solvers false: every block goes through the difference-quotient fallback (to
  // compare the two, tests/core/test_implicit_stage_solver.cpp and the cable bench).
  ImplicitStageSolver(System& system, bool use_block_solvers, _SUNContext* ctx);
  ~ImplicitStageSolver();
  ImplicitStageSolver(const ImplicitStageSolver&) = delete;
  ImplicitStageSolver& operator=(const ImplicitStageSolver&) = delete;

  // Evaluates every block's Jacobian at (t, x) and prepares I - gamma J_i. `ewt` are the
  // integrator's error weights and h its step (the difference-quotient increments). Returns
  // false when a block's matrix is singular (a recoverable failure: the step is retried).
  bool setup(double t, std::span<const double> x, double gamma, std::span<const double> ewt,
             double h);
  // Overwrites b with z = (I - gamma J_I)^{-1} b from the last setup.
  void solve(std::span<double> b);

  long setups() const { return setups_; }
  // True when no block needs the difference-quotient fallback.
  bool all_own_solvers() const { return fallback_.empty(); }
  // implicit_derivatives() calls made for difference-quotient Jacobians.
  long dq_evaluations() const { return dq_evaluations_; }

 private:
  struct Fallback;
  System& system_;
  bool use_block_solvers_;
  _SUNContext* ctx_;
  std::vector<std::size_t> own_;  // blocks solved by their own solver
  std::vector<std::unique_ptr<Fallback>> fallback_;
  long setups_ = 0;
  long dq_evaluations_ = 0;
};

}  // namespace icesim::core
