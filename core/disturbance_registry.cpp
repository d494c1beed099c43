#include "usvtrack/core/disturbance_registry.hpp"

#include "usvtrack/core/errors.hpp"

namespace usv {

template <>
DisturbanceRegistry& DisturbanceRegistry::instance() {
  static DisturbanceRegistry registry({"disturbance", "", ""});
  return registry;
}

std::unique_ptr<Disturbance> make_disturbance(const std::string& type, const ParameterValues& values) {
  return DisturbanceRegistry::instance().require(type, "disturbance type").create(ParameterView(values, type + "."));
}

}  // namespace usv
