#pragma once
// Controllers written in Python (docs/PYTHON.md): a usv::Controller whose law is the compute()
// of a Python object, registered in the ControllerRegistry like any other controller, so that
// every driver, config key and output treats it as one. Its compute() takes the GIL for the call
// (a study of it runs on threads, one at a time in Python); nothing else of the run does. A class
// with a compiled law (its attribute compiled: a C function of compiled_law.hpp, a numba cfunc) is
// called through that function instead, without the GIL.
#include <pybind11/pybind11.h>

#include <limits>
#include <string>
#include <vector>

#include "usvtrack/controllers/anti_windup.hpp"
#include "usvtrack/core/actuator.hpp"
#include "usvtrack/core/controller.hpp"

namespace usv::python {

// What compute(input) receives: the measurements of usv::ControlInput, copied, and the nominal
// model and the actuators for the time of the call only (after it, they raise). With the class's
// anti-windup keys (windup non-null), integral_rate() and estimate_rate() apply the scheme of the
// run and keep the largest correction each made in the call, which the framework writes as the
// signals of core/windup_signals.hpp.
struct PythonControlInput {
  double t = 0.0;
  Vec3 eta, nu, eta_dot, eta_d, eta_d_dot, eta_d_ddot;
  std::vector<double> state;
  const VesselModel* nominal = nullptr;
  const ActuatorView* actuator = nullptr;
  const AntiWindupParameters* windup = nullptr;
  double integral_correction = 0.0, estimate_correction = 0.0;
};

// One parameter of a Python controller, as a ParameterSpec relative to its section.
// A real, int or vec3 (each component) may be bounded; a choice lists its values.
struct PythonParameter {
  std::string name, kind, default_value, description, unit;  // kind: real, vec3, int, bool, text, choice
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  bool lower_open = false, upper_open = false;
  std::vector<std::string> choices;
};

// Registers the Python class under name: each scenario that names it makes one instance,
// cls(setup, parameters), whose compute(input) (or the class's compiled law) is the law; windup
// says which of its states take the framework's anti-windup keys. Throws ConfigError for a name
// that is taken or malformed, or a parameter of an unknown kind.
void register_python_controller(const std::string& name, const std::string& summary,
                                const std::vector<PythonParameter>& parameters, pybind11::object cls,
                                const WindupStates& windup);

}  // namespace usv::python
