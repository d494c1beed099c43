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
};

struct RunRecord {
  std::string status;  // "completed" or "failed"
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
