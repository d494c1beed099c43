#include "usvtrack/studies/drivers/paired_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <regex>
#include <type_traits>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/core/text.hpp"
#include "usvtrack/studies/claims/comparative_claims.hpp"
#include "usvtrack/studies/records/result_fields.hpp"
#include "usvtrack/studies/reports/metrics_table.hpp"

namespace usv {

namespace {

// Whether column `name` of numeric_metrics is a flag (1 or 0), which a comparison does not pair.
std::vector<bool> flag_columns() {
  std::vector<bool> flags;
  StudyRunResult r;
  auto add = [&](const FieldInfo& field, const auto& value) {
    if (!field.tabulated) return;
    for_each_column(field, value, [&](const Column&, const auto& scalar) {
      using T = std::decay_t<decltype(scalar)>;
      if constexpr (!std::is_same_v<T, std::string>)
        flags.push_back(std::is_same_v<T, bool> || std::is_same_v<T, std::optional<bool>>);
    });
  };
  visit_run_metrics(r.metrics, add);
  visit_run_cost(r, add);
  return flags;
}

std::string cell(std::optional<double> v) { return v ? format_real(*v) : std::string(); }

std::string short_number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

std::string interval_text(const SampleStatistics& s, const char* unit = "") {
  if (s.count == 0) return "-";
  std::string text = short_number(s.mean) + unit;
  if (s.mean_low) text += " [" + short_number(*s.mean_low) + unit + ", " + short_number(*s.mean_high) + unit + "]";
  return text;
}

}  // namespace

std::vector<std::string> paired_metric_names() {
  std::vector<std::string> names;
  const std::vector<bool> flags = flag_columns();
  const auto columns = numeric_metrics(StudyRunResult{});
  for (std::size_t k = 0; k < columns.size(); ++k)
    if (!flags[k]) names.push_back(columns[k].first);
  return names;
}

PairedSamples::PairedSamples(std::vector<std::string> labels)
    : labels_(std::move(labels)), metrics_(paired_metric_names()), flags_(flag_columns()) {}

void PairedSamples::add(std::size_t member, std::size_t controller, const StudyRunResult& result) {
  if (rows_.size() <= member) rows_.resize(member + 1, std::vector<MetricRow>(labels_.size()));
  MetricRow row(metrics_.size());
  if (result.status == RunStatus::completed) {
    std::size_t k = 0, m = 0;
    for (const auto& [name, value] : numeric_metrics(result)) {
      if (!flags_[k++]) row[m++] = value && std::isfinite(*value) ? value : std::nullopt;
    }
  }
  rows_[member][controller] = std::move(row);
}

std::vector<std::pair<double, double>> PairedSamples::pairs(std::size_t a, std::size_t b, std::size_t metric) const {
  std::vector<std::pair<double, double>> out;
  for (const auto& member : rows_) {
    if (member[a].empty() || member[b].empty()) continue;
    const auto& va = member[a][metric];
    const auto& vb = member[b][metric];
    if (va && vb) out.emplace_back(*va, *vb);
  }
  return out;
}

std::optional<std::size_t> PairedSamples::metric_index(const std::string& name) const {
  const auto it = std::find(metrics_.begin(), metrics_.end(), name);
  if (it == metrics_.end()) return std::nullopt;
  return static_cast<std::size_t>(it - metrics_.begin());
}

std::optional<std::size_t> PairedSamples::label_index(const std::string& label) const {
  const auto it = std::find(labels_.begin(), labels_.end(), label);
  if (it == labels_.end()) return std::nullopt;
  return static_cast<std::size_t>(it - labels_.begin());
}

PairedMetric compare_paired(const PairedSamples& samples, std::size_t a, std::size_t b, std::size_t metric) {
  PairedMetric out;
  out.a = samples.labels()[a];
  out.b = samples.labels()[b];
  out.metric = samples.metrics()[metric];
  const auto pairs = samples.pairs(a, b, metric);
  out.pairs = pairs.size();
  std::vector<double> differences, ratios, reductions;
  std::size_t wins = 0;
  for (const auto& [va, vb] : pairs) {
    out.mean_a += va / static_cast<double>(pairs.size());
    out.mean_b += vb / static_cast<double>(pairs.size());
    differences.push_back(va - vb);
    wins += va < vb;
    if (vb > 0.0) {
      ratios.push_back(va / vb);
      reductions.push_back(100.0 * (1.0 - va / vb));
    }
  }
  out.difference = describe(differences);
  out.ratio = describe(ratios);
  out.reduction = describe(reductions);
  out.wins = wilson_interval(wins, pairs.size());
  return out;
}

std::vector<PairedMetric> paired_comparisons(const PairedSamples& samples) {
  std::vector<PairedMetric> out;
  for (std::size_t b = 1; b < samples.labels().size(); ++b)
    for (std::size_t m = 0; m < samples.metrics().size(); ++m) {
      const auto pairs = samples.pairs(0, b, m);
      if (pairs.empty()) continue;
      const bool constant = std::all_of(pairs.begin(), pairs.end(), [&](const auto& p) {
        return p.first == pairs.front().first && p.second == pairs.front().second;
      });
      if (!constant) out.push_back(compare_paired(samples, 0, b, m));
    }
  return out;
}

PairedClaim parse_paired_claim(const std::string& text, const std::vector<std::string>& labels,
                               const std::vector<std::string>& metrics, const std::string& origin) {
  static const std::regex form(R"(^\s*(\S+)\s+reduces\s+(\S+)\s+by\s+at\s+least\s+(\S+?)\s*%\s*(?:against\s+(\S+))?\s*$)");
  const std::string allowed = "'A reduces METRIC by at least P% against B', A and B among --controllers, METRIC a "
                              "column of runs.csv such as iae_x (\"against B\" may be left out with two controllers)";
  const auto refuse = [&](const std::string& what) {
    throw ConfigError(origin + " '" + printable(text) + "': " + what + "; allowed: " + allowed);
  };
  std::smatch match;
  if (!std::regex_match(text, match, form)) refuse("not a claim of the allowed form");
  PairedClaim claim;
  claim.text = trim(text);
  claim.a = match[1];
  claim.metric = match[2];
  const std::optional<double> percent = parse_real(match[3]);
  if (!percent) refuse("'" + printable(match[3].str()) + "' is not a number of percent");
  claim.at_least = *percent;
  if (match[4].matched) {
    claim.b = match[4];
  } else {
    if (labels.size() != 2) refuse("'against B' is needed with " + std::to_string(labels.size()) + " controllers");
    claim.b = labels[0] == claim.a ? labels[1] : labels[0];
  }
  std::string list;
  for (const auto& l : labels) list += (list.empty() ? "" : ", ") + l;
  for (const std::string* label : {&claim.a, &claim.b})
    if (std::find(labels.begin(), labels.end(), *label) == labels.end())
      refuse("'" + printable(*label) + "' is not among the controllers (" + list + ")");
  if (claim.a == claim.b) refuse("A and B are the same controller");
  if (std::find(metrics.begin(), metrics.end(), claim.metric) == metrics.end())
    refuse("'" + printable(claim.metric) + "' is not a metric column (usvtrack fields lists them)");
  return claim;
}

ClaimJudgement judge_paired_claim(const PairedSamples& samples, const PairedClaim& claim) {
  ClaimJudgement j;
  j.claim = claim;
  j.comparison = compare_paired(samples, *samples.label_index(claim.a), *samples.label_index(claim.b),
                                *samples.metric_index(claim.metric));
  j.verdict = mean_at_least(j.comparison.reduction, claim.at_least);
  return j;
}

std::string comparison_csv(const std::vector<PairedMetric>& comparisons) {
  std::string csv = csv_line({"a", "b", "metric", "pairs", "mean_a", "mean_b", "difference_mean", "difference_low",
                              "difference_high", "ratio_mean", "ratio_low", "ratio_high", "reduction_mean",
                              "reduction_low", "reduction_high", "wins", "win_rate", "win_low", "win_high"});
  for (const auto& c : comparisons) {
    std::vector<std::string> row{c.a, c.b, c.metric, std::to_string(c.pairs), format_real(c.mean_a), format_real(c.mean_b)};
    for (const SampleStatistics* s : {&c.difference, &c.ratio, &c.reduction}) {
      row.push_back(s->count ? format_real(s->mean) : "");
      row.push_back(cell(s->mean_low));
      row.push_back(cell(s->mean_high));
    }
    row.insert(row.end(), {std::to_string(c.wins.successes), format_real(c.wins.fraction), format_real(c.wins.low),
                           format_real(c.wins.high)});
    csv += csv_line(row);
  }
  return csv;
}

std::string claims_csv(const std::vector<ClaimJudgement>& judgements) {
  std::string csv = csv_line({"claim", "a", "b", "metric", "at_least", "pairs", "reduction_mean", "reduction_low",
                              "reduction_high", "verdict"});
  for (const auto& j : judgements) {
    const auto& r = j.comparison.reduction;
    csv += csv_line({j.claim.text, j.claim.a, j.claim.b, j.claim.metric, format_real(j.claim.at_least),
                     std::to_string(r.count), r.count ? format_real(r.mean) : "", cell(r.mean_low), cell(r.mean_high),
                     verdict_name(j.verdict)});
  }
  return csv;
}

std::string comparison_markdown(const std::vector<PairedMetric>& comparisons,
                                const std::vector<ClaimJudgement>& judgements) {
  std::string md = "## Paired comparison\n\nEvery controller ran on each member's same conditions (common random "
                   "numbers); each value is over the members where both runs completed. Intervals are 95%: "
                   "Student-t for the means of the paired differences, ratios and reductions, Wilson for the win "
                   "rate (A < B: lower is better).\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& c : comparisons)
    rows.push_back({c.a + " vs " + c.b, c.metric, std::to_string(c.pairs), short_number(c.mean_a), short_number(c.mean_b),
                    interval_text(c.difference), interval_text(c.ratio), interval_text(c.reduction, "%"),
                    std::to_string(c.wins.successes) + " of " + std::to_string(c.wins.trials) + " (" +
                        short_number(100.0 * c.wins.fraction) + "% [" + short_number(100.0 * c.wins.low) + "%, " +
                        short_number(100.0 * c.wins.high) + "%])"});
  md += markdown_table({"A vs B", "metric", "pairs", "mean A", "mean B", "A - B", "A / B", "reduction", "A wins"}, rows);
  if (!judgements.empty()) {
    md += "\n## Claims\n\nA claim holds when the 95% interval of the mean paired reduction lies at or above the "
          "claimed percentage, is violated when it lies below it, and is inconclusive otherwise (the rule of the "
          "comparative claims of section 5.2).\n\n";
    std::vector<std::vector<std::string>> claim_rows;
    for (const auto& j : judgements)
      claim_rows.push_back({j.claim.text, std::to_string(j.comparison.reduction.count),
                            interval_text(j.comparison.reduction, "%"), verdict_name(j.verdict)});
    md += markdown_table({"claim", "pairs", "mean reduction [95%]", "verdict"}, claim_rows);
  }
  return md;
}

}  // namespace usv
