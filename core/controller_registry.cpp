#include "usvtrack/core/controller_registry.hpp"

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"
#include "usvtrack/core/user_parts.hpp"

namespace usv {

template <>
ControllerRegistry& ControllerRegistry::instance() {
  static ControllerRegistry registry({"controller", "", ""});
  return registry;
}

std::unique_ptr<Controller> make_controller(const std::string& name, const ControllerSetup& setup,
                                            const ParameterValues& values) {
  const auto& registry = ControllerRegistry::instance();
  const auto& factory = registry.require(name, "controller");
  const ParameterView view(values, name + ".");
  if (const auto origin = registry.origin(name))
    return make_user_controller(*origin, [&] { return factory.create(setup, view); });
  return factory.create(setup, view);
}

}  // namespace usv
