// usvtrack.Scenario: a scenario from a config file and overrides, loaded and checked by the code
// behind `usvtrack run --config FILE --set key=value`: the same keys, values and messages (an
// override is named "--set KEY" in them, as it is the same thing), and the same refusal of an
// override that acts on nothing.
#include "bindings.hpp"

#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "scenario_spec.hpp"
#include "typed_parameters.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/storage/data_files.hpp"

namespace py = pybind11;

namespace usv::python {

namespace {

// A Python value as the text of a --set value: numbers in their shortest exact form (Python's
// repr), booleans as true/false, a sequence of three as "a,b,c" (initial.eta = -1,-2,-pi/6),
// anything else as str().
std::string override_text(const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value)) return py::repr(value).cast<std::string>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    std::string text;
    for (const auto& item : value) text += (text.empty() ? "" : ",") + override_text(item);
    return text;
  }
  return py::str(value).cast<std::string>();
}

std::vector<std::string> override_items(const py::object& overrides) {
  std::vector<std::string> items;
  if (overrides.is_none()) return items;
  for (const auto& [key, value] : overrides.cast<py::dict>())
    items.push_back(py::str(key).cast<std::string>() + "=" + override_text(value));
  return items;
}

// A path as text: str, pathlib.Path or any os.PathLike, or a bundled config's name, resolved as
// --config resolves it (an empty one refused); None for no config file.
std::string path_text(const py::object& path) {
  if (path.is_none()) return "";
  return config_path_argument(py::module_::import("os").attr("fspath")(path).cast<std::string>());
}

// The checks of `usvtrack run` before anything is written: the values resolved against the
// schema, every override acting on the run, the run's objects buildable (PT-NTSMC's eq. 41 has a
// solution, a wave file reads).
ScenarioSpec checked_spec(std::shared_ptr<const ScenarioSource> source, const std::vector<std::string>& overrides) {
  ScenarioSpec spec{source->path(), overrides, source->resolve(overrides), source};
  refuse_unused_overrides(scenario_schema(), spec.values, overrides, "--set");
  const Scenario built(spec.values);
  return spec;
}

// The scenario with more overrides ("key=value"); a key given again replaces its earlier value (the
// command line refuses a key twice).
ScenarioSpec with_items(const ScenarioSpec& self, const std::vector<std::string>& more) {
  std::vector<std::string> items = self.overrides;
  for (const auto& item : more) {
    const std::string key = override_key(item);
    std::erase_if(items, [&](const std::string& old) { return override_key(old) == key; });
    items.push_back(item);
  }
  py::gil_scoped_release release;
  return checked_spec(self.source, items);  // the config this scenario read, not read again
}

// Keyword values of one section as overrides, each typed by its key's kind in the schema; a name
// the section lacks goes on as given, to be refused as --set refuses it.
std::vector<std::string> typed_items(const std::string& section, const py::kwargs& values) {
  const ParameterSchema schema = scenario_schema();
  std::vector<std::string> items;
  for (const auto& [name, value] : values) {
    const std::string key = section + "." + py::str(name).cast<std::string>();
    const ParameterSpec* spec = schema.find(key);
    if (!spec) {
      items.push_back(key + "=" + override_text(value));
      continue;
    }
    try {
      items.push_back(key + "=" + typed_override_text(*spec, value));
    } catch (const ConfigError& e) {
      throw ConfigError("--set " + key + ": " + e.what());
    }
  }
  return items;
}

}  // namespace

void bind_scenario(py::module_& m) {
  py::class_<ScenarioSpec>(m, "Scenario",
                           "One closed-loop run's values, checked as `usvtrack run` checks them. Build it with "
                           "Scenario.from_config(path, overrides).")
      .def_static(
          "from_config",
          [](const py::object& path, const py::object& overrides) {
            const std::string config = path_text(path);
            const std::vector<std::string> items = override_items(overrides);
            py::gil_scoped_release release;  // a wave file may take a while to read
            return checked_spec(std::make_shared<const ScenarioSource>(config), items);
          },
          py::arg("path") = py::none(), py::arg("overrides") = py::none(),
          "A scenario from a config file (a path, or a bundled config's name such as 'paper-5.1'; None: every "
          "key at its default; an empty path is refused) and overrides {key: value}, as `--config PATH --set "
          "key=value`. Raises ConfigError (a ValueError) naming the key, the value and what is allowed.")
      .def(
          "with_overrides",
          [](const ScenarioSpec& self, const py::object& overrides) { return with_items(self, override_items(overrides)); },
          py::arg("overrides"),
          "This scenario with more overrides {key: value}; a key given again takes the new value. The config is the "
          "one this scenario read (the file is not read again).")
      .def(
          "parameters",
          [](const ScenarioSpec& self, const std::string& section) {
            return section_values(scenario_schema(), self.values, section);
          },
          py::arg("section"),
          "The resolved keys of one config section ('pt-ntsmc', 'solver', a plugin's controller) as {name: value}, "
          "typed by what the schema declares: an integer as int, a real as float, a boolean as bool, a vector as a "
          "tuple of three floats, a choice as its word, text as str, an unset optional as None. Raises ConfigError "
          "for a section without keys.")
      .def(
          "with_parameters",
          [](const ScenarioSpec& self, const std::string& section, const py::kwargs& values) {
            return with_items(self, typed_items(section, values));
          },
          py::arg("section"),
          "This scenario with keys of one section set from typed values, with_parameters('pt-ntsmc', "
          "predefined_time=2.0, switching='sign'): each value must be of its key's kind (an int for an integer, an int "
          "or a float for a real, a bool, three numbers for a vector, a str for a choice or text, None to unset an "
          "optional key), and is then checked as any override is (the config is not read again). Raises "
          "ConfigError naming the key.")
      .def_property_readonly("config_path", [](const ScenarioSpec& self) { return self.config_path; })
      .def_property_readonly("overrides", [](const ScenarioSpec& self) { return self.overrides; },
                             "The overrides as the command line would take them: [\"key=value\", ...].")
      .def_property_readonly("values", [](const ScenarioSpec& self) { return self.values.all(); },
                             "Every key's resolved value as text (what summary.json records under \"scenario\").")
      .def_property_readonly("controller", [](const ScenarioSpec& self) { return self.values.text("controller.name"); })
      .def_property_readonly("config_note", [](const ScenarioSpec& self) { return config_source_note(self.values); },
                             "The command line's note when no config file sets a key (empty otherwise).")
      .def("__repr__", [](const ScenarioSpec& self) {
        std::string text = "usvtrack.Scenario(" + (self.config_path.empty() ? std::string("None") : "'" + self.config_path + "'");
        for (const auto& item : self.overrides) text += ", " + item;
        return text + ")";
      });
}

}  // namespace usv::python
