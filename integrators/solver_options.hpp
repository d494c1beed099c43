#pragma once
// Options and statistics of an integration, independent of the integrator behind them.
#include <optional>
#include <string>
#include <vector>

#include "usvtrack/core/api.hpp"
#include "usvtrack/core/parameter_struct.hpp"

USVTRACK_API_BEGIN
namespace usv {

// bdf, adams: CVODE (integrators/cvode_solver.hpp); rk4: the classical Runge-Kutta 4 at a fixed step,
// erk: an adaptive explicit Runge-Kutta pair, both ARKODE's ERKStep (integrators/arkode_erk_solver.hpp).
enum class IntegrationMethod { bdf, adams, rk4, erk };

// The embedded pairs of ARKODE that method erk offers, named by the order of the step (the
// embedding is one order lower): Bogacki-Shampine 3(2), Dormand-Prince 5(4), Fehlberg 8(7). The
// error estimate is the difference of the two. SUNDIALS 6.4's Verner 6(5) (ARKODE_VERNER_8_5_6)
// is left out: at a fixed step it converges at order 3 on y' = y cos t (docs/PERFORMANCE.md).
enum class ExplicitPair { bogacki_shampine_3, dormand_prince_5, fehlberg_8 };

// How CVODE solves the implicit equation of each step: Newton's method with a dense
// difference-quotient Jacobian, or functional (fixed-point) iteration, which needs no Jacobian and
// suits Adams on a non-stiff problem (SUNNonlinSol_FixedPoint, optionally with Anderson acceleration).
enum class NonlinearSolver { newton, fixed_point };

const char* method_name(IntegrationMethod m);      // "bdf", as solver.method spells it
std::vector<std::string> method_names();           // every method, in the order of the enum
std::vector<std::string> adaptive_method_names();  // those under rtol and atol: all but rk4
const Choices<IntegrationMethod>& method_choices();  // every method by its name, in the order of the enum
const char* explicit_pair_name(ExplicitPair p);  // "dormand_prince_5", as solver.erk_pair spells it
std::vector<std::string> explicit_pair_names();  // every pair, in order of the step's order
std::optional<ExplicitPair> explicit_pair_from_name(const std::string& name);
const Choices<ExplicitPair>& explicit_pair_choices();  // every pair by its name, in order of the step's order
const char* nonlinear_solver_name(NonlinearSolver s);

// The settings of an integration; serialize() declares the [solver] keys of a scenario that set
// them (initial_step is no key: the solver's estimate), each acting only with the methods it
// belongs to.
struct SolverOptions {
  IntegrationMethod method = IntegrationMethod::bdf;
  double rtol = 1e-7;
  double atol = 1e-9;
  double max_step = 0.0;      // 0: no limit
  double initial_step = 0.0;  // 0: the solver's estimate
  long max_steps = 100000;    // per output interval
  int max_order = 0;          // 0: the method's maximum (5 for BDF, 12 for Adams)
  double fixed_step = 0.001;  // the step of rk4 (s); the other methods ignore it
  ExplicitPair explicit_pair = ExplicitPair::dormand_prince_5;  // erk only
  bool quadrature_error_control = false;  // whether the integrals (IAE, ITAE, energy) limit the step
  // CVODE's limits within one step; beyond them a step fails with CV_CONV_FAILURE or CV_ERR_FAILURE.
  int max_nonlinear_iterations = 3;   // Newton iterations per attempt (CVodeSetMaxNonlinIters)
  int max_convergence_failures = 10;  // Newton failures per step (CVodeSetMaxConvFails)
  int max_error_test_failures = 7;    // error-test failures per step (CVODE's and erk's)
  NonlinearSolver nonlinear_solver = NonlinearSolver::newton;
  int anderson_depth = 0;  // fixed_point only: iterates kept by Anderson acceleration (0: plain iteration)

