#include "python_controller.hpp"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "compiled_law.hpp"
#include "python_windup.hpp"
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

std::vector<std::string> names_of(const py::object& items) {
  std::vector<std::string> names;
  for (const auto& n : items) names.push_back(py::str(n).cast<std::string>());
  return names;
}

EventRole role_of(const std::string& word) {
  if (word == role_name(EventRole::none)) return EventRole::none;
  if (word == role_name(EventRole::settling_bound)) return EventRole::settling_bound;
  throw std::runtime_error("time_events(): the role '" + printable(word) + "'; allowed: none, settling_bound");
}

// time_events(): usvtrack.TimeEvent(name, time, role) items, or (name, time[, role]) tuples.
std::vector<TimeEvent> time_events_of(const py::object& items) {
  std::vector<TimeEvent> events;
  for (const auto& item : items) {
    if (py::isinstance<py::tuple>(item)) {
      const auto t = item.cast<py::tuple>();
      if (t.size() != 2 && t.size() != 3)
        throw std::runtime_error("time_events(): a tuple (name, time) or (name, time, role), got " +
                                 std::to_string(t.size()) + " items");
      events.push_back({py::str(t[0]).cast<std::string>(), t[1].cast<double>(),
                        t.size() == 3 ? role_of(py::str(t[2]).cast<std::string>()) : EventRole::none});
    } else {
      events.push_back({py::str(item.attr("name")).cast<std::string>(), item.attr("time").cast<double>(),
                        role_of(py::str(item.attr("role")).cast<std::string>())});
    }
  }
  return events;
}

// What a run of the class needs besides the instance: its anti-windup group and, for a compiled
// law, the function and the section's numbers in the order of compiled_law.hpp.
struct PythonLawSetup {
  WindupStates windup_states;
  AntiWindupParameters windup;
  CompiledLaw compiled = nullptr;
  std::vector<double> compiled_parameters;
};

class PythonController final : public Controller {
 public:
  PythonController(py::object instance, const ControllerSetup& setup, ParameterReport report, PythonLawSetup law)
      : instance_(std::move(instance)), nominal_(setup.nominal), report_(std::move(report)), law_(std::move(law)) {
    if (py::hasattr(instance_, "states")) state_names_ = names_of(instance_.attr("states"));
    initial_.assign(state_names_.size(), 0.0);
    if (!state_names_.empty() && py::hasattr(instance_, "initial_state")) {
      const auto initial = py::cast<std::vector<double>>(instance_.attr("initial_state")());
      if (initial.size() != state_names_.size())
        throw std::runtime_error("initial_state() gave " + std::to_string(initial.size()) + " values for " +
                                 std::to_string(state_names_.size()) + " states");
      initial_ = initial;
    }
    if (py::hasattr(instance_, "signals")) own_signals_ = names_of(instance_.attr("signals"));
    signal_names_ = own_signals_;
    windup_signals_ = windup_signal_names(law_.windup, law_.windup_states);
    for (const auto& n : windup_signals_) signal_names_.push_back(n);
    if (py::hasattr(instance_, "time_events")) time_events_ = time_events_of(instance_.attr("time_events")());
    // claims = {name: formula}: what the law claims of its runs, judged by verify (docs/PYTHON.md).
    if (py::hasattr(instance_, "claims")) {
      const py::object claims = instance_.attr("claims");
      if (!py::isinstance<py::dict>(claims))
        throw std::runtime_error("claims must be a dict {name: formula}, got " +
                                 py::str(py::type::of(claims).attr("__name__")).cast<std::string>());
      for (const auto& [name, formula] : claims.cast<py::dict>())
        claims_.emplace_back(py::str(name).cast<std::string>(), py::str(formula).cast<std::string>());
    }
    scratch_signals_.assign(own_signals_.size(), 0.0);
  }
  ~PythonController() override {
    py::gil_scoped_acquire gil;
    instance_ = py::object();
  }

  std::size_t state_size() const override { return state_names_.size(); }
  std::vector<std::string> state_names() const override { return state_names_; }
  void initial_state(double* state) const override { std::copy(initial_.begin(), initial_.end(), state); }
  std::vector<std::string> signal_names() const override { return signal_names_; }
  std::vector<TimeEvent> time_events() const override { return time_events_; }

  void compute(const ControlInput& in, ControlOutput& out) const override {
    if (law_.compiled) return compute_compiled(in, out);
    py::gil_scoped_acquire gil;
    try {
      py::object input = py::cast(PythonControlInput{in.t, in.eta, in.nu, in.eta_dot, in.ref.position,
                                                     in.ref.velocity, in.ref.acceleration,
                                                     std::vector<double>(in.state, in.state + state_size()),
                                                     &nominal_, &actuator_of(in),
                                                     windup_states_given() ? &law_.windup : nullptr});
      const py::object result = instance_.attr("compute")(input);
      auto& held = input.cast<PythonControlInput&>();  // the model and actuators end with the call
      held.nominal = nullptr;
      held.actuator = nullptr;
      held.windup = nullptr;
      read_output(result, out);
      write_windup_signals(held, out);
    } catch (const py::error_already_set& e) {
      rethrow_as_text(e);
    }
  }

