#include "core/integrator.hpp"

#include <arkode/arkode_arkstep.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_band.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <sstream>

#include "core/errors.hpp"
#include "core/implicit_stage_solver.hpp"
#include "core/nvector.hpp"

namespace icesim::core {

namespace {

const std::vector<std::string> kFixed = {"euler", "heun",        "rk3",
                                         "rk4",   "imex_ark324", "imex_ark436"};
const std::vector<std::string> kAll = {"euler",
                                       "heun",
                                       "rk3",
                                       "rk4",
                                       "dopri5",
                                       "verner6",
                                       "fehlberg8",
                                       "cvode_bdf",
                                       "cvode_adams",
                                       "imex_ark324",
                                       "imex_ark436",
                                       "imex_ark324_adaptive",
                                       "imex_ark436_adaptive"};

std::string at_time(double t) {
  std::ostringstream s;
  s.precision(10);
  s << t;
  return s.str();
}

}  // namespace

const std::vector<std::string>& integrator_methods() { return kAll; }

bool IntegratorSettings::imex() const { return method.rfind("imex_", 0) == 0; }

bool IntegratorSettings::fixed_step() const {
  return std::find(kFixed.begin(), kFixed.end(), method) != kFixed.end();
}

int IntegratorSettings::order() const {
  if (method == "euler") return 1;
  if (method == "heun") return 2;
  if (method == "rk3") return 3;
  if (method == "rk4") return 4;
  if (method == "imex_ark324" || method == "imex_ark324_adaptive") return 3;
  if (method == "imex_ark436" || method == "imex_ark436_adaptive") return 4;
  if (method == "dopri5") return 5;
  if (method == "verner6") return 6;
  if (method == "fehlberg8") return 8;
  return 0;  // CVODE: variable order
}

struct Integrator::Impl {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  void* erk = nullptr;
  void* cvode = nullptr;
  SUNMatrix jac = nullptr;
  SUNLinearSolver ls = nullptr;
  ARKodeButcherTable table = nullptr;
  std::size_t size = 0;
  double t = 0.0;
  std::exception_ptr error;
  long restarts = 0;
  // IMEX: the step in use (halved when the Newton iteration fails), successes since, and the
  // state at the step's start to retry from.
  double h_imex = 0.0;
  int good_steps = 0;
  std::vector<double> backup;
  // IMEX: the time of the current stage's linear solves and how many there were
  // (IntegratorSettings::jacobian_refresh_iteration).
  double solve_t = std::numeric_limits<double>::quiet_NaN();
  int stage_solves = 0;
  long prior_steps = 0;
  long prior_rhs = 0;
  long prior_nni = 0, prior_ncf = 0, prior_setups = 0, prior_etf = 0;
  // IMEX: the Newton systems' solver, what the custom SUNLinearSolver reaches it through, and
  // the error weights for its difference quotients.
  std::unique_ptr<ImplicitStageSolver> stage;
  std::shared_ptr<void> ls_content_owner;  // the custom SUNLinearSolver's content
  N_Vector ewt = nullptr;
  N_Vector dky = nullptr;  // interpolate()'s output

