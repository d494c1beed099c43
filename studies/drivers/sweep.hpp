#pragma once
// sweep: one controller over the Cartesian product of grids of config keys. Writes runs.csv
// (one row per run: index, grid values, status, reason, metrics; no timings, so that it is
// the same byte for byte for any --jobs), timings.csv, study.json and runs/NNN/ folders.
#include <string>
#include <vector>

#include "usvtrack/studies/drivers/compare.hpp"
#include "usvtrack/studies/execution/study_runner.hpp"
#include "usvtrack/studies/execution/grid.hpp"

namespace usv {

struct SweepRequest {
  std::string config;
  std::vector<std::string> overrides;
  std::string controller;  // empty: the config's controller.name
  std::vector<GridAxis> axes;
  std::string out_dir;  // must exist
  std::string kind = "sweep";
  StudyOptions options;
};

// Throws ConfigError when a key is both an axis and an override (the command line's --grid and
// --set), before anything is prepared.
void check_sweep_request(const SweepRequest& request);

// Runs the sweep, streaming runs.csv, timings.csv and study.json row by row as the runs come in
// (in run order), so that its memory does not grow with its number of runs; each file appears,
// whole, when the study has finished. `rows`, when given, receives every run as well.
StudyTally run_sweep(const SweepRequest& request, const StudyRowSink& rows = {});

}  // namespace usv
