#include "usvtrack/core/user_parts.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "usvtrack/core/names.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/core/text.hpp"

namespace usv {

namespace {

constexpr double no_time = std::numeric_limits<double>::quiet_NaN();
using Axes = std::array<const char*, 3>;
constexpr Axes body_axes{"X", "Y", "N"};

// "it returned a non-finite tau (X = nan)": the first component that is not finite, by name.
// Called after every call of the right-hand side: name_of is only called for the message.
template <class NameOf>
void check_finite(const UserCodeOrigin& origin, const char* call, double t, const double* values, std::size_t n,
                  const char* what, const NameOf& name_of) {
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(values[i]))
      throw_user_fault(origin, call, t,
                       std::string("it returned a non-finite ") + what + " (" + name_of(i) + " = " + format_real(values[i]) + ")");
}

void check_vec3(const UserCodeOrigin& origin, const char* call, double t, const Vec3& v, const char* what,
                const Axes& axes) {
  check_finite(origin, call, t, v.data(), 3, what, [&](std::size_t i) { return std::string(axes[i]); });
}

void check_matrix(const UserCodeOrigin& origin, const char* call, double t, const Mat3& m, const char* what) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(m(r, c)))
        throw_user_fault(origin, call, t,
                         std::string("it returned a non-finite ") + what + " (entry (" + std::to_string(r) + ", " +
                             std::to_string(c) + ") = " + format_real(m(r, c)) + ")");
}

// Names that become columns of timeseries.csv ("state_<name>", "ctrl_<name>", "dist_<name>"): each
// passes the name rule, none twice.
void check_column_names(const UserCodeOrigin& origin, const char* call, const std::vector<std::string>& names) {
  std::set<std::string> seen;
  for (const auto& name : names) {
    const std::string problem = name_problem(name);
    if (!problem.empty())
      throw_user_fault(origin, call, no_time,
                       "it gave the name '" + printable(name) + "', which is not allowed: " + problem + "; allowed: " +
                           name_rule());
    if (!seen.insert(name).second) throw_user_fault(origin, call, no_time, "it gave the name '" + name + "' twice");
  }
}

// A part is destroyed inside the scope of a call too: destructors are noexcept, so one that throws
// ends in std::terminate and abort, which is then reported as the part's (studies/execution/user_exit.hpp).
template <class Part>
void destroy(const UserCodeOrigin& origin, std::unique_ptr<Part>& part) {
  const detail::UserCallScope scope(origin, "its destructor", no_time);
  part.reset();
}

template <class Part>
std::unique_ptr<Part> created(const UserCodeOrigin& origin, const std::function<std::unique_ptr<Part>()>& create) {
  std::unique_ptr<Part> part = call_user_code(origin, "create()", create, no_time, UserCallKind::creating);
  if (!part) throw_user_fault(origin, "create()", no_time, "it returned no " + origin.kind + " (a null pointer)");
  return part;
}

