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

// One key, named by the environment when its specs are made.
struct EnvironmentNamedParameters {
  double gain = 1.0;

  template <class Archive>
  void serialize(Archive& a) {
    const char* key = std::getenv("USVTRACK_TEST_PLUGIN_KEY");
    a.real(key ? key : "gain", gain, "1", "unused");
  }
};

usv::ControllerFactory named_by_environment() {
  if (std::getenv("USVTRACK_TEST_PLUGIN_THROW")) throw 42;
  return usv::controller_factory<EnvironmentNamedParameters>(
      from_environment("USVTRACK_TEST_PLUGIN_NAME", "env-named"), "zero force, named by the environment",
      [](const usv::ControllerSetup&, const EnvironmentNamedParameters&) { return std::make_unique<ZeroForce>(); });
}

}  // namespace

USVTRACK_REGISTER_CONTROLLER(named_by_environment)
