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

namespace usv {

struct RunSummary {
  std::string folder;  // relative to the sweep folder
  std::string controller;
  RunStatus status = RunStatus::not_run;
  std::string initial_eta;  // the scenario's initial.eta, as written
  double duration = 0.0;
  std::optional<double> convergence_time_overall;
  std::optional<bool> converged_within_T;  // empty: the run cannot tell (studies/execution/result_fields.hpp)
  std::optional<double> predefined_time;  // T
  std::optional<double> settling_time;    // T_c, when the controller reports it
};

// Reads a summary.json (metrics.convergence_time_overall, metrics.predefined_time, ...).
RunSummary read_run_summary(const std::string& path, const std::string& folder);
// Every summary.json below dir (not dir's own), sorted by folder. Throws ConfigError when
// dir is not a folder or holds none.
std::vector<RunSummary> read_run_summaries(const std::string& dir);

// convergence_time_overall <= T for every run (runs without a T are skipped and counted).
ClaimResult evaluate_predefined_time_property(const std::vector<RunSummary>& runs);

}  // namespace usv
