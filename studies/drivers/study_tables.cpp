#include "usvtrack/studies/drivers/study_tables.hpp"

#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/drivers/compare.hpp"
#include "usvtrack/studies/drivers/ensemble.hpp"
#include "usvtrack/studies/drivers/montecarlo.hpp"
#include "usvtrack/studies/drivers/sweep.hpp"

namespace usv {

std::unique_ptr<StudyTables> study_tables(const StudyPlan& plan) {
  if (plan.kind == "compare") return std::make_unique<CompareTables>(plan);
  if (plan.kind == "montecarlo") return std::make_unique<MonteCarloTables>(plan);
  if (plan.kind == "sweep") return std::make_unique<SweepTables>(plan);
  if (plan.kind == "ensemble") return std::make_unique<EnsembleTables>(plan);
  throw std::logic_error("study_tables: no tables for a study of kind '" + plan.kind + "'");
}

StudyTally run_planned_study(const StudyPlan& plan, StudyTables& tables, const StudyRowSink& rows) {
  const StudyTally tally = execute_study(plan, [&](std::size_t i, const StudyRunSpec& spec, const StudyRunResult& result) {
    tables.add(i, spec, result);
    if (rows) rows(i, spec, result);
  });
  tables.finish();
  return tally;
}

StudyTally run_planned_study(const StudyPlan& plan) {
  const std::unique_ptr<StudyTables> tables = study_tables(plan);
  return run_planned_study(plan, *tables);
}

}  // namespace usv
