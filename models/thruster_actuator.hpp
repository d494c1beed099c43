#pragma once
// Thrusters as the loop's actuators: the law's tau goes through the thrust allocation
// (models/thrust_allocation.hpp) to each thruster of a layout, and the vessel feels what the
// thrusters deliver, B(alpha) f (the per-axis models of input_saturation.hpp and
// thruster_dynamics.hpp stay the other choice).
//
// Without a lag (time_constant = 0) the thrusters deliver the allocation at once. With one, each
// thruster's force is a state that follows its allocated target through a first-order lag of time
// constant T at a rate of at most its force_rate, and an azimuth thruster's angle a state that turns
// toward its target the same way at most at its angle_rate:
//   df_i/dt = clip((f_i,target - f_i) / T, -force_rate_i, force_rate_i)                    (fixed)
//   dm_i/dt = clip((|f_i,target| - m_i) / T, -force_rate_i, force_rate_i),
//   dalpha_i/dt = clip(wrap(angle(f_i,target) - alpha_i) / T, -angle_rate_i, angle_rate_i)  (azimuth)
// wrap to (-pi, pi]; a target of no force leaves the angle where it is. The thrusters start idle
// (f = 0, m = 0) with each azimuth thruster at its layout angle.
#include <string>
#include <vector>

#include "usvtrack/core/actuator.hpp"
#include "usvtrack/core/api.hpp"
#include "usvtrack/models/thrust_allocation.hpp"

USVTRACK_API_BEGIN
namespace usv {

class ThrusterActuator final : public Actuator {
 public:
  // time_constant: 0 (no lag; then no thruster may have a rate limit) or > 0. Throws
  // std::invalid_argument otherwise.
  ThrusterActuator(ThrustAllocation allocation, double time_constant);

  std::size_t state_size() const override { return lagged() ? states_ : 0; }
  std::vector<std::string> state_names() const override;
  void initial_state(double* state) const override;
  Vec3 apply(const Vec3& tau_commanded, const double* state, double* state_derivative) const override;
  // Per axis the smaller of what the thrusters give along +axis and -axis.
  Vec3 limits() const override;
  ParameterReport report() const override;
  // thrust_<name> (N) per thruster, and angle_<name> (rad) per azimuth thruster.
  std::vector<std::string> signal_names() const override;
  void signals(const Vec3& tau_commanded, const double* state, double* out) const override;

  const ThrustAllocation& allocation() const { return allocation_; }
  bool lagged() const { return time_constant_ > 0.0; }

 private:
  // Each thruster's force (a magnitude for an azimuth thruster) and angle now.
  void thruster_outputs(const Vec3& tau_commanded, const double* state, double* force, double* angle) const;

  ThrustAllocation allocation_;
  double time_constant_;
  std::size_t states_ = 0;  // one per fixed thruster, two (m, alpha) per azimuth thruster
};

}  // namespace usv
USVTRACK_API_END
