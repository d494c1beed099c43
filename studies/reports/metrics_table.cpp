#include "usvtrack/studies/reports/metrics_table.hpp"

#include <cstdio>
#include <sstream>
#include <type_traits>

#include "usvtrack/studies/records/result_fields.hpp"

namespace usv {

namespace {

template <class T>
std::optional<double> as_number(const T& v) {
  if constexpr (std::is_same_v<T, std::string>) {
    return std::nullopt;
  } else if constexpr (std::is_same_v<T, std::optional<double>>) {
    return v;
  } else if constexpr (std::is_same_v<T, std::optional<bool>>) {
    return v ? std::optional<double>(*v ? 1.0 : 0.0) : std::nullopt;
  } else {
    return static_cast<double>(v);
  }
}

bool completed(const StudyRunResult& r) { return r.status == RunStatus::completed; }

}  // namespace

std::vector<std::string> metric_columns() {
  std::vector<std::string> names;
  StudyRunResult r;
  visit_study_run_result(r, [&](const FieldInfo& field, auto& value) {
    if (!field.tabulated) return;
    for_each_column(field, value, [&](const Column& c, auto&) { names.push_back(c.name()); });
  });
  return names;
}

std::vector<std::string> metric_cells(const StudyRunResult& r) {
  std::vector<std::string> cells;
  auto put = [&](bool keep) {
    return [&cells, keep](const FieldInfo& field, const auto& value) {
      if (!field.tabulated) return;
      for_each_column(field, value,
                      [&](const Column&, const auto& scalar) { cells.push_back(keep ? scalar_text(scalar) : ""); });
    };
  };
  visit_run_identity(r, put(true));
  visit_run_metrics(r.metrics, put(completed(r)));
  visit_run_cost(r, put(true));
  return cells;
}

std::vector<std::pair<std::string, std::optional<double>>> numeric_metrics(const StudyRunResult& r) {
  std::vector<std::pair<std::string, std::optional<double>>> out;
  auto put = [&](bool keep) {
    return [&out, keep](const FieldInfo& field, const auto& value) {
      if (!field.tabulated) return;
      for_each_column(field, value, [&](const Column& c, const auto& scalar) {
        using T = std::decay_t<decltype(scalar)>;
        if constexpr (!std::is_same_v<T, std::string>) out.emplace_back(c.name(), keep ? as_number(scalar) : std::nullopt);
      });
    };
  };
  visit_run_metrics(r.metrics, put(completed(r)));
  visit_run_cost(r, put(true));
  return out;
}

std::vector<std::string> parameter_columns(const std::string& key, const ParameterSchema& schema) {
  const ParameterSpec* spec = schema.find(key);
  if (!spec || spec->kind != ValueKind::vec3) return {key};
  std::vector<std::string> names;
  for (std::size_t k = 0; k < 3; ++k)
    names.push_back(key + "." + (k < spec->components.size() ? spec->components[k] : std::to_string(k)));
  return names;
}

std::vector<std::string> parameter_cells(const std::string& key, const std::string& value,
                                         const ParameterSchema& schema) {
  const ParameterSpec* spec = schema.find(key);
  if (!spec) return {value};
  switch (spec->kind) {
    case ValueKind::vec3: {
      const auto v = parse_vec3_value(*spec, value);
      if (!v) return {"", "", ""};
      return {format_real((*v)[0]), format_real((*v)[1]), format_real((*v)[2])};
    }
    case ValueKind::real: {
      const auto v = parse_real(value);
      return {v ? format_real(*v) : std::string()};
    }
    case ValueKind::integer: {  // read exactly, never through a double (a seed near 2^53)
      const auto v = parse_integer(value);
      return {v ? std::to_string(*v) : std::string()};
    }
    case ValueKind::boolean: {
      const auto v = parse_bool(value);
      return {v ? scalar_text(*v) : std::string()};
    }
    default:
      return {value};
  }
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
