#include "usvtrack/core/parameters.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "usvtrack/core/errors.hpp"

namespace usv {

namespace {

// Recursive-descent evaluator for the small expression language of numeric values.
class ExpressionParser {
 public:
  explicit ExpressionParser(const std::string& text) : s_(text) {}

  std::optional<double> parse() {
    auto value = expression();
    skip_space();
    if (!value || pos_ != s_.size() || !std::isfinite(*value)) return std::nullopt;
    return value;
  }

 private:
  void skip_space() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool eat(char c) {
    skip_space();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  std::optional<double> expression() {
    auto lhs = term();
    while (lhs) {
      if (eat('+')) {
        auto rhs = term();
        if (!rhs) return std::nullopt;
        *lhs += *rhs;
      } else if (eat('-')) {
        auto rhs = term();
        if (!rhs) return std::nullopt;
        *lhs -= *rhs;
      } else {
        break;
      }
    }
    return lhs;
  }
  std::optional<double> term() {
    auto lhs = factor();
    while (lhs) {
      if (eat('*')) {
        auto rhs = factor();
        if (!rhs) return std::nullopt;
        *lhs *= *rhs;
      } else if (eat('/')) {
        auto rhs = factor();
        if (!rhs || *rhs == 0.0) return std::nullopt;
        *lhs /= *rhs;
      } else {
        break;
      }
    }
    return lhs;
  }
  std::optional<double> factor() {
    if (++depth_ > 64) return std::nullopt;  // bounded recursion on hostile input
    std::optional<double> result;
    if (eat('-')) {
      auto v = factor();
      if (v) result = -*v;
    } else if (eat('+')) {
      result = factor();
    } else if (eat('(')) {
      auto v = expression();
      if (v && eat(')')) result = v;
    } else {
      result = atom();
    }
    --depth_;
    return result;
  }
  std::optional<double> atom() {
    skip_space();
    if (s_.compare(pos_, 2, "pi") == 0) {
      pos_ += 2;
      return pi;
    }
    const std::size_t start = pos_;
    while (pos_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[pos_]))) ++pos_;
    if (pos_ < s_.size() && s_[pos_] == '.') {
      ++pos_;
      while (pos_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[pos_]))) ++pos_;
    }
    if (pos_ == start || (pos_ == start + 1 && s_[start] == '.')) return std::nullopt;
    if (pos_ < s_.size() && (s_[pos_] == 'e' || s_[pos_] == 'E')) {
      std::size_t p = pos_ + 1;
      if (p < s_.size() && (s_[p] == '+' || s_[p] == '-')) ++p;
      const std::size_t digits = p;
      while (p < s_.size() && std::isdigit(static_cast<unsigned char>(s_[p]))) ++p;
      if (p == digits) return std::nullopt;
      pos_ = p;
    }
    const std::string number = s_.substr(start, pos_ - start);
    char* end = nullptr;
    const double v = std::strtod(number.c_str(), &end);
    if (end != number.c_str() + number.size()) return std::nullopt;
    return v;
  }

  const std::string& s_;
  std::size_t pos_ = 0;
  int depth_ = 0;
};



std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t subst = prev[j - 1] + (a[i - 1] != b[j - 1]);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, subst});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

// Compared as long double, whose 64-bit significand holds every long exactly: an integer key's
// value is never rounded to a neighbour of its bound (2^53 + 1 read as a double is 2^53).
// Whether text is written as an integer: digits with an optional sign, around spaces.
bool parse_integer_digits(const std::string& text) {
  const std::string t = trim(text);
  std::size_t i = (!t.empty() && (t[0] == '-' || t[0] == '+')) ? 1 : 0;
  if (i == t.size()) return false;
  for (; i < t.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(t[i]))) return false;
  return true;
}

bool in_range(const ParameterSpec& spec, long double v) {
  for (const double also : spec.also_allowed)
    if (v == also) return true;
  const long double lower = spec.lower, upper = spec.upper;
  if (spec.lower_open ? !(v > lower) : !(v >= lower)) return false;
  if (spec.upper_open ? !(v < upper) : !(v <= upper)) return false;
  return true;
}

std::string kind_name(ValueKind kind) {
  switch (kind) {
    case ValueKind::real: return "a real number";
    case ValueKind::integer: return "an integer";
    case ValueKind::boolean: return "true or false (also on, off, yes, no, 1, 0)";
    case ValueKind::choice: return "a name";
    case ValueKind::vec3: return "three comma-separated real numbers";
    case ValueKind::text: return "text";
  }
  return "a value";
}

