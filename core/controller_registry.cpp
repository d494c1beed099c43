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
  return ControllerRegistry::instance().require(name, "controller").create(setup, ParameterView(values, name + "."));
}

}  // namespace usv
