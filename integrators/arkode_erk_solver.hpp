#pragma once
// RAII wrapper over SUNDIALS ARKODE's ERKStep, the explicit Runge-Kutta methods: the context,
// vector and integrator memory are created together, every return code is checked, and all are
// freed in the destructor. Two methods (SolverOptions::method):
// - rk4: the classical Runge-Kutta 4 table at a fixed step (SolverOptions::fixed_step); the
//   tolerances, max_step, max_steps and max_order do not apply;
// - erk: an embedded pair (SolverOptions::explicit_pair) with ARKODE's adaptive step under rtol and
//   atol, max_step, max_steps and max_error_test_failures (max_order and the Newton settings do
//   not apply: there is no implicit equation).
// The system's integrals (quadrature_size()) are integrated as ordinary states: ARKODE has no
// quadratures. Under erk they stay out of the error test unless quadrature_error_control asks
// (their absolute tolerance is then so large that their weight is nil), as CVODE's do.
//
// What the simulator relies on (integrators/simulator.cpp), and what ARKODE gives:
// - the output is ARKODE's cubic Hermite interpolant of each step (its default for RK4, set for
//   erk, whose default degree would cost evaluations), and witness roots are located on it by
//   ARKODE's rootfinding;
// - the one step that would cross the stop time is shortened to end on it;
// - the right-hand side between a restart and the stop time is the one that holds before the
//   stop: an evaluation that rounding puts at the stop time itself (the last stage, the end
//   slope of the last step) is taken just before it, so that a switch at a time event (Gamma of
//   eq. 27 ends at T) never leaks into the step that ends there;
// - an RK4 step that produces a non-finite state fails (ARK_POSTPROCESS_STEP_FAIL): a fixed step
//   has no error test that would catch it; under erk a non-finite derivative is an unrecoverable
//   right-hand-side error (ARK_RHSFUNC_FAIL), since the error test would only shrink the step.
// A failure reports the last accepted step's time and state, like CVODE.
#include <memory>
#include <string>
#include <vector>

#include "usvtrack/core/api.hpp"
#include "usvtrack/core/ode_system.hpp"
#include "usvtrack/integrators/solver_options.hpp"
#include "usvtrack/integrators/stepper.hpp"

USVTRACK_API_BEGIN
namespace usv {

class ArkodeErkSolver final : public Stepper {
 public:
  // Throws std::invalid_argument for a method other than rk4 and erk, a non-positive or
  // non-finite fixed step (rk4) or a y0 of the wrong size, SolverError when ARKODE refuses the setup.
  ArkodeErkSolver(const OdeSystem& system, double t0, const std::vector<double>& y0, const SolverOptions& options);
  ~ArkodeErkSolver() override;
  ArkodeErkSolver(const ArkodeErkSolver&) = delete;
  ArkodeErkSolver& operator=(const ArkodeErkSolver&) = delete;

  int advance(double tout, double& t) override;
  int step_once(double tout, double& t) override;
  void interpolate(double t, double* out) const override;
  void set_stop_time(double t_stop) override;
  void reinit(double t) override;
  void reinit(double t, const double* y) override;
  std::vector<int> root_info() const override;

  const double* y() const override;
  std::size_t size() const override { return n_; }
  SolverStats stats() const override;
  const std::string& last_message() const override;
  std::string return_flag_name(int flag) const override { return flag_name(flag); }

  static std::string flag_name(int flag);

  struct Impl;  // defined in the .cpp; public so the C callbacks can reach it

 private:
  int evolve(double tout, double& t, int task);
  std::unique_ptr<Impl> impl_;
  std::size_t n_;
};

}  // namespace usv
USVTRACK_API_END
