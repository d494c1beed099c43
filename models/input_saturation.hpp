#pragma once
// Input saturation: the smooth saturation of eq. (60), read as tau_lim,i tanh(tau_i / tau_lim,i)
// per axis (the default), and a hard clip to [-tau_lim,i, tau_lim,i].
#include "usvtrack/core/actuator.hpp"
#include "usvtrack/core/api.hpp"

USVTRACK_API_BEGIN
namespace usv {

enum class SaturationShape { smooth, clip };
const char* saturation_shape_name(SaturationShape shape);  // "smooth", "clip"

// The saturated force of one axis.
double saturate(SaturationShape shape, double tau, double limit);

class InputSaturation final : public Actuator {
 public:
  InputSaturation(SaturationShape shape, const Vec3& limits);  // all limits > 0
  Vec3 apply(const Vec3& tau_commanded, const double* state, double* state_derivative) const override;
  Vec3 limits() const override { return limits_; }
  ParameterReport report() const override;
  SaturationShape shape() const { return shape_; }

 private:
  SaturationShape shape_;
  Vec3 limits_;
};

}  // namespace usv
USVTRACK_API_END
