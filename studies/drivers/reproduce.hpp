#pragma once
// reproduce: every study of the plan (configs/reproduce.ini), one folder each under the
// output directory, the figures drawn by scripts/plot.py, and REPORT.md placing each number
// beside the paper's. A study whose config or controllers are missing is reported as not
// run, with the reason, and the others still run; a compare study runs the controllers it
// has and names the missing ones.
#include <string>
#include <vector>

#include "usvtrack/studies/claims/comparative_claims.hpp"
#include "usvtrack/studies/drivers/compare.hpp"
#include "usvtrack/studies/execution/grid.hpp"
#include "usvtrack/studies/drivers/reproduce_plan.hpp"

namespace usv {

struct ReproduceRequest {
  std::string plan_path;
  std::string out_dir;  // must exist
  std::string plot_script;
  bool figures = true;
  StudyOptions options;
};

struct StudyReport {
  const PlannedStudy* plan = nullptr;
  bool ran = false;
  std::string not_run_reason;                    // when !ran
  std::vector<std::string> missing_controllers;  // compare: named in the plan, not registered
  StudyOutcome outcome;
  std::vector<GridAxis> axes;  // sweep
  bool figures_drawn = false;
  std::string figures_note;
  // compare with claims.*: the paper's comparative claims on its sea and over the Monte Carlo of
  // seas run in <study>/seas/.
  std::vector<ReductionClaim> reduction_claims;
  std::size_t seas_runs = 0, seas_failed = 0;
};

struct ReproduceOutcome {
  ReproducePlan plan;
  std::vector<StudyReport> studies;
  std::size_t failed_runs = 0;
  std::size_t not_run = 0;
  bool figure_failure = false;  // figures asked for and not drawn (no plotting tool, or it failed)
  std::string report;           // the text of REPORT.md
};

ReproduceOutcome run_reproduce(const ReproduceRequest& request);

// The relative difference of ours from the paper's, in percent, as text ("+1.2%").
std::string relative_difference(double ours, double paper);

}  // namespace usv
