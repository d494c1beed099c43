#pragma once
// The controller interface. A controller is built once from its parameters and the
// scenario's initial condition, then stays const: any state it needs (adaptive estimates,
// integrals of a manifold) lives in the closed-loop state vector, which core assembles.
#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "usvtrack/core/actuator.hpp"
#include "usvtrack/core/api.hpp"
#include "usvtrack/core/events.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/core/reference.hpp"
#include "usvtrack/core/vessel.hpp"

USVTRACK_API_BEGIN
namespace usv {

// What a controller may know when it is built.
struct ControllerSetup {
  const VesselModel& nominal;  // the model the controller is designed on (nominal parameters)
  const Reference& reference;
  double t0 = 0.0;
  Vec3 eta0 = Vec3::Zero();  // initial position, earth frame
  Vec3 nu0 = Vec3::Zero();   // initial velocity, body frame
};

// Measurements handed to the law at time t.
struct ControlInput {
  double t = 0.0;
  Vec3 eta;               // earth-frame position
  Vec3 nu;                // body-frame velocity
  Vec3 eta_dot;           // R(psi) nu
  ReferenceSample ref;    // eta_d and its derivatives
  const double* state;    // the controller's own states (state_size() entries)
  // The actuators as they are at t: what they deliver for a command and their limits, for
  // anti-windup (controllers/anti_windup.hpp). The closed loop always sets it; a law evaluated
  // on its own may leave it null, which reads as ideal actuators (actuator_of below).
  const ActuatorView* actuator = nullptr;
};

inline const ActuatorView& actuator_of(const ControlInput& in) {
  return in.actuator ? *in.actuator : ActuatorView::ideal();
}

struct ControlOutput {
  Vec3 tau = Vec3::Zero();      // commanded generalized force, body frame
  Vec3 sliding = Vec3::Zero();  // sliding variable s (zero for a law without one)
  double* state_derivative = nullptr;  // state_size() entries, always provided
  double* signals = nullptr;           // signal_names().size() entries, or null when not wanted
};

class Controller {
 public:
  virtual ~Controller() = default;

  virtual std::size_t state_size() const { return 0; }
  virtual std::vector<std::string> state_names() const { return {}; }
  virtual void initial_state(double* /*state*/) const {}

  // Called from the right-hand side: must not allocate.
  virtual void compute(const ControlInput& in, ControlOutput& out) const = 0;

  // Extra channels for the time series (manifold coordinates, gains...).
  virtual std::vector<std::string> signal_names() const { return {}; }
  // Times at which the law switches (the predefined time T): integrated to exactly.
  virtual std::vector<TimeEvent> time_events() const { return {}; }
  // Every resolved parameter, including those derived at construction.
  virtual ParameterReport parameters() const = 0;
  // What the law claims of its runs, as {name, formula} in the claim language of `usvtrack verify`
  // (docs/PLUGINS.md, "Claims"): formulas over the run's signals (timeseries.csv's columns, its own
  // signals as ctrl_<name>) and parameters (T, t_end, its reported numbers), for example
  // {"lyapunov_decreases", "always (ctrl_V_dot <= 0)"}. verify judges them on any run of the law.
  virtual std::vector<std::pair<std::string, std::string>> claims() const { return {}; }
};

}  // namespace usv
USVTRACK_API_END
