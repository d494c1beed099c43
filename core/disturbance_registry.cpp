#include "usvtrack/core/disturbance_registry.hpp"

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/user_parts.hpp"

namespace usv {

template <>
DisturbanceRegistry& DisturbanceRegistry::instance() {
  static DisturbanceRegistry registry({"disturbance", "", ""});
  return registry;
}

std::unique_ptr<Disturbance> make_disturbance(const std::string& type, const ParameterValues& values) {
  const auto& registry = DisturbanceRegistry::instance();
  const auto& factory = registry.require(type, "disturbance type");
  const ParameterView view(values, type + ".");
  if (const auto origin = registry.origin(type))
    return make_user_disturbance(*origin, [&] { return factory.create(view); });
  return factory.create(view);
}

}  // namespace usv
