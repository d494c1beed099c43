#include "usvtrack/studies/execution/run_signals.hpp"

#include <array>

#include "usvtrack/core/user_code.hpp"

namespace usv {

std::vector<SignalColumn> timeseries_columns(const Scenario& scenario) {
  std::vector<SignalColumn> out{{"t", "s"}};
  auto three = [&](const std::string& prefix, const std::array<const char*, 3>& names,
                   const std::array<const char*, 3>& units) {
    for (int i = 0; i < 3; ++i) out.push_back({prefix + names[i], units[i]});
  };
  const std::array<const char*, 3> dof{"x", "y", "psi"}, body{"X", "Y", "N"};
  const std::array<const char*, 3> position{"m", "m", "rad"}, speed{"m/s", "m/s", "rad/s"}, force{"N", "N", "N m"};
  three("", dof, position);
  three("", {"x_d", "y_d", "psi_d"}, position);
  three("e_", dof, position);
  three("", {"u", "v", "r"}, speed);
  three("", {"x_dot", "y_dot", "psi_dot"}, speed);
  three("tau_cmd_", body, force);
  three("tau_", body, force);
  three("d_", body, force);
  three("s_", dof, speed);
  for (const auto& n : scenario.controller().state_names()) out.push_back({"state_" + n, ""});
  for (const auto& n : scenario.controller().signal_names()) out.push_back({"ctrl_" + n, ""});
  for (const auto& n : scenario.disturbance().signal_names()) out.push_back({"dist_" + n, ""});
  // What the law reads, when it is not the true state (noise or an estimator), and its error.
  if (scenario.loop().senses()) {
    three("sensed_", dof, position);
    three("sensed_", {"u", "v", "r"}, speed);
    three("sense_error_", dof, position);
    three("sense_error_", {"u", "v", "r"}, speed);
  }
  if (const StateEstimator* e = scenario.estimator())
    for (const auto& n : e->state_names()) out.push_back({"est_" + n, ""});
  for (const auto& n : scenario.actuator().signal_names())
    out.push_back({"act_" + n, n.rfind("angle_", 0) == 0 ? "rad" : "N"});
  return out;
}

void timeseries_row(const LoopSample& s, const double* controller_state, std::size_t controller_states,
                    const std::vector<double>& controller_signals, const std::vector<double>& disturbance_signals,
                    std::vector<double>& row) {
  row.clear();
  row.push_back(s.t);
  for (const Vec3* v : {&s.eta, &s.eta_d, &s.eta_e, &s.nu, &s.eta_dot, &s.tau_commanded, &s.tau_applied,
                        &s.disturbance, &s.sliding})
    row.insert(row.end(), v->data(), v->data() + 3);
  row.insert(row.end(), controller_state, controller_state + controller_states);
  row.insert(row.end(), controller_signals.begin(), controller_signals.end());
  row.insert(row.end(), disturbance_signals.begin(), disturbance_signals.end());
}

void sensing_row(const ClosedLoop& loop, const LoopSample& s, const double* y, std::vector<double>& row) {
  if (loop.senses()) {
    const Vec3 eta_error = s.eta_sensed - s.eta, nu_error = s.nu_sensed - s.nu;
    for (const Vec3* v : {&s.eta_sensed, &s.nu_sensed, &eta_error, &nu_error}) row.insert(row.end(), v->data(), v->data() + 3);
  }
  if (loop.layout().has(loop_state::estimator_state)) {
    const StateBlock& b = loop.layout().block(loop_state::estimator_state);
    row.insert(row.end(), b.in(y), b.in(y) + b.size);
  }
}

void append_actuator_signals(const Scenario& scenario, const LoopSample& s, const double* y,
                             std::vector<double>& signals, std::vector<double>& row) {
  if (signals.empty()) return;
  const StateBlock& block = scenario.loop().layout().block(loop_state::actuator_state);
  scenario.actuator().signals(s.tau_commanded, block.in(y), signals.data());
  row.insert(row.end(), signals.begin(), signals.end());
}

SignalRecorder::SignalRecorder(const Scenario& scenario)
    : scenario_(scenario), columns_(timeseries_columns(scenario)), values_(columns_.size()),
      ydot_(scenario.loop().size()), controller_signals_(scenario.controller().signal_names().size()),
      disturbance_signals_(scenario.disturbance().signal_names().size()),
      actuator_signals_(scenario.actuator().signal_names().size()) {}

void SignalRecorder::on_sample(double t, const double* y) {
  if (failed_) return;
  LoopSample s;
  try {
    scenario_.loop().evaluate(t, y, ydot_.data(), s, controller_signals_.data(), disturbance_signals_.data());
  } catch (const UserCodeError&) {
    failed_ = true;  // the run's own writer saw the same fault at this sample and fails the run with it
    return;
  }
  s.t = t;
  const StateBlock& block = scenario_.loop().layout().block(loop_state::controller_state);
  timeseries_row(s, block.in(y), block.size, controller_signals_, disturbance_signals_, row_);
  sensing_row(scenario_.loop(), s, y, row_);
  append_actuator_signals(scenario_, s, y, actuator_signals_, row_);
  for (std::size_t c = 0; c < values_.size(); ++c) values_[c].push_back(row_[c]);
}

}  // namespace usv
