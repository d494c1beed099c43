#pragma once
// One closed-loop run of a scenario: integrate, stream the time series, collect events and
// the metrics of Tables 2-5, and write summary.json.
#include <array>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "usvtrack/integrators/simulator.hpp"
#include "usvtrack/studies/records/run_metrics.hpp"
#include "usvtrack/studies/setup/scenario.hpp"

namespace usv {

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
