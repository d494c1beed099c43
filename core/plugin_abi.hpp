#pragma once
// The binary interface between the framework and a controller plugin (a shared library
// loaded with `usvtrack run --plugin PATH`).
//
// A plugin exports two functions with C linkage:
//   int  usvtrack_plugin_abi_version(void);
//        the USVTRACK_PLUGIN_ABI_VERSION the plugin was compiled with. Its signature never
//        changes, so any plugin, old or new, can be asked safely.
//   void usvtrack_plugin_controllers(std::vector<usv::ControllerFactory>* out);
//        appends the plugin's controllers. Called only after the version matched, because
//        the types it passes are exactly what the version protects.
// Both are defined by core/controller_registry.hpp when a source is compiled with
// USVTRACK_BUILDING_PLUGIN (the CMake target usvtrack::plugin sets it), so a plugin's
// sources contain nothing but USVTRACK_REGISTER_CONTROLLER(...), as in-tree controllers do.
//
// Raise USVTRACK_PLUGIN_ABI_VERSION whenever a type a plugin sees changes its layout or
// virtual functions: Controller, ControllerSetup, ControlInput, ControlOutput, ControllerFactory,
// ParameterSpec, ParameterView, ParameterValues, ReportValue, VesselModel, RigidBodyTerms,
// Reference, ReferenceSample, TimeEvent, Actuator, ActuatorView.
//
// Versions: 1, the first; 2, ControlInput carries the ActuatorView (what the actuators deliver
// and their limits, for anti-windup) and Actuator has states of its own.
#include <vector>

#define USVTRACK_PLUGIN_ABI_VERSION 2

namespace usv {

struct ControllerFactory;

namespace plugin_abi {

inline constexpr int version = USVTRACK_PLUGIN_ABI_VERSION;

// Names the loader looks up with dlsym.
inline constexpr const char* version_symbol = "usvtrack_plugin_abi_version";
inline constexpr const char* controllers_symbol = "usvtrack_plugin_controllers";
// Optional: the framework version the plugin was built against, for messages only.
inline constexpr const char* framework_version_symbol = "usvtrack_plugin_framework_version";

using VersionFunction = int (*)();
using ControllersFunction = void (*)(std::vector<ControllerFactory>*);
using FrameworkVersionFunction = const char* (*)();

}  // namespace plugin_abi
}  // namespace usv
