#include "usvtrack/studies/drivers/sweep.hpp"

#include "usvtrack/core/controller_registry.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/storage/atomic_file.hpp"
#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/reports/metrics_table.hpp"
#include "usvtrack/studies/storage/manifest.hpp"

namespace usv {

void check_sweep_request(const SweepRequest& request) {
  for (const auto& axis : request.axes)
    if (const std::string* item = find_override(request.overrides, axis.key))
      throw ConfigError("command line: config key '" + axis.key + "' is given by --grid and by '--set " + *item +
                        "'; allowed: one of them");
}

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

}  // namespace

StudyTally run_sweep(const SweepRequest& request, const StudyRowSink& rows) {
  std::vector<std::string> overrides = request.overrides;
  if (!request.controller.empty()) {
    if (!ControllerRegistry::instance().find(request.controller))
      throw ConfigError("--controller: unknown controller '" + request.controller + "' (usvtrack list names them)");
    overrides.push_back("controller.name=" + request.controller);
  }
  const StudyRuns runs = StudyRuns::grid(request.axes);
  StudyOptions options = request.options;
  options.kind = request.kind;

  const std::string dir = request.out_dir + "/";
  std::vector<std::string> keys;
  for (const auto& a : request.axes) keys.push_back(a.key);
  AtomicFile runs_csv(dir + "runs.csv"), timings_csv(dir + "timings.csv");
  StudyManifestWriter manifest(dir + "study.json", {request.kind, request.config, overrides, keys});
  const ParameterSchema schema = scenario_schema();
  runs_csv.write(runs_header(request.axes, schema));
  timings_csv.write(timings_header());
  const StudyTally tally = execute_study(
      request.config, overrides, runs, request.out_dir, options,
      [&](std::size_t i, const StudyRunSpec& spec, const StudyRunResult& result) {
        runs_csv.write(runs_row(i, spec, result, schema));
        timings_csv.write(timings_row(i, spec, result));
        manifest.add_run(i, spec, result);
        if (rows) rows(i, spec, result);
      });
  runs_csv.commit();
  timings_csv.commit();
  manifest.commit();
  return tally;
}

}  // namespace usv
