// A plugin whose law is the framework's PT-NTSMC under another name: a ManifoldProvider behind the
// guard that wraps every plugin's law (core/user_parts.hpp), which `verify` must still find. Its
// parameters are a struct of the framework's shared groups (the manifold and the switching term).
#include <memory>
#include <string>

#include "usvtrack/controllers/pt_ntsmc.hpp"
#include "usvtrack/core/controller_registry.hpp"

namespace {

struct PluginPtNtsmcParameters {
  usv::ManifoldParameters manifold;
  double disturbance_bound_l = 20.0;
  usv::SwitchingParameters switching;

  template <class Archive>
  void serialize(Archive& a) {
    manifold.serialize(a, "1");
    a.real("disturbance_bound_l", disturbance_bound_l, "20", "l of eq. (11)").at_least(0.0);
    switching.serialize(a);
  }
  void check(const std::string& prefix) const { manifold.check(prefix); }
};

usv::ControllerFactory plugin_pt_ntsmc() {
  return usv::controller_factory<PluginPtNtsmcParameters>(
      "plugin-pt-ntsmc", "PT-NTSMC, built by a plugin",
      [](const usv::ControllerSetup& setup, const PluginPtNtsmcParameters& p) {
        return std::make_unique<usv::PtNtsmc>(setup,
                                              usv::PtNtsmcParameters{p.manifold, p.disturbance_bound_l, p.switching});
      });
}

}  // namespace

USVTRACK_REGISTER_CONTROLLER(plugin_pt_ntsmc)
