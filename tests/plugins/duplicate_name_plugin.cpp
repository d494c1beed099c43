// A plugin with two controllers, the second named like the in-tree PT-NTSMC. The loader must
// refuse the plugin as a whole: neither name may reach the registry.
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

usv::ControllerFactory zero_force_factory(const std::string& name) {
  usv::ControllerFactory f;
  f.name = name;
  f.summary = "zero force";
  f.create = [](const usv::ControllerSetup&, const usv::ParameterView&) -> std::unique_ptr<usv::Controller> {
    return std::make_unique<ZeroForce>();
  };
  return f;
}

usv::ControllerFactory fresh_name_factory() { return zero_force_factory("duplicate-test-first"); }
usv::ControllerFactory taken_name_factory() { return zero_force_factory("pt-ntsmc"); }

}  // namespace

USVTRACK_REGISTER_CONTROLLER(fresh_name_factory)
USVTRACK_REGISTER_CONTROLLER(taken_name_factory)
