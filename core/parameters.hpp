#pragma once
// Typed, range-checked parameters. Every configurable value of the framework (and of a
// plugin controller) is declared once as a ParameterSpec; text values from config files or
// the command line are checked against the specs before anything runs.
#include <cstddef>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "usvtrack/core/api.hpp"
#include "usvtrack/core/text.hpp"  // trim, printable
#include "usvtrack/core/types.hpp"

USVTRACK_API_BEGIN
namespace usv {

enum class ValueKind { real, integer, boolean, choice, vec3, text };

// One condition a key's effect depends on: `key` takes one of `values` (negated: none of them; ""
// stands for unset). `key` is a name of the spec's own section ("switching"), a full key of any
// section ("saturation.enabled"), or a property of the run ("@actuator_limits", run_property below)
// that the application defines in terms of its own keys, so that a controller can depend on what the
// actuators do without knowing how they are configured. Values compare as the key's kind reads them
// ("0" and "0.0" are one real, "on" and "true" one boolean).
struct UseTerm {
  std::string key;
  std::vector<std::string> values;
  bool negated = false;
};
// A clause holds when all its terms hold.
using UseClause = std::vector<UseTerm>;

// Properties of a run that a key may depend on (UseTerm::key): scenario_schema() replaces each by
// the keys that decide it (studies/setup/scenario.cpp).
namespace run_property {
// The actuators limit the force they deliver (ActuatorView::limits() finite): a saturation depth
// (controllers/anti_windup.hpp) is non-zero only then.
inline constexpr const char* actuator_limits = "@actuator_limits";
// The actuators deliver the command with a lag (the delivered force trails the command even within
// the limits): a deficit applied - commanded exists without limits only then.
inline constexpr const char* actuator_lag = "@actuator_lag";
}  // namespace run_property

struct ParameterSpec {
  std::string key;            // full key, "section.name"
  ValueKind kind = ValueKind::real;
  std::string default_value;  // text form; empty with optional = true means "unset"
  std::string description;
  std::string unit;
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  bool lower_open = false;  // lower bound excluded
  bool upper_open = false;
  std::vector<std::string> choices;  // for ValueKind::choice
  bool optional = false;
  // For ValueKind::vec3: what the components are, for table columns (initial.eta.x, ...).
  std::vector<std::string> components{"x", "y", "psi"};
  // For ValueKind::vec3: one real number is taken for all three components ("1e-3" reads as
  // 1e-3,1e-3,1e-3), for a key that was a scalar before it took one value per component.
  bool one_for_all = false;
  // When the key has an effect: while one of these clauses holds (pt-ntsmc.boundary_layer only with
  // switching = sat; ftsmc.anti_windup = conditional only with @actuator_limits). Empty: always. A key
  // named in a term acts through the key it names: when that key has no effect, neither has this one.
  // A value given on the command line for a key without effect is refused (scenario.hpp, why_unused).
  std::vector<UseClause> used_when;
  // Values allowed besides the range [lower, upper]: 0 where 0 turns a feature off and the range
  // excludes the small values that cannot work (actuator.time_constant: 0, or at least 1e-6 s).
  std::vector<double> also_allowed;

  std::string allowed() const;  // "1 < value < 2", "one of: sign, sat", ...
};

// Builders that keep declarations short and readable.
ParameterSpec real_param(std::string key, std::string default_value, std::string description,
                         std::string unit = "");
ParameterSpec vec3_param(std::string key, std::string default_value, std::string description,
                         std::string unit = "");
ParameterSpec choice_param(std::string key, std::string default_value, std::vector<std::string> choices,
                           std::string description);
ParameterSpec bool_param(std::string key, std::string default_value, std::string description);
ParameterSpec int_param(std::string key, std::string default_value, std::string description);
ParameterSpec text_param(std::string key, std::string default_value, std::string description);
ParameterSpec& above(ParameterSpec& spec, double lower, bool open = true);
ParameterSpec& below(ParameterSpec& spec, double upper, bool open = true);
// Conditions of ParameterSpec::used_when: when(key, values) holds while key takes one of values,
// unless(key, values) while it takes none of them, property(name) while the property of the run holds.
UseTerm when(std::string key, std::vector<std::string> values);
UseTerm unless(std::string key, std::vector<std::string> values);
UseTerm property(std::string name);
// Replaces the spec's conditions: by one clause of one term, or by the clauses given.
ParameterSpec& used_when(ParameterSpec& spec, std::string key, std::vector<std::string> values);
ParameterSpec& used_when(ParameterSpec& spec, std::vector<UseClause> clauses);
// Adds a term to every clause (to the one clause it makes when there is none).
ParameterSpec& also_needs(ParameterSpec& spec, UseTerm term);
// Allows value besides the range (ParameterSpec::also_allowed).
ParameterSpec& also_allowing(ParameterSpec& spec, double value);

// Strict numeric parsing: decimal numbers, pi, + - * / and parentheses ("-pi/6", "27/19").
// NaN and infinities are never accepted. Returns nullopt on any malformed text.
std::optional<double> parse_real(const std::string& text);
std::optional<Vec3> parse_vec3(const std::string& text);
// A vec3 key's value: three numbers, or one for all three where the spec takes one (one_for_all).
std::optional<Vec3> parse_vec3_value(const ParameterSpec& spec, const std::string& text);
// An integer written as one: decimal digits with an optional sign, read exactly (not through a
// double). Returns nullopt on anything else and on a number beyond a long.
std::optional<long> parse_integer(const std::string& text);
std::optional<bool> parse_bool(const std::string& text);
std::string format_real(double value);  // shortest text that reads back to the same double


class ParameterSchema {
 public:
  void add(ParameterSpec spec);  // throws std::logic_error on a duplicate key
  void add_all(const std::vector<ParameterSpec>& specs);
  const ParameterSpec* find(const std::string& key) const;
  const std::vector<ParameterSpec>& specs() const { return specs_; }
  // The nearest declared key by edit distance, for "did you mean" messages.
  std::optional<std::string> nearest(const std::string& key) const;

