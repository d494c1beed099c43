// A plugin whose controller's name and key are read from the environment when the loader asks for
// its factories (USVTRACK_TEST_PLUGIN_NAME, USVTRACK_TEST_PLUGIN_KEY; "env-named" and "gain" when
// unset), so that one library tries every name the name rule (core/names.hpp) must refuse. With
// USVTRACK_TEST_PLUGIN_THROW set, asking for its factories throws 42 (not a std::exception).
#include <cstdlib>
#include <memory>
#include <string>

#include "usvtrack/core/controller.hpp"
#include "usvtrack/core/controller_registry.hpp"

namespace {

class ZeroForce final : public usv::Controller {
 public:
  void compute(const usv::ControlInput&, usv::ControlOutput& out) const override { out.tau.setZero(); }
  usv::ParameterReport parameters() const override { return {}; }
};

std::string from_environment(const char* variable, const char* otherwise) {
  const char* value = std::getenv(variable);
  return value ? value : otherwise;
}

usv::ControllerFactory named_by_environment() {
  if (std::getenv("USVTRACK_TEST_PLUGIN_THROW")) throw 42;
  usv::ControllerFactory f;
  f.name = from_environment("USVTRACK_TEST_PLUGIN_NAME", "env-named");
  f.summary = "zero force, named by the environment";
  f.parameters = {usv::real_param(from_environment("USVTRACK_TEST_PLUGIN_KEY", "gain"), "1", "unused")};
  f.create = [](const usv::ControllerSetup&, const usv::ParameterView&) -> std::unique_ptr<usv::Controller> {
    return std::make_unique<ZeroForce>();
  };
  return f;
}

}  // namespace

USVTRACK_REGISTER_CONTROLLER(named_by_environment)
