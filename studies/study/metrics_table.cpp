#include "studies/study/metrics_table.hpp"

#include <cstdio>
#include <sstream>

#include "core/parameters.hpp"

namespace usv {

namespace {

const char* const dofs[3] = {"x", "y", "psi"};
const char* const axes[3] = {"X", "Y", "N"};

std::string cell(std::optional<double> v) { return v ? format_real(*v) : std::string(); }

}  // namespace

std::vector<std::pair<std::string, std::optional<double>>> numeric_metrics(const StudyRunResult& r) {
  const auto& m = r.metrics;
  const bool ok = r.status == "completed";
  std::vector<std::pair<std::string, std::optional<double>>> out;
  auto add = [&](const std::string& name, std::optional<double> v) { out.emplace_back(name, ok ? v : std::nullopt); };
  for (int i = 0; i < 3; ++i) add(std::string("iae_") + dofs[i], m.iae[i]);
  for (int i = 0; i < 3; ++i) add(std::string("itae_") + dofs[i], m.itae[i]);
  for (int i = 0; i < 3; ++i) add(std::string("convergence_time_") + dofs[i], m.convergence_time[i]);
  add("convergence_time", m.convergence_time_overall);
  add("predefined_time", m.predefined_time);
  for (int i = 0; i < 3; ++i) add(std::string("peak_tau_") + axes[i], m.peak_tau[i]);
  for (int i = 0; i < 3; ++i) add(std::string("control_energy_") + axes[i], m.control_energy[i]);
  for (int i = 0; i < 3; ++i) add(std::string("chattering_") + axes[i], m.chattering_index[i]);
  add("duration", m.duration);
  add("convergence_tolerance", m.tolerance);
  out.emplace_back("t_final", r.t_final);
  out.emplace_back("steps", static_cast<double>(r.steps));
  out.emplace_back("rhs_evals", static_cast<double>(r.rhs_evals));
  return out;
}

std::vector<std::string> metric_columns() {
  std::vector<std::string> names{"status", "reason", "converged", "converged_within_T"};
  for (const auto& [name, value] : numeric_metrics(StudyRunResult{})) names.push_back(name);
  return names;
}

std::vector<std::string> metric_cells(const StudyRunResult& r) {
  const auto& m = r.metrics;
  const bool ok = r.status == "completed";
  std::vector<std::string> cells{r.status, r.reason};
  cells.push_back(ok ? (m.convergence_time_overall ? "true" : "false") : "");
  std::string within;
  if (ok && m.predefined_time)
    within = m.convergence_time_overall && *m.convergence_time_overall <= *m.predefined_time ? "true" : "false";
  cells.push_back(within);
  for (const auto& [name, value] : numeric_metrics(r)) cells.push_back(cell(value));
  return cells;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string csv_line(const std::vector<std::string>& cells) {
  std::string line;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i) line += ',';
    line += csv_field(cells[i]);
  }
  return line + "\n";
}

std::string timings_header() { return csv_line({"index", "label", "wall_s"}); }

std::string timings_row(std::size_t index, const StudyRunSpec& spec, const StudyRunResult& result) {
  return csv_line({std::to_string(index), spec.label, format_real(result.wall_s)});
}

std::string markdown_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  std::ostringstream s;
  auto row = [&](const std::vector<std::string>& cells) {
    s << "|";
    for (const auto& c : cells) s << " " << c << " |";
    s << "\n";
  };
  row(header);
  s << "|";
  for (std::size_t i = 0; i < header.size(); ++i) s << (i == 0 ? " --- |" : " ---: |");
  s << "\n";
  for (const auto& r : rows) row(r);
  return s.str();
}

std::string fixed(std::optional<double> value, int digits) {
  if (!value) return "-";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, *value);
  return buffer;
}

}  // namespace usv
