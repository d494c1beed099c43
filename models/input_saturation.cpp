#include "models/input_saturation.hpp"

#include <cmath>
#include <stdexcept>

namespace usv {

SmoothSaturation::SmoothSaturation(const Vec3& limits) : limits_(limits) {
  for (int i = 0; i < 3; ++i)
    if (!(limits_[i] > 0.0)) throw std::invalid_argument("saturation limits must be positive");
}

Vec3 SmoothSaturation::apply(const Vec3& tau) const {
  Vec3 out;
  for (int i = 0; i < 3; ++i) out[i] = limits_[i] * std::tanh(tau[i] / limits_[i]);  // eq. (60)
  return out;
}

}  // namespace usv
