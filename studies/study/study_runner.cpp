#include "studies/study/study_runner.hpp"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

#include "core/errors.hpp"
#include "studies/scenario.hpp"
#include "studies/study/run_dispatch.hpp"

namespace usv {

namespace {

void run_one(const ParameterValues& values, const StudyRunSpec& spec, const std::string& out_dir,
             StudyRunResult& result) {
  const auto start = std::chrono::steady_clock::now();
  result.controller = values.text("controller.name");
  try {
    const Scenario scenario(values);
    std::string dir;
    if (!spec.subdir.empty()) {
      dir = (std::filesystem::path(out_dir) / spec.subdir).string();
      std::error_code ec;
      std::filesystem::create_directories(dir, ec);
      if (ec) throw ConfigError("cannot create '" + dir + "': " + ec.message());
    }
    const RunRecord record = execute_run(scenario, dir);
    result.status = record.status;
    result.reason = record.failure_reason;
    result.metrics = record.metrics;
    result.t_final = record.simulation.t_final;
    result.steps = record.simulation.stats.steps;
    result.rhs_evals = record.simulation.stats.rhs_evals;
  } catch (const std::exception& e) {
    result.status = "failed";
    result.reason = e.what();
  }
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

std::size_t count_failed(const std::vector<StudyRunResult>& results) {
  std::size_t n = 0;
  for (const auto& r : results) n += r.status != "completed";
  return n;
}

std::vector<StudyRunResult> execute_study(const std::string& config_path, const std::vector<std::string>& base_overrides,
                                          const std::vector<StudyRunSpec>& runs, const std::string& out_dir,
                                          const StudyOptions& options) {
  std::vector<ParameterValues> values;
  values.reserve(runs.size());
  for (const auto& spec : runs) {
    std::vector<std::string> overrides = base_overrides;
    overrides.insert(overrides.end(), spec.overrides.begin(), spec.overrides.end());
    try {
      values.push_back(load_scenario_values(config_path, overrides));
    } catch (const ConfigError& e) {
      throw ConfigError("run '" + spec.label + "': " + e.what());
    }
  }

  std::vector<StudyRunResult> results(runs.size());
  ProgressLine progress(options.label, runs.size(), progress_enabled(options.progress, runs.size()), std::cerr,
                        stderr_is_terminal());
  std::vector<std::size_t> pending(runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) pending[i] = i;
  dispatch_threaded(
      pending, options.jobs,
      [&](std::size_t i) {
        StudyRunResult result;
        run_one(values[i], runs[i], out_dir, result);
        return result;
      },
      [&](std::size_t i, StudyRunResult&& result) {
        results[i] = std::move(result);
        progress.run_finished(results[i].status != "completed");
      });
  progress.finish();
  return results;
}

}  // namespace usv
