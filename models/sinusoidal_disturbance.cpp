#include "usvtrack/models/sinusoidal_disturbance.hpp"

#include <cmath>

#include "usvtrack/core/disturbance_registry.hpp"

namespace usv {

Vec3 SinusoidalDisturbance::force(double t, const Vec3&, const Vec3&) const {
  return {p_.amplitude * std::sin(p_.frequency * t), p_.amplitude * (1.0 - std::cos(p_.frequency * t)),
          p_.yaw_rate * t};  // eq. (54)
}

namespace {

DisturbanceFactory sinusoid_factory() {
  return disturbance_factory<SinusoidParameters>(
      "sinusoid", "body-frame sinusoidal disturbance, eq. (54)",
      [](const SinusoidParameters& p) -> std::unique_ptr<Disturbance> {
        return std::make_unique<SinusoidalDisturbance>(p);
      });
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
