#pragma once
// One closed-loop run of a scenario: integrate, stream the time series, collect events and
// the metrics of Tables 2-5, and write summary.json.
#include <array>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "usvtrack/integrators/simulator.hpp"
#include "usvtrack/studies/setup/scenario.hpp"

namespace usv {

// The numbers of one run. Every field is listed, with its unit and meaning, by
// visit_run_metrics (studies/execution/result_fields.hpp), which the journal, the MPI messages, runs.csv,
// the statistics and summary.json all read; docs/OUTPUTS.md documents them.
struct RunMetrics {
  double duration = 0.0;       // the simulated time these integrals cover
  Vec3 iae = Vec3::Zero();     // int_0^t_end |eta_e| dt, integrated by CVODE with the state
  Vec3 itae = Vec3::Zero();    // int_0^t_end t |eta_e| dt
  Vec3 control_energy = Vec3::Zero();  // int tau_applied,i^2 dt
  // Settling (core/settling.hpp): the band, the hold time and, per DOF, what the errors did.
  double tolerance = 0.0;
  double settling_hold = 0.0;
  std::array<std::optional<double>, 3> convergence_time;  // t_s per DOF; empty: censored
  std::array<bool, 3> censored{true, true, true};
  std::array<std::optional<double>, 3> first_entry;
  std::array<int, 3> tolerance_crossings{0, 0, 0};
  std::optional<double> convergence_time_overall;
  bool converged = false;                    // all three DOFs settled
  std::optional<bool> converged_within_T;    // empty: no T, or the run cannot tell
  std::optional<double> predefined_time;     // the controller's T, when it has one
  std::optional<double> steady_state_start;  // where the after-T window starts
  std::array<std::optional<double>, 3> fraction_in_band_after_T;
  std::array<std::optional<double>, 3> sup_abs_error_after_T;
  // Evaluated on the output grid (simulation.output_interval):
  Vec3 peak_tau = Vec3::Zero();             // max |tau_applied,i| over the samples
  Vec3 peak_tau_commanded = Vec3::Zero();   // max |tau_commanded,i| over the samples
  Vec3 tau_total_variation = Vec3::Zero();  // sum |tau_i(t_k+1) - tau_i(t_k)| over the samples
  Vec3 chattering_index = Vec3::Zero();     // total variation per second of simulated time
  std::array<std::optional<double>, 3> saturated_fraction;  // of the samples with |tau_cmd,i| > tau_lim,i
  std::size_t samples = 0;                  // output samples these were taken from
};

// The columns of the metrics that are not finite numbers ("iae_x, itae_x"); empty when all are.
// A run with any is never reported completed.
std::string non_finite_metrics(const RunMetrics& metrics);

// How a run ended: completed (to t_end), failed (the solver, or an error where it started, stopped
// it; the reason says why), interrupted (stopped by a signal: nothing written), not run (a
// study's run it never started) or not written (the system failed it: its folder or files could
// not be written, a full disk, a folder that went away; never journaled, so --resume runs it again).
enum class RunStatus { not_run, completed, failed, interrupted, not_written };
// "not run", "completed", "failed", "interrupted", "not written": the words of summary.json, runs.csv
// and the journal.
const char* to_string(RunStatus status);
// The status a word names; nullopt for any other text.
std::optional<RunStatus> run_status_named(const std::string& word);

struct RunRecord {
  RunStatus status = RunStatus::not_run;
  std::string failure_reason;  // empty when completed: the solver's flag and message
  SimulationResult simulation;
  RunMetrics metrics;
  std::optional<Vec3> final_reference;  // eta_d where the run ended; empty when the reference failed there
};

// Runs the scenario. With a non-empty out_dir (which must exist), writes timeseries.csv
// (when output.timeseries is on) and summary.json there, each through a temporary file
// renamed into place.
struct RunOptions {
  // Stop at the next step after SIGINT or SIGTERM (studies/execution/interrupt.hpp): the run is
  // "interrupted" and writes nothing, its temporary files removed. A study's runs do not: the
  // runs in flight finish and are journaled.
  bool stop_on_interrupt = false;
  // Observers of the caller (a claim check, a work-precision study) that see every sample and
  // event of the run after its own recording, so that they measure the very run whose metrics,
  // settling and failure handling the record holds. Not owned; none may be null.
  SimulationObservers observers;
};

RunRecord execute_run(const Scenario& scenario, const std::string& out_dir = "", const RunOptions& options = {});

// An estimate of what a run or a study writes, by file, from the values alone (output rows times
// columns at about 20 bytes a number), so that output.max_bytes is checked before anything is written.
struct OutputEstimate {
  double summaries = 0.0;   // summary.json of each run
  double timeseries = 0.0;  // timeseries.csv
  double errors = 0.0;      // errors.csv
  double tables = 0.0;      // a study's rows of runs.csv, timings.csv, study.json and the journal
  double wave_file = 0.0;   // the CSV of `usvtrack waves --export`
  double total() const { return summaries + timeseries + errors + tables + wave_file; }
  void add(const OutputEstimate& other, double times = 1.0);
};
OutputEstimate estimated_run_output(const ParameterValues& values);
// Throws ConfigError when the estimate exceeds output.max_bytes, saying the size by file and how to
// proceed. `what` names the run or the study ("the run", "the study of 12 runs").
void check_output_size(const ParameterValues& values, const OutputEstimate& estimate, const std::string& what);

void write_summary_json(std::ostream& out, const Scenario& scenario, const RunRecord& record);

// The keys whose value names an input file the run reads (the key "file" of the sections in use,
// the disturbance's and the controller's: waves.file), when set. summary.json records each file's
// checksum under "input_files", so that a rerun from the summary sees a changed file.
std::vector<std::string> input_file_keys(const ParameterValues& values);

// Writes text to path through path + ".tmp" and a rename, so readers never see half a file.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace usv
