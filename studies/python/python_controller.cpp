#include "python_controller.hpp"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <cmath>
#include <stdexcept>

#include "typed_parameters.hpp"
#include "usvtrack/core/controller_registry.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/names.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/execution/user_exit.hpp"

namespace py = pybind11;

namespace usv::python {

namespace {

Vec3 vec3_of(const py::handle& value, const char* what) {
  const auto items = py::cast<std::vector<double>>(value);
  if (items.size() != 3) throw std::runtime_error(std::string(what) + " must have 3 components");
  return Vec3(items[0], items[1], items[2]);
}

// A Python error, as text, while the GIL is held, so that the Python error object never leaves
// the GIL. The guard every call into the controller goes through (core/user_code.hpp) names the
// class and the call; the solver records it as the run's failure.
[[noreturn]] void rethrow_as_text(const py::error_already_set& e) { throw std::runtime_error(e.what()); }

class PythonController final : public Controller {
 public:
  PythonController(py::object instance, const ControllerSetup& setup, ParameterReport report)
      : instance_(std::move(instance)), nominal_(setup.nominal), report_(std::move(report)) {
    if (py::hasattr(instance_, "states"))
      for (const auto& n : instance_.attr("states")) state_names_.push_back(py::str(n).cast<std::string>());
    initial_.assign(state_names_.size(), 0.0);
    if (!state_names_.empty() && py::hasattr(instance_, "initial_state")) {
      const auto initial = py::cast<std::vector<double>>(instance_.attr("initial_state")());
      if (initial.size() != state_names_.size())
        throw std::runtime_error("initial_state() gave " + std::to_string(initial.size()) + " values for " +
                                 std::to_string(state_names_.size()) + " states");
      initial_ = initial;
    }
    // claims = {name: formula}: what the law claims of its runs, judged by verify (docs/PYTHON.md).
    if (py::hasattr(instance_, "claims")) {
      const py::object claims = instance_.attr("claims");
      if (!py::isinstance<py::dict>(claims))
        throw std::runtime_error("claims must be a dict {name: formula}, got " +
                                 py::str(py::type::of(claims).attr("__name__")).cast<std::string>());
      for (const auto& [name, formula] : claims.cast<py::dict>())
        claims_.emplace_back(py::str(name).cast<std::string>(), py::str(formula).cast<std::string>());
    }
  }
  ~PythonController() override {
    py::gil_scoped_acquire gil;
    instance_ = py::object();
  }

  std::size_t state_size() const override { return state_names_.size(); }
  std::vector<std::string> state_names() const override { return state_names_; }
  void initial_state(double* state) const override { std::copy(initial_.begin(), initial_.end(), state); }

  void compute(const ControlInput& in, ControlOutput& out) const override {
    py::gil_scoped_acquire gil;
    try {
      py::object input = py::cast(PythonControlInput{in.t, in.eta, in.nu, in.eta_dot, in.ref.position,
                                                     in.ref.velocity, in.ref.acceleration,
                                                     std::vector<double>(in.state, in.state + state_size()),
                                                     &nominal_, &actuator_of(in)});
      const py::object result = instance_.attr("compute")(input);
      auto& held = input.cast<PythonControlInput&>();  // the model and actuators end with the call
      held.nominal = nullptr;
      held.actuator = nullptr;
      read_output(result, out);
    } catch (const py::error_already_set& e) {
      rethrow_as_text(e);
    }
  }

  ParameterReport parameters() const override { return report_; }
  std::vector<std::pair<std::string, std::string>> claims() const override { return claims_; }

 private:
  // tau, or (tau, state_derivative) for a controller with states.
  void read_output(const py::object& result, ControlOutput& out) const {
    const bool pair = py::isinstance<py::tuple>(result) && py::len(result) == 2;
    out.tau = vec3_of(pair ? result[py::int_(0)] : result, "compute()'s tau");
    out.sliding.setZero();
    if (state_size() == 0) return;
    if (!pair) throw std::runtime_error("compute() must return (tau, state_derivative) for a controller with states");
    const auto derivative = py::cast<std::vector<double>>(result[py::int_(1)]);
    if (derivative.size() != state_size())
      throw std::runtime_error("compute()'s state_derivative has " + std::to_string(derivative.size()) +
                               " values for " + std::to_string(state_size()) + " states");
    std::copy(derivative.begin(), derivative.end(), out.state_derivative);
  }

