#pragma once
// compare: one scenario (same disturbance realization, same initial state) for each of
// several controllers, or variants of one (studies/drivers/controller_variant.hpp). Writes
// metrics.csv (one row per run), table.md (the layout of the paper's Tables 2-5), timings.csv,
// study.json and one run folder per run.
#include <string>
#include <vector>

#include "usvtrack/studies/drivers/controller_variant.hpp"
#include "usvtrack/studies/execution/study_runner.hpp"

namespace usv {

struct CompareRequest {
  std::string config;
  std::vector<std::string> overrides;
  std::vector<std::string> controllers;  // "name" or "name[key=value,...]", each label at most once
  std::string out_dir;                   // must exist
  StudyOptions options;
};

// Parses and checks the list: throws ConfigError for an empty list, a malformed entry, an
// unknown controller or a label given twice.
std::vector<ControllerVariant> check_controller_list(const std::vector<std::string>& controllers);

// Checks the request before anything is prepared: its list (check_controller_list), and that no
// override sets controller.name, which each entry of the list replaces. Throws ConfigError.
void check_compare_request(const CompareRequest& request);

// Throws ConfigError for a bad list or a bad config, before any run.
StudyOutcome run_compare(const CompareRequest& request);

// The tables of table.md for these runs (one row per run, labelled by its spec's label).
std::string compare_tables_markdown(const StudyOutcome& outcome);

// Table cells for a run's settling: the time, or "not settled" when censored; and whether it
// settled within T ("yes", "no", "cannot tell", or "-" without a T).
std::string settling_cell(const RunMetrics& m, int dof);
std::string overall_settling_cell(const RunMetrics& m);
std::string within_T_cell(const RunMetrics& m);

}  // namespace usv
