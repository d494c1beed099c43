#include "metrics_conversion.hpp"

#include <optional>

#include "usvtrack/studies/records/result_fields.hpp"

namespace py = pybind11;

namespace usv::python {

namespace {

template <class T>
py::object scalar_object(const T& value) {
  return py::cast(value);
}
template <class T>
py::object scalar_object(const std::optional<T>& value) {
  return value ? py::cast(*value) : py::none();
}

}  // namespace

py::dict metrics_dict(const RunMetrics& metrics) {
  py::dict out;
  visit_run_metrics(metrics, [&](const FieldInfo& field, const auto& value) {
    if (field.axes == FieldAxes::none) {
      for_each_column(field, value, [&](const Column&, const auto& scalar) { out[field.name] = scalar_object(scalar); });
      return;
    }
    py::list components;
    for_each_column(field, value, [&](const Column&, const auto& scalar) { components.append(scalar_object(scalar)); });
    out[field.name] = components;
  });
  return out;
}

py::object failure_dict(const SimulationResult& simulation) {
  if (!simulation.failure) return py::none();
  const auto& f = *simulation.failure;
  py::dict failure;
  failure["t"] = f.time;
  failure["integrator"] = f.integrator;
  failure["flag"] = f.flag_name;
  failure["code"] = f.code;
  failure["message"] = f.message;
  return failure;
}

}  // namespace usv::python
