#include "usvtrack/studies/records/run_metrics.hpp"

#include <cmath>
#include <optional>
#include <type_traits>

#include "usvtrack/core/parameters.hpp"
#include "usvtrack/studies/records/result_fields.hpp"

namespace usv {

const char* to_string(RunStatus status) {
  switch (status) {
    case RunStatus::not_run: return "not run";
    case RunStatus::completed: return "completed";
    case RunStatus::failed: return "failed";
    case RunStatus::interrupted: return "interrupted";
    case RunStatus::not_written: return "not written";
  }
  return "not run";
}

std::optional<RunStatus> run_status_named(const std::string& word) {
  for (const RunStatus s :
       {RunStatus::not_run, RunStatus::completed, RunStatus::failed, RunStatus::interrupted, RunStatus::not_written})
    if (word == to_string(s)) return s;
  return std::nullopt;
}

std::string non_finite_metrics(const RunMetrics& metrics) {
  std::string names;
  visit_run_metrics(metrics, [&](const FieldInfo& field, const auto& value) {
    for_each_column(field, value, [&](const Column& column, const auto& scalar) {
      using Scalar = std::decay_t<decltype(scalar)>;
      bool finite = true;
      if constexpr (std::is_same_v<Scalar, double>) finite = std::isfinite(scalar);
      else if constexpr (std::is_same_v<Scalar, std::optional<double>>) finite = !scalar || std::isfinite(*scalar);
      if (!finite) names += (names.empty() ? "" : ", ") + column.name();
    });
  });
  return names;
}

std::string band_text(const Vec3& band) {
  if (band[0] == band[1] && band[1] == band[2]) return format_real(band[0]);
  return format_real(band[0]) + ", " + format_real(band[1]) + ", " + format_real(band[2]);
}

}  // namespace usv
