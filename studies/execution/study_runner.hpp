#pragma once
// Runs the closed-loop simulations of one study. Every run gets its own Scenario (nothing is
// shared between threads but the read-only registries) and runs on a worker of the
// dispatcher; its result is journaled, then reported in run order whatever --jobs is.
// A run that fails (solver failure, or an exception while building or running it) is
// recorded with its reason; the other runs go on.
#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/records/study_run.hpp"
#include "usvtrack/studies/execution/progress.hpp"
#include "usvtrack/studies/execution/run_list.hpp"

namespace usv {


// A requested number of worker threads, checked: 0 (every core) to 4096. Throws ConfigError naming
// it as `what` ("--jobs", "jobs =").
unsigned study_jobs(int requested, const std::string& what);

struct StudyOptions {
  unsigned jobs = 0;  // 0: every core
  ProgressMode progress;
  std::string label = "study";  // names the progress line
  std::string kind;             // names the study in its journal (empty: the label)
  bool resume = false;          // --resume: keep the runs out_dir/journal records, run the others
  std::string axis_origin = "--grid";  // what a grid study's axes are called in messages
};

// Receives the result of every run of a study in run order (0, 1, 2, ...), whatever order
// the runs finish in, so that a study's tables can be streamed to disk as it goes.
using StudyRowSink = std::function<void(std::size_t index, const StudyRunSpec& spec, const StudyRunResult& result)>;

struct StudyTally {
  std::size_t runs = 0;
  std::size_t failed = 0;  // status other than completed
};

struct StudyPlan;  // studies/execution/study_plan.hpp

// Runs the plan's runs from the plan's config (read once, when the plan was made). Checks the study
// first, in a time that does not grow with a grid's number of runs: every run's values (a grid at
// its representative points), every explicit override or grid key acting on some run (why_unused,
// studies/setup/key_use.hpp) and the output against output.max_bytes; a failure throws ConfigError
// before anything runs. Run folders are created under the plan's out_dir.
// Each finished run is appended to out_dir/journal (studies/storage/journal.hpp, its fingerprint
// made from the plan) as it finishes, then handed to `rows` in run order: a run that finishes before
// an earlier one waits (only such runs are held, not the study's results). With options.resume, the
// runs the journal there records are taken from it (a journal of another study throws
// JournalMismatch), the folders of the others are emptied, and only those run. After SIGINT/SIGTERM
// (studies/execution/interrupt.hpp) no new run starts; once the runs in flight are journaled,
// StudyInterrupted is thrown. An exception thrown by `rows` (a table that cannot be written) stops
// the study the same way and is rethrown once the runs in flight are journaled. On an MPI rank
// other than 0 only the runs it is handed run; `rows` is not called there.
StudyTally execute_study(const StudyPlan& plan, const StudyRowSink& rows);
// The checks execute_study makes before anything runs, alone: throws ConfigError as it would;
// returns the fingerprint the study's journal records (studies/storage/journal.hpp).
std::string check_study(const StudyPlan& plan);
// The same for a config given by its path (read once here) and "key=value" overrides.
StudyTally execute_study(const std::string& config_path, const std::vector<std::string>& base_overrides,
                         const StudyRuns& runs, const std::string& out_dir, const StudyOptions& options,
                         const StudyRowSink& rows);

// Every run's spec and result, for studies small enough to hold them (compare, reproduce).
struct StudyOutcome {
  std::vector<StudyRunSpec> runs;
  std::vector<StudyRunResult> results;
};

// A row sink that appends every spec and result to outcome.
StudyRowSink collect_into(StudyOutcome& outcome);

// execute_study of the plan, keeping every spec and result.
StudyOutcome collect_study(const StudyPlan& plan);
// execute_study of these runs, keeping every spec and result.
StudyOutcome collect_study(const std::string& config_path, const std::vector<std::string>& base_overrides,
                           std::vector<StudyRunSpec> runs, const std::string& out_dir, const StudyOptions& options);

std::size_t count_failed(const std::vector<StudyRunResult>& results);

}  // namespace usv
