#include "usvtrack/studies/drivers/ensemble_sensitivity.hpp"

#include <cmath>
#include <cstdio>

#include "usvtrack/core/parameters.hpp"
#include "usvtrack/studies/reports/bootstrap.hpp"
#include "usvtrack/studies/reports/metrics_table.hpp"
#include "usvtrack/studies/reports/statistics.hpp"

namespace usv {

namespace {

std::string cell(const std::optional<double>& v) { return v ? format_real(*v) : std::string(); }

std::string short_number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", v);
  return std::string(buffer) == "-0.000" ? "0.000" : buffer;
}

std::string with_interval(const std::optional<double>& v, const std::optional<double>& low,
                          const std::optional<double>& high) {
  if (!v) return "-";
  return short_number(*v) + " [" + short_number(*low) + ", " + short_number(*high) + "]";
}

}  // namespace

SensitivitySamples::SensitivitySamples(std::vector<std::string> labels, std::vector<std::string> keys,
                                       std::size_t base_points)
    : labels_(std::move(labels)),
      keys_(std::move(keys)),
      metrics_(paired_metric_names()),
      base_points_(base_points),
      values_(labels_.size(), std::vector<MetricRow>(base_points * (keys_.size() + 2))) {}

void SensitivitySamples::add(std::size_t member, std::size_t controller, const StudyRunResult& result) {
  MetricRow row(metrics_.size());
  if (result.status == RunStatus::completed) {
    std::size_t m = 0;  // the metrics are numeric_metrics' columns without the flags, in order
    for (const auto& [name, value] : numeric_metrics(result))
      if (m < metrics_.size() && name == metrics_[m]) row[m++] = value && std::isfinite(*value) ? value : std::nullopt;
  }
  values_.at(controller).at(member) = std::move(row);
}

std::vector<SensitivitySamples::Row> SensitivitySamples::rows() const {
  std::vector<Row> out;
  const std::size_t k = keys_.size(), stride = k + 2;
  for (std::size_t c = 0; c < labels_.size(); ++c) {
    const auto& runs = values_[c];
    for (std::size_t m = 0; m < metrics_.size(); ++m) {
      const auto at = [&](std::size_t member) -> std::optional<double> {
        return runs[member].empty() ? std::nullopt : runs[member][m];
      };
      std::vector<SaltelliPoint> points(base_points_);
      for (std::size_t j = 0; j < base_points_; ++j) {
        points[j].a = at(j * stride);
        points[j].b = at(j * stride + 1);
        for (std::size_t i = 0; i < k; ++i) points[j].mixed.push_back(at(j * stride + 2 + i));
      }
      std::vector<Row> metric_rows;
      bool defined = false;
      for (std::size_t i = 0; i < k; ++i) {
        // Each (metric, key) resamples from a stream of its own: one index does not depend on the others.
        const SobolIndex index = sobol_index(points, i, confidence_level, default_bootstrap_resamples,
                                             derived_seed(default_bootstrap_seed, metrics_[m] + " " + keys_[i]));
        defined = defined || index.first.has_value();
        metric_rows.push_back({labels_[c], metrics_[m], keys_[i], index});
      }
      if (defined) out.insert(out.end(), metric_rows.begin(), metric_rows.end());
    }
  }
  return out;
}

std::vector<std::string> sensitivity_columns() {
  return {"variant", "metric", "key", "base_points", "points", "variance", "first", "first_low", "first_high",
          "total", "total_low", "total_high", "interval_method", "resamples"};
}

std::string sensitivity_csv(const SensitivitySamples& samples) {
  std::string csv = csv_line(sensitivity_columns());
  for (const auto& r : samples.rows()) {
    const SobolIndex& s = r.index;
    csv += csv_line({r.variant, r.metric, r.key, std::to_string(samples.base_points()), std::to_string(s.points),
                     format_real(s.variance), cell(s.first), cell(s.first_low), cell(s.first_high), cell(s.total),
                     cell(s.total_low), cell(s.total_high), s.first ? "percentile" : "",
                     s.first ? std::to_string(s.resamples) : ""});
  }
  return csv;
}

std::string sensitivity_markdown(const SensitivitySamples& samples) {
  std::string md =
      "Sobol indices of every metric for each drawn key, from Saltelli's design of " +
      std::to_string(samples.base_points()) + " base points (A, B and the " + std::to_string(samples.keys().size()) +
      " mixes A_B^i at each): the first-order index S_i (Saltelli 2010), the share of the metric's variance that the "
      "key explains alone, and the total index ST_i (Jansen), its share with every interaction it takes part in; "
      "ST_i near 0 means the key does not matter. 95% percentile bootstrap intervals over the base points (" +
      std::to_string(default_bootstrap_resamples) + " resamples, seed " + std::to_string(default_bootstrap_seed) +
      ", each metric and key its own stream). With few base points an index can come out below 0 or above 1: the "
      "interval says how far to trust it.\n\n";
  std::vector<std::vector<std::string>> rows;
  std::string variant;
  const auto flush = [&] {
    if (rows.empty()) return;
    md += "## " + variant + "\n\n" +
          markdown_table({"metric", "key", "points", "first order S_i [95%]", "total ST_i [95%]"}, rows) + "\n";
    rows.clear();
  };
  for (const auto& r : samples.rows()) {
    if (r.variant != variant) flush();
    variant = r.variant;
    rows.push_back({r.metric, r.key, std::to_string(r.index.points),
                    with_interval(r.index.first, r.index.first_low, r.index.first_high),
                    with_interval(r.index.total, r.index.total_low, r.index.total_high)});
  }
  flush();
  return md;
}

}  // namespace usv
