#pragma once
// Thrusters with dynamics (what the paper's conclusion names as future work): the delivered
// force tau_a is a state that follows the (saturated) command through a first-order lag of time
// constant T_a, at a rate of at most r_i per axis:
//   d tau_a,i / dt = clip( (sat(tau_cmd,i) - tau_a,i) / T_a, -r_i, r_i ),   tau_applied = tau_a
// with sat the input saturation (or none). tau_a(0) = 0: the thrusters start idle.
#include <optional>

#include "usvtrack/core/actuator.hpp"
#include "usvtrack/core/api.hpp"
#include "usvtrack/models/input_saturation.hpp"

USVTRACK_API_BEGIN
namespace usv {

struct ThrusterDynamicsParameters {
  std::optional<SaturationShape> saturation;  // none: the command is not limited
  Vec3 limits = Vec3::Constant(std::numeric_limits<double>::infinity());
  double time_constant = 0.1;  // T_a > 0, s
  Vec3 rate_limit = Vec3::Constant(std::numeric_limits<double>::infinity());  // r_i > 0; infinite: none
};

class ThrusterDynamics final : public Actuator {
 public:
  explicit ThrusterDynamics(const ThrusterDynamicsParameters& p);  // throws std::invalid_argument

  std::size_t state_size() const override { return 3; }
  std::vector<std::string> state_names() const override { return {"tau_a_X", "tau_a_Y", "tau_a_N"}; }
  void initial_state(double* state) const override;
  Vec3 apply(const Vec3& tau_commanded, const double* state, double* state_derivative) const override;
  Vec3 limits() const override { return p_.limits; }
  ParameterReport report() const override;

 private:
  ThrusterDynamicsParameters p_;
};

}  // namespace usv
USVTRACK_API_END
