#include "usvtrack/integrators/arkode_erk_solver.hpp"

#include <arkode/arkode_butcher.h>
#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <type_traits>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/parameters.hpp"  // format_real

namespace usv {

static_assert(ARK_SUCCESS == step_success && ARK_TSTOP_RETURN == step_stop_time && ARK_ROOT_RETURN == step_root,
              "the simulator reads ARKODE's return flags as the stepper's");

struct ArkodeErkSolver::Impl {
  const OdeSystem* system = nullptr;
  std::size_t n = 0;
  bool adaptive = false;  // erk: an embedded pair under tolerances; rk4: the fixed step
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;  // the full state [states, integrals] where the solver stands
  void* mem = nullptr;
  std::string message;  // what went wrong in the last call: a callback's text, then ARKODE's
  std::vector<int> root_directions;
  long restarts = 0;
  // The segment's stop time; evaluations that rounding puts at or past it are taken just before.
  bool stop_set = false;
  double stop = 0.0;
  double before_stop = 0.0;
  // The time of the last accepted step, which is what a failure reports (ARKODE reports the
  // time of the stage that failed, beside the last accepted state). rk4: a step is accepted once
  // its end slope is evaluated, the first right-hand side after the step's post-processing; erk:
  // see follow_accepted_steps().
  double accepted_time = 0.0;
  bool completing = false;
  double completing_time = 0.0;

  ~Impl() {
    if (mem) ERKStepFree(&mem);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }

  void restart_at(double t) {
    accepted_time = t;
    completing = false;
    stop_set = false;  // ERKStepReset clears ARKODE's stop time as well
    if (mem) ERKStepGetNumSteps(mem, &seen_steps);
  }

