#pragma once
// The body-frame disturbance of eq. (54):
//   d = [A sin(w t), A (1 - cos(w t)), c t]   with A = 10, w = 0.04, c = 0.04 in the paper.
#include "usvtrack/core/api.hpp"
#include "usvtrack/core/disturbance.hpp"

USVTRACK_API_BEGIN
namespace usv {

class SinusoidalDisturbance final : public Disturbance {
 public:
  SinusoidalDisturbance(double amplitude, double frequency, double yaw_rate)
      : amplitude_(amplitude), frequency_(frequency), yaw_rate_(yaw_rate) {}
  Vec3 force(double t, const Vec3& eta, const Vec3& nu) const override;

 private:
  double amplitude_, frequency_, yaw_rate_;
};

}  // namespace usv
USVTRACK_API_END
