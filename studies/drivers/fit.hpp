#pragma once
// fit: the keys a paper leaves unstated found by minimising the distance between a run's metrics and
// a published table, on the falsifier's search (falsify.hpp: the same ranges, design, optimisers,
// budget, journal and --resume). The table is a small CSV of rows `metric,dof,value` (iae,x,1.8384);
// each cell is the run's column metric_dof (runs.csv's names: iae_x). The distance is the root mean
// square of the relative residuals (model - published) / published over the cells.
// Writes DIR/search.json, evaluations.csv (its value column `distance`), fit.ini (the best setting as a
// config), fit.json and fit.md (the best fit, the residual of each cell, and each key's profile: the
// distance along its range with the other keys at the best fit, and the values within 10% of the least
// distance: how well the table determines the key), profile.csv.
#include <optional>
#include <string>
#include <vector>

#include "usvtrack/studies/drivers/falsify.hpp"
#include "usvtrack/studies/records/run_metrics.hpp"

namespace usv {

struct FitCell {
  std::string column;  // "iae_x"
  double value = 0.0;  // the published number
};

// Reads the table. Throws ConfigError naming the file and line: no rows, a row that is not
// metric,dof,value, an unknown column (with what is allowed), a value that is not a non-zero number,
// a cell given twice.
std::vector<FitCell> read_fit_table(const std::string& path);

// The number of a run's column ("iae_x", "convergence_time_overall"); empty when the run has none.
std::optional<double> metric_column(const RunMetrics& metrics, const std::string& column);

struct FitRequest {
  FalsifyRequest search;    // config, overrides, ranges, budget, design, seed, jobs, resume (no claim)
  std::string table;
  long profile_points = 7;  // per key, 2 to 101
};

struct FitReport {
  SearchRun search;
  std::vector<FitCell> cells;
  std::vector<double> best_model;  // the best run's value of each cell
  std::string brief;
};

// Throws ConfigError as plan_search and read_fit_table do, before anything is written.
FalsifyPlan plan_fit(const FitRequest& request, std::vector<FitCell>& cells);
FitReport run_fit(const FitRequest& request, const FalsifyPlan& plan, const std::vector<FitCell>& cells,
                  const std::string& out_dir);

}  // namespace usv
