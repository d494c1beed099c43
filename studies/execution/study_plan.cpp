#include "usvtrack/studies/execution/study_plan.hpp"

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"

namespace usv {

const std::string& StudyPlan::config_path() const {
  static const std::string none;
  return config ? config->path() : none;
}

std::vector<std::string> StudyPlan::override_items() const {
  std::vector<std::string> items;
  items.reserve(overrides.size());
  for (const auto& o : overrides) items.push_back(o.item());
  return items;
}

OverrideOrigins StudyPlan::override_origins() const {
  OverrideOrigins origins;
  for (const auto& o : overrides)
    if (!o.origin.empty()) origins.emplace(o.key, o.origin);
  return origins;
}

ParameterValues StudyPlan::base_values() const { return config->resolve(override_items(), override_origins()); }

std::vector<StudyOverride> set_overrides(const std::vector<std::string>& items, const std::string& option) {
  std::vector<StudyOverride> overrides;
  for (const auto& item : items) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw ConfigError(option + " '" + printable(item) + "': expected key=value, for example " + option +
                        " pt-ntsmc.predefined_time=2");
    StudyOverride o;
    o.key = item.substr(0, eq);
    o.value = item.substr(eq + 1);
    o.option = option;
    overrides.push_back(std::move(o));
  }
  return overrides;
}

StudyPlan listed_study_plan(std::shared_ptr<const ScenarioSource> config, const std::vector<std::string>& overrides,
                            std::vector<StudyRunSpec> runs, const std::string& out_dir, const StudyOptions& options) {
  StudyPlan plan;
  plan.kind = options.kind.empty() ? options.label : options.kind;
  plan.config = std::move(config);
  plan.overrides = set_overrides(overrides);
  plan.runs = StudyRuns::listed(std::move(runs));
  plan.out_dir = out_dir;
  plan.options = options;
  return plan;
}

}  // namespace usv
