#pragma once
// One closed-loop run of a scenario: integrate, stream the time series, collect events and
// the metrics of Tables 2-5, and write summary.json.
#include <array>
#include <optional>
#include <ostream>
#include <string>

#include "integrators/simulator.hpp"
#include "studies/scenario.hpp"

namespace usv {

struct RunMetrics {
  Vec3 iae = Vec3::Zero();     // int_0^t_end |eta_e| dt, integrated by CVODE with the state
  Vec3 itae = Vec3::Zero();    // int_0^t_end t |eta_e| dt
  Vec3 control_energy = Vec3::Zero();  // int tau_applied,i^2 dt
  std::array<std::optional<double>, 3> convergence_time;  // per DOF; empty: not converged
  std::optional<double> convergence_time_overall;
  std::array<int, 3> tolerance_crossings{0, 0, 0};
  double duration = 0.0;       // the simulated time these integrals cover
  double tolerance = 0.0;
  std::optional<double> predefined_time;  // the controller's T, when it has one
  // Evaluated on the output grid (simulation.output_interval), from the applied tau:
  Vec3 peak_tau = Vec3::Zero();          // max |tau_i| over the samples
  Vec3 tau_total_variation = Vec3::Zero();  // sum |tau_i(t_k+1) - tau_i(t_k)| over the samples
  Vec3 chattering_index = Vec3::Zero();  // total variation per second of simulated time
  std::size_t samples = 0;               // output samples these three were taken from
};

struct RunRecord {
  std::string status;  // "completed" or "failed"
  std::string failure_reason;  // empty when completed: the solver's flag and message
  SimulationResult simulation;
  RunMetrics metrics;
};

// Runs the scenario. With a non-empty out_dir (which must exist), writes timeseries.csv
// (when output.timeseries is on) and summary.json there, each through a temporary file
// renamed into place.
RunRecord execute_run(const Scenario& scenario, const std::string& out_dir = "");

void write_summary_json(std::ostream& out, const Scenario& scenario, const RunRecord& record);

// Writes text to path through path + ".tmp" and a rename, so readers never see half a file.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace usv
