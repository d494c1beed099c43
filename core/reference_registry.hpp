#pragma once
// Reference trajectories register themselves by name (core/registry.hpp). Unlike controllers,
// they share one config section: reference.type names the trajectory and its keys sit beside it
// ([reference] type = circle, radius = 5), each acting only for its own type. In a plugin,
// USVTRACK_REGISTER_REFERENCE records the factory for the loader (usvtrack_plugin_references,
// core/plugin_abi.hpp).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "usvtrack/core/api.hpp"
#include "usvtrack/core/parameter_struct.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/core/reference.hpp"
#include "usvtrack/core/registry.hpp"

USVTRACK_API_BEGIN
namespace usv {

struct ReferenceFactory {
  std::string name;     // the value of reference.type
  std::string summary;  // one line
  std::vector<ParameterSpec> parameters;  // keys relative to [reference], distinct across types
  // May throw std::invalid_argument for values that are fine one by one but not together.
  std::function<std::unique_ptr<Reference>(const ParameterView&)> create;
};

// All in [reference], picked by reference.type.
using ReferenceRegistry = Registry<ReferenceFactory>;
template <>
ReferenceRegistry& ReferenceRegistry::instance();

// Creates the reference registered as `type` from checked values ("reference.key"). A
// std::invalid_argument of its constructor becomes a ConfigError naming the type.
std::unique_ptr<Reference> make_reference(const std::string& type, const ParameterValues& values);

// A reference whose parameters are the struct P (core/parameter_struct.hpp): make(p) returns it.
template <class P, class Make>
ReferenceFactory reference_factory(std::string name, std::string summary, Make make) {
  ReferenceFactory f;
  f.name = std::move(name);
  f.summary = std::move(summary);
  f.parameters = parameter_specs<P>();
  f.create = [make](const ParameterView& view) -> std::unique_ptr<Reference> { return make(read_parameters<P>(view)); };
  return f;
}

}  // namespace usv
USVTRACK_API_END

USVTRACK_DEFINE_PLUGIN_ENTRY(usvtrack_plugin_references, ::usv::ReferenceFactory)

#define USVTRACK_REGISTER_REFERENCE(factory_function) \
  USVTRACK_REGISTER_FACTORY(::usv::ReferenceFactory, factory_function)
