#pragma once
// sweep: one controller over the Cartesian product of grids of config keys. Writes runs.csv
// (one row per run: index, grid values, status, reason, metrics; no timings, so that it is
// the same byte for byte for any --jobs), timings.csv, study.json and runs/NNN/ folders.
#include <string>
#include <vector>

#include "studies/study/compare.hpp"
#include "studies/study/grid.hpp"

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

StudyOutcome run_sweep(const SweepRequest& request);

// The runs of a sweep, in the order of cartesian_product.
std::vector<StudyRunSpec> sweep_runs(const std::vector<GridAxis>& axes);

std::string runs_csv(const std::vector<GridAxis>& axes, const StudyOutcome& outcome);

}  // namespace usv
