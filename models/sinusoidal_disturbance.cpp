#include "usvtrack/models/sinusoidal_disturbance.hpp"

#include <cmath>

#include "usvtrack/core/disturbance_registry.hpp"

namespace usv {

Vec3 SinusoidalDisturbance::force(double t, const Vec3&, const Vec3&) const {
  return {amplitude_ * std::sin(frequency_ * t), amplitude_ * (1.0 - std::cos(frequency_ * t)),
          yaw_rate_ * t};  // eq. (54)
}

namespace {

DisturbanceFactory sinusoid_factory() {
  DisturbanceFactory f;
  f.name = "sinusoid";
  f.summary = "body-frame sinusoidal disturbance, eq. (54)";
  auto amplitude = real_param("amplitude", "10", "A in eq. (54)", "N");
  auto frequency = real_param("frequency", "0.04", "w in eq. (54)", "rad/s");
  auto yaw_rate = real_param("yaw_rate", "0.04", "c in eq. (54): the yaw moment grows as c t", "N m/s");
  // A = 0 leaves the yaw moment c t alone: the frequency then acts on nothing.
  f.parameters = {above(amplitude, 0.0, false), used_when(above(frequency, 0.0, false), {{unless("amplitude", {"0"})}}),
                  yaw_rate};
  f.create = [](const ParameterView& p) -> std::unique_ptr<Disturbance> {
    return std::make_unique<SinusoidalDisturbance>(p.real("amplitude"), p.real("frequency"), p.real("yaw_rate"));
  };
  return f;
}

DisturbanceFactory none_factory() {
  DisturbanceFactory f;
  f.name = "none";
  f.summary = "no external load";
  f.create = [](const ParameterView&) -> std::unique_ptr<Disturbance> { return std::make_unique<NoDisturbance>(); };
  return f;
}

}  // namespace

USVTRACK_REGISTER_DISTURBANCE(sinusoid_factory)
USVTRACK_REGISTER_DISTURBANCE(none_factory)

}  // namespace usv
