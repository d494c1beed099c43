#pragma once
// sweep: one controller over the Cartesian product of grids of config keys (its plan:
// plan_sweep, studies/drivers/study_plans.hpp). Writes runs.csv (one row per run: index, grid
// values, status, reason, metrics; no timings, so that it is the same byte for byte for any
// --jobs), timings.csv, study.json and runs/NNN/ folders.
#include <string>

#include "usvtrack/studies/drivers/study_tables.hpp"
#include "usvtrack/studies/storage/atomic_file.hpp"
#include "usvtrack/studies/storage/manifest.hpp"

namespace usv {

// runs.csv, timings.csv and study.json streamed row by row as the runs come in (in run order),
// so that a sweep's memory does not grow with its number of runs; each file appears, whole, at
// finish(). A Monte Carlo study writes the same (MonteCarloTables).
class SweepTables : public StudyTables {
 public:
  explicit SweepTables(const StudyPlan& plan);
  void add(std::size_t index, const StudyRunSpec& spec, const StudyRunResult& result) override;
  void finish() override;
  void report(std::ostream& out, const StudyTally& tally) const override;
  std::string listing() const override { return "runs.csv"; }

 protected:
  const StudyPlan& plan_;

 private:
  ParameterSchema schema_;
  AtomicFile runs_csv_, timings_csv_;
  StudyManifestWriter manifest_;
};

}  // namespace usv
