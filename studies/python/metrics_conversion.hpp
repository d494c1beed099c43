#pragma once
// A run's metrics as a Python dict, walked from the one list of result fields
// (studies/records/result_fields.hpp) as summary.json's "metrics" is: the same keys, a
// 3-component field as a list of three, an empty value as None; the doubles themselves, not text.
// And how a run failed, as summary.json's "failure".
#include <pybind11/pybind11.h>

#include "usvtrack/studies/execution/run.hpp"

namespace usv::python {

pybind11::dict metrics_dict(const RunMetrics& metrics);

// The solver's failure (t, flag, code, message), or None for a run that completed.
pybind11::object failure_dict(const SimulationResult& simulation);

}  // namespace usv::python
