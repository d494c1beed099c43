#pragma once
// The signals of a run by name, as timeseries.csv has them: the columns, their units, a row from
// one sample, and an observer that keeps every row in memory (for verify's claims over a run's
// signals; studies/claims/claim_formula.hpp). timeseries.csv's writer takes its header and rows
// from here too, so the names a claim may use are the file's columns.
#include <string>
#include <vector>

#include "usvtrack/core/closed_loop.hpp"
#include "usvtrack/integrators/simulator.hpp"
#include "usvtrack/studies/setup/scenario.hpp"

namespace usv {

struct SignalColumn {
  std::string name;
  std::string unit;  // "" when not known (a user's state or signal)
};

// t, x, y, psi, x_d, ..., e_x, ..., u, v, r, x_dot, ..., tau_cmd_X, ..., tau_X, ..., d_X, ..., s_x, ...,
// state_<name> (the controller's states), ctrl_<name> (its signals), dist_<name> (the disturbance's),
// act_<name> (the actuator's: each thruster's force and angle).
std::vector<SignalColumn> timeseries_columns(const Scenario& scenario);

// One row of those columns (t first).
void timeseries_row(const LoopSample& s, const double* controller_state, std::size_t controller_states,
                    const std::vector<double>& controller_signals, const std::vector<double>& disturbance_signals,
                    std::vector<double>& row);
// The columns after those, when the law reads something other than the true state: what it reads
// (sensed_*), its error (sense_error_* = sensed - true) and the estimator's states (est_*); nothing otherwise.
void sensing_row(const ClosedLoop& loop, const LoopSample& s, const double* y, std::vector<double>& row);
// The actuator's signals at the sample (its act_ columns, last in the row) appended to row; signals is
// scratch of their count.
void append_actuator_signals(const Scenario& scenario, const LoopSample& s, const double* y,
                             std::vector<double>& signals, std::vector<double>& row);

// Keeps the row of every output sample, re-evaluated through the closed loop as timeseries.csv's are.
// A user part that fails at a sample stops the run (the run's own writer reports why).
class SignalRecorder final : public SimulationObserver {
 public:
  explicit SignalRecorder(const Scenario& scenario);
  void on_sample(double t, const double* y) override;
  bool stop_requested() const override { return failed_; }

  const std::vector<SignalColumn>& columns() const { return columns_; }
  // column-major: values()[c][k] is column c at sample k
  const std::vector<std::vector<double>>& values() const { return values_; }

 private:
  const Scenario& scenario_;
  std::vector<SignalColumn> columns_;
  std::vector<std::vector<double>> values_;
  std::vector<double> ydot_, controller_signals_, disturbance_signals_, actuator_signals_, row_;
  bool failed_ = false;
};

}  // namespace usv
