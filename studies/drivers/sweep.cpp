#include "usvtrack/studies/drivers/sweep.hpp"

#include <ostream>

#include "usvtrack/studies/reports/metrics_table.hpp"

namespace usv {

namespace {

std::string runs_header(const std::vector<GridAxis>& axes, const ParameterSchema& schema) {
  std::vector<std::string> header{"index"};
  for (const auto& a : axes)
    for (auto& column : parameter_columns(a.key, schema)) header.push_back(std::move(column));
  for (const auto& c : metric_columns()) header.push_back(c);
  return csv_line(header);
}

std::string runs_row(std::size_t index, const StudyRunSpec& spec, const StudyRunResult& result,
                     const ParameterSchema& schema) {
  std::vector<std::string> row{std::to_string(index)};
  for (const auto& [key, value] : spec.parameters)
    for (auto& cell : parameter_cells(key, value, schema)) row.push_back(std::move(cell));
  for (const auto& c : metric_cells(result)) row.push_back(c);
  return csv_line(row);
}

std::vector<std::string> axis_keys(const StudyRuns& runs) {
  std::vector<std::string> keys;
  for (const auto& a : runs.axes()) keys.push_back(a.key);
  return keys;
}

}  // namespace

SweepTables::SweepTables(const StudyPlan& plan)
    : plan_(plan),
      schema_(plan.config->schema()),
      runs_csv_(plan.out_dir + "/runs.csv"),
      timings_csv_(plan.out_dir + "/timings.csv"),
      manifest_(plan.out_dir + "/study.json", {plan.kind, plan.config_path(), plan.override_items(), axis_keys(plan.runs)}) {
  runs_csv_.write(runs_header(plan.runs.axes(), schema_));
  timings_csv_.write(timings_header());
}

void SweepTables::add(std::size_t i, const StudyRunSpec& spec, const StudyRunResult& result) {
  runs_csv_.write(runs_row(i, spec, result, schema_));
  timings_csv_.write(timings_row(i, spec, result));
  manifest_.add_run(i, spec, result);
}

void SweepTables::finish() {
  runs_csv_.commit();
  timings_csv_.commit();
  manifest_.commit();
}

void SweepTables::report(std::ostream& out, const StudyTally& tally) const {
  out << "sweep: " << tally.runs << " runs, " << tally.failed << " failed; wrote " << plan_.out_dir << "/runs.csv\n";
}

}  // namespace usv
