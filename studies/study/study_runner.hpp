#pragma once
// Runs the closed-loop simulations of one study. Every run gets its own Scenario (nothing is
// shared between threads but the read-only registries), runs on a worker of parallel_for,
// and reports into its own slot, so results come out in run order whatever --jobs is.
// A run that fails (solver failure, or an exception while building or running it) is
// recorded with its reason; the other runs go on.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "studies/run.hpp"
#include "studies/study/progress.hpp"

namespace usv {

struct StudyRunSpec {
  std::string label;                                            // "pt-ntsmc", "case 3", "17"
  std::vector<std::pair<std::string, std::string>> parameters;  // the grid point, reported as columns
  std::vector<std::string> overrides;                           // "key=value" on top of the study's own
  std::string subdir;                                           // relative to the study folder; empty: no files
};

struct StudyRunResult {
  std::string status = "not run";  // "completed" or "failed"
  std::string reason;              // why a run failed
  std::string controller;
  RunMetrics metrics;
  double t_final = 0.0;
  long steps = 0;
  long rhs_evals = 0;
  double wall_s = 0.0;  // kept apart from the deterministic outputs (timings.csv)
};

struct StudyOptions {
  unsigned jobs = 0;  // 0: every core
  ProgressMode progress;
  std::string label = "study";  // names the progress line
  std::string kind;             // names the study in its journal (empty: the label)
  bool resume = false;          // --resume: keep the runs out_dir/journal records, run the others
};

// Resolves every run's values first (config file, base overrides, the run's overrides); a
// bad value throws ConfigError before anything runs. Run folders are created under out_dir.
// Each finished run is appended to out_dir/journal (studies/study/study_journal.hpp) as it
// finishes. With options.resume, the runs the journal there records are taken from it (a
// journal of another study throws JournalMismatch), the folders of the others are emptied,
// and only those run. After SIGINT/SIGTERM (studies/study/interrupt.hpp) no new run starts;
// once the runs in flight are journaled, StudyInterrupted is thrown.
std::vector<StudyRunResult> execute_study(const std::string& config_path, const std::vector<std::string>& base_overrides,
                                          const std::vector<StudyRunSpec>& runs, const std::string& out_dir,
                                          const StudyOptions& options);

std::size_t count_failed(const std::vector<StudyRunResult>& results);

}  // namespace usv
