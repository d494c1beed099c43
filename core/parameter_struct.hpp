#pragma once
// One declaration per parameter. A component's parameters are one struct whose serialize(Archive&)
// names each field once, with its default (as a config file writes it), description and unit, and
// the bounds and conditions the returned Field adds; the schema (`usvtrack keys`), the reader with
// its checks, the report in summary.json, the text a config would hold (for a program that builds
// its values from structs) and the Python module's view all come from that one function:
//
//   struct PdParameters {
//     Vec3 kp, kd;
//     Switching switching = Switching::sat;
//     std::optional<double> limit;
//     template <class Archive>
//     void serialize(Archive& a) {
//       a.vec3("kp", kp, "2,2,1", "proportional gains", "N/m, N/m, N m/rad").above(0);
//       a.vec3("kd", kd, "4,4,2", "derivative gains").above(0, false);
//       a.choice("switching", switching, "sat", {{"sat", Switching::sat}, {"sign", Switching::sign}}, "switching");
//       a.optional_real("limit", limit, "largest |tau|: empty, none", "N").above(0);
//     }
//   };
//
// parameter_specs<PdParameters>() are its specs (keys relative to its section), read_parameters<PdParameters>(view)
// its values, parameter_report(p) its report. A struct may also have `void check(const std::string& prefix) const`,
// called after reading, for conditions between its fields (it throws ConfigError naming the keys). Integers are
// read as integers and choices turned into their enum once, when the struct is read.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "usvtrack/core/api.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/core/types.hpp"

USVTRACK_API_BEGIN
namespace usv {

// The bounds and conditions of one field; each call changes the spec being built, and does
// nothing when the archive builds none (reading, reporting).
class Field {
 public:
  explicit Field(ParameterSpec* spec = nullptr) : spec_(spec) {}
  Field& above(double lower, bool open = true);      // value > lower (>= with open = false)
  Field& below(double upper, bool open = true);      // value < upper (<= with open = false)
  Field& at_least(double lower) { return above(lower, false); }
  Field& at_most(double upper) { return below(upper, false); }
  Field& used_when(std::string key, std::vector<std::string> values);  // ParameterSpec::used_when
  Field& used_when(std::vector<UseClause> clauses);
  Field& also_needs(UseTerm term);
  Field& also_allowing(double value);
  Field& components(std::vector<std::string> names);  // of a vec3, for table columns

 private:
  ParameterSpec* spec_;
};

// A choice's words and the values they stand for, in the order `usvtrack keys` lists them.
template <class T>
using Choices = std::vector<std::pair<std::string, T>>;

// Builds the specs of a struct's fields, keys prefixed with `prefix` ("" or "pt-ntsmc.").
class SchemaArchive {
 public:
  explicit SchemaArchive(std::string prefix = "") : prefix_(std::move(prefix)) {}
  Field real(const char* name, double&, std::string default_text, std::string description, std::string unit = "");
  Field optional_real(const char* name, std::optional<double>&, std::string description, std::string unit = "");
  // A real that may be left empty, and then takes another field's value (declared before it):
  // settling_time empty means T_c = T.
  Field real_or(const char* name, double&, const double& otherwise, std::string description, std::string unit = "");
  template <class Int, std::enable_if_t<std::is_integral_v<Int> && !std::is_same_v<Int, bool>, int> = 0>
  Field integer(const char* name, Int&, std::string default_text, std::string description) {
    return add(int_param(prefix_ + name, std::move(default_text), std::move(description)));
  }
  Field boolean(const char* name, bool&, std::string default_text, std::string description);
  Field vec3(const char* name, Vec3&, std::string default_text, std::string description, std::string unit = "");
  Field optional_vec3(const char* name, std::optional<Vec3>&, std::string description, std::string unit = "");
  // Three values, or one written for all three (a key that was one number before it took one per
  // component: convergence_tolerance = 1e-3 still means 1e-3 for x, y and psi).
  Field vec3_or_one(const char* name, Vec3&, std::string default_text, std::string description, std::string unit = "");
  Field text(const char* name, std::string&, std::string default_text, std::string description);
  // A text that may be left empty (unset): a file to read instead of generating something.
  Field optional_text(const char* name, std::optional<std::string>&, std::string description);
  Field choice(const char* name, std::string&, std::string default_text, std::vector<std::string> words,
               std::string description);
  template <class T, std::enable_if_t<std::is_enum_v<T>, int> = 0>
  Field choice(const char* name, T&, std::string default_text, const Choices<T>& choices, std::string description) {
    std::vector<std::string> words;
    for (const auto& c : choices) words.push_back(c.first);
    return add(choice_param(prefix_ + name, std::move(default_text), std::move(words), std::move(description)));
  }

  std::vector<ParameterSpec>& specs() { return specs_; }

