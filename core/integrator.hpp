#pragma once
// The one adapter between icesim and SUNDIALS. Every SUNDIALS call goes through here and every
// return code is checked and turned into a RunError naming the call and the time.
//
// Methods, chosen by name in the scenario (simulation.integrator.method):
//   fixed step (ARKODE ARKStep, explicit only, fixed step):  euler, heun, rk3, rk4 (classic)
//   adaptive (ARKODE ARKStep, explicit, error control):      dopri5 (order 5), verner6, fehlberg8
// ARKStep rather than ERKStep: the Debian SUNDIALS 6.4.1 ERKStep wrongly reuses the last stage
// derivative as the next step's first for tables that are not first-same-as-last (fixed in
// SUNDIALS 6.7.0), which turned Heun into a lagged one-evaluation method and classic RK4 into a
// third-order one (measured: tests/core/test_integrator.cpp, docs/integrators.md).
//   adaptive implicit (CVODE):                      cvode_bdf (stiff), cvode_adams
//   fixed-step IMEX (ARKStep additive Runge-Kutta, Kennedy & Carpenter 2003):
//     imex_ark324 (order 3), imex_ark436 (order 4); adaptive (the pairs' embedded error
//     estimates, ARKODE's step controller): imex_ark324_adaptive, imex_ark436_adaptive.
//     The blocks' implicit parts
//     (Block::implicit_derivatives) are solved by Newton; its linear systems go to
//     core::ImplicitStageSolver, block by block (a block's own solver, or a difference-quotient
//     band Jacobian of its slice); the rest is explicit.
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "core/system.hpp"

struct _generic_N_Vector;   // SUNDIALS' N_Vector, kept out of this header
struct _generic_SUNMatrix;  // SUNDIALS' SUNMatrix

namespace icesim::core {

struct IntegratorSettings {
  std::string method = "rk4";
  double step_s = 1e-3;  // fixed-step methods: the step; adaptive: initial guess (0: auto)
  double relative_tolerance = 1e-6;
  double absolute_tolerance = 1e-9;
  double max_step_s = 0.0;  // adaptive: largest step (0: no limit)
  // ARKStep (IMEX at a fixed step: its Newton test) and CVODE: one absolute tolerance per state
  // (ARKStepSVtolerances, CVodeSVtolerances), e.g. positions and velocities apart; empty:
  // absolute_tolerance for all. Its size must match the state's at every start() (a block that
  // resizes its state makes start() throw InputError).
  std::vector<double> absolute_tolerances;
  // IMEX: solve the Newton systems with the blocks' own solvers where they provide one (false:
  // a difference-quotient band Jacobian and band LU for every block's slice).
  bool block_stage_solvers = true;
  // cvode_bdf / cvode_adams: Newton matrix I - gamma J_I with J_I the Jacobian of the blocks'
  // implicit parts only, solved by the IMEX stage solver (above), instead of a dense
  // difference-quotient Jacobian of the whole right-hand side (false, the default).
  bool cvode_implicit_jacobian = false;
  // cvode_bdf / cvode_adams: the largest order (0: CVODE's, 5 / 12). BDF is A-stable up to
  // order 2 only (Dahlquist's second barrier); lightly damped stiff oscillations (a cable's
  // axial modes) force orders 3-5 into small steps (docs/integrators.md).
  int max_order = 0;
  // IMEX: take each implicit stage's derivative from its Newton solution,
  // f_I(z_i) = (z_i - a_i) / (h gamma) (ARKStepSetDeduceImplicitRhs), instead of evaluating the
  // implicit part once more per stage; exact to the Newton tolerance (docs/integrators.md).
  bool deduce_implicit_rhs = false;
  // IMEX: before the k-th linear solve of one stage's Newton iteration (k >= 2; 0: never),
  // re-evaluate the Jacobians at the current iterate. The Newton matrix is otherwise the one
  // set up at the step's first implicit stage, at ARKODE's predicted stage value; where that
  // prediction is far off (the cable benchmark: where the wave surface crosses a node) the
  // iteration only contracts linearly (~0.5 per iteration) and fails after 10 (docs/gear.md).
  int jacobian_refresh_iteration = 0;

  bool fixed_step() const;
  bool imex() const;  // an imex_* method: step limited by the explicit parts only
  int order() const;  // theoretical order of the method
};

const std::vector<std::string>& integrator_methods();

struct IntegratorStats {
  long steps = 0;
  long rhs_evaluations = 0;
  long restarts = 0;
  long newton_iterations = 0;    // IMEX: nonlinear (Newton) iterations over all stages
  long newton_failures = 0;      // IMEX: Newton convergence failures
  long linear_setups = 0;        // IMEX: Jacobian evaluations and factorisations
  long error_test_failures = 0;  // adaptive: steps rejected by the local error test
};

class Integrator {
 public:
  Integrator(System& system, IntegratorSettings settings);
  ~Integrator();
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;

  // Starts (or restarts after an event) from time t with state x (x's size may have changed).
  void start(double t, const std::vector<double>& x);
  // Takes one accepted step, never past t_stop; writes the new state to x; returns the new time.
  double step(double t_stop, std::vector<double>& x);
  // The state at t within the last step (t_last_step_start <= t <= the current time), from the
  // method's dense output (ARKStepGetDky: ARKODE's Hermite interpolant; CVodeGetDky: the
  // Nordsieck history). Lets adaptive methods sample output times without a stop time at each.
  void interpolate(double t, std::vector<double>& x) const;

  const IntegratorSettings& settings() const { return settings_; }
  IntegratorStats stats() const;

 private:
  struct Impl;
  _generic_N_Vector* tolerance_vector() const;  // settings_.absolute_tolerances, checked
  void set_arkode_tolerances(double t);
  static int rhs_callback(double t, _generic_N_Vector* y, _generic_N_Vector* ydot, void* user);
  static int explicit_callback(double t, _generic_N_Vector* y, _generic_N_Vector* ydot, void* user);
  static int implicit_callback(double t, _generic_N_Vector* y, _generic_N_Vector* ydot, void* user);
  static int linsys_callback(double t, _generic_N_Vector* y, _generic_N_Vector* fy,
                             _generic_SUNMatrix* a, _generic_SUNMatrix* m, int jok, int* jcur,
                             double gamma, void* user, _generic_N_Vector* tmp1,
                             _generic_N_Vector* tmp2, _generic_N_Vector* tmp3);
  static int cvode_linsys_callback(double t, _generic_N_Vector* y, _generic_N_Vector* fy,
                                   _generic_SUNMatrix* a, int jok, int* jcur, double gamma,
                                   void* user, _generic_N_Vector* tmp1, _generic_N_Vector* tmp2,
                                   _generic_N_Vector* tmp3);

  System& system_;
  IntegratorSettings settings_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace icesim::core
