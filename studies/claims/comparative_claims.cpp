#include "usvtrack/studies/claims/comparative_claims.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>

#include "usvtrack/studies/setup/controller_variant.hpp"
#include "usvtrack/studies/reports/metrics_table.hpp"

namespace usv {

namespace {

constexpr double rounding = 0.05;  // the paper prints reductions to 0.1 percentage points
const char* const dof_names[3] = {"x", "y", "psi"};

const StudyRunResult* find_run(const ComparisonRuns& runs, const std::string& label) {
  for (const auto& [l, r] : runs)
    if (l == label && r.status == RunStatus::completed) return &r;
  return nullptr;
}

std::optional<double> reduction(const ComparisonRuns& runs, const std::string& proposed, const std::string& baseline,
                                const std::string& metric, int dof) {
  const StudyRunResult* p = find_run(runs, proposed);
  const StudyRunResult* b = find_run(runs, baseline);
  if (!p || !b) return std::nullopt;
  const double mp = metric == "iae" ? p->metrics.iae[dof] : p->metrics.itae[dof];
  const double mb = metric == "iae" ? b->metrics.iae[dof] : b->metrics.itae[dof];
  if (!(mb > 0.0) || !std::isfinite(mp) || !std::isfinite(mb)) return std::nullopt;
  return 100.0 * (1.0 - mp / mb);
}

std::string pct(std::optional<double> v) {
  if (!v) return "-";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f%%", *v);
  return buffer;
}

}  // namespace

Verdict mean_at_least(const SampleStatistics& values, double threshold) {
  if (!values.mean_low || !values.mean_high) return Verdict::not_reached;
  if (*values.mean_low >= threshold) return Verdict::holds;
  if (*values.mean_high < threshold) return Verdict::violated;
  return Verdict::inconclusive;
}

std::vector<ReductionClaim> evaluate_reduction_claims(const ComparativeClaimPlan& plan, const ComparisonRuns& sea,
                                                      const std::vector<ComparisonRuns>& seas) {
  std::vector<ReductionClaim> out;
  for (const auto& [label, result] : sea) {
    if (label == plan.proposed) continue;
    const std::string controller = variant_controller(label);
    for (const std::string metric : {"iae", "itae"}) {
      const auto& claimed = metric == "iae" ? plan.iae_reduction : plan.itae_reduction;
      const auto it = claimed.find(controller);
      if (it == claimed.end()) continue;
      for (int i = 0; i < 3; ++i) {
        ReductionClaim c;
        c.baseline = label;
        c.metric = metric;
        c.dof = i;
        c.claimed = it->second[i];
        c.on_sea = reduction(sea, plan.proposed, label, metric, i);
        if (c.on_sea) c.verdict_on_sea = *c.on_sea >= c.claimed - rounding ? Verdict::holds : Verdict::violated;
        std::vector<double> values;
        std::size_t better = 0;
        for (const auto& realization : seas)
          if (const auto r = reduction(realization, plan.proposed, label, metric, i)) {
            values.push_back(*r);
            better += *r > 0.0;
          }
        c.seas = values.size();
        c.over_seas = describe(values);
        c.better = wilson_interval(better, values.size());
        c.verdict_over_seas = mean_at_least(c.over_seas, c.claimed - rounding);
        out.push_back(c);
      }
    }
  }
  return out;
}

std::vector<ClaimResult> reduction_claim_records(const std::vector<ReductionClaim>& claims) {
  std::vector<ClaimResult> out;
  for (const auto& c : claims) {
    ClaimResult r;
    const std::string metric = c.metric == "iae" ? "IAE" : "ITAE";
    r.name = "reduction." + c.metric + "_" + dof_names[c.dof] + ".vs." + c.baseline;
    r.statement = "the proposed law reduces " + metric + "_" + dof_names[c.dof] + " by " + pct(c.claimed) +
                  " against " + variant_display_name(c.baseline) + (c.metric == "iae" ? " (Table 4's text)" : " (Table 5's text)");
    r.inequality = "100 (1 - " + metric + "_proposed / " + metric + "_baseline) >= " + pct(c.claimed) +
                   (c.seas > 0 ? ", for the lower end of the 95% interval of its mean over the seas"
                               : ", on the comparison's sea");
    r.equations = c.metric == "iae" ? "Table 4" : "Table 5";
    r.bound = {{"claimed_reduction_percent", c.claimed}};
    r.margin_unit = "percentage points";
    if (c.on_sea) r.measured.push_back({"reduction_on_sea_percent", *c.on_sea});
    if (c.seas > 0) {
      r.measured.push_back({"seas", static_cast<double>(c.seas)});
      r.measured.push_back({"mean_reduction_percent", c.over_seas.mean});
      if (c.over_seas.mean_low) {
        r.measured.push_back({"mean_reduction_low_percent", *c.over_seas.mean_low});
        r.measured.push_back({"mean_reduction_high_percent", *c.over_seas.mean_high});
        r.margin = *c.over_seas.mean_low - c.claimed;
      }
      r.measured.push_back({"fraction_of_seas_better", c.better.fraction});
      r.verdict = c.verdict_over_seas;
      r.note = "on the comparison's sea: " + pct(c.on_sea) + " (" + verdict_name(c.verdict_on_sea) + ")";
    } else {
      r.verdict = c.verdict_on_sea;
      if (c.on_sea) r.margin = *c.on_sea - c.claimed;
    }
    if (!c.on_sea && c.seas == 0) r.note = "a run of the pair did not complete";
    out.push_back(r);
  }
  return out;
}

std::string reduction_claims_markdown(const std::vector<ReductionClaim>& claims, long seeds) {
  // One table per baseline controller (its claimed reductions in the header), one row per variant.
  std::vector<std::string> controllers;
  for (const auto& c : claims) {
    const std::string controller = variant_controller(c.baseline);
    if (std::find(controllers.begin(), controllers.end(), controller) == controllers.end()) controllers.push_back(controller);
  }
  std::string md;
  for (const auto& controller : controllers) {
    std::vector<std::string> header{"against " + variant_display_name(controller)};
    std::vector<std::string> variants;
    std::map<std::string, std::vector<const ReductionClaim*>> by_variant;
    for (const auto& c : claims) {
      if (variant_controller(c.baseline) != controller) continue;
      if (!by_variant.count(c.baseline)) variants.push_back(c.baseline);
      by_variant[c.baseline].push_back(&c);
    }
    for (const auto* c : by_variant[variants.front()])
      header.push_back(std::string(c->metric == "iae" ? "IAE_" : "ITAE_") + dof_names[c->dof] + ", claimed " +
                       pct(c->claimed));
    header.push_back("claims that hold");
    std::vector<std::vector<std::string>> rows;
    for (const auto& v : variants) {
      std::vector<std::string> row{v == controller ? variant_display_name(v) + " (as written)" : variant_display_name(v)};
      int holding = 0, total = 0;
      for (const auto* c : by_variant[v]) {
        const Verdict verdict = seeds > 0 ? c->verdict_over_seas : c->verdict_on_sea;
        std::string text;
        if (seeds > 0 && c->seas > 0) {
          text = pct(c->over_seas.mean);
          if (c->over_seas.mean_low) text += " [" + pct(c->over_seas.mean_low) + ", " + pct(c->over_seas.mean_high) + "]";
          text += ", better in " + std::to_string(c->better.successes) + "/" + std::to_string(c->better.trials);
        } else {
          text = pct(c->on_sea);
        }
        row.push_back(text + ": **" + verdict_name(verdict) + "**");
        holding += verdict == Verdict::holds;
        ++total;
      }
      row.push_back(std::to_string(holding) + " of " + std::to_string(total));
      rows.push_back(row);
    }
    md += markdown_table(header, rows) + "\n";
  }
  md += seeds > 0 ? "Each cell: the mean reduction over the " + std::to_string(seeds) +
                        " seas [its 95% interval] and in how many seas the proposed law is better at all; the "
                        "reduction on the comparison's own sea is in reduction_claims.md.\n"
                  : "Each cell: the reduction on the comparison's sea.\n";
  return md;
}

}  // namespace usv
