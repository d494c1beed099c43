// usvtrack.Controller's compiled side: the input a Python law receives, and its registration in
// the ControllerRegistry (usvtrack/controller.py is the Python side).
#include "bindings.hpp"

#include <limits>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "python_controller.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/vessel.hpp"

namespace py = pybind11;

namespace usv::python {

namespace {

const VesselModel& nominal_of(const PythonControlInput& in) {
  if (!in.nominal) throw ConfigError("ControlInput.nominal() is there only during compute()");
  return *in.nominal;
}
const ActuatorView& actuator_of(const PythonControlInput& in) {
  if (!in.actuator) throw ConfigError("ControlInput.applied() is there only during compute()");
  return *in.actuator;
}

}  // namespace

void bind_controller(py::module_& m) {
  py::class_<PythonControlInput>(m, "ControlInput",
                                 "What a Python controller's compute() receives at time t (arrays of 3: x, y, psi "
                                 "in the earth frame; nu in the body frame).")
      .def_readonly("t", &PythonControlInput::t)
      .def_readonly("eta", &PythonControlInput::eta)
      .def_readonly("nu", &PythonControlInput::nu)
      .def_readonly("eta_dot", &PythonControlInput::eta_dot, "R(psi) nu")
      .def_readonly("eta_d", &PythonControlInput::eta_d, "the reference position")
      .def_readonly("eta_d_dot", &PythonControlInput::eta_d_dot)
      .def_readonly("eta_d_ddot", &PythonControlInput::eta_d_ddot)
      .def_readonly("state", &PythonControlInput::state, "the controller's own states")
      .def(
          "nominal",
          [](const PythonControlInput& in) {
            RigidBodyTerms terms;
            nominal_of(in).evaluate(in.t, in.nu, terms);
            return py::make_tuple(terms.inertia, terms.coriolis, terms.damping);
          },
          "(M, C(nu), D(nu)) of the nominal model at this input, as 3x3 arrays.")
      .def(
          "applied", [](const PythonControlInput& in, const Vec3& tau) -> Vec3 { return actuator_of(in).applied(tau); },
          py::arg("tau"), "What the actuators deliver now for the command tau.");

  py::class_<PythonParameter>(m, "_Parameter")
      .def(py::init([](std::string name, std::string kind, std::string default_value, std::string description,
                       std::string unit, double lower, double upper, bool lower_open, bool upper_open,
                       std::vector<std::string> choices) {
             return PythonParameter{std::move(name), std::move(kind), std::move(default_value), std::move(description),
                                    std::move(unit), lower, upper, lower_open, upper_open, std::move(choices)};
           }),
           py::arg("name"), py::arg("kind"), py::arg("default"), py::arg("description"), py::arg("unit") = "",
           py::arg("lower") = -std::numeric_limits<double>::infinity(),
           py::arg("upper") = std::numeric_limits<double>::infinity(), py::arg("lower_open") = false,
           py::arg("upper_open") = false, py::arg("choices") = std::vector<std::string>{});
  m.def("_register_controller", &register_python_controller, py::arg("name"), py::arg("summary"),
        py::arg("parameters"), py::arg("cls"));
}

}  // namespace usv::python
