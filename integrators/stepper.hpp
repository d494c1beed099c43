#pragma once
// What the simulator's loop (integrators/simulator.cpp) asks of an integrator: advance towards an
// output time with dense output, stop at witness roots and at a stop time, restart cleanly after
// a time event. CVODE (integrators/cvode_solver.hpp) and ARKODE's explicit Runge-Kutta, RK4 and
// the adaptive pairs (integrators/arkode_erk_solver.hpp), implement it, so the output grid and the
// event policy exist once.
#include <cstddef>
#include <string>
#include <vector>

#include "usvtrack/core/api.hpp"
#include "usvtrack/core/events.hpp"
#include "usvtrack/integrators/solver_options.hpp"

USVTRACK_API_BEGIN
namespace usv {

// The non-negative return flags of advance() and step_once(): the values CVODE and ARKODE
// share (CV_SUCCESS = ARK_SUCCESS, CV_TSTOP_RETURN = ARK_TSTOP_RETURN, CV_ROOT_RETURN =
// ARK_ROOT_RETURN). A negative flag is a failure, named by return_flag_name().
inline constexpr int step_success = 0;    // at tout (advance) or after one step (step_once)
inline constexpr int step_stop_time = 1;  // at the stop time
inline constexpr int step_root = 2;       // at a witness root (root_info() says which)

// The witnesses' directions as CVODE's and ARKODE's rootfinding takes them: +1 rising, -1
// falling, 0 either.
inline std::vector<int> root_direction_codes(const std::vector<WitnessSpec>& witnesses) {
  std::vector<int> codes;
  for (const auto& w : witnesses)
    codes.push_back(w.direction == Crossing::rising ? 1 : w.direction == Crossing::falling ? -1 : 0);
  return codes;
}

class Stepper {
 public:
  virtual ~Stepper() = default;

  // Integrates towards tout without shortening steps for it (the output is interpolated).
  // Returns the flag; t and y() hold where it stopped.
  virtual int advance(double tout, double& t) = 0;
  // Takes one internal step towards tout.
  virtual int step_once(double tout, double& t) = 0;
  // The interpolated solution at t within the last step, into out (size() entries).
  virtual void interpolate(double t, double* out) const = 0;
  // The integration lands exactly on t_stop and returns step_stop_time there.
  virtual void set_stop_time(double t_stop) = 0;
  // Restart from (t, y()) as if from a new initial condition (after a switch in the RHS).
  virtual void reinit(double t) = 0;
  // The same from a changed state y (size() entries): after a time event that changed the
  // system's discrete entries.
  virtual void reinit(double t, const double* y) = 0;
  // The witnesses found at the last step_root: +1 rising, -1 falling, 0 none.
  virtual std::vector<int> root_info() const = 0;

  // The full state [differential states, discrete entries, integrals] where the integrator stands.
  virtual const double* y() const = 0;
  virtual std::size_t size() const = 0;
  virtual SolverStats stats() const = 0;
  // What went wrong in the last call (a callback's exception, then the integrator's text).
  virtual const std::string& last_message() const = 0;
  // The name of a return flag, e.g. CV_TOO_MUCH_WORK or ARK_RHSFUNC_FAIL.
  virtual std::string return_flag_name(int flag) const = 0;
};

}  // namespace usv
USVTRACK_API_END