// Returns an empty string when the value is valid, else what is wrong.
std::string check_value(const ParameterSpec& spec, const std::string& value) {
  const std::string allowed = spec.allowed();
  switch (spec.kind) {
    case ValueKind::real: {
      auto v = parse_real(value);
      if (!v) return "is not a finite real number; allowed: " + allowed;
      if (!in_range(spec, *v)) return "is out of range; allowed: " + allowed;
      return "";
    }
    case ValueKind::integer: {
      auto v = parse_integer(value);
      if (!v) {
        if (parse_integer_digits(value)) return "is out of range; allowed: " + allowed;  // beyond a long
        return "is not an integer (decimal digits, an optional sign); allowed: " + allowed;
      }
      if (!in_range(spec, static_cast<long double>(*v))) return "is out of range; allowed: " + allowed;
      return "";
    }
    case ValueKind::boolean:
      return parse_bool(value) ? "" : "is not a boolean; allowed: " + allowed;
    case ValueKind::choice:
      return std::find(spec.choices.begin(), spec.choices.end(), value) != spec.choices.end()
                 ? ""
                 : "is not a valid choice; allowed: " + allowed;
    case ValueKind::vec3: {
      auto v = parse_vec3_value(spec, value);
      if (!v)
        return std::string(spec.one_for_all ? "is neither one finite real number nor three comma-separated ones"
                                            : "is not three comma-separated finite real numbers") +
               "; allowed: " + allowed;
      for (int i = 0; i < 3; ++i)
        if (!in_range(spec, (*v)[i])) return "has an element out of range; allowed: " + allowed;
      return "";
    }
    case ValueKind::text:
      return "";
  }
  return "";
}

// What an unknown key could have been: the keys of its section when the section exists,
// else the sections.
std::string known_keys_hint(const ParameterSchema& schema, const std::string& key) {
  const auto dot = key.find('.');
  const std::string section = dot == std::string::npos ? "" : key.substr(0, dot + 1);
  std::string names;
  std::vector<std::string> sections;
  for (const auto& s : schema.specs()) {
    if (!section.empty() && s.key.compare(0, section.size(), section) == 0)
      names += (names.empty() ? "" : ", ") + s.key.substr(section.size());
    const std::string own = s.key.substr(0, s.key.find('.'));
    if (std::find(sections.begin(), sections.end(), own) == sections.end()) sections.push_back(own);
  }
  if (!names.empty()) return "; allowed in [" + section.substr(0, section.size() - 1) + "]: " + names;
  std::string list;
  for (const auto& s : sections) list += (list.empty() ? "" : ", ") + s;
  return "; allowed sections: " + list;
}

}  // namespace

std::string ParameterSpec::allowed() const {
  std::ostringstream out;
  if (kind == ValueKind::choice) {
    out << "one of: ";
    for (std::size_t i = 0; i < choices.size(); ++i) out << (i ? ", " : "") << choices[i];
    return out.str();
  }
  if (kind == ValueKind::boolean || kind == ValueKind::text) return kind_name(kind);
  for (const double also : also_allowed) out << format_real(also) << ", or ";
  out << kind_name(kind);
  if (kind == ValueKind::vec3 && one_for_all) out << " (or one for all three)";
  const bool has_lower = std::isfinite(lower), has_upper = std::isfinite(upper);
  if (has_lower || has_upper) {
    out << (kind == ValueKind::vec3 ? ", each " : " ");
    if (has_lower) out << format_real(lower) << (lower_open ? " < " : " <= ");
    out << "value";
    if (has_upper) out << (upper_open ? " < " : " <= ") << format_real(upper);
  }
  if (optional) out << " (or empty for unset)";
  return out.str();
}

