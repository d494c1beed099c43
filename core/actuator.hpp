#pragma once
// What the actuators deliver for a commanded tau (body frame): a static map such as input
// saturation, or a model with states of its own (a thruster lag, a rate limit), whose states
// the closed loop integrates with the vessel's.
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "usvtrack/core/api.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/core/types.hpp"

USVTRACK_API_BEGIN
namespace usv {

class Actuator {
 public:
  virtual ~Actuator() = default;

  virtual std::size_t state_size() const { return 0; }
  virtual std::vector<std::string> state_names() const { return {}; }
  virtual void initial_state(double* /*state*/) const {}

  // The force delivered now for the command, given the actuator's states; writes the states'
  // derivatives when state_derivative is not null. Called from the right-hand side: must not allocate.
  virtual Vec3 apply(const Vec3& tau_commanded, const double* state, double* state_derivative) const = 0;
  // tau_lim,i: the most axis i can deliver (infinite without a limit).
  virtual Vec3 limits() const { return Vec3::Constant(std::numeric_limits<double>::infinity()); }
  // The model and its resolved values, for summary.json.
  virtual ParameterReport report() const = 0;
  // Optional channels of the time series (each thruster's force and angle), evaluated only at output
  // samples from the command and the states there.
  virtual std::vector<std::string> signal_names() const { return {}; }
  virtual void signals(const Vec3& /*tau_commanded*/, const double* /*state*/, double* /*out*/) const {}
};

class IdealActuator final : public Actuator {
 public:
  Vec3 apply(const Vec3& tau_commanded, const double*, double*) const override { return tau_commanded; }
  ParameterReport report() const override { return {{"model", {}, "ideal", "tau_applied = tau_commanded"}}; }
};

// What a controller may know of the actuators while it computes its law (ControlInput): their
// limits and the force they deliver for a command at this instant. Anti-windup schemes need
// both (controllers/anti_windup.hpp).
class ActuatorView {
 public:
  ActuatorView(const Actuator& actuator, const double* state) : actuator_(&actuator), state_(state) {}
  // The force the actuators deliver now when commanded tau_commanded.
  Vec3 applied(const Vec3& tau_commanded) const { return actuator_->apply(tau_commanded, state_, nullptr); }
  Vec3 limits() const { return actuator_->limits(); }
  // A view of ideal actuators, for a law evaluated outside a closed loop.
  static const ActuatorView& ideal();

 private:
  const Actuator* actuator_;
  const double* state_;
};

}  // namespace usv
USVTRACK_API_END
