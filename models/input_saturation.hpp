#pragma once
// Smooth input saturation of eq. (60), read as tau_lim,i tanh(tau_i / tau_lim,i) per axis.
#include "core/actuator.hpp"

namespace usv {

class SmoothSaturation final : public Actuator {
 public:
  explicit SmoothSaturation(const Vec3& limits);  // all limits > 0
  Vec3 apply(const Vec3& tau_commanded) const override;
  const Vec3& limits() const { return limits_; }

 private:
  Vec3 limits_;
};

}  // namespace usv
