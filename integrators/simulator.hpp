#pragma once
// The simulator owns the integration loop: output samples on a fixed grid (interpolated,
// never shortening the solver's steps), witness-function events located by rootfinding, and
// time events integrated to exactly and followed by a clean restart. The same loop drives CVODE
// (bdf, adams) and ARKODE's explicit Runge-Kutta (rk4 at a fixed step, erk adaptive) through integrators/stepper.hpp.
#include <optional>
#include <string>
#include <vector>

#include "usvtrack/core/api.hpp"
#include "usvtrack/core/events.hpp"
#include "usvtrack/core/ode_system.hpp"
#include "usvtrack/integrators/solver_options.hpp"

USVTRACK_API_BEGIN
namespace usv {

class SimulationObserver {
 public:
  virtual ~SimulationObserver() = default;
  virtual void on_sample(double /*t*/, const double* /*y*/) {}
  virtual void on_event(const EventRecord& /*event*/, const double* /*y*/) {}
  // Asked between the integrator's steps: true ends the simulation there (SimulationResult::interrupted).
  virtual bool stop_requested() const { return false; }
};

struct SimulationFailure {
  int code = 0;             // the integrator's return flag: CVODE's, or ARKODE's for rk4 and erk
  std::string flag_name;    // e.g. CV_TOO_MUCH_WORK, ARK_RHSFUNC_FAIL
  std::string message;      // what the integrator (or the right-hand side) said
  double time = 0.0;
  std::vector<double> state;
};

struct SimulationResult {
  bool completed = false;
  bool interrupted = false;  // the observer asked to stop (a signal): neither completed nor failed
  double t_final = 0.0;
  std::vector<double> y_final;
  std::vector<EventRecord> events;
  SolverStats stats;
  std::optional<SimulationFailure> failure;
};

struct SimulationSpan {
  double t0 = 0.0;
  double t_final = 1.0;
  double output_interval = 0.0;  // 0: samples only at t0 and t_final
};

SimulationResult simulate(const OdeSystem& system, const std::vector<double>& y0, const SimulationSpan& span,
                          const SolverOptions& options, SimulationObserver* observer = nullptr);

}  // namespace usv
USVTRACK_API_END