  // erk: ARKODE reports a failed step at the time of its failing stage, beside the last accepted
  // state, so the accepted time is followed here. After a call that did not fail it is ARKODE's
  // internal time; within a call, each stage evaluation after an accepted step adds that step
  // (ERKStepGetLastStep), clamped to the stop time as ARKODE clamps it. Every step evaluates at
  // least one stage, so no step goes unseen.
  long seen_steps = 0;
  void note_accepted_time() {
    sunrealtype internal = accepted_time;
    ERKStepGetCurrentTime(mem, &internal);
    accepted_time = internal;
    ERKStepGetNumSteps(mem, &seen_steps);
  }
  void follow_accepted_steps() {
    long steps = seen_steps;
    ERKStepGetNumSteps(mem, &steps);
    if (steps == seen_steps) return;
    sunrealtype last = 0.0;
    ERKStepGetLastStep(mem, &last);
    accepted_time += last;
    if (stop_set && accepted_time > stop) accepted_time = stop;
    seen_steps = steps;
  }
};

namespace {

void check(int flag, const char* call) {
  if (flag < 0) throw SolverError(std::string(call) + " failed: " + ArkodeErkSolver::flag_name(flag));
}

bool all_finite(N_Vector v, std::size_t n) {
  const double* x = N_VGetArrayPointer(v);
  return std::all_of(x, x + n, [](double e) { return std::isfinite(e); });
}

int rhs_callback(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
  auto& s = *static_cast<ArkodeErkSolver::Impl*>(user_data);
  if (s.adaptive) s.follow_accepted_steps();
  const double t_eval = s.stop_set && t >= s.stop ? s.before_stop : t;
  int flag = rhs_unrecoverable;
  try {
    flag = s.system->rhs(t_eval, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  } catch (const std::exception& e) {
    s.message = std::string("exception in the right-hand side: ") + e.what();
    return rhs_unrecoverable;
  }
  if (flag == rhs_ok && s.adaptive) {
    // An error test would only shrink the step on a NaN until it vanished.
    if (!all_finite(ydot, s.n)) {
      s.message = "the right-hand side returned a non-finite derivative at t = " + format_real(t_eval);
      return rhs_unrecoverable;
    }
  } else if (flag == rhs_ok) {
    if (s.completing) {
      s.accepted_time = s.completing_time;
      s.completing = false;
    }
  } else if (flag > 0) {
    // ERKStep does not retry a step after a recoverable error (ARK_UNREC_RHSFUNC_ERR), at a fixed
    // step or an adaptive one.
    s.message = "the right-hand side reported a recoverable error at t = " + format_real(t_eval) +
                (s.adaptive ? "; ARKODE's explicit Runge-Kutta does not retry the step (try a smaller solver.max_step "
                              "or a CVODE method)"
                            : "; a fixed-step method has no smaller step to retry with (try a smaller solver.step)");
  } else {
    s.message = "the right-hand side reported an unrecoverable error at t = " + format_real(t_eval);
  }
  return flag;
}

// Called by ARKODE on each computed step before it is accepted: a fixed step has no error
// test, so a non-finite state would otherwise run on silently.
int step_check_callback(sunrealtype t, N_Vector y, void* user_data) {
  auto& s = *static_cast<ArkodeErkSolver::Impl*>(user_data);
  if (!all_finite(y, s.n)) {
    s.message = "the RK4 step from t = " + format_real(s.accepted_time) + " to t = " + format_real(t) +
                " produced a non-finite state (try a smaller solver.step)";
    return -1;
  }
  s.completing = true;
  s.completing_time = t;
  return 0;
}

int root_callback(sunrealtype t, N_Vector y, sunrealtype* g, void* user_data) {
  auto& s = *static_cast<ArkodeErkSolver::Impl*>(user_data);
  try {
    s.system->witness_values(t, N_VGetArrayPointer(y), g);
    return 0;
  } catch (const std::exception& e) {
    s.message = std::string("exception in a witness function: ") + e.what();
    return -1;
  }
}

void error_handler(int /*code*/, const char* module, const char* function, char* msg, void* data) {
  auto& s = *static_cast<ArkodeErkSolver::Impl*>(data);
  // A callback's own explanation comes first; ARKODE's follows.
  const std::string arkode_text = std::string(module) + "." + function + ": " + msg;
  s.message = s.message.empty() ? arkode_text : s.message + "; " + arkode_text;
}

// The classical Runge-Kutta 4 (c = 0, 1/2, 1/2, 1; b = 1/6, 1/3, 1/3, 1/6), with no embedding:
// ERKStepSetTable copies it.
void set_classical_rk4_table(void* mem) {
  sunrealtype c[4] = {0.0, 0.5, 0.5, 1.0};
  sunrealtype A[16] = {0.0, 0.0, 0.0, 0.0,  //
                       0.5, 0.0, 0.0, 0.0,  //
                       0.0, 0.5, 0.0, 0.0,  //
                       0.0, 0.0, 1.0, 0.0};
  sunrealtype b[4] = {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0};
  const std::unique_ptr<ARKodeButcherTableMem, void (*)(ARKodeButcherTable)> table(
      ARKodeButcherTable_Create(4, 4, 0, c, A, b, nullptr), ARKodeButcherTable_Free);
  if (!table) throw SolverError("ARKodeButcherTable_Create failed");
  check(ERKStepSetTable(mem, table.get()), "ERKStepSetTable");
}

ARKODE_ERKTableID table_of(ExplicitPair pair) {
  switch (pair) {
    case ExplicitPair::bogacki_shampine_3: return ARKODE_BOGACKI_SHAMPINE_4_2_3;
    case ExplicitPair::dormand_prince_5: return ARKODE_DORMAND_PRINCE_7_4_5;
    case ExplicitPair::fehlberg_8: return ARKODE_FEHLBERG_13_7_8;
  }
  throw std::invalid_argument("unknown explicit Runge-Kutta pair");
}

// The adaptive step of erk: the pair, the tolerances (the integrals out of the error test unless
// asked: an absolute tolerance of 1e300 gives them a weight of 1e-300) and the step limits.
void set_adaptive_step(void* mem, const SolverOptions& options, const OdeSystem& system, SUNContext ctx) {
  check(ERKStepSetTableNum(mem, table_of(options.explicit_pair)), "ERKStepSetTableNum");
  const std::size_t n = system.size();
  const std::size_t integrals = system.quadrature_size();
  if (options.quadrature_error_control || integrals == 0) {
    check(ERKStepSStolerances(mem, options.rtol, options.atol), "ERKStepSStolerances");
  } else {
    const std::unique_ptr<std::remove_pointer_t<N_Vector>, void (*)(N_Vector)> atol(
        N_VNew_Serial(static_cast<sunindextype>(n), ctx), N_VDestroy);
    if (!atol) throw SolverError("N_VNew_Serial failed");
    double* a = N_VGetArrayPointer(atol.get());
    std::fill(a, a + (n - integrals), options.atol);
    std::fill(a + (n - integrals), a + n, 1e300);
    check(ERKStepSVtolerances(mem, options.rtol, atol.get()), "ERKStepSVtolerances");  // copies atol
  }
  if (options.max_step > 0.0) check(ERKStepSetMaxStep(mem, options.max_step), "ERKStepSetMaxStep");
  if (options.initial_step > 0.0) check(ERKStepSetInitStep(mem, options.initial_step), "ERKStepSetInitStep");
  check(ERKStepSetMaxNumSteps(mem, options.max_steps), "ERKStepSetMaxNumSteps");
  // The cubic Hermite interpolant (the values and slopes at the step's ends) costs no evaluation;
  // ARKODE's default for these pairs, degree 4 or 5, evaluates the right-hand side again for
  // every output step.
  check(ERKStepSetInterpolantDegree(mem, 3), "ERKStepSetInterpolantDegree");
  check(ERKStepSetMaxErrTestFails(mem, options.max_error_test_failures), "ERKStepSetMaxErrTestFails");
}

}  // namespace

std::string ArkodeErkSolver::flag_name(int flag) {
  char* name = ERKStepGetReturnFlagName(flag);
  std::string out = name ? name : "UNKNOWN";
  std::free(name);
  return out;
}

ArkodeErkSolver::ArkodeErkSolver(const OdeSystem& system, double t0, const std::vector<double>& y0,
                                 const SolverOptions& options)
    : impl_(std::make_unique<Impl>()), n_(system.size()) {
  if (options.method != IntegrationMethod::rk4 && options.method != IntegrationMethod::erk)
    throw std::invalid_argument(std::string("ARKODE's explicit stepper runs rk4 and erk, not ") +
                                method_name(options.method));
  const bool adaptive = options.method == IntegrationMethod::erk;
  if (!adaptive && (!(options.fixed_step > 0.0) || !std::isfinite(options.fixed_step)))
    throw std::invalid_argument("the RK4 step must be positive and finite, got " + format_real(options.fixed_step));
  if (y0.size() != n_) throw std::invalid_argument("initial state has the wrong size");
  Impl& s = *impl_;
  s.system = &system;
  s.n = n_;
  s.adaptive = adaptive;
  s.restart_at(t0);
  check(SUNContext_Create(nullptr, &s.ctx), "SUNContext_Create");
  s.y = N_VNew_Serial(static_cast<sunindextype>(n_), s.ctx);
  if (!s.y) throw SolverError("N_VNew_Serial failed");
  std::copy(y0.begin(), y0.end(), N_VGetArrayPointer(s.y));

  s.mem = ERKStepCreate(rhs_callback, t0, s.y, s.ctx);
  if (!s.mem) throw SolverError("ERKStepCreate failed");
  check(ERKStepSetErrHandlerFn(s.mem, error_handler, &s), "ERKStepSetErrHandlerFn");
  // Before the post-processing and root functions: ARKODE hands them the user data set at the time.
  check(ERKStepSetUserData(s.mem, &s), "ERKStepSetUserData");
  if (adaptive) {
    // No post-processing here: it would cost the first-same-as-last pairs (Bogacki-Shampine,
    // Dormand-Prince) one evaluation per step; a non-finite derivative is caught in rhs_callback.
    set_adaptive_step(s.mem, options, system, s.ctx);
  } else {
    set_classical_rk4_table(s.mem);
    check(ERKStepSetFixedStep(s.mem, options.fixed_step), "ERKStepSetFixedStep");
    check(ERKStepSetMaxNumSteps(s.mem, -1), "ERKStepSetMaxNumSteps");  // the step, not a budget, sets the work
    // A post-processing function also makes ARKODE evaluate each step's end slope afresh rather
    // than copy the last stage's (SUNDIALS 6.4 takes c_4 = 1 for first-same-as-last, which the
    // classical table is not: its last stage is not at the new state).
    check(ERKStepSetPostprocessStepFn(s.mem, step_check_callback), "ERKStepSetPostprocessStepFn");
  }

  const auto& witnesses = system.witnesses();
  if (!witnesses.empty()) {
    check(ERKStepRootInit(s.mem, static_cast<int>(witnesses.size()), root_callback), "ERKStepRootInit");
    s.root_directions = root_direction_codes(witnesses);
    check(ERKStepSetRootDirection(s.mem, s.root_directions.data()), "ERKStepSetRootDirection");
    check(ERKStepSetNoInactiveRootWarn(s.mem), "ERKStepSetNoInactiveRootWarn");
  }
}

ArkodeErkSolver::~ArkodeErkSolver() = default;

int ArkodeErkSolver::evolve(double tout, double& t, int task) {
  Impl& s = *impl_;
  s.message.clear();
  sunrealtype tret = t;
  const int flag = ERKStepEvolve(s.mem, tout, s.y, &tret, task);
  // On failure y holds the last accepted state (ARKODE copies it out); t is its time.
  if (flag < 0) {
    t = s.accepted_time;
  } else {
    t = tret;
    if (s.adaptive) s.note_accepted_time();
  }
  return flag;
}

int ArkodeErkSolver::advance(double tout, double& t) { return evolve(tout, t, ARK_NORMAL); }

int ArkodeErkSolver::step_once(double tout, double& t) { return evolve(tout, t, ARK_ONE_STEP); }

void ArkodeErkSolver::interpolate(double t, double* out) const {
  const Impl& s = *impl_;
  N_Vector v = N_VMake_Serial(static_cast<sunindextype>(s.n), out, s.ctx);
  if (!v) throw SolverError("N_VMake_Serial failed");
  const int flag = ERKStepGetDky(s.mem, t, 0, v);
  N_VDestroy(v);
  check(flag, "ERKStepGetDky");
}

void ArkodeErkSolver::set_stop_time(double t_stop) {
  Impl& s = *impl_;
  check(ERKStepSetStopTime(s.mem, t_stop), "ERKStepSetStopTime");
  s.stop_set = true;
  s.stop = t_stop;
  s.before_stop = std::nextafter(t_stop, -HUGE_VAL);
}

void ArkodeErkSolver::reinit(double t) {
  Impl& s = *impl_;
  ++s.restarts;
  check(ERKStepReset(s.mem, t, s.y), "ERKStepReset");
  s.restart_at(t);
  if (!s.root_directions.empty())
    check(ERKStepSetRootDirection(s.mem, s.root_directions.data()), "ERKStepSetRootDirection");
}

// The discrete entries ride in ARKODE's vector with a zero derivative, so every stage leaves them as
// they are; a changed state is copied in whole.
void ArkodeErkSolver::reinit(double t, const double* y) {
  std::copy(y, y + impl_->n, N_VGetArrayPointer(impl_->y));
  reinit(t);
}

std::vector<int> ArkodeErkSolver::root_info() const {
  std::vector<int> info(impl_->system->witnesses().size(), 0);
  if (!info.empty()) check(ERKStepGetRootInfo(impl_->mem, info.data()), "ERKStepGetRootInfo");
  return info;
}

const double* ArkodeErkSolver::y() const { return N_VGetArrayPointer(impl_->y); }

const std::string& ArkodeErkSolver::last_message() const { return impl_->message; }

SolverStats ArkodeErkSolver::stats() const {
  void* mem = impl_->mem;
  SolverStats st;
  // ERKStepReset keeps the counters: they cover the whole run.
  ERKStepGetNumSteps(mem, &st.steps);
  ERKStepGetNumRhsEvals(mem, &st.rhs_evals);
  if (!impl_->root_directions.empty()) ERKStepGetNumGEvals(mem, &st.root_function_evals);
  ERKStepGetLastStep(mem, &st.last_step);
  if (impl_->adaptive) ERKStepGetNumErrTestFails(mem, &st.error_test_failures);
  st.restarts = impl_->restarts;
  return st;
}

}  // namespace usv