 private:
  std::vector<ParameterSpec> specs_;
  std::map<std::string, std::size_t> index_;
};

// Where the values came from, for the summary and for a note when a scenario comes from no file.
struct ValuesProvenance {
  std::string config_file;               // empty: no config file
  std::size_t keys_from_file = 0;        // keys the file set
  std::size_t keys_from_command_line = 0;  // keys --set, --controller or a grid point set
  std::string summary_file;              // run --from: the summary the values were read from
};

// Checked values for every key of a schema (defaults filled in). Only resolve() makes one,
// so a ParameterValues always satisfies its schema. Each value is parsed once, by its key's kind
// (an integer as an integer, never through a double); the text it was given as is kept beside it,
// for summary.json and reruns.
class ParameterValues {
 public:
  // Throws ConfigError naming the key, the value and what is allowed.
  // origins (optional) names where each given key came from ("file.ini:12", "--set").
  static ParameterValues resolve(const ParameterSchema& schema, const std::map<std::string, std::string>& given,
                                 const std::map<std::string, std::string>& origins = {});

  bool is_set(const std::string& key) const;
  double real(const std::string& key) const;
  long integer(const std::string& key) const;
  bool boolean(const std::string& key) const;
  Vec3 vec3(const std::string& key) const;
  const std::string& text(const std::string& key) const;  // also for choices
  std::optional<double> optional_real(const std::string& key) const;

  const std::map<std::string, std::string>& all() const { return text_; }
  ParameterValues with(const std::string& key, const std::string& value, const ParameterSchema& schema) const;

  const ValuesProvenance& provenance() const { return provenance_; }
  void set_provenance(ValuesProvenance provenance) { provenance_ = std::move(provenance); }

 private:
  // An unset optional key, a real, an integer, a boolean or a vector; choices and text are text_ alone.
  using Parsed = std::variant<std::monostate, double, long, bool, Vec3>;
  const Parsed& parsed(const std::string& key) const;
  std::map<std::string, std::string> text_;
  std::map<std::string, Parsed> parsed_;
  ValuesProvenance provenance_;
};

// A view of the keys under one section prefix: view.real("alpha") reads "pt-ntsmc.alpha".
class ParameterView {
 public:
  ParameterView(const ParameterValues& values, std::string prefix) : values_(&values), prefix_(std::move(prefix)) {}
  double real(const std::string& name) const { return values_->real(prefix_ + name); }
  long integer(const std::string& name) const { return values_->integer(prefix_ + name); }
  bool boolean(const std::string& name) const { return values_->boolean(prefix_ + name); }
  Vec3 vec3(const std::string& name) const { return values_->vec3(prefix_ + name); }
  const std::string& text(const std::string& name) const { return values_->text(prefix_ + name); }
  std::optional<double> optional_real(const std::string& name) const { return values_->optional_real(prefix_ + name); }
  bool is_set(const std::string& name) const { return values_->is_set(prefix_ + name); }
  const std::string& prefix() const { return prefix_; }
  const ParameterValues& values() const { return *values_; }

 private:
  const ParameterValues* values_;
  std::string prefix_;
};

// A resolved value for reports (summary.json's controller_parameters and the like).
struct ReportValue {
  std::string name;
  std::vector<double> numbers;  // one number or a vector
  std::string text;             // used when numbers is empty
  std::string note;             // where it came from ("solved from eq. (41)")
};
using ParameterReport = std::vector<ReportValue>;

}  // namespace usv
USVTRACK_API_END
