#include "usvtrack/studies/drivers/fit.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <set>
#include <sstream>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"
#include "usvtrack/studies/claims/claim_formula.hpp"
#include "usvtrack/studies/execution/parallel_for.hpp"
#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/records/result_fields.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/storage/csv_text.hpp"

namespace usv {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

std::vector<std::string> metric_columns() {
  std::vector<std::string> names;
  RunMetrics m;
  visit_run_metrics(m, [&](const FieldInfo& field, auto& value) {
    for_each_column(field, value, [&](const Column& c, auto&) { names.push_back(c.name()); });
  });
  return names;
}

std::string text_of(double v) { return std::isfinite(v) ? format_real(v) : (v > 0 ? "inf" : "nan"); }

// The distance of a run's metrics to the table, and each cell's value (NaN: the run has none).
double distance(const RunMetrics& metrics, const std::vector<FitCell>& cells, std::vector<double>* model) {
  double sum = 0.0;
  for (const auto& c : cells) {
    const std::optional<double> v = metric_column(metrics, c.column);
    if (model) model->push_back(v.value_or(std::numeric_limits<double>::quiet_NaN()));
    if (!v) return infinity;
    const double r = (*v - c.value) / c.value;
    sum += r * r;
  }
  return std::sqrt(sum / static_cast<double>(cells.size()));
}

SearchOutcome fit_outcome(const Scenario& scenario, const std::vector<FitCell>& cells) {
  const RunRecord run = execute_run(scenario);
  SearchOutcome out{run.status, run.failure_reason, infinity};
  if (run.status == RunStatus::completed) out.value = distance(run.metrics, cells, nullptr);
  if (run.status == RunStatus::completed && !std::isfinite(out.value))
    out.reason = "the run gives no value of some cell of the table";
  return out;
}

}  // namespace

std::optional<double> metric_column(const RunMetrics& metrics, const std::string& column) {
  std::optional<double> out;
  visit_run_metrics(metrics, [&](const FieldInfo& field, const auto& value) {
    for_each_column(field, value, [&](const Column& c, const auto& scalar) {
      if (c.name() != column) return;
      using T = std::decay_t<decltype(scalar)>;
      if constexpr (std::is_arithmetic_v<T>) out = static_cast<double>(scalar);
      else if constexpr (std::is_same_v<T, std::optional<double>>) out = scalar;
    });
  });
  return out;
}

std::vector<FitCell> read_fit_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError("--table '" + path + "' cannot be read; allowed: a CSV file of metric,dof,value rows");
  const std::vector<std::string> known = metric_columns();
  std::vector<FitCell> cells;
  std::set<std::string> seen;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string where = path + ":" + std::to_string(number) + ": ";
    line = trim(line);
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream cells_text(line);
    for (std::string cell; std::getline(cells_text, cell, ',');) f.push_back(trim(cell));
    if (f.size() != 3)
      throw ConfigError(where + "'" + printable(line) + "' is not a row metric,dof,value; allowed: for example iae,x,1.8384");
    if (f[0] == "metric" && number == 1) continue;  // the header
    const std::string column = f[1].empty() || f[1] == "-" ? f[0] : f[0] + "_" + f[1];
    if (std::find(known.begin(), known.end(), column) == known.end()) {
      const auto nearest = nearest_names(column, known);
      std::string names;
      for (const auto& n : nearest) names += (names.empty() ? "" : ", ") + n;
      throw ConfigError(where + "'" + printable(column) + "' is no metric of a run; nearest: " + names +
                        " (usvtrack fields lists them)");
    }
    const std::optional<double> value = parse_real(f[2]);
    if (!value || !std::isfinite(*value) || *value == 0.0)
      throw ConfigError(where + "value '" + printable(f[2]) + "'; allowed: a finite number other than 0 (the "
                        "residual is relative to it)");
    if (!seen.insert(column).second) throw ConfigError(where + "'" + column + "' is given twice; allowed: one row per cell");
    cells.push_back({column, *value});
  }
  if (cells.empty()) throw ConfigError("--table '" + path + "' has no row; allowed: metric,dof,value rows");
  return cells;
}

FalsifyPlan plan_fit(const FitRequest& request, std::vector<FitCell>& cells) {
  if (!request.search.claim.formula.empty()) throw ConfigError("fit takes no claim; it minimises the distance to --table");
  cells = read_fit_table(request.table);
  if (request.profile_points < 2 || request.profile_points > 101)
    throw ConfigError("--profile-points = " + std::to_string(request.profile_points) + "; allowed: 2 to 101 per key");
  FalsifyRequest search = request.search;
  search.stop_at_violation = false;
  FalsifyPlan plan = plan_search(search, false);
  return plan;
}

