#pragma once
// Parameters as Python values, by the kind the schema declares for each key (a component's struct:
// core/parameter_struct.hpp): an integer as int, a real as float, a boolean as bool, a vector as a
// tuple of three floats, a choice as its word, text as str, an unset optional as None. And back: a
// Python value for a key as the text of an override, its type checked against the key's kind before
// the value is checked as every value is (ParameterValues::resolve: range, choices).
#include <pybind11/pybind11.h>

#include <string>

#include "usvtrack/core/parameters.hpp"

namespace usv::python {

// The value of `key` (spec's kind) in values.
pybind11::object typed_value(const ParameterSpec& spec, const ParameterValues& values, const std::string& key);

// The keys of one section ("pt-ntsmc") of a schema, by name relative to it, as typed values.
// Throws ConfigError for a section without keys, naming the sections there are.
pybind11::dict section_values(const ParameterSchema& schema, const ParameterValues& values, const std::string& section);

// value as the text of an override of spec.key. Throws ConfigError naming the key, the Python type
// given and the ones allowed when the type does not fit the kind (a float for an integer key, a str
// for a real, None for a key that cannot be unset).
std::string typed_override_text(const ParameterSpec& spec, const pybind11::handle& value);

}  // namespace usv::python
