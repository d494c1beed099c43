#pragma once
// Whether a controller's report (summary.json's controller_parameters) holds every resolved key of
// its section with the value the scenario gave it: the report is its parameter struct's
// (parameter_report), whatever the law adds after it.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "usvtrack/studies/setup/scenario.hpp"

namespace usv::testing {

inline void check_reported_keys(const std::string& controller, const std::vector<std::string>& overrides) {
  std::vector<std::string> given = overrides;
  given.push_back("controller.name=" + controller);
  const Scenario scenario(load_scenario_values(std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini", given));
  const ParameterReport report = scenario.controller().parameters();
  const ParameterValues& values = scenario.values();
  const std::string prefix = controller + ".";
  const ParameterSchema schema = scenario_schema();
  int keys = 0;
  for (const auto& spec : schema.specs()) {
    if (spec.key.compare(0, prefix.size(), prefix) != 0 || !values.is_set(spec.key)) continue;
    ++keys;
    const std::string name = spec.key.substr(prefix.size());
    const ReportValue* entry = nullptr;
    for (const auto& r : report)
      if (r.name == name) entry = &r;
    INFO(spec.key);
    REQUIRE(entry);
    switch (spec.kind) {
      case ValueKind::real: CHECK(entry->numbers == std::vector<double>{values.real(spec.key)}); break;
      case ValueKind::integer:
        CHECK(entry->numbers == std::vector<double>{static_cast<double>(values.integer(spec.key))});
        break;
      case ValueKind::vec3: {
        const Vec3 v = values.vec3(spec.key);
        CHECK(entry->numbers == std::vector<double>{v[0], v[1], v[2]});
        break;
      }
      case ValueKind::boolean: CHECK(entry->text == (values.boolean(spec.key) ? "true" : "false")); break;
      case ValueKind::choice:
      case ValueKind::text: CHECK(entry->text == values.text(spec.key)); break;
    }
  }
  CHECK(keys > 5);
}

}  // namespace usv::testing