  void free_solver() {
    if (erk) {
      long n = 0, nfe = 0;
      ARKStepGetNumSteps(erk, &n);
      long nfi = 0;
      ARKStepGetNumRhsEvals(erk, &nfe, &nfi);
      prior_steps += n;
      prior_rhs += nfe + nfi;
      long netf = 0;
      ARKStepGetNumErrTestFails(erk, &netf);
      prior_etf += netf;
      if (stage) {
        long nni = 0, ncf = 0;
        ARKStepGetNumNonlinSolvIters(erk, &nni);
        ARKStepGetNumNonlinSolvConvFails(erk, &ncf);
        prior_nni += nni;
        prior_ncf += ncf;
        prior_setups += stage->setups();
      }
      ARKStepFree(&erk);
    }
    if (cvode) {
      long n = 0, nfe = 0;
      CVodeGetNumSteps(cvode, &n);
      CVodeGetNumRhsEvals(cvode, &nfe);
      prior_steps += n;
      prior_rhs += nfe;
      long netf = 0;
      CVodeGetNumErrTestFails(cvode, &netf);
      prior_etf += netf;
      long nni = 0, ncf = 0;
      CVodeGetNumNonlinSolvIters(cvode, &nni);
      CVodeGetNumNonlinSolvConvFails(cvode, &ncf);
      prior_nni += nni;
      prior_ncf += ncf;
      if (stage) prior_setups += stage->setups();
      CVodeFree(&cvode);
    }
    if (ls) SUNLinSolFree(ls);
    if (jac) SUNMatDestroy(jac);
    if (y) N_VDestroy(y);
    if (ewt) N_VDestroy(ewt);
    if (dky) N_VDestroy(dky);
    dky = nullptr;
    stage.reset();
    ewt = nullptr;
    erk = cvode = nullptr;
    ls = nullptr;
    jac = nullptr;
    y = nullptr;
  }
  ~Impl() {
    free_solver();
    if (table) ARKodeButcherTable_Free(table);
    if (ctx) SUNContext_Free(&ctx);
  }
};

namespace {

// SUNDIALS' own error text, captured instead of printed, for the RunError message.
thread_local std::string last_sundials_message;
void capture_error(int, const char* module, const char* function, char* msg, void*) {
  last_sundials_message = std::string(module) + "::" + function + ": " + msg;
}

void check_arkode(int flag, const char* call, double t) {
  if (flag < 0)
    throw RunError(std::string("integrator failed at t = ") + at_time(t) + " s: " + call +
                   " returned " + ARKStepGetReturnFlagName(flag) +
                   (last_sundials_message.empty() ? "" : " (" + last_sundials_message + ")"));
}
void check_cvode(int flag, const char* call, double t) {
  if (flag < 0)
    throw RunError(std::string("integrator failed at t = ") + at_time(t) + " s: " + call +
                   " returned " + CVodeGetReturnFlagName(flag) +
                   (last_sundials_message.empty() ? "" : " (" + last_sundials_message + ")"));
}
void check_ptr(const void* p, const char* call) {
  if (!p) throw RunError(std::string("SUNDIALS ") + call + " failed (out of memory?)");
}

// Classic fourth-order Runge-Kutta and forward Euler tableaux (Butcher 2008, eq. 235a / 200).
ARKodeButcherTable make_table(const std::string& method) {
  if (method == "rk4") {
    const double c[4] = {0.0, 0.5, 0.5, 1.0};
    const double A[16] = {0, 0, 0, 0, 0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 1.0, 0};
    const double b[4] = {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0};
    return ARKodeButcherTable_Create(4, 4, 0, const_cast<double*>(c), const_cast<double*>(A),
                                     const_cast<double*>(b), nullptr);
  }
  if (method == "euler") {
    const double c[1] = {0.0};
    const double A[1] = {0.0};
    const double b[1] = {1.0};
    return ARKodeButcherTable_Create(1, 1, 0, const_cast<double*>(c), const_cast<double*>(A),
                                     const_cast<double*>(b), nullptr);
  }
  return nullptr;
}

// The SUNLinearSolver of the IMEX Newton iterations: a direct solver whose matrix is a
// placeholder; Integrator::linsys_callback (ARKStepSetLinSysFn) sets up the
// ImplicitStageSolver where ARKODE would build I - gamma J, and solve() calls it.
struct LsContent {
  ImplicitStageSolver* solver = nullptr;
  std::exception_ptr* error = nullptr;
  // Called before every solve (IntegratorSettings::jacobian_refresh_iteration); false: the
  // refreshed matrix is singular (recoverable).
  std::function<bool()> before_solve;
};
SUNLinearSolver_Type ls_type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID ls_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int ls_nothing(SUNLinearSolver) { return 0; }
int ls_setup(SUNLinearSolver, SUNMatrix) { return 0; }  // done in linsys_callback
int ls_solve(SUNLinearSolver s, SUNMatrix, N_Vector x, N_Vector b, double) {
  auto* c = static_cast<LsContent*>(s->content);
  try {
    const sunindextype n = N_VGetLength(b);
    double* xd = nvector_data(x);
    const double* bd = nvector_data(b);
    if (c->before_solve && !c->before_solve()) return SUNLS_PACKAGE_FAIL_REC;
    std::copy(bd, bd + n, xd);
    c->solver->solve(std::span<double>(xd, static_cast<std::size_t>(n)));
    return 0;
  } catch (...) {
    *c->error = std::current_exception();
    return SUNLS_PACKAGE_FAIL_UNREC;
  }
}
int ls_free(SUNLinearSolver s) {
  s->content = nullptr;  // owned by Integrator::Impl
  SUNLinSolFreeEmpty(s);
  return 0;
}
SUNLinearSolver make_stage_linear_solver(LsContent* content, SUNContext ctx) {
  SUNLinearSolver s = SUNLinSolNewEmpty(ctx);
  if (!s) return nullptr;
  s->content = content;
  s->ops->gettype = ls_type;
  s->ops->getid = ls_id;
  s->ops->initialize = ls_nothing;
  s->ops->setup = ls_setup;
  s->ops->solve = ls_solve;
  s->ops->free = ls_free;
  return s;
}
SUNMatrix_ID placeholder_id(SUNMatrix) { return SUNMATRIX_CUSTOM; }
void placeholder_destroy(SUNMatrix a) { SUNMatFreeEmpty(a); }
// ARKODE's direct-solver path wants a matrix; the stage solver keeps its own.
SUNMatrix make_placeholder_matrix(SUNContext ctx) {
  SUNMatrix a = SUNMatNewEmpty(ctx);
  if (!a) return nullptr;
  a->ops->getid = placeholder_id;
  a->ops->destroy = placeholder_destroy;
  return a;
}

}  // namespace

Integrator::Integrator(System& system, IntegratorSettings settings)
    : system_(system), settings_(std::move(settings)), impl_(std::make_unique<Impl>()) {
  if (std::find(kAll.begin(), kAll.end(), settings_.method) == kAll.end())
    throw InputError("unknown integrator method '" + settings_.method + "'");
  if (SUNContext_Create(nullptr, &impl_->ctx) != 0) throw RunError("SUNContext_Create failed");
  impl_->table = make_table(settings_.method);
}

Integrator::~Integrator() = default;

int Integrator::rhs_callback(double t, N_Vector yv, N_Vector dv, void* user) {
  auto* self = static_cast<Integrator*>(user);
  Impl& m = *self->impl_;
  try {
    double h = self->settings_.step_s;
    if (m.erk) ARKStepGetCurrentStep(m.erk, &h);
    if (m.cvode) CVodeGetCurrentStep(m.cvode, &h);
    const std::span<const double> x(nvector_data(yv), m.size);
    const std::span<double> dx(nvector_data(dv), m.size);
    self->system_.evaluate(t, m.t, h, x, dx);
    return 0;
  } catch (...) {
    m.error = std::current_exception();
    return -1;  // unrecoverable: the step fails and the error is rethrown
  }
}

int Integrator::explicit_callback(double t, N_Vector yv, N_Vector dv, void* user) {
  auto* self = static_cast<Integrator*>(user);
  Impl& m = *self->impl_;
  try {
    double h = self->settings_.step_s;
    ARKStepGetCurrentStep(m.erk, &h);
    const std::span<const double> x(nvector_data(yv), m.size);
    const std::span<double> dx(nvector_data(dv), m.size);
    self->system_.evaluate_explicit(t, m.t, h, x, dx);
    return 0;
  } catch (...) {
    m.error = std::current_exception();
    return -1;
  }
}

int Integrator::linsys_callback(double t, N_Vector yv, N_Vector, SUNMatrix, SUNMatrix, int,
                                int* jcur, double gamma, void* user, N_Vector, N_Vector, N_Vector) {
  auto* self = static_cast<Integrator*>(user);
  Impl& m = *self->impl_;
  try {
    double h = self->settings_.step_s;
    if (m.cvode) {
      check_cvode(CVodeGetCurrentStep(m.cvode, &h), "CVodeGetCurrentStep", t);
      check_cvode(CVodeGetErrWeights(m.cvode, m.ewt), "CVodeGetErrWeights", t);
    } else {
      check_arkode(ARKStepGetCurrentStep(m.erk, &h), "ARKStepGetCurrentStep", t);
      check_arkode(ARKStepGetErrWeights(m.erk, m.ewt), "ARKStepGetErrWeights", t);
    }
    *jcur = 1;  // the Jacobians are always evaluated afresh (cheap next to ARKODE's reuse logic)
    const std::span<const double> x(nvector_data(yv), m.size);
    const std::span<const double> w(nvector_data(m.ewt), m.size);
    return m.stage->setup(t, x, gamma, w, h) ? 0 : 1;  // 1: singular, recoverable
  } catch (...) {
    m.error = std::current_exception();
    return -1;
  }
}

int Integrator::cvode_linsys_callback(double t, N_Vector y, N_Vector fy, SUNMatrix a, int jok,
                                      int* jcur, double gamma, void* user, N_Vector tmp1,
                                      N_Vector tmp2, N_Vector tmp3) {
  return linsys_callback(t, y, fy, a, nullptr, jok, jcur, gamma, user, tmp1, tmp2, tmp3);
}

int Integrator::implicit_callback(double t, N_Vector yv, N_Vector dv, void* user) {
  auto* self = static_cast<Integrator*>(user);
  Impl& m = *self->impl_;
  try {
    const std::span<const double> x(nvector_data(yv), m.size);
    const std::span<double> dx(nvector_data(dv), m.size);
    self->system_.evaluate_implicit(t, x, dx);
    return 0;
  } catch (...) {
    m.error = std::current_exception();
    return -1;
  }
}

N_Vector Integrator::tolerance_vector() const {
  const Impl& m = *impl_;
  if (settings_.absolute_tolerances.size() != m.size)
    throw InputError("integrator: " + std::to_string(settings_.absolute_tolerances.size()) +
                     " absolute tolerances for " + std::to_string(m.size) + " states");
  N_Vector a = make_nvector(static_cast<sunindextype>(m.size), m.ctx);
  check_ptr(a, "N_Vector creation");
  std::copy(settings_.absolute_tolerances.begin(), settings_.absolute_tolerances.end(),
            nvector_data(a));
  return a;
}

void Integrator::set_arkode_tolerances(double t) {
  Impl& m = *impl_;
  if (settings_.absolute_tolerances.empty()) {
    check_arkode(
        ARKStepSStolerances(m.erk, settings_.relative_tolerance, settings_.absolute_tolerance),
        "ARKStepSStolerances", t);
    return;
  }
  N_Vector a = tolerance_vector();
  const int flag = ARKStepSVtolerances(m.erk, settings_.relative_tolerance, a);  // copies a
  N_VDestroy(a);
  check_arkode(flag, "ARKStepSVtolerances", t);
}

void Integrator::start(double t, const std::vector<double>& x) {
  Impl& m = *impl_;
  const bool same_size = m.y && m.size == x.size();
  m.t = t;
  if (same_size && m.erk) {
    std::copy(x.begin(), x.end(), nvector_data(m.y));
    check_arkode(ARKStepReset(m.erk, t, m.y), "ARKStepReset", t);
    ++m.restarts;
    return;
  }
  if (same_size && m.cvode) {
    std::copy(x.begin(), x.end(), nvector_data(m.y));
    check_cvode(CVodeReInit(m.cvode, t, m.y), "CVodeReInit", t);
    ++m.restarts;
    return;
  }
  if (m.y) ++m.restarts;
  m.free_solver();
  m.size = x.size();
  m.y = make_nvector(static_cast<sunindextype>(m.size), m.ctx);
  check_ptr(m.y, "N_Vector creation");
  std::copy(x.begin(), x.end(), nvector_data(m.y));

  const std::string& method = settings_.method;
  if (method.rfind("cvode_", 0) == 0) {
    m.cvode = CVodeCreate(method == "cvode_bdf" ? CV_BDF : CV_ADAMS, m.ctx);
    check_ptr(m.cvode, "CVodeCreate");
    check_cvode(CVodeInit(m.cvode, &Integrator::rhs_callback, t, m.y), "CVodeInit", t);
    check_cvode(CVodeSetErrHandlerFn(m.cvode, capture_error, nullptr), "CVodeSetErrHandlerFn", t);
    check_cvode(CVodeSetUserData(m.cvode, this), "CVodeSetUserData", t);
    if (settings_.absolute_tolerances.empty()) {
      check_cvode(
          CVodeSStolerances(m.cvode, settings_.relative_tolerance, settings_.absolute_tolerance),
          "CVodeSStolerances", t);
    } else {
      N_Vector a = tolerance_vector();
      const int flag = CVodeSVtolerances(m.cvode, settings_.relative_tolerance, a);
      N_VDestroy(a);
      check_cvode(flag, "CVodeSVtolerances", t);
    }
    check_cvode(CVodeSetMaxNumSteps(m.cvode, 100000000), "CVodeSetMaxNumSteps", t);
    if (settings_.max_step_s > 0)
      check_cvode(CVodeSetMaxStep(m.cvode, settings_.max_step_s), "CVodeSetMaxStep", t);
    if (settings_.step_s > 0)
      check_cvode(CVodeSetInitStep(m.cvode, settings_.step_s), "CVodeSetInitStep", t);
    if (settings_.max_order > 0)
      check_cvode(CVodeSetMaxOrd(m.cvode, settings_.max_order), "CVodeSetMaxOrd", t);
    if (settings_.cvode_implicit_jacobian) {
      // Newton matrix I - gamma J_I of the blocks' implicit parts (the IMEX stage solver) in
      // place of the whole right-hand side's Jacobian J: CVODE's Newton is a modified one
      // anyway, and the terms left out (the explicit parts) are the non-stiff ones.
      m.stage =
          std::make_unique<ImplicitStageSolver>(system_, settings_.block_stage_solvers, m.ctx);
      m.ewt = make_nvector(static_cast<sunindextype>(m.size), m.ctx);
      check_ptr(m.ewt, "N_Vector creation");
      auto content = std::make_shared<LsContent>();
      content->solver = m.stage.get();
      content->error = &m.error;
      m.ls_content_owner = content;
      m.jac = make_placeholder_matrix(m.ctx);
      check_ptr(m.jac, "SUNMatNewEmpty");
      m.ls = make_stage_linear_solver(content.get(), m.ctx);
      check_ptr(m.ls, "SUNLinSolNewEmpty");
      check_cvode(CVodeSetLinearSolver(m.cvode, m.ls, m.jac), "CVodeSetLinearSolver", t);
      check_cvode(CVodeSetLinSysFn(m.cvode, &Integrator::cvode_linsys_callback), "CVodeSetLinSysFn",
                  t);
      return;
    }
    // Newton iteration with a dense Jacobian for both: robust for the small stiff systems these
    // methods are chosen for.
    const auto n = static_cast<sunindextype>(m.size);
    m.jac = SUNDenseMatrix(n, n, m.ctx);
    check_ptr(m.jac, "SUNDenseMatrix");
    m.ls = SUNLinSol_Dense(m.y, m.jac, m.ctx);
    check_ptr(m.ls, "SUNLinSol_Dense");
    check_cvode(CVodeSetLinearSolver(m.cvode, m.ls, m.jac), "CVodeSetLinearSolver", t);
    return;
  }

  if (settings_.imex()) {
    m.erk = ARKStepCreate(&Integrator::explicit_callback, &Integrator::implicit_callback, t, m.y,
                          m.ctx);
    check_ptr(m.erk, "ARKStepCreate");
    check_arkode(ARKStepSetErrHandlerFn(m.erk, capture_error, nullptr), "ARKStepSetErrHandlerFn",
                 t);
    check_arkode(ARKStepSetUserData(m.erk, this), "ARKStepSetUserData", t);
    // Kennedy & Carpenter 2003 ARK3(2)4L[2]SA / ARK4(3)6L[2]SA pairs (SUNDIALS 6.4 tables).
    const bool four = method.rfind("imex_ark436", 0) == 0;
    check_arkode(ARKStepSetTableNum(
                     m.erk, four ? ARKODE_ARK436L2SA_DIRK_6_3_4 : ARKODE_ARK324L2SA_DIRK_4_2_3,
                     four ? ARKODE_ARK436L2SA_ERK_6_3_4 : ARKODE_ARK324L2SA_ERK_4_2_3),
                 "ARKStepSetTableNum", t);
    // Newton on the implicit stages. I - gamma J_I is block diagonal over blocks (each implicit
    // part depends on its block's states only), so its systems go to the ImplicitStageSolver,
    // block by block, through a custom direct SUNLinearSolver; ARKODE's linear-system function
    // (ARKStepSetLinSysFn) is where it is set up, with ARKODE's t, state and gamma.
    m.stage = std::make_unique<ImplicitStageSolver>(system_, settings_.block_stage_solvers, m.ctx);
    m.ewt = make_nvector(static_cast<sunindextype>(m.size), m.ctx);
    check_ptr(m.ewt, "N_Vector creation");
    auto content = std::make_shared<LsContent>();
    content->solver = m.stage.get();
    content->error = &m.error;
    if (settings_.jacobian_refresh_iteration >= 2) {
      // The linear solves of one stage share ARKODE's current time (the stages' times differ);
      // before the k-th, the stage solver is set up again at ARKODE's current iterate (the
      // state of the last residual evaluation) with the stage's gamma.
      content->before_solve = [this]() {
        Impl& mm = *impl_;
        double tcur = 0.0;
        check_arkode(ARKStepGetCurrentTime(mm.erk, &tcur), "ARKStepGetCurrentTime", mm.t);
        if (tcur != mm.solve_t) mm.solve_t = tcur, mm.stage_solves = 0;
        if (++mm.stage_solves != settings_.jacobian_refresh_iteration) return true;
        N_Vector ycur = nullptr;
        double gamma = 0.0, h = 0.0;
        check_arkode(ARKStepGetCurrentState(mm.erk, &ycur), "ARKStepGetCurrentState", tcur);
        check_arkode(ARKStepGetCurrentGamma(mm.erk, &gamma), "ARKStepGetCurrentGamma", tcur);
        check_arkode(ARKStepGetCurrentStep(mm.erk, &h), "ARKStepGetCurrentStep", tcur);
        check_arkode(ARKStepGetErrWeights(mm.erk, mm.ewt), "ARKStepGetErrWeights", tcur);
        return mm.stage->setup(tcur, std::span<const double>(nvector_data(ycur), mm.size), gamma,
                               std::span<const double>(nvector_data(mm.ewt), mm.size), h);
      };
    }
    m.ls_content_owner = content;
    m.jac = make_placeholder_matrix(m.ctx);
    check_ptr(m.jac, "SUNMatNewEmpty");
    m.ls = make_stage_linear_solver(content.get(), m.ctx);
    check_ptr(m.ls, "SUNLinSolNewEmpty");
    check_arkode(ARKStepSetLinearSolver(m.erk, m.ls, m.jac), "ARKStepSetLinearSolver", t);
    check_arkode(ARKStepSetLinSysFn(m.erk, &Integrator::linsys_callback), "ARKStepSetLinSysFn", t);
    check_arkode(ARKStepSetMaxNumSteps(m.erk, 100000000), "ARKStepSetMaxNumSteps", t);
    if (settings_.fixed_step()) {
      check_arkode(ARKStepSetFixedStep(m.erk, settings_.step_s), "ARKStepSetFixedStep", t);
      m.h_imex = settings_.step_s;
      m.good_steps = 0;
    } else {
      // Adaptive: the pairs' embedded error estimates (Kennedy & Carpenter 2003, the b-hat
      // rows) drive ARKODE's default PID step controller; a Newton convergence failure retries
      // the step at ARKODE's reduced step (etacf, 0.25) instead of our halving.
      if (settings_.max_step_s > 0)
        check_arkode(ARKStepSetMaxStep(m.erk, settings_.max_step_s), "ARKStepSetMaxStep", t);
      if (settings_.step_s > 0)
        check_arkode(ARKStepSetInitStep(m.erk, settings_.step_s), "ARKStepSetInitStep", t);
    }
    // Up to 10 Newton iterations (ARKODE's default 3 fails on lines whose segments turn from
    // slack to taut within a step; measured: 5x fewer step halvings on the cable benchmark) and
    // the maximum-order predictor (ARKODE predictor 1), without which the falling, slack start
    // of the catenary test does not converge even at 1/2048 of its step.
    check_arkode(ARKStepSetMaxNonlinIters(m.erk, 10), "ARKStepSetMaxNonlinIters", t);
    // When every implicit block solves its own stage systems, a fresh Jacobian costs about one
    // Newton iteration: take one every step (ARKODE's default reuses it for 20 steps), which
    // cut the Newton iterations of the cable benchmark from 20 to 11 per step (docs/gear.md).
    if (m.stage->all_own_solvers())
      check_arkode(ARKStepSetLSetupFrequency(m.erk, 1), "ARKStepSetLSetupFrequency", t);
    check_arkode(ARKStepSetPredictorMethod(m.erk, 1), "ARKStepSetPredictorMethod", t);
    if (settings_.deduce_implicit_rhs)
      check_arkode(ARKStepSetDeduceImplicitRhs(m.erk, SUNTRUE), "ARKStepSetDeduceImplicitRhs", t);
    // Tolerances set the Newton iteration's convergence test (a WRMS norm of the correction)
    // and, adaptive, the local error test.
    set_arkode_tolerances(t);
    return;
  }

  m.erk = ARKStepCreate(&Integrator::rhs_callback, nullptr, t, m.y, m.ctx);
  check_ptr(m.erk, "ARKStepCreate");
  check_arkode(ARKStepSetErrHandlerFn(m.erk, capture_error, nullptr), "ARKStepSetErrHandlerFn", t);
  check_arkode(ARKStepSetUserData(m.erk, this), "ARKStepSetUserData", t);
  if (m.table) {
    check_arkode(ARKStepSetTables(m.erk, m.table->q, m.table->p, nullptr, m.table),
                 "ARKStepSetTables", t);
  } else {
    // ARKODE's own explicit tables (SUNDIALS 6.4 arkode_butcher_erk.h).
    static const std::map<std::string, ARKODE_ERKTableID> tables = {
        {"heun", ARKODE_HEUN_EULER_2_1_2},
        {"rk3", ARKODE_BOGACKI_SHAMPINE_4_2_3},
        {"dopri5", ARKODE_DORMAND_PRINCE_7_4_5},
        {"verner6", ARKODE_VERNER_8_5_6},
        {"fehlberg8", ARKODE_FEHLBERG_13_7_8}};
    check_arkode(ARKStepSetTableNum(m.erk, ARKODE_DIRK_NONE, tables.at(method)),
                 "ARKStepSetTableNum", t);
  }
  check_arkode(ARKStepSetMaxNumSteps(m.erk, 100000000), "ARKStepSetMaxNumSteps", t);
  if (settings_.fixed_step()) {
    check_arkode(ARKStepSetFixedStep(m.erk, settings_.step_s), "ARKStepSetFixedStep", t);
  } else {
    set_arkode_tolerances(t);
    if (settings_.max_step_s > 0)
      check_arkode(ARKStepSetMaxStep(m.erk, settings_.max_step_s), "ARKStepSetMaxStep", t);
    if (settings_.step_s > 0)
      check_arkode(ARKStepSetInitStep(m.erk, settings_.step_s), "ARKStepSetInitStep", t);
  }
}

double Integrator::step(double t_stop, std::vector<double>& x) {
  Impl& m = *impl_;
  double t_out = m.t;
  int flag = 0;
  m.error = nullptr;
  last_sundials_message.clear();
  if (m.erk && settings_.imex() && settings_.fixed_step()) {
    // A fixed step that is halved, from the step's start, when the Newton iteration fails (a
    // slack segment snapping taut is not smooth), and doubled back after 4 good steps.
    const double* y0 = nvector_data(m.y);
    m.backup.assign(y0, y0 + m.size);
    for (;;) {
      check_arkode(ARKStepSetStopTime(m.erk, t_stop), "ARKStepSetStopTime", m.t);
      flag = ARKStepEvolve(m.erk, t_stop, m.y, &t_out, ARK_ONE_STEP);
      if (m.error) std::rethrow_exception(m.error);
      if (flag != ARK_CONV_FAILURE || m.h_imex < settings_.step_s / 1024) break;
      m.h_imex *= 0.5;
      m.good_steps = 0;
      std::copy(m.backup.begin(), m.backup.end(), nvector_data(m.y));
      check_arkode(ARKStepSetFixedStep(m.erk, m.h_imex), "ARKStepSetFixedStep", m.t);
      check_arkode(ARKStepReset(m.erk, m.t, m.y), "ARKStepReset", m.t);
      last_sundials_message.clear();
    }
    check_arkode(flag, "ARKStepEvolve", m.t);
    if (m.h_imex < settings_.step_s && ++m.good_steps >= 4) {
      m.h_imex = std::min(2.0 * m.h_imex, settings_.step_s);
      m.good_steps = 0;
      check_arkode(ARKStepSetFixedStep(m.erk, m.h_imex), "ARKStepSetFixedStep", t_out);
      check_arkode(ARKStepReset(m.erk, t_out, m.y), "ARKStepReset", t_out);
    }
  } else if (m.erk) {
    check_arkode(ARKStepSetStopTime(m.erk, t_stop), "ARKStepSetStopTime", m.t);
    flag = ARKStepEvolve(m.erk, t_stop, m.y, &t_out, ARK_ONE_STEP);
    if (m.error) std::rethrow_exception(m.error);
    check_arkode(flag, "ARKStepEvolve", m.t);
  } else {
    check_cvode(CVodeSetStopTime(m.cvode, t_stop), "CVodeSetStopTime", m.t);
    flag = CVode(m.cvode, t_stop, m.y, &t_out, CV_ONE_STEP);
    if (m.error) std::rethrow_exception(m.error);
    check_cvode(flag, "CVode", m.t);
  }
  m.t = t_out;
  const double* d = nvector_data(m.y);
  x.assign(d, d + m.size);
  return t_out;
}

void Integrator::interpolate(double t, std::vector<double>& x) const {
  Impl& m = *impl_;
  if (!m.y) throw RunError("Integrator::interpolate called before start");
  if (!m.dky) {
    m.dky = make_nvector(static_cast<sunindextype>(m.size), m.ctx);
    check_ptr(m.dky, "N_Vector creation");
  }
  last_sundials_message.clear();
  if (m.erk)
    check_arkode(ARKStepGetDky(m.erk, t, 0, m.dky), "ARKStepGetDky", t);
  else
    check_cvode(CVodeGetDky(m.cvode, t, 0, m.dky), "CVodeGetDky", t);
  const double* d = nvector_data(m.dky);
  x.assign(d, d + m.size);
}

IntegratorStats Integrator::stats() const {
  IntegratorStats s;
  const Impl& m = *impl_;
  s.newton_iterations = m.prior_nni;
  s.newton_failures = m.prior_ncf;
  s.linear_setups = m.prior_setups;
  long n = 0, nfe = 0, netf = 0;
  if (m.erk) {
    ARKStepGetNumSteps(m.erk, &n);
    long nfi = 0;
    ARKStepGetNumRhsEvals(m.erk, &nfe, &nfi);
    nfe += nfi;
    ARKStepGetNumErrTestFails(m.erk, &netf);
  } else if (m.cvode) {
    CVodeGetNumSteps(m.cvode, &n);
    CVodeGetNumRhsEvals(m.cvode, &nfe);
    CVodeGetNumErrTestFails(m.cvode, &netf);
    long nni = 0, ncf = 0;
    CVodeGetNumNonlinSolvIters(m.cvode, &nni);
    CVodeGetNumNonlinSolvConvFails(m.cvode, &ncf);
    s.newton_iterations += nni;
    s.newton_failures += ncf;
    if (m.stage) s.linear_setups += m.stage->setups();
  }
  s.error_test_failures = m.prior_etf + netf;
  s.steps = m.prior_steps + n;
  s.rhs_evaluations = m.prior_rhs + nfe;
  s.restarts = m.restarts;
  if (m.erk && m.stage) {
    long nni = 0, ncf = 0;
    ARKStepGetNumNonlinSolvIters(m.erk, &nni);
    ARKStepGetNumNonlinSolvConvFails(m.erk, &ncf);
    s.newton_iterations += nni;
    s.newton_failures += ncf;
    s.linear_setups += m.stage->setups();
  }
  return s;
}

}  // namespace icesim::core
