#pragma once
// Claims across runs (the predefined-time property of Theorem 2): in a sweep over initial
// states (or over T), every run's tracking errors settle before its own predefined time T,
// whatever the initial state. Works from the runs' summary.json files alone, so it applies
// to any folder of run sub-folders (a sweep, or runs made one by one).
#include <optional>
#include <string>
#include <vector>

#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/claims/claims.hpp"
#include "usvtrack/studies/storage/finished_folder.hpp"

namespace usv {

struct RunSummary {
  std::string folder;  // relative to the sweep folder
  std::string controller;
  RunStatus status = RunStatus::not_run;
  std::string initial_eta;  // the scenario's initial.eta, as written
  double duration = 0.0;
  std::optional<double> convergence_time_overall;
  std::optional<bool> converged_within_T;  // empty: the run cannot tell (studies/records/result_fields.hpp)
  std::optional<double> predefined_time;  // T
  std::optional<double> settling_time;    // T_c, when the controller reports it
  bool has_summary = true;  // false: a study's run that failed before writing its summary.json
  std::string reason;       // why it failed, when it did
};

// Reads a summary.json (metrics.convergence_time_overall, metrics.predefined_time, ...).
RunSummary read_run_summary(const std::string& path, const std::string& folder);
// The runs of a finished folder (studies/storage/finished_folder.hpp, opened with its runs): a
// study's in run order as its study.json lists them, else every run folder below it, by name.
// A study's run that failed before writing its summary.json is taken from study.json (status
// failed, its reason). Throws ConfigError when the folder is a single run's or holds none.
std::vector<RunSummary> read_run_summaries(const FinishedFolder& folder);
// The same for dir, opened for reading first: refused while it is being written or unfinished.
std::vector<RunSummary> read_run_summaries(const std::string& dir);

// t_s <= T for every run that has a T (runs without one are skipped and counted). Violated when a
// run settled after its T or did not settle although it was outside its band after T; then the
// margin is the most negative T - t_s when every violating run settled, and unknown (NaN) when one
// did not, since by how much its t_s exceeds T is not known: a run that did not settle has no
// margin, never an infinite one. Not reached when a run cannot tell (it ended before T, was too
// short for the settling hold, or failed before writing its summary); the margin is then unknown
// too, and the tightest settled run is named in the note.
ClaimResult evaluate_predefined_time_property(const std::vector<RunSummary>& runs);

}  // namespace usv