class UserController final : public Controller {
 public:
  UserController(UserCodeOrigin origin, std::unique_ptr<Controller> law)
      : origin_(std::move(origin)), law_(std::move(law)) {
    const Controller& law_ref = *law_;
    states_ = call_user_code(origin_, "state_size()", [&] { return law_ref.state_size(); });
    state_names_ = call_user_code(origin_, "state_names()", [&] { return law_ref.state_names(); });
    if (state_names_.size() != states_)
      throw_user_fault(origin_, "state_names()", no_time,
                       "it gave " + std::to_string(state_names_.size()) + " names for the " + std::to_string(states_) +
                           " states of state_size(); allowed: one name per state");
    check_column_names(origin_, "state_names()", state_names_);
    initial_.assign(states_, 0.0);
    call_user_code(origin_, "initial_state()", [&] { law_ref.initial_state(initial_.data()); });
    check_finite(origin_, "initial_state()", no_time, initial_.data(), states_, "initial state", [this](std::size_t i) { return state_names_[i]; });
    signal_names_ = call_user_code(origin_, "signal_names()", [&] { return law_ref.signal_names(); });
    check_column_names(origin_, "signal_names()", signal_names_);
    time_events_ = call_user_code(origin_, "time_events()", [&] { return law_ref.time_events(); });
    for (const auto& e : time_events_)
      if (!std::isfinite(e.time))
        throw_user_fault(origin_, "time_events()", no_time,
                         "it gave the time event '" + printable(e.name) + "' at t = " + format_real(e.time) +
                             "; allowed: a finite time");
    if (std::count_if(time_events_.begin(), time_events_.end(),
                      [](const TimeEvent& e) { return e.role == EventRole::settling_bound; }) > 1)
      throw_user_fault(origin_, "time_events()", no_time,
                       "it gave more than one time event with the role settling_bound; allowed: at most one");
    parameters_ = call_user_code(origin_, "parameters()", [&] { return law_ref.parameters(); });
    claims_ = call_user_code(origin_, "claims()", [&] { return law_ref.claims(); });
    for (const auto& [name, formula] : claims_)
      if (!name_problem(name).empty())
        throw_user_fault(origin_, "claims()", no_time,
                         "it gave the claim name '" + printable(name) + "': " + name_problem(name) +
                             "; allowed: " + name_rule());
  }

  ~UserController() override { destroy(origin_, law_); }

  std::size_t state_size() const override { return states_; }
  std::vector<std::string> state_names() const override { return state_names_; }
  void initial_state(double* state) const override { std::copy(initial_.begin(), initial_.end(), state); }

  void compute(const ControlInput& in, ControlOutput& out) const override {
    call_user_code(origin_, "compute()", [&] { law_->compute(in, out); }, in.t);
    check_vec3(origin_, "compute()", in.t, out.tau, "tau", body_axes);
    check_vec3(origin_, "compute()", in.t, out.sliding, "sliding variable", {"s_x", "s_y", "s_psi"});
    check_finite(origin_, "compute()", in.t, out.state_derivative, states_, "state derivative", [this](std::size_t i) { return state_names_[i]; });
    if (out.signals)
      check_finite(origin_, "compute()", in.t, out.signals, signal_names_.size(), "signal",
                   [&](std::size_t i) { return signal_names_[i]; });
  }

  std::vector<std::string> signal_names() const override { return signal_names_; }
  std::vector<TimeEvent> time_events() const override { return time_events_; }
  ParameterReport parameters() const override { return parameters_; }
  std::vector<std::pair<std::string, std::string>> claims() const override { return claims_; }

  const Controller& law() const { return *law_; }
  const UserCodeOrigin& origin() const { return origin_; }

 private:
  UserCodeOrigin origin_;
  std::unique_ptr<Controller> law_;
  std::size_t states_ = 0;
  std::vector<std::string> state_names_, signal_names_;
  std::vector<double> initial_;
  std::vector<TimeEvent> time_events_;
  ParameterReport parameters_;
  std::vector<std::pair<std::string, std::string>> claims_;
};

class UserDisturbance final : public Disturbance {
 public:
  UserDisturbance(UserCodeOrigin origin, std::unique_ptr<Disturbance> load)
      : origin_(std::move(origin)), load_(std::move(load)) {
    signal_names_ = call_user_code(origin_, "signal_names()", [&] { return load_->signal_names(); });
    check_column_names(origin_, "signal_names()", signal_names_);
  }

  ~UserDisturbance() override { destroy(origin_, load_); }

  Vec3 force(double t, const Vec3& eta, const Vec3& nu) const override {
    const Vec3 d = call_user_code(origin_, "force()", [&] { return load_->force(t, eta, nu); }, t);
    check_vec3(origin_, "force()", t, d, "load", body_axes);
    return d;
  }
  std::vector<std::string> signal_names() const override { return signal_names_; }
  void signals(double t, const Vec3& eta, const Vec3& nu, double* out) const override {
    call_user_code(origin_, "signals()", [&] { load_->signals(t, eta, nu, out); }, t);
    check_finite(origin_, "signals()", t, out, signal_names_.size(), "signal",
                 [&](std::size_t i) { return signal_names_[i]; });
  }