  template <class Archive>
  void serialize(Archive& a) {
    const std::vector<std::string> cvode{"bdf", "adams"};
    const std::vector<std::string> adaptive = adaptive_method_names();
    a.choice("method", method, "bdf", method_choices(),
             "CVODE linear multistep method (bdf, adams), fixed-step Runge-Kutta 4 (rk4) or ARKODE's adaptive explicit "
             "Runge-Kutta pair solver.erk_pair (erk)");
    a.choice("erk_pair", explicit_pair, "dormand_prince_5", explicit_pair_choices(),
             "the embedded pair of erk, by the order of its step: Bogacki-Shampine 3(2), Dormand-Prince 5(4), Fehlberg "
             "8(7)")
        .used_when("method", {"erk"});
    a.real("step", fixed_step, "0.001", "the rk4 step (the adaptive methods ignore it)", "s")
        .above(0)
        .used_when("method", {"rk4"});
    a.real("rtol", rtol, "1e-7", "relative tolerance (bdf, adams, erk)").above(0).below(1).used_when("method", adaptive);
    a.real("atol", atol, "1e-9", "absolute tolerance (bdf, adams, erk)").above(0).used_when("method", adaptive);
    a.real("max_step", max_step, "0", "largest step (0: no limit)", "s").at_least(0).used_when("method", adaptive);
    a.integer("max_steps", max_steps, "100000", "most steps between two outputs").at_least(1).used_when("method", adaptive);
    a.integer("max_order", max_order, "0", "largest method order (0: the method's own): up to 5 with bdf, 12 with adams")
        .at_least(0)
        .at_most(12)
        .used_when("method", cvode);
    a.integer("max_nonlinear_iterations", max_nonlinear_iterations, "3", "most Newton iterations per step attempt")
        .at_least(1)
        .at_most(1000)
        .used_when("method", cvode);
    a.integer("max_convergence_failures", max_convergence_failures, "10",
              "most Newton failures in one step before CV_CONV_FAILURE")
        .at_least(1)
        .at_most(1000)
        .used_when("method", cvode);
    a.integer("max_error_test_failures", max_error_test_failures, "7",
              "most error-test failures in one step before CV_ERR_FAILURE")
        .at_least(1)
        .at_most(1000)
        .used_when("method", adaptive);
    a.boolean("quadrature_error_control", quadrature_error_control, "false",
              "whether the integrals (IAE, ITAE, control energy) take part in CVODE's error test")
        .used_when("method", adaptive);
    a.choice("nonlinear_solver", nonlinear_solver, "newton",
             {{"newton", NonlinearSolver::newton}, {"fixed_point", NonlinearSolver::fixed_point}},
             "CVODE's iteration for each step: newton (dense difference-quotient Jacobian) or fixed_point (no Jacobian; "
             "for adams on a non-stiff problem; measured no faster on the paper's scenarios)")
        .used_when("method", cvode);
    a.integer("anderson_depth", anderson_depth, "0",
              "fixed_point only: iterates kept by Anderson acceleration (0: plain fixed-point iteration)")
        .at_least(0)
        .at_most(20)
        .used_when("nonlinear_solver", {"fixed_point"});
  }
  // CVODE allocates BDF for order 5 at most: a larger max_order with bdf is refused (ConfigError).
  void check(const std::string& prefix) const;
};

struct SolverStats {
  long steps = 0;
  long rhs_evals = 0;          // including those spent on difference-quotient Jacobians
  long jacobian_rhs_evals = 0;
  long quadrature_rhs_evals = 0;  // CVODE's evaluations of the integrals alone (OdeSystem::quadrature_rhs), in rhs_evals
  long jacobian_evals = 0;
  long error_test_failures = 0;
  long nonlinear_iterations = 0;
  long nonlinear_failures = 0;
  long root_function_evals = 0;
  long restarts = 0;           // clean restarts at time events
  double last_step = 0.0;
  double wall_s = 0.0;         // simulate()'s wall-clock time
  double cpu_s = 0.0;          // and the CPU time of the thread that ran it
};

}  // namespace usv
USVTRACK_API_END
