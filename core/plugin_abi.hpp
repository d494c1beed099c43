#pragma once
// The binary interface between the framework and a plugin (a shared library loaded with
// `usvtrack run --plugin PATH`) that adds controllers, disturbances, references or vessel models.
//
// A plugin exports, with C linkage:
//   int  usvtrack_plugin_abi_version(void);                      required
//        the USVTRACK_PLUGIN_ABI_VERSION the plugin was compiled with. Its signature never
//        changes, so any plugin, old or new, can be asked safely.
//   const char* usvtrack_plugin_framework_version(void);         optional, for messages only
//   void usvtrack_plugin_controllers(std::vector<usv::ControllerFactory>* out);    one per kind,
//   void usvtrack_plugin_disturbances(std::vector<usv::DisturbanceFactory>* out);  each optional
//   void usvtrack_plugin_references(std::vector<usv::ReferenceFactory>* out);
//   void usvtrack_plugin_vessels(std::vector<usv::VesselFactory>* out);
//        append the plugin's factories of that kind. Called only after the version matched,
//        because the types they pass are exactly what the version protects. A kind's entry point
//        is there when a source of the plugin includes that kind's registry header; a plugin
//        without it offers none of that kind. A plugin offers at least one factory.
// Every symbol the loader looks up must be a function (ELF STT_FUNC or STT_GNU_IFUNC) of the
// plugin itself; anything else is refused before it is called.
// The entry points are defined by core/registry.hpp and the kind headers
// (core/controller_registry.hpp, disturbance_registry.hpp, reference_registry.hpp,
// vessel_registry.hpp) when a source is compiled with USVTRACK_BUILDING_PLUGIN (the CMake
// target usvtrack::plugin sets it), so a plugin's sources contain nothing but
// USVTRACK_REGISTER_CONTROLLER(...), USVTRACK_REGISTER_DISTURBANCE(...), ... lines, as in-tree
// sources do.
//
// Raise USVTRACK_PLUGIN_ABI_VERSION whenever a type a plugin sees changes its layout or
// virtual functions: Controller, ControllerSetup, ControlInput, ControlOutput, ControllerFactory,
// Disturbance, Diagnostic, DisturbanceFactory, Reference, ReferenceSample, ReferenceFactory, VesselModel,
// RigidBodyTerms, VesselModels, VesselFactory, ParameterSpec, ParameterView, ParameterValues,
// ReportValue, TimeEvent, Actuator, ActuatorView, and the controllers' parameter groups a plugin may
// hold (ManifoldParameters, SwitchingParameters, AntiWindupParameters, ...); or when an entry point is
// added or changes.
//
// Versions: 1, the first; 2, ControlInput carries the ActuatorView (what the actuators deliver
// and their limits, for anti-windup) and Actuator has states of its own; 3, plugins offer
// disturbances, references and vessel models beside controllers (usvtrack_plugin_disturbances,
// usvtrack_plugin_references, usvtrack_plugin_vessels; every entry point optional but the version);
// 4, ParameterSpec's conditions are clauses of terms on any key or a property of the run (used_when)
// and it holds values allowed besides its range (also_allowed).
// 5, Disturbance reports its diagnostics (Disturbance::diagnostics, core/diagnostic.hpp) and
// ParameterValues holds each value parsed once, beside its text.
// 6, the controllers' parameter groups are structs that declare their keys (serialize), and
// AntiWindupParameters::integral_limit is optional (unset: no limit).
// 7, Controller declares claims of its own (Controller::claims(): {name, formula} in verify's claim
// language), a virtual function after parameters().
// 8, TimeEvent carries its role (EventRole: none or settling_bound): the after-T metrics and the
// claims' T take the event with the role settling_bound whatever its name; Actuator reports signals
// of its own (Actuator::signal_names, Actuator::signals: each thruster's force and angle), virtual
// functions after report().
#include <vector>

#define USVTRACK_PLUGIN_ABI_VERSION 8

namespace usv {

struct ControllerFactory;
struct DisturbanceFactory;
struct ReferenceFactory;
struct VesselFactory;

namespace plugin_abi {

inline constexpr int version = USVTRACK_PLUGIN_ABI_VERSION;

// Names the loader looks up with dlsym.
inline constexpr const char* version_symbol = "usvtrack_plugin_abi_version";
inline constexpr const char* framework_version_symbol = "usvtrack_plugin_framework_version";
inline constexpr const char* controllers_symbol = "usvtrack_plugin_controllers";
inline constexpr const char* disturbances_symbol = "usvtrack_plugin_disturbances";
inline constexpr const char* references_symbol = "usvtrack_plugin_references";
inline constexpr const char* vessels_symbol = "usvtrack_plugin_vessels";

using VersionFunction = int (*)();
using FrameworkVersionFunction = const char* (*)();
// The entry point of the kind of Factory: void (std::vector<Factory>*).
template <class Factory>
using FactoriesFunction = void (*)(std::vector<Factory>*);

}  // namespace plugin_abi
}  // namespace usv
