// A library that uses USVTRACK_REGISTER_CONTROLLER but is compiled without
// USVTRACK_BUILDING_PLUGIN (it links to usvtrack, not usvtrack::plugin): it has no entry point
// and its registration runs at load time. The loader must refuse it and register nothing.
#include <memory>

#include "usvtrack/core/controller.hpp"
#include "usvtrack/core/controller_registry.hpp"

namespace {

class ZeroForce final : public usv::Controller {
 public:
  void compute(const usv::ControlInput&, usv::ControlOutput& out) const override { out.tau.setZero(); }
  usv::ParameterReport parameters() const override { return {}; }
};

usv::ControllerFactory no_entry_factory() {
  usv::ControllerFactory f;
  f.name = "no-entry-test";
  f.summary = "zero force";
  f.create = [](const usv::ControllerSetup&, const usv::ParameterView&) -> std::unique_ptr<usv::Controller> {
    return std::make_unique<ZeroForce>();
  };
  return f;
}

}  // namespace

USVTRACK_REGISTER_CONTROLLER(no_entry_factory)
