#pragma once
// Vessel models register themselves by name (core/registry.hpp). Like references they share one
// config section: vessel.model names the vessel and its keys sit beside it ([vessel]
// model = cybership2, uncertainty = eq56). A vessel factory makes both models a run needs: the
// plant the closed loop integrates and the nominal model the controller is designed with. In a
// plugin, USVTRACK_REGISTER_VESSEL records the factory for the loader (usvtrack_plugin_vessels,
// core/plugin_abi.hpp).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "usvtrack/core/api.hpp"
#include "usvtrack/core/parameter_struct.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/core/registry.hpp"
#include "usvtrack/core/vessel.hpp"

USVTRACK_API_BEGIN
namespace usv {

struct VesselModels {
  std::unique_ptr<VesselModel> plant;    // the actual vessel, with its modelled variations if any
  std::unique_ptr<VesselModel> nominal;  // what the controller knows of it
};

struct VesselFactory {
  std::string name;     // the value of vessel.model
  std::string summary;  // one line
  std::vector<ParameterSpec> parameters;  // keys relative to [vessel], distinct across models
  std::function<VesselModels(const ParameterView&)> create;  // both models non-null
};

// All in [vessel], picked by vessel.model.
using VesselRegistry = Registry<VesselFactory>;
template <>
VesselRegistry& VesselRegistry::instance();

// Creates the plant and nominal model of the vessel registered as `model` from checked values
// ("vessel.key"). Throws ConfigError for an unknown name or a factory that returns no model.
VesselModels make_vessel(const std::string& model, const ParameterValues& values);

// A vessel model whose parameters are the struct P (core/parameter_struct.hpp): make(p) returns
// its plant and nominal model.
template <class P, class Make>
VesselFactory vessel_factory(std::string name, std::string summary, Make make) {
  VesselFactory f;
  f.name = std::move(name);
  f.summary = std::move(summary);
  f.parameters = parameter_specs<P>();
  f.create = [make](const ParameterView& view) -> VesselModels { return make(read_parameters<P>(view)); };
  return f;
}

}  // namespace usv
USVTRACK_API_END

USVTRACK_DEFINE_PLUGIN_ENTRY(usvtrack_plugin_vessels, ::usv::VesselFactory)

#define USVTRACK_REGISTER_VESSEL(factory_function) \
  USVTRACK_REGISTER_FACTORY(::usv::VesselFactory, factory_function)
