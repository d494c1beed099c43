#pragma once
// compare: one scenario (same disturbance realization, same initial state) for each of
// several controllers. Writes metrics.csv (one row per controller), table.md (the layout of
// the paper's Tables 2-5), timings.csv, study.json and one run folder per controller.
#include <string>
#include <vector>

#include "studies/study/study_runner.hpp"

namespace usv {

struct CompareRequest {
  std::string config;
  std::vector<std::string> overrides;
  std::vector<std::string> controllers;  // registered names, each at most once
  std::string out_dir;                   // must exist
  StudyOptions options;
};

// Throws ConfigError for an empty list or an unknown or repeated controller.
void check_controller_list(const std::vector<std::string>& controllers);

// Throws ConfigError for an unknown or repeated controller or a bad config, before any run.
StudyOutcome run_compare(const CompareRequest& request);

// The tables of table.md for these runs (one per controller, in order).
std::string compare_tables_markdown(const std::vector<StudyRunResult>& results);

}  // namespace usv
