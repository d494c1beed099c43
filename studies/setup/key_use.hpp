#pragma once
// Whether a key acts on a run, and the refusal of an explicit key (--set, --grid, a controller
// variant's) that would act on nothing. A key acts on nothing when it belongs to a controller or a
// disturbance the run does not use, to another vessel model or reference type than the run's, or
// when none of its conditions (ParameterSpec::used_when) holds. A key named in a condition must act
// itself: ftsmc.anti_windup_gain acts only with anti_windup = back_calculation, which acts only with
// actuator limits or a thruster lag, so the gain needs them too.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "usvtrack/core/parameters.hpp"

namespace usv {

// The keys that decide each run property (core/parameters.hpp, run_property), as conditions.
using RunPropertyDefinitions = std::map<std::string, std::vector<UseClause>>;

// Makes every condition of the specs refer to full keys: a name of the spec's own section becomes
// "section.name", a run property is replaced by its definition (a clause with a property term
// becomes one clause per clause of the definition). Throws std::logic_error for a condition on a key
// that is not among the specs or on an unknown property: a declaration error, not the user's.
void resolve_conditions(std::vector<ParameterSpec>& specs, const RunPropertyDefinitions& properties);

// When the key acts, in words ("saturation.enabled = true, or with (a = x, and b other than 0)"),
// as `usvtrack keys` prints it; empty for a key that always acts. The spec's conditions resolved.
std::string use_conditions_text(const ParameterSpec& spec);

// Why a key has no effect on a run with these values, or nullopt when it has one. The reason says
// what the key acts through and what would make it act ("it acts only with saturation.enabled =
// true, and this run has saturation.enabled = 'false'"). The schema's conditions must have been
// resolved (scenario_schema() does it).
std::optional<std::string> why_unused(const ParameterSchema& schema, const ParameterValues& values,
                                      const std::string& key);

// Tracks whether the explicit overrides of a study ("key=value", each with where it came from:
// "--set", "--grid", ...) have an effect on at least one of its runs.
class OverrideUse {
 public:
  void add(const std::string& item, const std::string& origin);  // once per key; later adds are ignored
  // Marks the keys that have an effect on the run with these values.
  void record(const ParameterSchema& schema, const ParameterValues& values);
  // Throws ConfigError for the first key no recorded run uses, naming it, its section and why.
  void refuse_unused() const;

 private:
  struct Entry {
    std::string key, item, origin, reason;
    bool used = false;
  };
  std::vector<Entry> entries_;
};

// OverrideUse of one run: throws ConfigError for the first override without effect.
void refuse_unused_overrides(const ParameterSchema& schema, const ParameterValues& values,
                             const std::vector<std::string>& overrides, const std::string& origin);

}  // namespace usv
