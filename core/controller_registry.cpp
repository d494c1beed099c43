#include "usvtrack/core/controller_registry.hpp"

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"

namespace usv {

template <>
ControllerRegistry& ControllerRegistry::instance() {
  static ControllerRegistry registry({"controller", "", ""});
  return registry;
}

std::unique_ptr<Controller> make_controller(const std::string& name, const ControllerSetup& setup,
                                            const ParameterValues& values) {
  const auto* factory = ControllerRegistry::instance().find(name);
  if (!factory) {
    std::string known;
    for (const auto& n : ControllerRegistry::instance().names()) known += (known.empty() ? "" : ", ") + n;
    throw ConfigError("unknown controller '" + printable(name) + "'; registered controllers: " + known);
  }
  return factory->create(setup, ParameterView(values, name + "."));
}

}  // namespace usv
