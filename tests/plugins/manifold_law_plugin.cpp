// A plugin whose law is the framework's PT-NTSMC under another name: a ManifoldProvider behind the
// guard that wraps every plugin's law (core/user_parts.hpp), which `verify` must still find.
#include <memory>

#include "usvtrack/controllers/pt_ntsmc.hpp"
#include "usvtrack/core/controller_registry.hpp"

namespace {

usv::ControllerFactory plugin_pt_ntsmc() {
  usv::ControllerFactory f;
  f.name = "plugin-pt-ntsmc";
  f.summary = "PT-NTSMC, built by a plugin";
  f.parameters = usv::manifold_parameter_specs("1");
  auto l = usv::real_param("disturbance_bound_l", "20", "l of eq. (11)");
  f.parameters.push_back(usv::above(l, 0.0, false));
  for (auto& s : usv::switching_parameter_specs()) f.parameters.push_back(s);
  f.create = [](const usv::ControllerSetup& setup, const usv::ParameterView& p) -> std::unique_ptr<usv::Controller> {
    return std::make_unique<usv::PtNtsmc>(setup, usv::read_manifold_parameters(p), p.real("disturbance_bound_l"),
                                          usv::read_switching_parameters(p));
  };
  return f;
}

}  // namespace

USVTRACK_REGISTER_CONTROLLER(plugin_pt_ntsmc)
