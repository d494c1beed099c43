#include "usvtrack/studies/drivers/ensemble.hpp"

#include <ostream>

#include "usvtrack/core/text.hpp"
#include "usvtrack/studies/reports/metrics_table.hpp"

namespace usv {

namespace {

std::string runs_header(const EnsembleLayout& layout) {
  std::vector<std::string> header{"index", "member"};
  if (!layout.controllers.empty()) header.push_back("variant");
  header.insert(header.end(), layout.drawn.begin(), layout.drawn.end());
  for (const auto& c : metric_columns()) header.push_back(c);
  return csv_line(header);
}

// The run's parameters are member, controller (paired) and the drawn values, in the header's order.
std::string runs_row(std::size_t index, const StudyRunSpec& spec, const StudyRunResult& result) {
  std::vector<std::string> row{std::to_string(index)};
  for (const auto& [name, value] : spec.parameters) row.push_back(value);
  for (const auto& c : metric_cells(result)) row.push_back(c);
  return csv_line(row);
}

std::string drawn_list(const EnsembleLayout& layout) {
  std::string list;
  for (const auto& d : layout.drawn) list += (list.empty() ? "`" : ", `") + d + "`";
  return list;
}

// A controller's statistics under its own heading: its sections one level down.
std::string nested(std::string md) {
  std::string out;
  std::size_t start = 0;
  while (start < md.size()) {
    const std::size_t end = md.find('\n', start);
    const std::string line = md.substr(start, end == std::string::npos ? std::string::npos : end - start + 1);
    out += (line.rfind("## ", 0) == 0 ? "#" : "") + line;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

}  // namespace

EnsembleTables::EnsembleTables(const StudyPlan& plan)
    : plan_(plan),
      layout_(*plan.ensemble),
      runs_csv_(plan.out_dir + "/runs.csv"),
      timings_csv_(plan.out_dir + "/timings.csv"),
      manifest_(plan.out_dir + "/study.json", {plan.kind, plan.config_path(), plan.override_items(), plan.ensemble->drawn}),
      samples_(plan.ensemble->controller_count()) {
  runs_csv_.write(runs_header(layout_));
  timings_csv_.write(timings_header());
  if (!layout_.controllers.empty()) paired_.emplace(layout_.controllers);
  if (layout_.base_points > 0)
    sensitivity_.emplace(layout_.controllers.empty()
                             ? std::vector<std::string>{plan.base_values().text("controller.name")}
                             : layout_.controllers,
                         layout_.drawn, layout_.base_points);
}

void EnsembleTables::add(std::size_t index, const StudyRunSpec& spec, const StudyRunResult& result) {
  runs_csv_.write(runs_row(index, spec, result));
  timings_csv_.write(timings_row(index, spec, result));
  manifest_.add_run(index, spec, result);
  const std::size_t controllers = layout_.controller_count();
  samples_[index % controllers].add(result);
  if (paired_) paired_->add(index / controllers, index % controllers, result);
  if (sensitivity_) sensitivity_->add(index / controllers, index % controllers, result);
}

void EnsembleTables::finish() {
  runs_csv_.commit();
  timings_csv_.commit();
  manifest_.commit();
  const std::string dir = plan_.out_dir + "/";
  const bool paired = paired_.has_value();

  std::vector<std::string> columns = statistics_columns();
  columns.insert(columns.begin(), "variant");
  std::string csv = csv_line(columns);
  std::string md = "# Ensemble\n\nScenario: `" + (plan_.config_path().empty() ? std::string("defaults") : plan_.config_path()) +
                   "`, " + std::to_string(layout_.members) + " members drawing " + drawn_list(layout_) + " by the " +
                   layout_.design + " design" +
                   (layout_.base_points ? " (" + std::to_string(layout_.base_points) + " base points)" : "") +
                   " from seed " + std::to_string(layout_.seed) + ", " +
                   (paired ? "each run for every controller on the same draws" : "one controller") + ".\n\n";
  for (std::size_t c = 0; c < samples_.size(); ++c) {
    const std::string label = paired ? layout_.controllers[c] : plan_.base_values().text("controller.name");
    for (auto& row : statistics_cells(samples_[c])) {
      row.insert(row.begin(), label);
      csv += csv_line(row);
    }
    if (paired) md += "## " + label + "\n\n" + nested(statistics_markdown(samples_[c])) + "\n";
    else md += statistics_markdown(samples_[c]);
  }
  write_file_atomically(dir + "statistics.csv", csv);
  write_file_atomically(dir + "statistics.md", md);
  if (sensitivity_) {
    write_file_atomically(dir + "sensitivity.csv", sensitivity_csv(*sensitivity_));
    write_file_atomically(dir + "sensitivity.md", "# Ensemble: global sensitivity\n\n" +
                                                      sensitivity_markdown(*sensitivity_));
  }
  if (!paired) return;

  for (const auto& text : layout_.claims)
    judgements_.push_back(
        judge_paired_claim(*paired_, parse_paired_claim(text, layout_.controllers, paired_->metrics(), "--claim")));
  const std::vector<PairedMetric> comparisons = paired_comparisons(*paired_);
  write_file_atomically(dir + "comparison.csv", comparison_csv(comparisons));
  write_file_atomically(dir + "claims.csv", claims_csv(judgements_));
  write_file_atomically(dir + "comparison.md", "# Ensemble: paired comparison\n\n" + std::to_string(layout_.members) +
                                                   " members, each controller against " + layout_.controllers[0] +
                                                   ".\n\n" + comparison_markdown(comparisons, judgements_));
}

std::pair<std::size_t, std::size_t> EnsembleTables::violated_claims() const {
  std::size_t violated = 0;
  for (const auto& j : judgements_) violated += j.verdict == Verdict::violated;
  return {violated, judgements_.size()};
}

void EnsembleTables::report(std::ostream& out, const StudyTally& tally) const {
  out << "ensemble: " << layout_.members << " members";
  if (!layout_.controllers.empty()) out << " x " << layout_.controllers.size() << " controllers";
  out << ", " << tally.failed << " runs failed; wrote " << plan_.out_dir << "/runs.csv"
      << (layout_.controllers.empty() ? "" : ", comparison.csv") << "\n";
  for (const auto& j : judgements_) out << "claim '" << j.claim.text << "': " << verdict_name(j.verdict) << "\n";
}

}  // namespace usv
