#include "usvtrack/studies/records/result_fields.hpp"

#include <algorithm>
#include <charconv>

#include "usvtrack/core/parameters.hpp"

namespace usv {

const char* component_name(FieldAxes axes, int component) {
  static const char* const dof[3] = {"x", "y", "psi"};
  static const char* const body[3] = {"X", "Y", "N"};
  if (component < 0 || component > 2 || axes == FieldAxes::none) return "";
  return axes == FieldAxes::dof ? dof[component] : body[component];
}

std::string Column::name() const {
  if (component < 0) return field.name;
  return std::string(field.name) + "_" + component_name(field.axes, component);
}

std::string Column::unit() const {
  const std::string all = field.unit;
  if (component < 0 || all.find('|') == std::string::npos) return all;
  std::size_t start = 0;
  for (int k = 0; k < component; ++k) start = all.find('|', start) + 1;
  const std::size_t end = all.find('|', start);
  return all.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

const char* to_string(FieldRange range) {
  switch (range) {
    case FieldRange::real: return "real";
    case FieldRange::non_negative: return ">= 0";
    case FieldRange::unit_interval: return "[0, 1]";
  }
  return "real";
}

std::string scalar_text(double v) { return format_real(v); }
std::string scalar_text(const std::optional<double>& v) { return v ? format_real(*v) : std::string(); }
std::string scalar_text(bool v) { return v ? "1" : "0"; }
std::string scalar_text(const std::optional<bool>& v) { return v ? scalar_text(*v) : std::string(); }
std::string scalar_text(int v) { return std::to_string(v); }
std::string scalar_text(long v) { return std::to_string(v); }
std::string scalar_text(std::size_t v) { return std::to_string(v); }
std::string scalar_text(const std::string& v) { return v; }

namespace {
template <class T>
bool parse_whole(const std::string& text, T& v) {
  T parsed{};
  const auto r = std::from_chars(text.data(), text.data() + text.size(), parsed);
  if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size()) return false;
  v = parsed;
  return true;
}
}  // namespace

bool read_scalar_text(const std::string& text, double& v) { return parse_whole(text, v); }
bool read_scalar_text(const std::string& text, std::optional<double>& v) {
  if (text.empty()) {
    v.reset();
    return true;
  }
  double x = 0.0;
  if (!parse_whole(text, x)) return false;
  v = x;
  return true;
}
bool read_scalar_text(const std::string& text, bool& v) {
  if (text != "0" && text != "1") return false;
  v = text == "1";
  return true;
}
bool read_scalar_text(const std::string& text, std::optional<bool>& v) {
  if (text.empty()) {
    v.reset();
    return true;
  }
  bool b = false;
  if (!read_scalar_text(text, b)) return false;
  v = b;
  return true;
}
bool read_scalar_text(const std::string& text, int& v) { return parse_whole(text, v); }
bool read_scalar_text(const std::string& text, long& v) { return parse_whole(text, v); }
bool read_scalar_text(const std::string& text, std::size_t& v) { return parse_whole(text, v); }
bool read_scalar_text(const std::string& text, std::string& v) {
  v = text;
  return true;
}

std::string scalar_text(RunStatus v) { return to_string(v); }

bool read_scalar_text(const std::string& text, RunStatus& v) {
  const auto status = run_status_named(text);
  if (status) v = *status;
  return status.has_value();
}

std::vector<Column> result_columns() {
  std::vector<Column> columns;
  StudyRunResult r;
  visit_study_run_result(r, [&](const FieldInfo& field, auto& value) {
    if (!field.tabulated) return;
    for_each_column(field, value, [&](const Column& c, auto&) { columns.push_back(c); });
  });
  return columns;
}

}  // namespace usv

namespace usv {

namespace {

std::string summary_path(const std::string& name, bool metric) {
  if (metric) return "metrics." + name;
  if (name == "status" || name == "controller") return name;
  if (name == "reason") return "failure_reason";
  if (name == "t_final") return "final_state.t";
  if (name == "wall_s") return "timing.wall_s";
  return "solver." + name;
}

std::string cell_text(std::string s) {
  for (std::size_t p = 0; (p = s.find('|', p)) != std::string::npos; p += 2) s.replace(p, 1, "\\|");
  return s;
}

}  // namespace

std::string result_fields_markdown() {
  std::string md = "| column in runs.csv, metrics.csv | unit | range | summary.json | meaning |\n|---|---|---|---|---|\n";
  StudyRunResult r;
  auto row = [&](bool metric) {
    return [&md, metric](const FieldInfo& field, const auto& value) {
      std::string columns;
      std::vector<std::string> unit_of;
      for_each_column(field, value, [&](const Column& c, const auto&) {
        columns += (columns.empty() ? "" : ", ") + ("`" + c.name() + "`");
        unit_of.push_back(c.unit());
      });
      std::string units = unit_of.front();
      if (std::any_of(unit_of.begin(), unit_of.end(), [&](const std::string& u) { return u != unit_of.front(); })) {
        units.clear();
        for (const auto& u : unit_of) units += (units.empty() ? "" : " / ") + u;
      }
      if (!field.tabulated) columns = "(timings.csv: `" + std::string(field.name) + "`)";
      std::string where = "`" + summary_path(field.name, metric) + "`";
      if (field.axes != FieldAxes::none) where += " (3 values)";
      const bool numeric = !std::is_same_v<std::decay_t<decltype(value)>, std::string> &&
                           !std::is_same_v<std::decay_t<decltype(value)>, RunStatus>;
      md += "| " + columns + " | " + cell_text(units.empty() ? "-" : units) + " | " +
            (numeric ? to_string(field.range) : "-") + " | " + where + " | " +
            cell_text(field.description) + " |\n";
    };
  };
  visit_run_identity(r, row(false));
  visit_run_metrics(r.metrics, row(true));
  visit_run_cost(r, row(false));
  return md;
}

}  // namespace usv
