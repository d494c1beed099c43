#pragma once
// compare: one scenario (same disturbance realization, same initial state) for each of
// several controllers, or variants of one (studies/setup/controller_variant.hpp). Writes
// metrics.csv (one row per run), table.md (the layout of the paper's Tables 2-5), timings.csv,
// study.json and one run folder per run.
#include <string>
#include <vector>

#include "usvtrack/studies/setup/controller_variant.hpp"
#include "usvtrack/studies/drivers/study_tables.hpp"
#include "usvtrack/studies/execution/study_runner.hpp"

namespace usv {

// Parses and checks the list: throws ConfigError for an empty list, a malformed entry, an
// unknown controller or a label given twice, naming the list as `what` ("--controllers").
std::vector<ControllerVariant> check_controller_list(const std::vector<std::string>& controllers,
                                                     const std::string& what = "--controllers");

// metrics.csv, timings.csv, table.md and study.json of a comparison (its plan: plan_compare,
// studies/drivers/study_plans.hpp), written when its runs are done; it holds every run's result.
class CompareTables : public StudyTables {
 public:
  explicit CompareTables(const StudyPlan& plan) : plan_(plan) {}
  void add(std::size_t index, const StudyRunSpec& spec, const StudyRunResult& result) override;
  void finish() override;
  void report(std::ostream& out, const StudyTally& tally) const override;
  std::string listing() const override { return "metrics.csv"; }
  const StudyOutcome& outcome() const { return outcome_; }

 private:
  const StudyPlan& plan_;
  StudyOutcome outcome_;
};

// The tables of table.md for these runs (one row per run, labelled by its spec's label).
std::string compare_tables_markdown(const StudyOutcome& outcome);

// Table cells for a run's settling: the time, or "not settled" when censored; and whether it
// settled within T ("yes", "no", "cannot tell", or "-" without a T).
std::string settling_cell(const RunMetrics& m, int dof);
std::string overall_settling_cell(const RunMetrics& m);
std::string within_T_cell(const RunMetrics& m);

}  // namespace usv
