#pragma once
// The parts of the Python module usvtrack._core, one file each, added to the module in order by
// module.cpp. Each binds what the executable's commands use, so that Python and the command line
// load, check and run scenarios through the same code.
#include <pybind11/pybind11.h>

namespace usv::python {

void bind_errors(pybind11::module_& m);    // ConfigError (a ValueError), IoError, SolverError
void bind_catalog(pybind11::module_& m);   // controllers(), disturbances(), keys(), load_plugins()
void bind_scenario(pybind11::module_& m);  // Scenario.from_config(path, overrides)
void bind_run(pybind11::module_& m);       // run_scenario(scenario, folder, mode)
void bind_controller(pybind11::module_& m);  // ControlInput, _register_controller (Python controllers)
void bind_studies(pybind11::module_& m);     // run_sweep, run_compare, run_montecarlo, draw_figures
void bind_claims(pybind11::module_& m);      // verify_run, verify_sweep

}  // namespace usv::python
