#include "usvtrack/studies/drivers/montecarlo.hpp"

#include <algorithm>
#include <ostream>
#include <filesystem>
#include <cstdio>
#include <limits>
#include <type_traits>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/records/result_fields.hpp"
#include "usvtrack/studies/reports/error_envelope.hpp"
#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/reports/metrics_table.hpp"
#include "usvtrack/studies/reports/statistics.hpp"

namespace usv {

namespace {

bool is_settling_column(const std::string& name) {
  return name.rfind("convergence_time", 0) == 0 || name.rfind("censored_", 0) == 0 || name == "converged";
}

// The settling column of a DOF (0..2) or the overall one (3).
const char* const settling_names[4] = {"settling_time_x", "settling_time_y", "settling_time_psi", "settling_time_overall"};

std::string cell(std::optional<double> v) { return v ? format_real(*v) : std::string(); }

std::string percent(double f) { return fixed(100.0 * f, 1) + "%"; }

std::string short_number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

}  // namespace

MetricSamples::MetricSamples() {
  StudyRunResult r;
  auto add_columns = [&](const FieldInfo& field, const auto& value) {
    if (!field.tabulated) return;
    for_each_column(field, value, [&](const Column& c, const auto& scalar) {
      using T = std::decay_t<decltype(scalar)>;
      if constexpr (std::is_same_v<T, std::string>) return;
      else if (!is_settling_column(c.name()))
        columns_.push_back(
            {c.name(), std::is_same_v<T, bool> || std::is_same_v<T, std::optional<bool>>, field.range, {}});
    });
  };
  visit_run_metrics(r.metrics, add_columns);
  visit_run_cost(r, add_columns);
}

void MetricSamples::add(const StudyRunResult& result) {
  ++runs_;
  if (result.status != RunStatus::completed) return;
  ++completed_;
  std::size_t k = 0;
  for (const auto& [name, value] : numeric_metrics(result)) {
    if (is_settling_column(name)) continue;
    if (value) columns_[k].values.push_back(*value);
    ++k;
  }
  const RunMetrics& m = result.metrics;
  const double censored_at = result.t_final - m.settling_hold;  // the latest settling it could have confirmed
  for (int i = 0; i < 3; ++i)
    settling_[i].push_back(m.convergence_time[i] ? CensoredTime{*m.convergence_time[i], true}
                                                 : CensoredTime{censored_at, false});
  settling_[3].push_back(m.convergence_time_overall ? CensoredTime{*m.convergence_time_overall, true}
                                                    : CensoredTime{censored_at, false});
}

std::vector<MetricSamples::Row> MetricSamples::rows() const {
  std::vector<Row> out;
  for (int i = 0; i < 4; ++i) {
    Row r;
    r.metric = settling_names[i];
    r.kind = Kind::settling_time;
    r.runs = completed_;
    std::vector<double> settled;
    for (const auto& t : settling_[i])
      if (t.observed) settled.push_back(t.time);
    r.defined = settled.size();
    r.fraction = wilson_interval(settled.size(), completed_);
    r.values = describe_within(settled, FieldRange::non_negative, derived_seed(default_bootstrap_seed, r.metric),
                               default_bootstrap_resamples);
    r.survival = kaplan_meier(settling_[i]);
    out.push_back(r);
  }
  for (const auto& c : columns_) {
    if (!c.values.empty() && c.values.size() == completed_ &&
        std::all_of(c.values.begin(), c.values.end(), [&](double v) { return v == c.values.front(); }))
      continue;  // a constant
    if (c.values.empty() && completed_ > 0) continue;  // never defined (no T, no limit): nothing to say
    Row r;
    r.metric = c.name;
    r.kind = c.flag ? Kind::flag : Kind::value;
    r.runs = completed_;
    r.defined = c.values.size();
    if (c.flag) {
      std::size_t yes = 0;
      for (double v : c.values) yes += v != 0.0;
      r.fraction = wilson_interval(yes, c.values.size());
    } else {
      r.values = describe_within(c.values, c.range, derived_seed(default_bootstrap_seed, c.name),
                                 default_bootstrap_resamples);
    }
    out.push_back(r);
  }
  return out;
}

std::vector<std::pair<std::string, double>> MetricSamples::constants() const {
  std::vector<std::pair<std::string, double>> out;
  for (const auto& c : columns_)
    if (!c.values.empty() && c.values.size() == completed_ &&
        std::all_of(c.values.begin(), c.values.end(), [&](double v) { return v == c.values.front(); }))
      out.emplace_back(c.name, c.values.front());
  return out;
}

std::vector<std::string> statistics_columns() {
  return {"metric", "kind", "runs", "n", "fraction", "fraction_low", "fraction_high", "mean", "mean_low", "mean_high",
          "interval_method", "resamples", "std", "min", "q05", "q25", "median", "q75", "q95", "max", "km_median"};
}

std::vector<std::vector<std::string>> statistics_cells(const MetricSamples& samples) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& r : samples.rows()) {
    const char* kind = r.kind == MetricSamples::Kind::flag            ? "flag"
                       : r.kind == MetricSamples::Kind::settling_time ? "settling_time"
                                                                      : "value";
    std::vector<std::string> row{r.metric, kind, std::to_string(r.runs), std::to_string(r.defined)};
    if (r.fraction) row.insert(row.end(), {format_real(r.fraction->fraction), format_real(r.fraction->low),
                                           format_real(r.fraction->high)});
    else row.insert(row.end(), {"", "", ""});
    const auto& v = r.values;
    if (r.kind != MetricSamples::Kind::flag && v.count > 0)
      row.insert(row.end(), {format_real(v.mean), cell(v.mean_low), cell(v.mean_high), to_string(v.interval_method),
                             v.resamples ? std::to_string(v.resamples) : "", format_real(v.standard_deviation),
                             format_real(v.min), format_real(v.q05), format_real(v.q25), format_real(v.median),
                             format_real(v.q75), format_real(v.q95), format_real(v.max)});
    else if (r.kind == MetricSamples::Kind::flag)
      row.insert(row.end(), {"", "", "", "wilson", "", "", "", "", "", "", "", "", ""});
    else
      row.insert(row.end(), 13, "");
    row.push_back(r.survival ? cell(r.survival->median) : "");
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string statistics_csv(const MetricSamples& samples) {
  std::string csv = csv_line(statistics_columns());
  for (const auto& row : statistics_cells(samples)) csv += csv_line(row);
  return csv;
}

std::string statistics_markdown(const MetricSamples& samples) {
  std::string md;
  const std::size_t failed = samples.runs() - samples.completed();
  md += std::to_string(samples.completed()) + " of " + std::to_string(samples.runs()) + " runs completed" +
        (failed ? "; the " + std::to_string(failed) + " failed runs are left out of every statistic below (runs.csv "
                  "says why they failed)"
                : "") +
        ". Intervals are 95%: Wilson score intervals for fractions; for a mean, one that stays inside the values the "
        "metric can take: the BCa bootstrap (" + std::to_string(default_bootstrap_resamples) +
        " resamples, seed " + std::to_string(default_bootstrap_seed) +
        ", each metric resampled by a stream of its own) for a non-negative metric or a fraction, the percentile "
        "bootstrap where BCa is undefined (all values equal), Student's t for a signed one; the column 'interval' "
        "names each row's method.\n\n";

  std::vector<std::vector<std::string>> settling, flags, values;
  for (const auto& r : samples.rows()) {
    if (r.kind == MetricSamples::Kind::settling_time) {
      const auto& f = *r.fraction;
      const auto& v = r.values;
      std::string among = "-", median = "-", q95 = "-", worst = "-", method = "-";
      if (v.count > 0) {
        if (v.interval_method != IntervalMethod::none) method = to_string(v.interval_method);
        among = fixed(v.mean) + (v.mean_low ? " [" + fixed(v.mean_low) + ", " + fixed(v.mean_high) + "]" : "");
        median = fixed(v.median);
        q95 = fixed(v.q95);
        worst = fixed(v.max);
      }
      settling.push_back({r.metric.substr(std::string("settling_time_").size()),
                          std::to_string(f.successes) + " of " + std::to_string(f.trials) + " (" + percent(f.fraction) +
                              ")",
                          "[" + percent(f.low) + ", " + percent(f.high) + "]", among, method, median, q95, worst,
                          r.survival->median ? fixed(r.survival->median) : "not reached (fewer than half settle)"});
    } else if (r.kind == MetricSamples::Kind::flag) {
      const auto& f = *r.fraction;
      flags.push_back({r.metric, std::to_string(f.successes) + " of " + std::to_string(f.trials),
                       percent(f.fraction), "[" + percent(f.low) + ", " + percent(f.high) + "]",
                       r.defined < r.runs ? std::to_string(r.runs - r.defined) + " runs cannot tell" : ""});
    } else {
      const auto& v = r.values;
      values.push_back({r.metric, std::to_string(v.count), short_number(v.mean),
                        v.mean_low ? "[" + short_number(*v.mean_low) + ", " + short_number(*v.mean_high) + "]" : "-",
                        v.interval_method == IntervalMethod::none ? "-" : to_string(v.interval_method),
                        short_number(v.standard_deviation), short_number(v.min), short_number(v.q05),
                        short_number(v.median), short_number(v.q95), short_number(v.max)});
    }
  }
  md += "## Settling\n\nA DOF settled when its error entered the band for the last time and stayed in it for at least "
        "the settling hold to the end of the run (docs/OUTPUTS.md); the other runs are right-censored. The settling "
        "times are those of the settled runs only; the Kaplan-Meier median uses every run, a censored one counted "
        "as not settled by t_end - hold.\n\n";
  md += markdown_table({"DOF", "settled", "95% interval", "settling time of the settled runs: mean [95% interval] (s)",
                        "interval", "median (s)", "95% (s)", "max (s)", "Kaplan-Meier median, all runs (s)"},
                       settling) +
        "\n";
  if (!flags.empty())
    md += "## Flags\n\n" +
          markdown_table({"flag", "true in", "fraction", "95% interval", "note"}, flags) + "\n";
  md += "## Metrics over the completed runs\n\n" +
        markdown_table({"metric", "n", "mean", "95% interval of the mean", "interval", "std", "min", "5%", "median", "95%", "max"},
                       values);
  const auto constants = samples.constants();
  if (!constants.empty()) {
    md += "\nThe same in every completed run:";
    for (std::size_t i = 0; i < constants.size(); ++i)
      md += std::string(i ? "," : "") + " " + constants[i].first + " = " + short_number(constants[i].second);
    md += ".\n";
  }
  return md;
}

void MonteCarloTables::add(std::size_t index, const StudyRunSpec& spec, const StudyRunResult& result) {
  SweepTables::add(index, spec, result);
  samples_.add(result);
}

void MonteCarloTables::finish() {
  SweepTables::finish();
  const StudyPlan& plan = plan_;
  const SeedRange& seeds = *plan.seeds;
  const std::string dir = plan.out_dir + "/";
  write_file_atomically(dir + "statistics.csv", statistics_csv(samples_));
  // The envelope of the errors, one run's errors.csv at a time (a failed run's file covers the
  // time up to its failure; a run without one adds nothing).
  ErrorEnvelope envelope;
  for (std::size_t i = 0; i < plan.runs.size(); ++i)
    envelope.add_file((std::filesystem::path(plan.out_dir) / plan.runs.at(i).subdir / "errors.csv").string());
  if (envelope.runs() > 0) write_file_atomically(dir + "envelope.csv", envelope.csv());
  std::string md = "# Monte Carlo study\n\nScenario: `" + plan.config_path() + "`, " + std::to_string(seeds.count) +
                   " realizations of " + seeds.key + " from " + std::to_string(seeds.first) + ", controller " +
                   (plan.controller.empty() ? std::string("of the config") : plan.controller) + ".\n\n";
  write_file_atomically(dir + "statistics.md", md + statistics_markdown(samples_));
}

void MonteCarloTables::report(std::ostream& out, const StudyTally& tally) const {
  out << "montecarlo: " << tally.runs << " realizations, " << tally.failed << " failed; wrote " << plan_.out_dir
      << "/statistics.csv\n";
}

}  // namespace usv
