#include "integrators/cvode_solver.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cstdlib>
#include <exception>
#include <stdexcept>

#include "core/errors.hpp"

namespace usv {

const char* method_name(IntegrationMethod m) { return m == IntegrationMethod::bdf ? "bdf" : "adams"; }

struct CvodeSolver::Impl {
  const OdeSystem* system = nullptr;
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  void* mem = nullptr;
  std::string message;
  std::vector<int> root_directions;
  SolverStats carried;  // counters of the segments before the last CVodeReInit (which resets them)

  ~Impl() {
    if (mem) CVodeFree(&mem);
    if (LS) SUNLinSolFree(LS);
    if (A) SUNMatDestroy(A);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

namespace {

void check(int flag, const char* call) {
  if (flag < 0) throw SolverError(std::string(call) + " failed: " + CvodeSolver::flag_name(flag));
}

int rhs_callback(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
  auto* impl = static_cast<CvodeSolver::Impl*>(user_data);
  try {
    return impl->system->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  } catch (const std::exception& e) {
    impl->message = std::string("exception in the right-hand side: ") + e.what();
    return rhs_unrecoverable;
  }
}

int root_callback(sunrealtype t, N_Vector y, sunrealtype* g, void* user_data) {
  auto* impl = static_cast<CvodeSolver::Impl*>(user_data);
  try {
    impl->system->witness_values(t, N_VGetArrayPointer(y), g);
    return 0;
  } catch (const std::exception& e) {
    impl->message = std::string("exception in a witness function: ") + e.what();
    return -1;
  }
}

void error_handler(int /*code*/, const char* module, const char* function, char* msg, void* data) {
  auto* impl = static_cast<CvodeSolver::Impl*>(data);
  impl->message = std::string(module) + "." + function + ": " + msg;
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
  check(SUNContext_Create(nullptr, &s.ctx), "SUNContext_Create");
  s.y = N_VNew_Serial(static_cast<sunindextype>(n_), s.ctx);
  if (!s.y) throw SolverError("N_VNew_Serial failed");
  std::copy(y0.begin(), y0.end(), N_VGetArrayPointer(s.y));

  s.mem = CVodeCreate(options.method == IntegrationMethod::bdf ? CV_BDF : CV_ADAMS, s.ctx);
  if (!s.mem) throw SolverError("CVodeCreate failed");
  check(CVodeSetErrHandlerFn(s.mem, error_handler, &s), "CVodeSetErrHandlerFn");
  check(CVodeInit(s.mem, rhs_callback, t0, s.y), "CVodeInit");
  check(CVodeSetUserData(s.mem, &s), "CVodeSetUserData");
  check(CVodeSStolerances(s.mem, options.rtol, options.atol), "CVodeSStolerances");
  s.A = SUNDenseMatrix(static_cast<sunindextype>(n_), static_cast<sunindextype>(n_), s.ctx);
  if (!s.A) throw SolverError("SUNDenseMatrix failed");
  s.LS = SUNLinSol_Dense(s.y, s.A, s.ctx);
  if (!s.LS) throw SolverError("SUNLinSol_Dense failed");
  check(CVodeSetLinearSolver(s.mem, s.LS, s.A), "CVodeSetLinearSolver");
  check(CVodeSetMaxNumSteps(s.mem, options.max_steps), "CVodeSetMaxNumSteps");
  if (options.max_step > 0.0) check(CVodeSetMaxStep(s.mem, options.max_step), "CVodeSetMaxStep");
  if (options.initial_step > 0.0) check(CVodeSetInitStep(s.mem, options.initial_step), "CVodeSetInitStep");
  if (options.max_order > 0) check(CVodeSetMaxOrd(s.mem, options.max_order), "CVodeSetMaxOrd");

  const auto& witnesses = system.witnesses();
  if (!witnesses.empty()) {
    check(CVodeRootInit(s.mem, static_cast<int>(witnesses.size()), root_callback), "CVodeRootInit");
    for (const auto& w : witnesses)
      s.root_directions.push_back(w.direction == Crossing::rising ? 1 : w.direction == Crossing::falling ? -1 : 0);
    check(CVodeSetRootDirection(s.mem, s.root_directions.data()), "CVodeSetRootDirection");
    check(CVodeSetNoInactiveRootWarn(s.mem), "CVodeSetNoInactiveRootWarn");
  }
}

CvodeSolver::~CvodeSolver() = default;

int CvodeSolver::advance(double tout, double& t) {
  sunrealtype tret = t;
  const int flag = CVode(impl_->mem, tout, impl_->y, &tret, CV_NORMAL);
  t = tret;
  return flag;
}

int CvodeSolver::step_once(double tout, double& t) {
  sunrealtype tret = t;
  const int flag = CVode(impl_->mem, tout, impl_->y, &tret, CV_ONE_STEP);
  t = tret;
  return flag;
}

void CvodeSolver::interpolate(double t, double* out) const {
  N_Vector v = N_VMake_Serial(static_cast<sunindextype>(n_), out, impl_->ctx);
  if (!v) throw SolverError("N_VMake_Serial failed");
  const int flag = CVodeGetDky(impl_->mem, t, 0, v);
  N_VDestroy(v);
  check(flag, "CVodeGetDky");
}

void CvodeSolver::set_stop_time(double t_stop) { check(CVodeSetStopTime(impl_->mem, t_stop), "CVodeSetStopTime"); }

void CvodeSolver::reinit(double t) {
  impl_->carried = stats();
  ++impl_->carried.restarts;
  check(CVodeReInit(impl_->mem, t, impl_->y), "CVodeReInit");
  if (!impl_->root_directions.empty())
    check(CVodeSetRootDirection(impl_->mem, impl_->root_directions.data()), "CVodeSetRootDirection");
}

std::vector<int> CvodeSolver::root_info() const {
  std::vector<int> info(impl_->system->witnesses().size(), 0);
  if (!info.empty()) check(CVodeGetRootInfo(impl_->mem, info.data()), "CVodeGetRootInfo");
  return info;
}

double* CvodeSolver::y() { return N_VGetArrayPointer(impl_->y); }
const double* CvodeSolver::y() const { return N_VGetArrayPointer(impl_->y); }

const std::string& CvodeSolver::last_message() const { return impl_->message; }

SolverStats CvodeSolver::stats() const {
  void* mem = impl_->mem;
  long steps = 0, nfe = 0, nfels = 0, nje = 0, netf = 0, nni = 0, nncf = 0, nge = 0;
  CVodeGetNumSteps(mem, &steps);
  CVodeGetNumRhsEvals(mem, &nfe);
  CVodeGetNumLinRhsEvals(mem, &nfels);
  CVodeGetNumJacEvals(mem, &nje);
  CVodeGetNumErrTestFails(mem, &netf);
  CVodeGetNumNonlinSolvIters(mem, &nni);
  CVodeGetNumNonlinSolvConvFails(mem, &nncf);
  CVodeGetNumGEvals(mem, &nge);
  SolverStats st = impl_->carried;
  st.steps += steps;
  st.rhs_evals += nfe + nfels;
  st.jacobian_rhs_evals += nfels;
  st.jacobian_evals += nje;
  st.error_test_failures += netf;
  st.nonlinear_iterations += nni;
  st.nonlinear_failures += nncf;
  st.root_function_evals += nge;
  CVodeGetLastStep(mem, &st.last_step);
  return st;
}

}  // namespace usv
