#include "usvtrack/models/input_saturation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace usv {

const char* saturation_shape_name(SaturationShape shape) { return shape == SaturationShape::clip ? "clip" : "smooth"; }

double saturate(SaturationShape shape, double tau, double limit) {
  if (shape == SaturationShape::clip) return std::clamp(tau, -limit, limit);
  return limit * std::tanh(tau / limit);  // eq. (60)
}

InputSaturation::InputSaturation(SaturationShape shape, const Vec3& limits) : shape_(shape), limits_(limits) {
  for (int i = 0; i < 3; ++i)
    if (!(limits_[i] > 0.0)) throw std::invalid_argument("saturation limits must be positive");
}

Vec3 InputSaturation::apply(const Vec3& tau, const double*, double*) const {
  Vec3 out;
  for (int i = 0; i < 3; ++i) out[i] = saturate(shape_, tau[i], limits_[i]);
  return out;
}

ParameterReport InputSaturation::report() const {
  return {{"model", {}, "saturation", shape_ == SaturationShape::smooth ? "tau_lim tanh(tau / tau_lim), eq. (60)"
                                                                       : "clip to [-tau_lim, tau_lim]"},
          {"saturation", {}, saturation_shape_name(shape_), ""},
          {"limits", {limits_[0], limits_[1], limits_[2]}, "", "tau_lim (N, N, N m)"}};
}

}  // namespace usv
