// usvtrack.Controller's compiled side: the input a Python law receives, and its registration in
// the ControllerRegistry (usvtrack/controller.py is the Python side).
#include "bindings.hpp"

#include <algorithm>
#include <cmath>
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
  if (!in.actuator) throw ConfigError("ControlInput.applied() and limits() are there only during compute()");
  return *in.actuator;
}
const AntiWindupParameters& windup_of(const PythonControlInput& in) {
  if (!in.windup)
    throw ConfigError("ControlInput's anti-windup calls need the class attribute anti_windup (\"integral\", "
                      "\"estimate\" or both) and are there only during compute()");
  return *in.windup;
}

// dx for a deficit: the law's map, a 3x3 matrix K (dx = K deficit) or a callable deficit -> dx.
Vec3 correction_of(const py::object& map, const Vec3& deficit) {
  if (PyCallable_Check(map.ptr())) return py::cast<Vec3>(map(deficit));
  return py::cast<Mat3>(map) * deficit;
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
          py::arg("tau"), "What the actuators deliver now for the command tau.")
      .def(
          "limits", [](const PythonControlInput& in) -> Vec3 { return actuator_of(in).limits(); },
          "tau_lim per axis X, Y, N (inf on an axis without a limit).")
      .def(
          "saturation_depth",
          [](const PythonControlInput& in, const Vec3& tau) -> Vec3 {
            return saturation_depth(windup_of(in), actuator_of(in), tau);
          },
          py::arg("tau"), "sigma_i per axis for the command tau (controllers/anti_windup.hpp), 0 to 1.")
      .def(
          "effective_integral",
          [](const PythonControlInput& in, const Vec3& state) -> Vec3 { return effective_integral(windup_of(in), state); },
          py::arg("state"), "The integral the law reads: clamped to integral_limit under clamp, else the state.")
      .def(
          "integral_rate",
          [](PythonControlInput& in, const Vec3& tau, const Vec3& state, const Vec3& rate, const py::object& map) -> Vec3 {
            const AntiWindupParameters& p = windup_of(in);
            if (p.scheme == AntiWindupScheme::none) return rate;
            const ActuatorView& actuator = actuator_of(in);
            const Vec3 deficit = actuator.applied(tau) - tau;
            const Vec3 depth = saturation_depth(p, actuator, tau);
            const Vec3 out = integral_rate(p, state, rate, correction_of(map, deficit),
                                           correction_of(map, depth.cwiseProduct(deficit)), depth.maxCoeff());
            in.integral_correction = std::max(in.integral_correction, windup_correction(out, rate));
            return out;
          },
          py::arg("tau"), py::arg("state"), py::arg("rate"), py::arg("correction"),
          "The rate of the integral state under the run's anti-windup scheme: rate is f as written, correction "
          "the law's map from a force deficit (applied - commanded, body frame) to the change of the integral "
          "that removes it, a 3x3 matrix or a callable.")
      .def(
          "estimate_rate",
          [](PythonControlInput& in, double rate, const Vec3& tau) -> double {
            const AntiWindupParameters& p = windup_of(in);
            const double out = estimate_rate(p, rate, saturation_depth(p, actuator_of(in), tau).maxCoeff());
            in.estimate_correction = std::max(in.estimate_correction, std::abs(out - rate));
            return out;
          },
          py::arg("rate"), py::arg("tau"),
          "The rate of an adaptive estimate under adaptation_when_saturated, for the command tau.");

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
  m.def(
      "_register_controller",
      [](const std::string& name, const std::string& summary, const std::vector<PythonParameter>& parameters,
         py::object cls, bool integral, bool estimate) {
        register_python_controller(name, summary, parameters, std::move(cls),
                                   WindupStates{.integral = integral, .estimate = estimate});
      },
      py::arg("name"), py::arg("summary"), py::arg("parameters"), py::arg("cls"), py::arg("integral_windup") = false,
      py::arg("estimate_windup") = false);
}

}  // namespace usv::python
