#include "studies/study/montecarlo.hpp"

#include <limits>

#include "core/errors.hpp"
#include "studies/ini.hpp"
#include "studies/run.hpp"
#include "studies/scenario.hpp"
#include "studies/study/metrics_table.hpp"
#include "studies/study/statistics.hpp"

namespace usv {

MetricSamples::MetricSamples() {
  for (const auto& [name, value] : numeric_metrics(StudyRunResult{})) names_.push_back(name);
  samples_.resize(names_.size());
}

void MetricSamples::add(const StudyRunResult& result) {
  const auto metrics = numeric_metrics(result);
  for (std::size_t k = 0; k < metrics.size() && k < samples_.size(); ++k)
    if (metrics[k].second) samples_[k].push_back(*metrics[k].second);
}

std::vector<std::pair<std::string, SampleStatistics>> MetricSamples::statistics() const {
  std::vector<std::pair<std::string, SampleStatistics>> out;
  for (std::size_t k = 0; k < names_.size(); ++k) out.emplace_back(names_[k], describe(samples_[k]));
  return out;
}

std::string statistics_csv(const MetricSamples& samples) {
  std::string csv = csv_line({"metric", "count", "mean", "std", "min", "q05", "q25", "median", "q75", "q95", "max"});
  for (const auto& [name, s] : samples.statistics()) {
    if (s.count == 0) {
      csv += csv_line({name, "0", "", "", "", "", "", "", "", "", ""});
      continue;
    }
    csv += csv_line({name, std::to_string(s.count), format_real(s.mean), format_real(s.standard_deviation),
                     format_real(s.min), format_real(s.q05), format_real(s.q25), format_real(s.median),
                     format_real(s.q75), format_real(s.q95), format_real(s.max)});
  }
  return csv;
}

std::string statistics_markdown(const MetricSamples& samples) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& [name, s] : samples.statistics()) {
    if (s.count == 0) {
      rows.push_back({name, "0", "-", "-", "-", "-", "-", "-", "-"});
      continue;
    }
    rows.push_back({name, std::to_string(s.count), fixed(s.mean), fixed(s.standard_deviation), fixed(s.min),
                    fixed(s.q05), fixed(s.median), fixed(s.q95), fixed(s.max)});
  }
  return markdown_table({"metric", "n", "mean", "std", "min", "5%", "median", "95%", "max"}, rows);
}

namespace {

// The study sets the seed key itself; a --set of it would be overridden without a word.
const std::string& refuse_set_seed(const MonteCarloRequest& request, const std::string& key) {
  if (const std::string* item = find_override(request.overrides, key))
    throw ConfigError("command line: '--set " + *item + "' sets the seed key '" + key +
                      "', which the Monte Carlo study varies; allowed: --first-seed to choose the first seed");
  return key;
}

}  // namespace

std::string resolve_seed_key(const MonteCarloRequest& request) {
  const ParameterSchema schema = scenario_schema();
  if (!request.seed_key.empty()) {
    if (!schema.find(request.seed_key))
      throw ConfigError("--seed-key: unknown key '" + request.seed_key + "' (usvtrack keys lists every key)");
    return refuse_set_seed(request, request.seed_key);
  }
  std::vector<std::string> overrides = request.overrides;
  if (!request.controller.empty()) overrides.push_back("controller.name=" + request.controller);
  const ParameterValues values = load_scenario_values(request.config, overrides);
  const std::string key = values.text("disturbance.type") + ".seed";
  if (!schema.find(key))
    throw ConfigError("the disturbance '" + values.text("disturbance.type") + "' has no key '" + key +
                      "'; a Monte Carlo study needs a random disturbance, or name its seed key with --seed-key");
  return refuse_set_seed(request, key);
}

StudyTally run_montecarlo(const MonteCarloRequest& request) {
  if (request.seeds < 1) throw ConfigError("--seeds: the number of realizations must be at least 1");
  const ParameterSchema schema = scenario_schema();
  const std::string seed_key = resolve_seed_key(request);
  SweepRequest sweep;
  sweep.config = request.config;
  sweep.overrides = request.overrides;
  // The product of a Monte Carlo study is its statistics and the summaries; every realization's
  // time series (4 MB for 50 s of paper-5.2) only when the config or a --set asks for them.
  if (!find_override(request.overrides, "output.timeseries") &&
      (request.config.empty() || !read_ini_file(request.config).values.count("output.timeseries")))
    sweep.overrides.insert(sweep.overrides.begin(), "output.timeseries=false");
  sweep.controller = request.controller;
  sweep.out_dir = request.out_dir;
  sweep.kind = "montecarlo";
  sweep.options = request.options;
  sweep.options.axis_origin = "--seeds (the seed key)";
  // One range of seeds: the axis holds its two ends, not a text per realization.
  if (request.first_seed > std::numeric_limits<long>::max() - (request.seeds - 1))
    throw ConfigError("--first-seed: " + std::to_string(request.first_seed) + " + " + std::to_string(request.seeds) +
                      " seeds pass the largest integer; allowed: a first seed up to " +
                      std::to_string(std::numeric_limits<long>::max() - (request.seeds - 1)));
  const long last_seed = request.first_seed + (request.seeds - 1);
  sweep.axes = parse_grids({seed_key + "=" + std::to_string(request.first_seed) + ".." + std::to_string(last_seed)},
                           schema);  // checks both ends against the key's range
  MetricSamples samples;
  const StudyTally tally =
      run_sweep(sweep, [&](std::size_t, const StudyRunSpec&, const StudyRunResult& result) { samples.add(result); });
  const std::string dir = request.out_dir + "/";
  write_file_atomically(dir + "statistics.csv", statistics_csv(samples));
  std::string md = "# Monte Carlo study\n\nScenario: `" + request.config + "`, " + std::to_string(request.seeds) +
                   " realizations of " + seed_key + " from " + std::to_string(request.first_seed) + "; " +
                   std::to_string(tally.runs - tally.failed) + " completed.\n\n";
  write_file_atomically(dir + "statistics.md", md + statistics_markdown(samples));
  return tally;
}

}  // namespace usv