ParameterSpec real_param(std::string key, std::string default_value, std::string description, std::string unit) {
  ParameterSpec s;
  s.key = std::move(key);
  s.kind = ValueKind::real;
  s.default_value = std::move(default_value);
  s.description = std::move(description);
  s.unit = std::move(unit);
  return s;
}
ParameterSpec vec3_param(std::string key, std::string default_value, std::string description, std::string unit) {
  ParameterSpec s = real_param(std::move(key), std::move(default_value), std::move(description), std::move(unit));
  s.kind = ValueKind::vec3;
  return s;
}
ParameterSpec choice_param(std::string key, std::string default_value, std::vector<std::string> choices,
                           std::string description) {
  ParameterSpec s = real_param(std::move(key), std::move(default_value), std::move(description));
  s.kind = ValueKind::choice;
  s.choices = std::move(choices);
  return s;
}
ParameterSpec bool_param(std::string key, std::string default_value, std::string description) {
  ParameterSpec s = real_param(std::move(key), std::move(default_value), std::move(description));
  s.kind = ValueKind::boolean;
  return s;
}
ParameterSpec int_param(std::string key, std::string default_value, std::string description) {
  ParameterSpec s = real_param(std::move(key), std::move(default_value), std::move(description));
  s.kind = ValueKind::integer;
  return s;
}
ParameterSpec text_param(std::string key, std::string default_value, std::string description) {
  ParameterSpec s = real_param(std::move(key), std::move(default_value), std::move(description));
  s.kind = ValueKind::text;
  return s;
}
ParameterSpec& above(ParameterSpec& spec, double lower, bool open) {
  spec.lower = lower;
  spec.lower_open = open;
  return spec;
}
ParameterSpec& below(ParameterSpec& spec, double upper, bool open) {
  spec.upper = upper;
  spec.upper_open = open;
  return spec;
}

UseTerm when(std::string key, std::vector<std::string> values) { return {std::move(key), std::move(values), false}; }
UseTerm unless(std::string key, std::vector<std::string> values) { return {std::move(key), std::move(values), true}; }
UseTerm property(std::string name) { return {std::move(name), {"true"}, false}; }

ParameterSpec& used_when(ParameterSpec& spec, std::string key, std::vector<std::string> values) {
  spec.used_when = {{when(std::move(key), std::move(values))}};
  return spec;
}

ParameterSpec& used_when(ParameterSpec& spec, std::vector<UseClause> clauses) {
  spec.used_when = std::move(clauses);
  return spec;
}

ParameterSpec& also_needs(ParameterSpec& spec, UseTerm term) {
  if (spec.used_when.empty()) spec.used_when.emplace_back();
  for (auto& clause : spec.used_when) clause.push_back(term);
  return spec;
}

ParameterSpec& also_allowing(ParameterSpec& spec, double value) {
  spec.also_allowed.push_back(value);
  return spec;
}

std::optional<double> parse_real(const std::string& text) {
  const std::string t = trim(text);
  if (t.empty() || t.size() > 256) return std::nullopt;
  return ExpressionParser(t).parse();
}

std::optional<Vec3> parse_vec3(const std::string& text) {
  Vec3 v;
  std::size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t comma = text.find(',', start);
    if ((i < 2) != (comma != std::string::npos)) return std::nullopt;
    const std::string part = text.substr(start, i < 2 ? comma - start : std::string::npos);
    auto x = parse_real(part);
    if (!x) return std::nullopt;
    v[i] = *x;
    start = comma + 1;
  }
  return v;
}

std::optional<Vec3> parse_vec3_value(const ParameterSpec& spec, const std::string& text) {
  if (spec.one_for_all && text.find(',') == std::string::npos) {
    const auto x = parse_real(text);
    if (!x) return std::nullopt;
    return Vec3::Constant(*x);
  }
  return parse_vec3(text);
}

std::optional<long> parse_integer(const std::string& text) {
  if (!parse_integer_digits(text)) return std::nullopt;
  std::string t = trim(text);
  if (t[0] == '+') t.erase(0, 1);
  long v = 0;
  const auto res = std::from_chars(t.data(), t.data() + t.size(), v);
  if (res.ec != std::errc() || res.ptr != t.data() + t.size()) return std::nullopt;  // beyond a long
  return v;
}

std::optional<bool> parse_bool(const std::string& text) {
  std::string t = trim(text);
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::tolower(c); });
  if (t == "true" || t == "on" || t == "yes" || t == "1") return true;
  if (t == "false" || t == "off" || t == "no" || t == "0") return false;
  return std::nullopt;
}

std::string format_real(double value) {
  char buf[64];
  const auto result = std::to_chars(buf, buf + sizeof buf, value);  // shortest text that reads back exactly
  return std::string(buf, result.ptr);
}

void ParameterSchema::add(ParameterSpec spec) {
  if (index_.count(spec.key)) throw std::logic_error("parameter '" + spec.key + "' is declared twice");
  index_[spec.key] = specs_.size();
  specs_.push_back(std::move(spec));
}

void ParameterSchema::add_all(const std::vector<ParameterSpec>& specs) {
  for (const auto& s : specs) add(s);
}

const ParameterSpec* ParameterSchema::find(const std::string& key) const {
  auto it = index_.find(key);
  return it == index_.end() ? nullptr : &specs_[it->second];
}

