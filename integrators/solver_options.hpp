#pragma once
// Options and statistics of an integration, independent of the integrator behind them.
#include <string>

namespace usv {

enum class IntegrationMethod { bdf, adams };

struct SolverOptions {
  IntegrationMethod method = IntegrationMethod::bdf;
  double rtol = 1e-8;
  double atol = 1e-10;
  double max_step = 0.0;      // 0: no limit
  double initial_step = 0.0;  // 0: the solver's estimate
  long max_steps = 100000;    // per output interval
  int max_order = 0;          // 0: the method's maximum (5 for BDF, 12 for Adams)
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

}  // namespace usv
