#include "usvtrack/integrators/cvode_solver.hpp"

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <stdexcept>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/parameters.hpp"

namespace usv {

static_assert(CV_SUCCESS == step_success && CV_TSTOP_RETURN == step_stop_time && CV_ROOT_RETURN == step_root,
              "the simulator reads CVODE's return flags as the stepper's");

struct CvodeSolver::Impl {
  const OdeSystem* system = nullptr;
  SUNContext ctx = nullptr;
  std::size_t n_states = 0;       // differential states: CVODE's y
  std::size_t n_quadratures = 0;  // the system's integrals: CVODE's quadratures
  std::size_t n_discrete = 0;     // held entries between the states and the integrals: not integrated
  N_Vector y = nullptr;
  N_Vector q = nullptr;
  std::vector<double> full;            // [states, discrete, quadratures] where the solver stands
  std::vector<double> scratch_y, scratch_ydot;  // the full vectors the system's rhs() sees (the discrete entries as held)
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  SUNNonlinearSolver NLS = nullptr;  // fixed_point only; Newton is CVODE's own default
  void* mem = nullptr;
  std::string message;  // what went wrong in the last call: a callback's exception, then CVODE's text
  long recoverable_returns = 0;  // the right-hand side's recoverable errors (a non-finite derivative)
  double last_recoverable_time = 0.0;
  mutable std::string full_message;
  std::vector<int> root_directions;
  SolverStats carried;  // counters of the segments before the last CVodeReInit (which resets them)