  ParameterReport parameters() const override { return report_; }
  std::vector<std::pair<std::string, std::string>> claims() const override { return claims_; }

 private:
  bool windup_states_given() const { return law_.windup_states.integral || law_.windup_states.estimate; }

  // The compiled law: no Python object is touched, so no GIL is taken.
  void compute_compiled(const ControlInput& in, ControlOutput& out) const {
    double input[compiled_input::size];
    pack_compiled_input(in, nominal_, input);
    double tau[3] = {0.0, 0.0, 0.0};
    double* signals = out.signals ? out.signals : scratch_signals_.data();
    const int status = law_.compiled(input, in.state, law_.compiled_parameters.data(), tau, out.state_derivative,
                                     signals);
    if (status != 0) throw std::runtime_error("the compiled law returned " + std::to_string(status) + ", not 0");
    out.tau = Vec3(tau[0], tau[1], tau[2]);
    out.sliding.setZero();
  }

  // tau; (tau, state_derivative) for a controller with states; or a dict with "tau" and, as the
  // class needs them, "state_derivative", "signals" ({name: value} or a sequence in the order of
  // signals) and "sliding".
  void read_output(const py::object& result, ControlOutput& out) const {
    out.sliding.setZero();
    if (py::isinstance<py::dict>(result)) {
      const auto d = result.cast<py::dict>();
      if (!d.contains("tau")) throw std::runtime_error("compute()'s dict has no 'tau'");
      out.tau = vec3_of(d["tau"], "compute()'s tau");
      if (d.contains("sliding")) out.sliding = vec3_of(d["sliding"], "compute()'s sliding");
      if (state_size() > 0) {
        if (!d.contains("state_derivative"))
          throw std::runtime_error("compute()'s dict has no 'state_derivative' for a controller with states");
        read_state_derivative(d["state_derivative"], out);
      }
      if (!own_signals_.empty()) {
        if (!d.contains("signals"))
          throw std::runtime_error("compute()'s dict has no 'signals' for a controller with signals");
        read_signals(d["signals"], out);
      }
      return;
    }
    if (!own_signals_.empty())
      throw std::runtime_error("compute() must return a dict {'tau': ..., 'signals': ...} for a controller with signals");
    const bool pair = py::isinstance<py::tuple>(result) && py::len(result) == 2;
    out.tau = vec3_of(pair ? result[py::int_(0)] : result, "compute()'s tau");
    if (state_size() == 0) return;
    if (!pair) throw std::runtime_error("compute() must return (tau, state_derivative) for a controller with states");
    read_state_derivative(result[py::int_(1)], out);
  }

  void read_state_derivative(const py::handle& value, ControlOutput& out) const {
    const auto derivative = py::cast<std::vector<double>>(value);
    if (derivative.size() != state_size())
      throw std::runtime_error("compute()'s state_derivative has " + std::to_string(derivative.size()) +
                               " values for " + std::to_string(state_size()) + " states");
    std::copy(derivative.begin(), derivative.end(), out.state_derivative);
  }

  void read_signals(const py::handle& value, ControlOutput& out) const {
    std::vector<double> values;
    if (py::isinstance<py::dict>(value)) {
      const auto d = value.cast<py::dict>();
      for (const auto& name : own_signals_) {
        if (!d.contains(name)) throw std::runtime_error("compute()'s signals have no '" + printable(name) + "'");
        values.push_back(d[py::str(name)].cast<double>());
      }
      if (d.size() != own_signals_.size())
        throw std::runtime_error("compute()'s signals have " + std::to_string(d.size()) + " entries for the " +
                                 std::to_string(own_signals_.size()) + " names of signals");
    } else {
      values = py::cast<std::vector<double>>(value);
      if (values.size() != own_signals_.size())
        throw std::runtime_error("compute()'s signals have " + std::to_string(values.size()) + " values for the " +
                                 std::to_string(own_signals_.size()) + " names of signals");
    }
    if (out.signals) std::copy(values.begin(), values.end(), out.signals);
  }

  // After the law's own signals, what its anti-windup did in this call (windup_signal_names' order).
  void write_windup_signals(const PythonControlInput& held, ControlOutput& out) const {
    if (!out.signals) return;
    std::size_t at = own_signals_.size();
    for (const auto& name : windup_signals_)
      out.signals[at++] = name == windup_signal::integral ? held.integral_correction : held.estimate_correction;
  }