 private:
  Field add(ParameterSpec spec);
  std::string prefix_;
  std::vector<ParameterSpec> specs_;
};

// Fills a struct's fields from checked values (the keys under `prefix`).
class ReadArchive {
 public:
  ReadArchive(const ParameterValues& values, std::string prefix) : values_(values), prefix_(std::move(prefix)) {}
  Field real(const char* name, double& field, const std::string&, const std::string&, const std::string& = "") {
    field = values_.real(prefix_ + name);
    return Field();
  }
  Field optional_real(const char* name, std::optional<double>& field, const std::string&, const std::string& = "") {
    field = values_.optional_real(prefix_ + name);
    return Field();
  }
  Field real_or(const char* name, double& field, const double& otherwise, const std::string&, const std::string& = "") {
    field = values_.optional_real(prefix_ + name).value_or(otherwise);
    return Field();
  }
  template <class Int, std::enable_if_t<std::is_integral_v<Int> && !std::is_same_v<Int, bool>, int> = 0>
  Field integer(const char* name, Int& field, const std::string&, const std::string&) {
    field = static_cast<Int>(values_.integer(prefix_ + name));  // the schema bounds it to Int's range
    return Field();
  }
  Field boolean(const char* name, bool& field, const std::string&, const std::string&) {
    field = values_.boolean(prefix_ + name);
    return Field();
  }
  Field vec3(const char* name, Vec3& field, const std::string&, const std::string&, const std::string& = "") {
    field = values_.vec3(prefix_ + name);
    return Field();
  }
  Field optional_vec3(const char* name, std::optional<Vec3>& field, const std::string&, const std::string& = "") {
    field = values_.is_set(prefix_ + name) ? std::optional<Vec3>(values_.vec3(prefix_ + name)) : std::nullopt;
    return Field();
  }
  Field vec3_or_one(const char* name, Vec3& field, const std::string&, const std::string&, const std::string& = "") {
    field = values_.vec3(prefix_ + name);  // one number was read as three equal ones
    return Field();
  }
  Field text(const char* name, std::string& field, const std::string&, const std::string&) {
    field = values_.text(prefix_ + name);
    return Field();
  }
  Field optional_text(const char* name, std::optional<std::string>& field, const std::string&) {
    field = values_.is_set(prefix_ + name) ? std::optional<std::string>(values_.text(prefix_ + name)) : std::nullopt;
    return Field();
  }
  Field choice(const char* name, std::string& field, const std::string&, const std::vector<std::string>&,
               const std::string&) {
    field = values_.text(prefix_ + name);
    return Field();
  }
  template <class T, std::enable_if_t<std::is_enum_v<T>, int> = 0>
  Field choice(const char* name, T& field, const std::string&, const Choices<T>& choices, const std::string&) {
    const std::string& word = values_.text(prefix_ + name);
    for (const auto& c : choices)
      if (c.first == word) {
        field = c.second;
        return Field();
      }
    throw ConfigError("key '" + prefix_ + name + "' = '" + printable(word) + "' is not one of its choices");
  }

 private:
  const ParameterValues& values_;
  std::string prefix_;
};

// The fields as summary.json reports them (controller_parameters and the like): a number, three,
// or text; an unset optional field is left out.
class ReportArchive {
 public:
  Field real(const char* name, double& field, const std::string&, const std::string&, const std::string& = "") {
    report_.push_back({name, {field}, "", ""});
    return Field();
  }
  Field optional_real(const char* name, std::optional<double>& field, const std::string&, const std::string& = "") {
    if (field) report_.push_back({name, {*field}, "", ""});
    return Field();
  }
  Field real_or(const char* name, double& field, const double&, const std::string&, const std::string& = "") {
    report_.push_back({name, {field}, "", ""});
    return Field();
  }
  template <class Int, std::enable_if_t<std::is_integral_v<Int> && !std::is_same_v<Int, bool>, int> = 0>
  Field integer(const char* name, Int& field, const std::string&, const std::string&) {
    report_.push_back({name, {static_cast<double>(field)}, "", ""});
    return Field();
  }
  Field boolean(const char* name, bool& field, const std::string&, const std::string&) {
    report_.push_back({name, {}, field ? "true" : "false", ""});
    return Field();
  }
  Field vec3(const char* name, Vec3& field, const std::string&, const std::string&, const std::string& = "") {
    report_.push_back({name, {field[0], field[1], field[2]}, "", ""});
    return Field();
  }
  Field optional_vec3(const char* name, std::optional<Vec3>& field, const std::string&, const std::string& = "") {
    if (field) report_.push_back({name, {(*field)[0], (*field)[1], (*field)[2]}, "", ""});
    return Field();
  }
  Field vec3_or_one(const char* name, Vec3& field, const std::string&, const std::string&, const std::string& = "") {
    report_.push_back({name, {field[0], field[1], field[2]}, "", ""});
    return Field();
  }
  Field text(const char* name, std::string& field, const std::string&, const std::string&) {
    report_.push_back({name, {}, field, ""});
    return Field();
  }
  Field optional_text(const char* name, std::optional<std::string>& field, const std::string&) {
    if (field) report_.push_back({name, {}, *field, ""});
    return Field();
  }
  Field choice(const char* name, std::string& field, const std::string&, const std::vector<std::string>&,
               const std::string&) {
    report_.push_back({name, {}, field, ""});
    return Field();
  }
  template <class T, std::enable_if_t<std::is_enum_v<T>, int> = 0>
  Field choice(const char* name, T& field, const std::string&, const Choices<T>& choices, const std::string&) {
    for (const auto& c : choices)
      if (c.second == field) report_.push_back({name, {}, c.first, ""});
    return Field();
  }