  ~Impl() {
    if (mem) CVodeFree(&mem);
    if (NLS) SUNNonlinSolFree(NLS);
    if (LS) SUNLinSolFree(LS);
    if (A) SUNMatDestroy(A);
    if (q) N_VDestroy(q);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

namespace {

void check(int flag, const char* call) {
  if (flag < 0) throw SolverError(std::string(call) + " failed: " + CvodeSolver::flag_name(flag));
}

// Evaluates the system's full right-hand side at the states y; the integrals' current values
// do not matter (nothing depends on them), so they are left at zero.
int full_rhs(CvodeSolver::Impl& impl, sunrealtype t, N_Vector y) {
  const double* ys = N_VGetArrayPointer(y);
  std::copy(ys, ys + impl.n_states, impl.scratch_y.begin());
  try {
    return impl.system->rhs(t, impl.scratch_y.data(), impl.scratch_ydot.data());
  } catch (const std::exception& e) {
    impl.message = std::string("exception in the right-hand side: ") + e.what();
    return rhs_unrecoverable;
  }
}

int note_flag(CvodeSolver::Impl& impl, double t, int flag) {
  if (flag > 0) {
    ++impl.recoverable_returns;
    impl.last_recoverable_time = t;
  }
  return flag;
}

int rhs_callback(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
  auto* impl = static_cast<CvodeSolver::Impl*>(user_data);
  if (impl->n_quadratures == 0 && impl->n_discrete == 0) {
    try {
      return note_flag(*impl, t, impl->system->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot)));
    } catch (const std::exception& e) {
      impl->message = std::string("exception in the right-hand side: ") + e.what();
      return rhs_unrecoverable;
    }
  }
  const int flag = full_rhs(*impl, t, y);
  std::copy(impl->scratch_ydot.begin(), impl->scratch_ydot.begin() + static_cast<long>(impl->n_states),
            N_VGetArrayPointer(ydot));
  return note_flag(*impl, t, flag);
}

int quadrature_callback(sunrealtype t, N_Vector y, N_Vector qdot, void* user_data) {
  auto* impl = static_cast<CvodeSolver::Impl*>(user_data);
  const double* ys = N_VGetArrayPointer(y);
  std::copy(ys, ys + impl->n_states, impl->scratch_y.begin());
  try {
    return note_flag(*impl, t, impl->system->quadrature_rhs(t, impl->scratch_y.data(), N_VGetArrayPointer(qdot)));
  } catch (const std::exception& e) {
    impl->message = std::string("exception in the integrals' right-hand side: ") + e.what();
    return rhs_unrecoverable;
  }
}

int root_callback(sunrealtype t, N_Vector y, sunrealtype* g, void* user_data) {
  auto* impl = static_cast<CvodeSolver::Impl*>(user_data);
  try {
    const double* ys = N_VGetArrayPointer(y);
    if (impl->n_discrete > 0) {  // the witnesses see the whole state, the held entries too
      std::copy(ys, ys + impl->n_states, impl->scratch_y.begin());
      ys = impl->scratch_y.data();
    }
    impl->system->witness_values(t, ys, g);
    return 0;
  } catch (const std::exception& e) {
    impl->message = std::string("exception in a witness function: ") + e.what();
    return -1;
  }
}

void error_handler(int /*code*/, const char* module, const char* function, char* msg, void* data) {
  auto* impl = static_cast<CvodeSolver::Impl*>(data);
  // A callback's own explanation (an exception's text) comes first; CVODE's follows.
  const std::string cvode_text = std::string(module) + "." + function + ": " + msg;
  impl->message = impl->message.empty() ? cvode_text : impl->message + "; " + cvode_text;
}

}  // namespace

std::string CvodeSolver::flag_name(int flag) {
  char* name = CVodeGetReturnFlagName(flag);
  std::string out = name ? name : "UNKNOWN";
  std::free(name);
  return out;
}

CvodeSolver::CvodeSolver(const OdeSystem& system, double t0, const std::vector<double>& y0,
                         const SolverOptions& options)
    : impl_(std::make_unique<Impl>()), n_(system.size()) {
  if (y0.size() != n_) throw std::invalid_argument("initial state has the wrong size");
  Impl& s = *impl_;
  s.system = &system;
  s.n_quadratures = std::min(system.quadrature_size(), n_);
  s.n_discrete = std::min(system.discrete_size(), n_ - s.n_quadratures);
  s.n_states = n_ - s.n_quadratures - s.n_discrete;
  if (s.n_states == 0) throw std::invalid_argument("a system of integrals only has nothing to integrate");
  s.full = y0;
  s.scratch_y.assign(n_, 0.0);
  std::copy(y0.begin() + static_cast<long>(s.n_states), y0.begin() + static_cast<long>(s.n_states + s.n_discrete),
            s.scratch_y.begin() + static_cast<long>(s.n_states));
  s.scratch_ydot.assign(n_, 0.0);
  check(SUNContext_Create(nullptr, &s.ctx), "SUNContext_Create");
  s.y = N_VNew_Serial(static_cast<sunindextype>(s.n_states), s.ctx);
  if (!s.y) throw SolverError("N_VNew_Serial failed");
  std::copy(y0.begin(), y0.begin() + static_cast<long>(s.n_states), N_VGetArrayPointer(s.y));

  s.mem = CVodeCreate(options.method == IntegrationMethod::bdf ? CV_BDF : CV_ADAMS, s.ctx);
  if (!s.mem) throw SolverError("CVodeCreate failed");
  check(CVodeSetErrHandlerFn(s.mem, error_handler, &s), "CVodeSetErrHandlerFn");
  check(CVodeInit(s.mem, rhs_callback, t0, s.y), "CVodeInit");
  check(CVodeSetUserData(s.mem, &s), "CVodeSetUserData");
  check(CVodeSStolerances(s.mem, options.rtol, options.atol), "CVodeSStolerances");
  if (s.n_quadratures > 0) {
    // The integrals ride along (CVodeQuadInit): they leave the Newton system and its dense
    // Jacobian, which is what makes a step cost O(states^2) rather than O(size^2).
    s.q = N_VNew_Serial(static_cast<sunindextype>(s.n_quadratures), s.ctx);
    if (!s.q) throw SolverError("N_VNew_Serial failed");
    std::copy(y0.begin() + static_cast<long>(s.n_states + s.n_discrete), y0.end(), N_VGetArrayPointer(s.q));
    check(CVodeQuadInit(s.mem, quadrature_callback, s.q), "CVodeQuadInit");
    if (options.quadrature_error_control) {
      check(CVodeSetQuadErrCon(s.mem, SUNTRUE), "CVodeSetQuadErrCon");
      check(CVodeQuadSStolerances(s.mem, options.rtol, options.atol), "CVodeQuadSStolerances");
    }
  }
  if (options.nonlinear_solver == NonlinearSolver::fixed_point) {
    if (options.anderson_depth < 0)
      throw std::invalid_argument("anderson_depth = " + std::to_string(options.anderson_depth) +
                                  "; allowed: 0 (no acceleration) or more");
    // No Jacobian and no linear solve: each iteration is one right-hand side.
    s.NLS = SUNNonlinSol_FixedPoint(s.y, options.anderson_depth, s.ctx);
    if (!s.NLS) throw SolverError("SUNNonlinSol_FixedPoint failed");
    check(CVodeSetNonlinearSolver(s.mem, s.NLS), "CVodeSetNonlinearSolver");
  } else {
    const auto ns = static_cast<sunindextype>(s.n_states);
    s.A = SUNDenseMatrix(ns, ns, s.ctx);
    if (!s.A) throw SolverError("SUNDenseMatrix failed");
    s.LS = SUNLinSol_Dense(s.y, s.A, s.ctx);
    if (!s.LS) throw SolverError("SUNLinSol_Dense failed");
    check(CVodeSetLinearSolver(s.mem, s.LS, s.A), "CVodeSetLinearSolver");
  }
  check(CVodeSetMaxNumSteps(s.mem, options.max_steps), "CVodeSetMaxNumSteps");
  if (options.max_step > 0.0) check(CVodeSetMaxStep(s.mem, options.max_step), "CVodeSetMaxStep");
  if (options.initial_step > 0.0) check(CVodeSetInitStep(s.mem, options.initial_step), "CVodeSetInitStep");
  if (options.max_order > 0) check(CVodeSetMaxOrd(s.mem, options.max_order), "CVodeSetMaxOrd");
  check(CVodeSetMaxNonlinIters(s.mem, options.max_nonlinear_iterations), "CVodeSetMaxNonlinIters");
  check(CVodeSetMaxConvFails(s.mem, options.max_convergence_failures), "CVodeSetMaxConvFails");
  check(CVodeSetMaxErrTestFails(s.mem, options.max_error_test_failures), "CVodeSetMaxErrTestFails");

  const auto& witnesses = system.witnesses();
  if (!witnesses.empty()) {
    check(CVodeRootInit(s.mem, static_cast<int>(witnesses.size()), root_callback), "CVodeRootInit");
    s.root_directions = root_direction_codes(witnesses);
    check(CVodeSetRootDirection(s.mem, s.root_directions.data()), "CVodeSetRootDirection");
    check(CVodeSetNoInactiveRootWarn(s.mem), "CVodeSetNoInactiveRootWarn");
  }
}

CvodeSolver::~CvodeSolver() = default;

int CvodeSolver::advance(double tout, double& t) {
  impl_->message.clear();
  sunrealtype tret = t;
  const int flag = CVode(impl_->mem, tout, impl_->y, &tret, CV_NORMAL);
  t = tret;
  sync_full(t, flag >= 0);
  return flag;
}

int CvodeSolver::step_once(double tout, double& t) {
  impl_->message.clear();
  sunrealtype tret = t;
  const int flag = CVode(impl_->mem, tout, impl_->y, &tret, CV_ONE_STEP);
  t = tret;
  sync_full(t, flag >= 0);
  return flag;
}

void CvodeSolver::sync_full(double t, bool advanced) {
  Impl& s = *impl_;
  const double* ys = N_VGetArrayPointer(s.y);
  std::copy(ys, ys + s.n_states, s.full.begin());
  if (s.n_quadratures == 0) return;
  sunrealtype tq = t;
  // After a failed step the integrals stay at their last good values: CVodeGetQuad refuses, or,
  // when the very first step failed with h = 0, interpolates 0/0 into NaN. After a step that
  // succeeded they are taken as they are, finite or not (a run reports non-finite metrics as failed).
  if (CVodeGetQuad(s.mem, &tq, s.q) == CV_SUCCESS) {
    const double* qs = N_VGetArrayPointer(s.q);
    if (advanced || std::all_of(qs, qs + s.n_quadratures, [](double v) { return std::isfinite(v); }))
      std::copy(qs, qs + s.n_quadratures, s.full.begin() + static_cast<long>(s.n_states + s.n_discrete));
  }
}

void CvodeSolver::interpolate(double t, double* out) const {
  const Impl& s = *impl_;
  N_Vector v = N_VMake_Serial(static_cast<sunindextype>(s.n_states), out, s.ctx);
  if (!v) throw SolverError("N_VMake_Serial failed");
  const int flag = CVodeGetDky(s.mem, t, 0, v);
  N_VDestroy(v);
  check(flag, "CVodeGetDky");
  // The held entries are constant within a step (they change only at events, where steps end).
  std::copy(s.full.begin() + static_cast<long>(s.n_states), s.full.begin() + static_cast<long>(s.n_states + s.n_discrete),
            out + s.n_states);
  if (s.n_quadratures == 0) return;
  N_Vector w = N_VMake_Serial(static_cast<sunindextype>(s.n_quadratures), out + s.n_states + s.n_discrete, s.ctx);
  if (!w) throw SolverError("N_VMake_Serial failed");
  const int qflag = CVodeGetQuadDky(s.mem, t, 0, w);
  N_VDestroy(w);
  check(qflag, "CVodeGetQuadDky");
}

void CvodeSolver::set_stop_time(double t_stop) { check(CVodeSetStopTime(impl_->mem, t_stop), "CVodeSetStopTime"); }

void CvodeSolver::reinit(double t) {
  impl_->carried = stats();
  ++impl_->carried.restarts;
  check(CVodeReInit(impl_->mem, t, impl_->y), "CVodeReInit");
  if (impl_->q) check(CVodeQuadReInit(impl_->mem, impl_->q), "CVodeQuadReInit");
  if (!impl_->root_directions.empty())
    check(CVodeSetRootDirection(impl_->mem, impl_->root_directions.data()), "CVodeSetRootDirection");
}

void CvodeSolver::reinit(double t, const double* y) {
  Impl& s = *impl_;
  std::copy(y, y + n_, s.full.begin());
  std::copy(y, y + s.n_states, N_VGetArrayPointer(s.y));
  std::copy(y + s.n_states, y + s.n_states + s.n_discrete, s.scratch_y.begin() + static_cast<long>(s.n_states));
  if (s.q) std::copy(y + s.n_states + s.n_discrete, y + n_, N_VGetArrayPointer(s.q));
  reinit(t);
}

std::vector<int> CvodeSolver::root_info() const {
  std::vector<int> info(impl_->system->witnesses().size(), 0);
  if (!info.empty()) check(CVodeGetRootInfo(impl_->mem, info.data()), "CVodeGetRootInfo");
  return info;
}

const double* CvodeSolver::y() const { return impl_->full.data(); }

const std::string& CvodeSolver::last_message() const {
  const Impl& s = *impl_;
  s.full_message = s.message;
  if (s.recoverable_returns > 0) {
    // Without this a NaN load reads as CV_TOO_MUCH_WORK or CV_CONV_FAILURE and nothing more.
    s.full_message += (s.full_message.empty() ? "" : "; ") + std::string("the right-hand side returned ") +
                      std::to_string(s.recoverable_returns) + " recoverable errors (a non-finite derivative), the last at t = " +
                      format_real(s.last_recoverable_time);
  }
  return s.full_message;
}

SolverStats CvodeSolver::stats() const {
  void* mem = impl_->mem;
  long steps = 0, nfe = 0, nfels = 0, nje = 0, netf = 0, nni = 0, nncf = 0, nge = 0, quadrature_evals = 0;
  CVodeGetNumSteps(mem, &steps);
  CVodeGetNumRhsEvals(mem, &nfe);
  if (impl_->LS) {  // the linear solver's counters exist only with Newton
    CVodeGetNumLinRhsEvals(mem, &nfels);
    CVodeGetNumJacEvals(mem, &nje);
  }
  CVodeGetNumErrTestFails(mem, &netf);
  CVodeGetNumNonlinSolvIters(mem, &nni);
  CVodeGetNumNonlinSolvConvFails(mem, &nncf);
  CVodeGetNumGEvals(mem, &nge);
  if (impl_->q) {
    long nfq = 0;
    CVodeGetQuadNumRhsEvals(mem, &nfq);
    nfe += nfq;  // counted as right-hand sides, though the system may evaluate them for less
    quadrature_evals = nfq;
  }
  SolverStats st = impl_->carried;
  st.steps += steps;
  st.rhs_evals += nfe + nfels;
  st.jacobian_rhs_evals += nfels;
  st.quadrature_rhs_evals += quadrature_evals;
  st.jacobian_evals += nje;
  st.error_test_failures += netf;
  st.nonlinear_iterations += nni;
  st.nonlinear_failures += nncf;
  st.root_function_evals += nge;
  CVodeGetLastStep(mem, &st.last_step);
  return st;
}

}  // namespace usv
