#pragma once
// Options and statistics of an integration, independent of the integrator behind them.
#include <string>

#include "usvtrack/core/api.hpp"

USVTRACK_API_BEGIN
namespace usv {

enum class IntegrationMethod { bdf, adams, rk4 };  // rk4: fixed-step, integrators/arkode_rk4_solver.hpp

// How CVODE solves the implicit equation of each step: Newton's method with a dense
// difference-quotient Jacobian, or functional (fixed-point) iteration, which needs no Jacobian and
// suits Adams on a non-stiff problem (SUNNonlinSol_FixedPoint, optionally with Anderson acceleration).
enum class NonlinearSolver { newton, fixed_point };

struct SolverOptions {
  IntegrationMethod method = IntegrationMethod::bdf;
  double rtol = 1e-7;
  double atol = 1e-9;
  double max_step = 0.0;      // 0: no limit
  double initial_step = 0.0;  // 0: the solver's estimate
  long max_steps = 100000;    // per output interval
  int max_order = 0;          // 0: the method's maximum (5 for BDF, 12 for Adams)
  double fixed_step = 0.001;  // the step of rk4 (s); the CVODE methods ignore it
  bool quadrature_error_control = false;  // whether the integrals (IAE, ITAE, energy) limit the step
  // CVODE's limits within one step; beyond them a step fails with CV_CONV_FAILURE or CV_ERR_FAILURE.
  int max_nonlinear_iterations = 3;   // Newton iterations per attempt (CVodeSetMaxNonlinIters)
  int max_convergence_failures = 10;  // Newton failures per step (CVodeSetMaxConvFails)
  int max_error_test_failures = 7;    // error-test failures per step (CVodeSetMaxErrTestFails)
  NonlinearSolver nonlinear_solver = NonlinearSolver::newton;
  int anderson_depth = 0;  // fixed_point only: iterates kept by Anderson acceleration (0: plain iteration)
};

struct SolverStats {
  long steps = 0;
  long rhs_evals = 0;          // including those spent on difference-quotient Jacobians
  long jacobian_rhs_evals = 0;
  long jacobian_evals = 0;
  long error_test_failures = 0;
  long nonlinear_iterations = 0;
  long nonlinear_failures = 0;
  long root_function_evals = 0;
  long restarts = 0;           // clean restarts at time events
  double last_step = 0.0;
  double wall_s = 0.0;
};

const char* method_name(IntegrationMethod m);
const char* nonlinear_solver_name(NonlinearSolver s);

}  // namespace usv
USVTRACK_API_END
