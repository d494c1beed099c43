// What `usvtrack list` and `usvtrack keys` print, as Python data: the registered names of each
// kind with their summaries, and every config key of the schema with its default and what is
// allowed. Plugins are loaded through the command line's loader, so their names and keys appear
// here as they do there.
#include "bindings.hpp"

#include <pybind11/stl.h>

#include "usvtrack/core/controller_registry.hpp"
#include "usvtrack/core/disturbance_registry.hpp"
#include "usvtrack/core/reference_registry.hpp"
#include "usvtrack/core/vessel_registry.hpp"
#include "usvtrack/studies/setup/plugin_loader.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/execution/user_exit.hpp"

namespace py = pybind11;

namespace usv::python {

namespace {

// name -> one-line summary, sorted by name as `usvtrack list` prints them.
template <class Factory>
py::dict names_and_summaries(const Registry<Factory>& registry) {
  py::dict out;
  for (const auto& name : registry.names()) out[py::str(name)] = registry.find(name)->summary;
  return out;
}

const char* kind_word(ValueKind kind) {
  switch (kind) {
    case ValueKind::real: return "real";
    case ValueKind::integer: return "integer";
    case ValueKind::boolean: return "boolean";
    case ValueKind::choice: return "choice";
    case ValueKind::vec3: return "vec3";
    case ValueKind::text: return "text";
  }
  return "?";
}

// One key as `usvtrack keys` describes it, with its kind.
py::dict key_record(const ParameterSpec& spec) {
  py::dict record;
  record["key"] = spec.key;
  record["default"] = spec.default_value;
  record["description"] = spec.description;
  record["unit"] = spec.unit;
  record["allowed"] = spec.allowed();
  record["acts_when"] = use_conditions_text(spec);  // empty: always
  record["kind"] = kind_word(spec.kind);             // what Scenario.parameters() gives for it
  record["choices"] = spec.choices;
  record["optional"] = spec.optional;
  return record;
}

}  // namespace

void bind_catalog(py::module_& m) {
  m.def("controllers", [] { return names_and_summaries(ControllerRegistry::instance()); },
        "The registered controllers (name -> summary), as `usvtrack list` prints them.");
  m.def("disturbances", [] { return names_and_summaries(DisturbanceRegistry::instance()); },
        "The registered disturbances (name -> summary).");
  m.def("references", [] { return names_and_summaries(ReferenceRegistry::instance()); },
        "The registered references (name -> summary).");
  m.def("vessel_models", [] { return names_and_summaries(VesselRegistry::instance()); },
        "The registered vessel models (name -> summary).");
  m.def("keys", [] {
        const ParameterSchema schema = scenario_schema();
        py::list out;
        for (const auto& spec : schema.specs()) out.append(key_record(spec));
        return out;
      },
      "Every config key, in the order of `usvtrack keys`: dicts of key, default, description, unit, allowed, "
      "acts_when (the conditions under which the key acts; empty: always), kind (real, integer, boolean, choice, "
      "vec3, text: the Python type Scenario.parameters() gives, float, int, bool, str, tuple, str), choices (the "
      "words of a choice) and optional (the key may be unset: None).");
  m.def("load_plugins",
        [](const std::vector<std::string>& paths) {
          load_plugins(paths);
          watch_user_code_exits();  // a plugin that ends the process is reported (user_exit.hpp)
        },
        py::arg("paths"),
        "Loads plugins as `--plugin PATH` does (docs/PLUGINS.md); a path already loaded is skipped.");
  m.def("loaded_plugins", &loaded_plugins, "The plugin files loaded so far, in load order.");
}

}  // namespace usv::python
