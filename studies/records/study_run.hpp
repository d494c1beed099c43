#pragma once
// One run of a study as the study's parts exchange it: what it is (its label, the grid point it
// reports, the overrides it runs with, its folder) and what it gave. Records shared by the journal,
// the MPI messages, the manifest and the tables, below all of them.
#include <string>
#include <utility>
#include <vector>

#include "usvtrack/studies/records/run_metrics.hpp"

namespace usv {

struct StudyRunSpec {
  std::string label;                                            // "pt-ntsmc", "case 3", "17"
  std::vector<std::pair<std::string, std::string>> parameters;  // the grid point, reported as columns
  std::vector<std::string> overrides;                           // "key=value" on top of the study's own
  // Keys set to integers of a grid's range (a Monte Carlo study's seed), applied after the overrides
  // as those integers (studies/setup/scenario_source.hpp, IntegerSetting).
  std::vector<std::pair<std::string, long>> integers;
  std::string subdir;                                           // relative to the study folder; empty: no files
};

struct StudyRunResult {
  RunStatus status = RunStatus::not_run;
  std::string reason;              // why a run failed
  std::string controller;
  RunMetrics metrics;
  double t_final = 0.0;
  long steps = 0;
  long rhs_evals = 0;
  double wall_s = 0.0;  // kept apart from the deterministic outputs (timings.csv)
};
}  // namespace usv