std::optional<std::string> ParameterSchema::nearest(const std::string& key) const {
  // A name without its section (a key above every [section] of an INI file): the key it ends.
  if (key.find('.') == std::string::npos)
    for (const auto& s : specs_)
      if (s.key.size() > key.size() && s.key.compare(s.key.size() - key.size(), key.size(), key) == 0 &&
          s.key[s.key.size() - key.size() - 1] == '.')
        return s.key;
  std::optional<std::string> best;
  std::size_t best_distance = std::max<std::size_t>(3, key.size() / 3) + 1;
  for (const auto& s : specs_) {
    const std::size_t d = edit_distance(key, s.key);
    if (d < best_distance) {
      best_distance = d;
      best = s.key;
    }
  }
  return best;
}

ParameterValues ParameterValues::resolve(const ParameterSchema& schema, const std::map<std::string, std::string>& given,
                                         const std::map<std::string, std::string>& origins) {
  auto origin_of = [&](const std::string& key) {
    auto it = origins.find(key);
    if (it != origins.end()) return it->second;
    return std::string(given.count(key) ? "config" : "default");
  };
  for (const auto& [key, value] : given) {
    if (!schema.find(key)) {
      std::string msg = origin_of(key) + ": unknown key '" + printable(key) + "'";
      if (auto near = schema.nearest(key))
        msg += "; did you mean '" + *near + "'?";
      else
        msg += known_keys_hint(schema, key);
      throw ConfigError(msg);
    }
  }
  ParameterValues values;
  for (const auto& spec : schema.specs()) {
    auto it = given.find(spec.key);
    const std::string value = trim(it != given.end() ? it->second : spec.default_value);
    if (value.empty()) {
      if (!spec.optional)
        throw ConfigError(origin_of(spec.key) + ": key '" + spec.key + "' has no value; allowed: " + spec.allowed());
    } else if (auto problem = check_value(spec, value); !problem.empty()) {
      throw ConfigError(origin_of(spec.key) + ": key '" + spec.key + "' = '" + printable(value) + "' " + problem);
    }
    values.text_[spec.key] = value;
    Parsed& parsed = values.parsed_[spec.key];
    if (value.empty()) continue;  // an unset optional key
    switch (spec.kind) {
      case ValueKind::real: parsed = parse_real(value).value(); break;
      case ValueKind::integer: parsed = parse_integer(value).value(); break;
      case ValueKind::boolean: parsed = parse_bool(value).value(); break;
      case ValueKind::vec3: parsed = parse_vec3_value(spec, value).value(); break;
      case ValueKind::choice:
      case ValueKind::text: break;
    }
  }
  return values;
}

ParameterValues ParameterValues::with(const std::string& key, const std::string& value,
                                      const ParameterSchema& schema) const {
  auto given = text_;
  given[key] = value;
  return resolve(schema, given);
}

bool ParameterValues::is_set(const std::string& key) const {
  auto it = text_.find(key);
  return it != text_.end() && !it->second.empty();
}

const std::string& ParameterValues::text(const std::string& key) const {
  auto it = text_.find(key);
  if (it == text_.end()) throw std::logic_error("parameter '" + key + "' is not declared");
  return it->second;
}

const ParameterValues::Parsed& ParameterValues::parsed(const std::string& key) const {
  auto it = parsed_.find(key);
  if (it == parsed_.end()) throw std::logic_error("parameter '" + key + "' is not declared");
  return it->second;
}

double ParameterValues::real(const std::string& key) const {
  const Parsed& p = parsed(key);
  if (const auto* v = std::get_if<double>(&p)) return *v;
  if (const auto* i = std::get_if<long>(&p)) return static_cast<double>(*i);  // an integer key read as a number
  throw std::logic_error("parameter '" + key + "' is unset or not a number");
}

std::optional<double> ParameterValues::optional_real(const std::string& key) const {
  if (!is_set(key)) return std::nullopt;
  return real(key);
}

long ParameterValues::integer(const std::string& key) const {
  const auto* v = std::get_if<long>(&parsed(key));
  if (!v) throw std::logic_error("parameter '" + key + "' is unset or not an integer");
  return *v;
}

bool ParameterValues::boolean(const std::string& key) const {
  const auto* v = std::get_if<bool>(&parsed(key));
  if (!v) throw std::logic_error("parameter '" + key + "' is not a boolean");
  return *v;
}

Vec3 ParameterValues::vec3(const std::string& key) const {
  const auto* v = std::get_if<Vec3>(&parsed(key));
  if (!v) throw std::logic_error("parameter '" + key + "' is not a 3-vector");
  return *v;
}

}  // namespace usv
