#pragma once
// RAII wrapper over SUNDIALS CVODE: the context, vector, dense matrix, linear solver and
// integrator memory are created together, every return code is checked, and all are freed
// in the destructor. One CvodeSolver integrates one OdeSystem; the system's integrals
// (quadrature_size()) are CVODE quadratures, outside the Newton system.
#include <memory>
#include <string>
#include <vector>

#include "usvtrack/core/api.hpp"
#include "usvtrack/core/ode_system.hpp"
#include "usvtrack/integrators/solver_options.hpp"
#include "usvtrack/integrators/stepper.hpp"

USVTRACK_API_BEGIN
namespace usv {

class CvodeSolver final : public Stepper {
 public:
  CvodeSolver(const OdeSystem& system, double t0, const std::vector<double>& y0, const SolverOptions& options);
  ~CvodeSolver() override;
  CvodeSolver(const CvodeSolver&) = delete;
  CvodeSolver& operator=(const CvodeSolver&) = delete;

  // Integrates towards tout (CV_NORMAL: steps are not shortened; the output is interpolated).
  // Returns the CVODE flag; t and y() hold where it stopped.
  int advance(double tout, double& t) override;
  // Takes one internal step towards tout (used for the first step, so that the initial step
  // size depends on the integration span rather than on the first output time).
  int step_once(double tout, double& t) override;
  // The interpolated solution at t within the last step, into out (size() entries).
  void interpolate(double t, double* out) const override;
  void set_stop_time(double t_stop) override;
  // Restart from (t, y()) as if from a new initial condition (after a switch in the RHS).
  void reinit(double t) override;
  void reinit(double t, const double* y) override;
  // The root functions found at the last CV_ROOT_RETURN: +1 rising, -1 falling, 0 none.
  std::vector<int> root_info() const override;

  // The full state [differential states, integrals] where the solver stands.
  const double* y() const override;
  std::size_t size() const override { return n_; }
  SolverStats stats() const override;
  // The last message CVODE reported, and any exception raised inside a callback.
  const std::string& last_message() const override;
  std::string return_flag_name(int flag) const override { return flag_name(flag); }

  static std::string flag_name(int flag);

  struct Impl;  // defined in the .cpp; public so the C callbacks can reach it

 private:
  void sync_full(double t, bool advanced);  // advanced: the call to CVode succeeded
  std::unique_ptr<Impl> impl_;
  std::size_t n_;
};

}  // namespace usv
USVTRACK_API_END