  py::object instance_;
  const VesselModel& nominal_;
  std::vector<std::string> state_names_, own_signals_, windup_signals_, signal_names_;
  std::vector<TimeEvent> time_events_;
  std::vector<std::pair<std::string, std::string>> claims_;
  std::vector<double> initial_;
  ParameterReport report_;  // its section's values, for summary.json's controller_parameters
  PythonLawSetup law_;
  mutable std::vector<double> scratch_signals_;  // a compiled law's signals when the run wants none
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

// The section's numbers for a compiled law, in declaration order (compiled_law.hpp).
std::vector<double> compiled_parameters(const std::vector<PythonParameter>& parameters, const ParameterView& view) {
  std::vector<double> out;
  for (const auto& p : parameters) {
    if (p.kind == "real") out.push_back(view.real(p.name));
    else if (p.kind == "int") out.push_back(static_cast<double>(view.integer(p.name)));
    else if (p.kind == "bool") out.push_back(view.boolean(p.name) ? 1.0 : 0.0);
    else if (p.kind == "vec3") {
      const Vec3 v = view.vec3(p.name);
      out.insert(out.end(), {v[0], v[1], v[2]});
    } else if (p.kind == "choice") {
      const auto at = std::find(p.choices.begin(), p.choices.end(), view.text(p.name));
      out.push_back(static_cast<double>(at - p.choices.begin()));
    }
  }
  return out;
}

// The class's compiled law: its attribute compiled, a numba cfunc (its .address) or an address as
// an int; null when it has none (None).
CompiledLaw compiled_law_of(const py::object& cls) {
  if (!py::hasattr(cls, "compiled")) return nullptr;
  py::object law = cls.attr("compiled");
  if (law.is_none()) return nullptr;
  if (py::hasattr(law, "address")) law = law.attr("address");
  if (!py::isinstance<py::int_>(law) || py::isinstance<py::bool_>(law))
    throw ConfigError("compiled must be a numba cfunc of the signature usvtrack.compiled.signature() (or its "
                      "address as an int), got " + py::str(py::type::of(law).attr("__name__")).cast<std::string>());
  const auto address = law.cast<std::uintptr_t>();
  if (address == 0) throw ConfigError("compiled is the address 0; allowed: a numba cfunc");
  return reinterpret_cast<CompiledLaw>(address);
}

}  // namespace

void register_python_controller(const std::string& name, const std::string& summary,
                                const std::vector<PythonParameter>& parameters, py::object cls,
                                const WindupStates& windup) {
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
  const CompiledLaw compiled = compiled_law_of(cls);
  if (compiled && (windup.integral || windup.estimate))
    throw ConfigError("controller '" + name + "': a compiled law cannot use the anti-windup schemes (they call back "
                      "into the framework); allowed: anti_windup = None with compiled, or an interpreted law");
  ControllerFactory factory;
  factory.name = name;
  factory.summary = summary;
  for (const auto& p : parameters) factory.parameters.push_back(spec_of(p));
  // The framework's anti-windup keys, as a C++ law holding an AntiWindupParameters declares them.
  for (auto& spec : windup_specs(windup)) {
    for (const auto& p : parameters)
      if (p.name == spec.key)
        throw ConfigError("parameter '" + p.name + "' of controller '" + name + "' is a key of its anti-windup "
                          "(controllers/anti_windup.hpp); allowed: another name");
    factory.parameters.push_back(std::move(spec));
  }
  // Faults in the class's code name it (core/user_code.hpp).
  const std::string source = "Python class '" + printable(py::str(cls.attr("__module__")).cast<std::string>()) + "." +
                             printable(py::str(cls.attr("__qualname__")).cast<std::string>()) + "'";
  // The registry lives as long as the process, past the interpreter: the class is kept by a
  // reference it never gives back, so that nothing of Python is released after Python ends
  // (nor, with it, a compiled law's code).
  PyObject* held = cls.release().ptr();
  factory.create = [held, parameters, windup, compiled, specs = factory.parameters](
                       const ControllerSetup& setup, const ParameterView& view) -> std::unique_ptr<Controller> {
    PythonLawSetup law{windup, read_windup(windup, view), compiled, {}};
    if (compiled) law.compiled_parameters = compiled_parameters(parameters, view);
    ParameterReport report = parameter_report(parameters, view);
    for (auto& value : windup_report(windup, law.windup)) report.push_back(std::move(value));
    py::gil_scoped_acquire gil;
    try {
      py::object instance = py::reinterpret_borrow<py::object>(held)(setup_dict(setup), parameter_values(specs, view));
      return std::make_unique<PythonController>(std::move(instance), setup, std::move(report), std::move(law));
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
