#pragma once
// The simulator owns the integration loop: output samples on a fixed grid (interpolated,
// never shortening the solver's steps), witness-function events located by rootfinding, and
// time events integrated to exactly and followed by a clean restart. The same loop drives CVODE
// (bdf, adams) and ARKODE's explicit Runge-Kutta (rk4 at a fixed step, erk adaptive) through integrators/stepper.hpp.
// Any number of observers watch one simulation: each gets every sample and every event, in
// the order of the list, so that a run's recording and a study's own measurements share the loop.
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

// The observers of one simulation, called in this order; none is null.
using SimulationObservers = std::vector<SimulationObserver*>;

struct SimulationFailure {
  std::string integrator;   // whose flag it is: "CVODE" (bdf, adams) or "ARKODE" (rk4, erk)
  int code = 0;             // the integrator's return flag
  std::string flag_name;    // e.g. CV_TOO_MUCH_WORK, ARK_RHSFUNC_FAIL
  std::string message;      // what the integrator (or the right-hand side) said
  double time = 0.0;
  std::vector<double> state;
};

struct SimulationResult {
  bool completed = false;
  bool interrupted = false;  // an observer asked to stop (a signal): neither completed nor failed
  double t_final = 0.0;
  std::vector<double> y_final;
  std::vector<EventRecord> events;
  SolverStats stats;  // wall_s and cpu_s include the observers' work
  std::optional<SimulationFailure> failure;
};

struct SimulationSpan {
  double t0 = 0.0;
  double t_final = 1.0;
  double output_interval = 0.0;  // 0: samples only at t0 and t_final
};

// Every observer gets every output sample and every event (witness crossings and time events)
// in list order; the simulation stops between two steps as soon as any of them asks to.
// Throws std::invalid_argument for a null observer.
SimulationResult simulate(const OdeSystem& system, const std::vector<double>& y0, const SimulationSpan& span,
                          const SolverOptions& options, const SimulationObservers& observers);
// One observer, or none (nullptr).
SimulationResult simulate(const OdeSystem& system, const std::vector<double>& y0, const SimulationSpan& span,
                          const SolverOptions& options, SimulationObserver* observer = nullptr);

}  // namespace usv
USVTRACK_API_END
