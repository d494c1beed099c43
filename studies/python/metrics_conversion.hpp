#pragma once
// A run's metrics as a Python dict, walked from the one list of result fields
// (studies/execution/result_fields.hpp) as summary.json's "metrics" is: the same keys, a
// 3-component field as a list of three, an empty value as None; the doubles themselves, not text.
#include <pybind11/pybind11.h>

#include "usvtrack/studies/execution/run.hpp"

namespace usv::python {

pybind11::dict metrics_dict(const RunMetrics& metrics);

}  // namespace usv::python