  ParameterReport& report() { return report_; }

 private:
  ParameterReport report_;
};

// The fields as a config file writes them, by key (prefix + name): what a program that builds its
// scenario from structs passes on as values. An unset optional field is written empty.
class TextArchive {
 public:
  explicit TextArchive(std::string prefix) : prefix_(std::move(prefix)) {}
  Field real(const char* name, double& field, const std::string&, const std::string&, const std::string& = "") {
    return put(name, format_real(field));
  }
  Field optional_real(const char* name, std::optional<double>& field, const std::string&, const std::string& = "") {
    return put(name, field ? format_real(*field) : std::string());
  }
  Field real_or(const char* name, double& field, const double& otherwise, const std::string&, const std::string& = "") {
    return put(name, field == otherwise ? std::string() : format_real(field));
  }
  template <class Int, std::enable_if_t<std::is_integral_v<Int> && !std::is_same_v<Int, bool>, int> = 0>
  Field integer(const char* name, Int& field, const std::string&, const std::string&) {
    return put(name, std::to_string(field));
  }
  Field boolean(const char* name, bool& field, const std::string&, const std::string&) {
    return put(name, field ? "true" : "false");
  }
  Field vec3(const char* name, Vec3& field, const std::string&, const std::string&, const std::string& = "") {
    return put(name, vec3_text(field));
  }
  Field optional_vec3(const char* name, std::optional<Vec3>& field, const std::string&, const std::string& = "") {
    return put(name, field ? vec3_text(*field) : std::string());
  }
  // Three equal values as the one number a config wrote before the key took three.
  Field vec3_or_one(const char* name, Vec3& field, const std::string&, const std::string&, const std::string& = "") {
    return put(name, field[0] == field[1] && field[1] == field[2] ? format_real(field[0]) : vec3_text(field));
  }
  Field text(const char* name, std::string& field, const std::string&, const std::string&) { return put(name, field); }
  Field optional_text(const char* name, std::optional<std::string>& field, const std::string&) {
    return put(name, field.value_or(std::string()));
  }
  Field choice(const char* name, std::string& field, const std::string&, const std::vector<std::string>&,
               const std::string&) {
    return put(name, field);
  }
  template <class T, std::enable_if_t<std::is_enum_v<T>, int> = 0>
  Field choice(const char* name, T& field, const std::string&, const Choices<T>& choices, const std::string&) {
    for (const auto& c : choices)
      if (c.second == field) return put(name, c.first);
    return Field();
  }

  std::map<std::string, std::string>& texts() { return texts_; }

 private:
  static std::string vec3_text(const Vec3& v) {
    return format_real(v[0]) + "," + format_real(v[1]) + "," + format_real(v[2]);
  }
  Field put(const char* name, std::string text) {
    texts_[prefix_ + name] = std::move(text);
    return Field();
  }
  std::string prefix_;
  std::map<std::string, std::string> texts_;
};

namespace detail {
template <class P, class = void>
struct has_check : std::false_type {};
template <class P>
struct has_check<P, std::void_t<decltype(std::declval<const P&>().check(std::string()))>> : std::true_type {};
}  // namespace detail

// The specs of P's fields, keys prefixed with prefix ("" for a registered factory's own section).
template <class P>
std::vector<ParameterSpec> parameter_specs(const std::string& prefix = "") {
  P p{};
  SchemaArchive archive(prefix);
  p.serialize(archive);
  return std::move(archive.specs());
}

// P read from checked values: the keys under prefix ("pt-ntsmc."), then P::check(prefix) if P has one.
template <class P>
P read_parameters(const ParameterValues& values, const std::string& prefix) {
  P p{};
  ReadArchive archive(values, prefix);
  p.serialize(archive);
  if constexpr (detail::has_check<P>::value) p.check(prefix);
  return p;
}
template <class P>
P read_parameters(const ParameterView& view) {
  return read_parameters<P>(view.values(), view.prefix());
}

// P's fields as summary.json reports them.
template <class P>
ParameterReport parameter_report(const P& p) {
  P copy = p;
  ReportArchive archive;
  copy.serialize(archive);
  return std::move(archive.report());
}

// P's fields as a config writes them, by key (prefix + name).
template <class P>
std::map<std::string, std::string> parameter_texts(const P& p, const std::string& prefix) {
  P copy = p;
  TextArchive archive(prefix);
  copy.serialize(archive);
  return std::move(archive.texts());
}

// P with every field at its declared default.
template <class P>
P default_parameters() {
  ParameterSchema schema;
  schema.add_all(parameter_specs<P>());
  return read_parameters<P>(ParameterValues::resolve(schema, {}), "");
}

}  // namespace usv
USVTRACK_API_END