 private:
  UserCodeOrigin origin_;
  std::unique_ptr<Disturbance> load_;
  std::vector<std::string> signal_names_;
};

class UserReference final : public Reference {
 public:
  UserReference(UserCodeOrigin origin, std::unique_ptr<Reference> path)
      : origin_(std::move(origin)), path_(std::move(path)) {}
  ~UserReference() override { destroy(origin_, path_); }

  ReferenceSample at(double t) const override {
    const ReferenceSample s = call_user_code(origin_, "at()", [&] { return path_->at(t); }, t);
    check_vec3(origin_, "at()", t, s.position, "position", {"x_d", "y_d", "psi_d"});
    check_vec3(origin_, "at()", t, s.velocity, "velocity", {"x_d_dot", "y_d_dot", "psi_d_dot"});
    check_vec3(origin_, "at()", t, s.acceleration, "acceleration", {"x_d_ddot", "y_d_ddot", "psi_d_ddot"});
    return s;
  }

 private:
  UserCodeOrigin origin_;
  std::unique_ptr<Reference> path_;
};

class UserVesselModel final : public VesselModel {
 public:
  // call: "evaluate() of the plant" or "... of the nominal model", the two models of one factory.
  UserVesselModel(UserCodeOrigin origin, std::unique_ptr<VesselModel> model, const char* call)
      : origin_(std::move(origin)), model_(std::move(model)), call_(call) {}
  ~UserVesselModel() override { destroy(origin_, model_); }

  void evaluate(double t, const Vec3& nu, RigidBodyTerms& out) const override {
    call_user_code(origin_, call_, [&] { model_->evaluate(t, nu, out); }, t);
    check_matrix(origin_, call_, t, out.inertia, "inertia M");
    check_matrix(origin_, call_, t, out.coriolis, "Coriolis matrix C(nu)");
    check_matrix(origin_, call_, t, out.damping, "damping D(nu)");
  }

 private:
  UserCodeOrigin origin_;
  std::unique_ptr<VesselModel> model_;
  const char* call_;
};

}  // namespace

const Controller& law_behind(const Controller& controller) {
  const auto* user = dynamic_cast<const UserController*>(&controller);
  return user ? user->law() : controller;
}

const UserCodeOrigin* user_origin_of(const Controller& controller) {
  const auto* user = dynamic_cast<const UserController*>(&controller);
  return user ? &user->origin() : nullptr;
}

std::unique_ptr<Controller> make_user_controller(const UserCodeOrigin& origin,
                                                 const std::function<std::unique_ptr<Controller>()>& create) {
  return std::make_unique<UserController>(origin, created(origin, create));
}

std::unique_ptr<Disturbance> make_user_disturbance(const UserCodeOrigin& origin,
                                                   const std::function<std::unique_ptr<Disturbance>()>& create) {
  return std::make_unique<UserDisturbance>(origin, created(origin, create));
}

std::unique_ptr<Reference> make_user_reference(const UserCodeOrigin& origin,
                                               const std::function<std::unique_ptr<Reference>()>& create) {
  return std::make_unique<UserReference>(origin, created(origin, create));
}

VesselModels make_user_vessel(const UserCodeOrigin& origin, const std::function<VesselModels()>& create) {
  VesselModels made = call_user_code(origin, "create()", create, no_time, UserCallKind::creating);
  if (!made.plant || !made.nominal)
    throw_user_fault(origin, "create()", no_time,
                     std::string("it returned no ") + (made.plant ? "nominal model" : "plant") +
                         " (a null pointer); a vessel factory returns both");
  VesselModels guarded;
  guarded.plant = std::make_unique<UserVesselModel>(origin, std::move(made.plant), "evaluate() of the plant");
  guarded.nominal = std::make_unique<UserVesselModel>(origin, std::move(made.nominal), "evaluate() of the nominal model");
  return guarded;
}

}  // namespace usv
