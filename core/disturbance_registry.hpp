#pragma once
// Disturbance models register themselves by name, like controllers (core/registry.hpp): the
// scenario's "disturbance.type" picks one; its parameters live under the section of the same
// name. In a plugin, USVTRACK_REGISTER_DISTURBANCE records the factory for the loader
// (usvtrack_plugin_disturbances, core/plugin_abi.hpp).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "usvtrack/core/api.hpp"
#include "usvtrack/core/disturbance.hpp"
#include "usvtrack/core/parameter_struct.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/core/registry.hpp"

USVTRACK_API_BEGIN
namespace usv {

struct DisturbanceFactory {
  std::string name;     // registered name, the value of disturbance.type and the section of its keys
  std::string summary;  // one line
  std::vector<ParameterSpec> parameters;  // keys relative to the section
  std::function<std::unique_ptr<Disturbance>(const ParameterView&)> create;
};

// Each disturbance's keys in its own section: [waves] height = ...
using DisturbanceRegistry = Registry<DisturbanceFactory>;
template <>
DisturbanceRegistry& DisturbanceRegistry::instance();

// Creates the disturbance registered as `type` from checked values ("type.key").
std::unique_ptr<Disturbance> make_disturbance(const std::string& type, const ParameterValues& values);

// A disturbance whose parameters are the struct P (core/parameter_struct.hpp): make(p) returns it.
template <class P, class Make>
DisturbanceFactory disturbance_factory(std::string name, std::string summary, Make make) {
  DisturbanceFactory f;
  f.name = std::move(name);
  f.summary = std::move(summary);
  f.parameters = parameter_specs<P>();
  f.create = [make](const ParameterView& view) -> std::unique_ptr<Disturbance> { return make(read_parameters<P>(view)); };
  return f;
}

}  // namespace usv
USVTRACK_API_END

USVTRACK_DEFINE_PLUGIN_ENTRY(usvtrack_plugin_disturbances, ::usv::DisturbanceFactory)

#define USVTRACK_REGISTER_DISTURBANCE(factory_function) \
  USVTRACK_REGISTER_FACTORY(::usv::DisturbanceFactory, factory_function)
