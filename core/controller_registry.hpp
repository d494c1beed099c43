#pragma once
// Controllers register themselves by name; the CLI and studies create them from the registry.
//
// A controller is one source file ending in
//     USVTRACK_REGISTER_CONTROLLER(my_factory_function)
// where my_factory_function() returns a ControllerFactory. The same line serves two builds
// (core/registry.hpp): in-tree it adds the factory to the registry at static initialization; in
// a plugin (compiled with USVTRACK_BUILDING_PLUGIN, which the CMake target usvtrack::plugin sets)
// it records the factory function in a list private to the plugin, which the loader
// (studies/setup/plugin_loader.hpp) collects through usvtrack_plugin_controllers after the ABI check.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "usvtrack/core/api.hpp"
#include "usvtrack/core/controller.hpp"
#include "usvtrack/core/parameter_struct.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/core/registry.hpp"

USVTRACK_API_BEGIN
namespace usv {

struct ControllerFactory {
  std::string name;     // registered name, also the config section of its parameters
  std::string summary;  // one line, with the paper's equation numbers
  std::vector<ParameterSpec> parameters;  // keys relative to the section ("alpha")
  std::function<std::unique_ptr<Controller>(const ControllerSetup&, const ParameterView&)> create;
};

// Each controller's keys in its own section: [pt-ntsmc] alpha = ...
using ControllerRegistry = Registry<ControllerFactory>;
template <>
ControllerRegistry& ControllerRegistry::instance();

// Creates a controller from a registered name and checked values ("name.key").
std::unique_ptr<Controller> make_controller(const std::string& name, const ControllerSetup& setup,
                                            const ParameterValues& values);

// A controller whose parameters are the struct P (core/parameter_struct.hpp): its keys come from
// P's declaration, and create reads P once and hands it over: make(setup, p) returns the controller.
template <class P, class Make>
ControllerFactory controller_factory(std::string name, std::string summary, Make make) {
  ControllerFactory f;
  f.name = std::move(name);
  f.summary = std::move(summary);
  f.parameters = parameter_specs<P>();
  f.create = [make](const ControllerSetup& setup, const ParameterView& view) -> std::unique_ptr<Controller> {
    return make(setup, read_parameters<P>(view));
  };
  return f;
}

}  // namespace usv
USVTRACK_API_END

USVTRACK_DEFINE_PLUGIN_ENTRY(usvtrack_plugin_controllers, ::usv::ControllerFactory)

#define USVTRACK_REGISTER_CONTROLLER(factory_function) \
  USVTRACK_REGISTER_FACTORY(::usv::ControllerFactory, factory_function)
