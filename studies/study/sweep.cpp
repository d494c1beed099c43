#include "studies/study/sweep.hpp"

#include "core/controller_registry.hpp"
#include "core/errors.hpp"
#include "studies/run.hpp"
#include "studies/study/metrics_table.hpp"
#include "studies/study/study_manifest.hpp"

namespace usv {

std::vector<StudyRunSpec> sweep_runs(const std::vector<GridAxis>& axes) {
  const auto points = cartesian_product(axes);
  const std::size_t width = std::to_string(points.empty() ? 0 : points.size() - 1).size();
  std::vector<StudyRunSpec> runs;
  runs.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    StudyRunSpec spec;
    std::string index = std::to_string(i);
    index = std::string(width > index.size() ? width - index.size() : 0, '0') + index;
    spec.label = index;
    spec.parameters = points[i];
    for (const auto& [key, value] : points[i]) spec.overrides.push_back(key + "=" + value);
    spec.subdir = "runs/" + index;
    runs.push_back(std::move(spec));
  }
  return runs;
}

std::string runs_csv(const std::vector<GridAxis>& axes, const StudyOutcome& outcome) {
  std::vector<std::string> header{"index"};
  for (const auto& a : axes) header.push_back(a.key);
  header.push_back("controller");
  for (const auto& c : metric_columns()) header.push_back(c);
  std::string csv = csv_line(header);
  for (std::size_t i = 0; i < outcome.runs.size(); ++i) {
    std::vector<std::string> row{std::to_string(i)};
    for (const auto& [key, value] : outcome.runs[i].parameters) row.push_back(value);
    row.push_back(outcome.results[i].controller);
    for (const auto& c : metric_cells(outcome.results[i])) row.push_back(c);
    csv += csv_line(row);
  }
  return csv;
}

StudyOutcome run_sweep(const SweepRequest& request) {
  std::vector<std::string> overrides = request.overrides;
  if (!request.controller.empty()) {
    if (!ControllerRegistry::instance().find(request.controller))
      throw ConfigError("--controller: unknown controller '" + request.controller + "' (usvtrack list names them)");
    overrides.push_back("controller.name=" + request.controller);
  }
  StudyOutcome outcome;
  outcome.runs = sweep_runs(request.axes);
  StudyOptions options = request.options;
  options.kind = request.kind;
  outcome.results = execute_study(request.config, overrides, outcome.runs, request.out_dir, options);

  const std::string dir = request.out_dir + "/";
  write_file_atomically(dir + "runs.csv", runs_csv(request.axes, outcome));
  write_file_atomically(dir + "timings.csv", timings_csv(outcome.runs, outcome.results));
  std::vector<std::string> keys;
  for (const auto& a : request.axes) keys.push_back(a.key);
  write_file_atomically(dir + "study.json",
                        study_json({request.kind, request.config, overrides, keys}, outcome.runs, outcome.results));
  return outcome;
}

}  // namespace usv