FitReport run_fit(const FitRequest& request, const FalsifyPlan& plan, const std::vector<FitCell>& cells,
                  const std::string& out_dir) {
  const std::string dir = out_dir + "/";
  const auto table = std::make_shared<const std::vector<FitCell>>(cells);
  const SearchObjective objective = [table](const Scenario& scenario) { return fit_outcome(scenario, *table); };
  FitReport report;
  report.cells = cells;
  // The table's cells are what the distances depend on: a resumed fit must have the same.
  std::string cells_text;
  for (const auto& c : cells) cells_text += c.column + "=" + format_real(c.value) + ";";
  report.search = run_search(plan, out_dir, objective, "distance", "distance to " + request.table + ": " + cells_text);
  const FalsifyResult& result = report.search.result;
  const SearchSpace& space = *plan.space;
  const FalsifyRequest& r = plan.request;

  nlohmann::ordered_json j;
  j["table"] = request.table;
  j["evaluations"] = result.evaluations.size();
  j["seconds"] = result.seconds;
  j["stopped_by"] = result.stopped_by;
  std::ostringstream md;
  md << "# Fit to " << request.table << "\n\n";
  if (!result.best) {
    report.brief = "No run of the " + std::to_string(result.evaluations.size()) + " completed with every cell.\n";
    md << report.brief;
    j["best"] = nullptr;
  } else {
    const FalsifyEvaluation& b = result.evaluations[*result.best];
    // The best run again, for its metrics (the search kept only its distance).
    std::vector<std::string> items = r.overrides;
    for (auto& o : space.overrides(report.search.best_unit)) items.push_back(std::move(o));
    const RunRecord best_run = execute_run(Scenario(plan.source->resolve(items, r.origins)));
    (void)distance(best_run.metrics, cells, &report.best_model);
    std::string point;
    for (std::size_t k = 0; k < space.dimensions(); ++k)
      point += (k ? ", " : "") + space.keys()[k].drawn.name + " = " + b.values[k];
    report.brief = "Best fit " + point + ": distance " + text_of(b.robustness) + " (rms relative residual) after " +
                   std::to_string(result.evaluations.size()) + " runs (" + text_of(std::round(result.seconds * 10) / 10) +
                   " s, stopped by " + result.stopped_by + "); its config: " + dir + "fit.ini\n";
    md << report.brief << "\n## Residual per cell\n\n| cell | published | model | relative residual |\n|---|---|---|---|\n";
    j["best"]["evaluation"] = *result.best;
    j["best"]["distance"] = b.robustness;
    for (std::size_t k = 0; k < space.dimensions(); ++k) j["best"]["values"][space.keys()[k].drawn.name] = b.values[k];
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const double m = report.best_model[c];
      md << "| " << cells[c].column << " | " << format_real(cells[c].value) << " | " << text_of(m) << " | "
         << text_of((m - cells[c].value) / cells[c].value) << " |\n";
      j["cells"].push_back({{"cell", cells[c].column}, {"published", cells[c].value}, {"model", m},
                            {"relative_residual", (m - cells[c].value) / cells[c].value}});
    }

    // Each key's profile: the distance along its range, the others at the best fit.
    const std::size_t n = static_cast<std::size_t>(request.profile_points);
    const std::size_t d = space.dimensions();
    std::vector<double> values(d * n), distances(d * n, infinity);
    parallel_for(d * n, r.jobs, [&](std::size_t i) {
      std::vector<double> unit = report.search.best_unit;
      unit[i / n] = static_cast<double>(i % n) / static_cast<double>(n - 1);
      values[i] = space.value(i / n, unit[i / n]);
      std::vector<std::string> at = r.overrides;
      for (auto& o : space.overrides(unit)) at.push_back(std::move(o));
      try {
        distances[i] = fit_outcome(Scenario(plan.source->resolve(at, r.origins)), cells).value;
      } catch (const ConfigError&) {
        distances[i] = infinity;
      }
    });
    std::string csv = csv_line({"key", "value", "distance"});
    md << "\n## How well each key is determined\n\nThe distance along each key's range with the other keys at the best "
          "fit (profile.csv); the values of the profile within 10% of the least distance found, with the best:\n\n| key | best | near-optimal values "
          "| distance at the range's ends |\n|---|---|---|---|\n";
    const double least = std::min(b.robustness, *std::min_element(distances.begin(), distances.end()));
    for (std::size_t k = 0; k < d; ++k) {
      double lo = std::stod(b.values[k]), hi = lo;  // the best fit is near-optimal itself
      for (std::size_t p = 0; p < n; ++p) {
        const std::size_t i = k * n + p;
        csv += csv_line({space.keys()[k].drawn.name, text_of(values[i]), text_of(distances[i])});
        if (distances[i] <= 1.1 * least) lo = std::min(lo, values[i]), hi = std::max(hi, values[i]);
        j["profiles"][space.keys()[k].drawn.name].push_back({{"value", values[i]}, {"distance", distances[i]}});
      }
      md << "| " << space.keys()[k].drawn.name << " | " << b.values[k] << " | "
         << (lo < hi ? "[" + text_of(lo) + ", " + text_of(hi) + "]" : "the best alone (every profile point is above)") << " | "
         << text_of(distances[k * n]) << ", " << text_of(distances[k * n + n - 1]) << " |\n";
    }
    write_file_atomically(dir + "profile.csv", csv);
    write_file_atomically(dir + "fit.ini", falsify_config_text(plan, b.values,
                                                               "The best fit of usvtrack fit to " + request.table +
                                                                   ": distance " + text_of(b.robustness) + "."));
  }
  j["summary"] = report.brief;
  write_file_atomically(dir + "fit.md", md.str());
  write_file_atomically(dir + "fit.json", j.dump(2) + "\n");
  return report;
}

}  // namespace usv
