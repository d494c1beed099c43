#include "typed_parameters.hpp"

#include <vector>

#include "usvtrack/core/errors.hpp"

namespace py = pybind11;

namespace usv::python {

namespace {

bool is_instance(const py::handle& value, const char* abstract_type) {
  return py::isinstance(value, py::module_::import("numbers").attr(abstract_type));
}
bool is_bool(const py::handle& value) { return py::isinstance<py::bool_>(value); }
// An int of any kind (numpy's too), not a bool.
bool is_integral(const py::handle& value) { return !is_bool(value) && is_instance(value, "Integral"); }
// An int or a float of any kind, not a bool.
bool is_real(const py::handle& value) { return !is_bool(value) && is_instance(value, "Real"); }

std::string real_text(const py::handle& value) {
  // An integer exactly as written; a float in its shortest exact form.
  if (is_integral(value)) return py::str(py::int_(py::reinterpret_borrow<py::object>(value))).cast<std::string>();
  return format_real(py::float_(py::reinterpret_borrow<py::object>(value)).cast<double>());
}

std::string type_name(const py::handle& value) { return py::type::of(value).attr("__name__").cast<std::string>(); }

// The Python types a key of this kind takes.
std::string python_types(const ParameterSpec& spec) {
  std::string types;
  switch (spec.kind) {
    case ValueKind::real: types = "an int or a float"; break;
    case ValueKind::integer: types = "an int"; break;
    case ValueKind::boolean: types = "a bool"; break;
    case ValueKind::vec3:
      types = spec.one_for_all ? "three ints or floats (a tuple, a list or an array), or one for all three"
                               : "three ints or floats (a tuple, a list or an array)";
      break;
    case ValueKind::choice:
    case ValueKind::text: types = "a str"; break;
  }
  return spec.optional ? types + ", or None to unset it" : types;
}

[[noreturn]] void refuse(const ParameterSpec& spec, const py::handle& value) {
  throw ConfigError("key '" + spec.key + "' = " + printable(py::repr(value).cast<std::string>(), 200) + " is of type " +
                    type_name(value) + "; allowed: " + python_types(spec) + " (" + spec.allowed() + ")");
}

}  // namespace

py::object typed_value(const ParameterSpec& spec, const ParameterValues& values, const std::string& key) {
  if (!values.is_set(key)) return py::none();  // only an optional key is ever unset
  switch (spec.kind) {
    case ValueKind::real: return py::float_(values.real(key));
    case ValueKind::integer: return py::int_(values.integer(key));
    case ValueKind::boolean: return py::bool_(values.boolean(key));
    case ValueKind::vec3: {
      const Vec3 v = values.vec3(key);
      return py::make_tuple(v[0], v[1], v[2]);
    }
    case ValueKind::choice:
    case ValueKind::text: return py::str(values.text(key));
  }
  return py::none();
}

py::dict section_values(const ParameterSchema& schema, const ParameterValues& values, const std::string& section) {
  const std::string prefix = section + ".";
  py::dict out;
  std::vector<std::string> sections;
  for (const auto& spec : schema.specs()) {
    if (spec.key.compare(0, prefix.size(), prefix) == 0)
      out[py::str(spec.key.substr(prefix.size()))] = typed_value(spec, values, spec.key);
    const std::string own = spec.key.substr(0, spec.key.find('.'));
    if (sections.empty() || sections.back() != own) sections.push_back(own);
  }
  if (out.empty()) {
    std::string list;
    for (const auto& s : sections) list += (list.empty() ? "" : ", ") + s;
    throw ConfigError("no config section '" + printable(section) + "'; allowed sections: " + list);
  }
  return out;
}

std::string typed_override_text(const ParameterSpec& spec, const py::handle& value) {
  if (value.is_none()) {
    if (!spec.optional) refuse(spec, value);
    return "";  // unset
  }
  switch (spec.kind) {
    case ValueKind::real:
      if (!is_real(value)) refuse(spec, value);
      return real_text(value);
    case ValueKind::integer:
      if (!is_integral(value)) refuse(spec, value);
      return py::str(py::int_(py::reinterpret_borrow<py::object>(value))).cast<std::string>();
    case ValueKind::boolean:
      if (!is_bool(value)) refuse(spec, value);
      return value.cast<bool>() ? "true" : "false";
    case ValueKind::vec3: {
      if (spec.one_for_all && is_real(value)) return real_text(value);  // one number for all three
      if (py::isinstance<py::str>(value) || !py::hasattr(value, "__iter__")) refuse(spec, value);
      const py::list items = py::module_::import("builtins").attr("list")(value).cast<py::list>();
      if (items.size() != 3) refuse(spec, value);
      std::string text;
      for (const auto& item : items) {
        if (!is_real(item)) refuse(spec, value);
        text += (text.empty() ? "" : ",") + real_text(item);
      }
      return text;
    }
    case ValueKind::choice:
    case ValueKind::text:
      if (!py::isinstance<py::str>(value)) refuse(spec, value);
      return value.cast<std::string>();
  }
  return "";
}

}  // namespace usv::python
