#pragma once
// What the actuators deliver for a commanded tau (body frame), for example input saturation.
#include "core/types.hpp"

namespace usv {

class Actuator {
 public:
  virtual ~Actuator() = default;
  virtual Vec3 apply(const Vec3& tau_commanded) const = 0;
};

class IdealActuator final : public Actuator {
 public:
  Vec3 apply(const Vec3& tau_commanded) const override { return tau_commanded; }
};

}  // namespace usv
