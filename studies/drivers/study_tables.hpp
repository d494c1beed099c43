#pragma once
// What a study writes of its runs, each kind its own (compare: metrics.csv and table.md; sweep:
// runs.csv; montecarlo: runs.csv and its statistics), behind one interface, so that the command
// line and the Python module run every kind of study with one body: make the folder ready, make
// the tables, run the plan into them, report.
#include <cstddef>
#include <iosfwd>
#include <memory>
#include <string>
#include <utility>

#include "usvtrack/studies/execution/study_plan.hpp"

namespace usv {

class StudyTables {
 public:
  virtual ~StudyTables() = default;
  // Every run, in run order, as execute_study hands it over (studies/execution/study_runner.hpp).
  virtual void add(std::size_t index, const StudyRunSpec& spec, const StudyRunResult& result) = 0;
  // After the last run: every table whole, in place.
  virtual void finish() = 0;
  // The command's closing lines on stdout.
  virtual void report(std::ostream& out, const StudyTally& tally) const = 0;
  // The table that says why a run failed ("runs.csv", "metrics.csv").
  virtual std::string listing() const = 0;
  // After finish(): how many of the study's claims are violated, of how many (an ensemble's --claim).
  virtual std::pair<std::size_t, std::size_t> violated_claims() const { return {0, 0}; }
};

// The tables of the plan's kind (compare, sweep, montecarlo), opened in its folder, which must
// be ready (prepare_study_folder).
std::unique_ptr<StudyTables> study_tables(const StudyPlan& plan);

// Runs the plan into its tables: execute_study, each run to tables.add (and to `rows`, when
// given), then tables.finish(). Throws what execute_study throws.
StudyTally run_planned_study(const StudyPlan& plan, StudyTables& tables, const StudyRowSink& rows = {});
// The same into the tables of the plan's kind (study_tables).
StudyTally run_planned_study(const StudyPlan& plan);

}  // namespace usv