  py::object instance_;
  const VesselModel& nominal_;
  std::vector<std::string> state_names_;
  std::vector<std::pair<std::string, std::string>> claims_;
  std::vector<double> initial_;
  ParameterReport report_;  // its section's values, for summary.json's controller_parameters
};

ParameterSpec unbounded_spec_of(const PythonParameter& p) {
  if (p.kind == "real") return real_param(p.name, p.default_value, p.description, p.unit);
  if (p.kind == "vec3") return vec3_param(p.name, p.default_value, p.description, p.unit);
  if (p.kind == "int") return int_param(p.name, p.default_value, p.description);
  if (p.kind == "bool") return bool_param(p.name, p.default_value, p.description);
  if (p.kind == "text") return text_param(p.name, p.default_value, p.description);
  if (p.kind == "choice") {
    if (p.choices.empty()) throw ConfigError("parameter '" + p.name + "': a choice needs at least one value");
    return choice_param(p.name, p.default_value, p.choices, p.description);
  }
  throw ConfigError("parameter '" + p.name + "' of kind '" + p.kind + "'; allowed: real, vec3, int, bool, text, choice");
}

// The spec with its bounds; the default must lie within them, as every built-in key's does.
ParameterSpec spec_of(const PythonParameter& p) {
  ParameterSpec spec = unbounded_spec_of(p);
  const bool bounded = std::isfinite(p.lower) || std::isfinite(p.upper);
  if (bounded && p.kind != "real" && p.kind != "vec3" && p.kind != "int")
    throw ConfigError("parameter '" + p.name + "' of kind " + p.kind + " has bounds; allowed: bounds on a real, int or vec3");
  if (p.lower > p.upper || (p.lower == p.upper && (p.lower_open || p.upper_open)))
    throw ConfigError("parameter '" + p.name + "': its bounds admit no value (lower " + format_real(p.lower) +
                      ", upper " + format_real(p.upper) + ")");
  if (std::isfinite(p.lower)) above(spec, p.lower, p.lower_open);
  if (std::isfinite(p.upper)) below(spec, p.upper, p.upper_open);
  ParameterSchema schema;
  schema.add(spec);
  try {
    (void)ParameterValues::resolve(schema, {{p.name, p.default_value}});
  } catch (const ConfigError&) {
    throw ConfigError("parameter '" + p.name + "': its default " + p.default_value + " is not allowed (" +
                      spec.allowed() + ")");
  }
  return spec;
}

// The checked values of the controller's section, typed by its keys' kinds (typed_parameters.hpp).
py::dict parameter_values(const std::vector<ParameterSpec>& specs, const ParameterView& view) {
  py::dict out;
  for (const auto& spec : specs) out[py::str(spec.key)] = typed_value(spec, view.values(), view.prefix() + spec.key);
  return out;
}

// The same values for summary.json, as the C++ controllers report theirs.
ParameterReport parameter_report(const std::vector<PythonParameter>& parameters, const ParameterView& view) {
  ParameterReport report;
  for (const auto& p : parameters) {
    ReportValue value{p.name, {}, "", p.description};
    if (p.kind == "real") value.numbers = {view.real(p.name)};
    else if (p.kind == "vec3") {
      const Vec3 v = view.vec3(p.name);
      value.numbers = {v[0], v[1], v[2]};
    } else if (p.kind == "int") value.numbers = {static_cast<double>(view.integer(p.name))};
    else if (p.kind == "bool") value.text = view.boolean(p.name) ? "true" : "false";
    else value.text = view.text(p.name);
    report.push_back(std::move(value));
  }
  return report;
}

py::dict setup_dict(const ControllerSetup& setup) {
  py::dict out;
  out["t0"] = setup.t0;
  out["eta0"] = setup.eta0;
  out["nu0"] = setup.nu0;
  return out;
}

}  // namespace

void register_python_controller(const std::string& name, const std::string& summary,
                                const std::vector<PythonParameter>& parameters, py::object cls) {
  // The name rule of every front end (core/names.hpp): the name is a config section and, in a
  // compare study, a folder; a parameter's name is a key and part of a variant's folder.
  check_name("controller name", name);
  for (const auto& p : parameters) check_name("parameter name", p.name);
  if (ControllerRegistry::instance().find(name))
    throw ConfigError("a controller named '" + name + "' is already registered; allowed: a new name");
  // Its keys live in the section of its name, which must be no other section of the config.
  const ParameterSchema schema = scenario_schema();
  for (const auto& spec : schema.specs())
    if (spec.key.rfind(name + ".", 0) == 0)
      throw ConfigError("a controller cannot be named '" + name + "': it is a section of the config (" + spec.key +
                        "); allowed: a new name");
  ControllerFactory factory;
  factory.name = name;
  factory.summary = summary;
  for (const auto& p : parameters) factory.parameters.push_back(spec_of(p));
  // Faults in the class's code name it (core/user_code.hpp).
  const std::string source = "Python class '" + printable(py::str(cls.attr("__module__")).cast<std::string>()) + "." +
                             printable(py::str(cls.attr("__qualname__")).cast<std::string>()) + "'";
  // The registry lives as long as the process, past the interpreter: the class is kept by a
  // reference it never gives back, so that nothing of Python is released after Python ends.
  PyObject* held = cls.release().ptr();
  factory.create = [held, parameters, specs = factory.parameters](
                       const ControllerSetup& setup, const ParameterView& view) -> std::unique_ptr<Controller> {
    py::gil_scoped_acquire gil;
    try {
      py::object instance = py::reinterpret_borrow<py::object>(held)(setup_dict(setup), parameter_values(specs, view));
      return std::make_unique<PythonController>(std::move(instance), setup, parameter_report(parameters, view));
    } catch (const py::error_already_set& e) {
      // A ValueError (usvtrack.ConfigError is one) from __init__ refuses values that do not go
      // together, as std::invalid_argument does in C++: bad input. Anything else is a fault.
      if (e.matches(PyExc_ValueError)) throw ConfigError(e.what());
      rethrow_as_text(e);
    }
  };
  ControllerRegistry::instance().add(std::move(factory), source);
  watch_user_code_exits();  // a law that ends the process is reported, never taken for success
}

}  // namespace usv::python
