#include "usvtrack/studies/drivers/ensemble_draws.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <boost/math/distributions/normal.hpp>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"

namespace usv {

namespace {

const double infinity = std::numeric_limits<double>::infinity();

double standard_normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

double standard_normal_quantile(double p) {
  return boost::math::quantile(boost::math::normal_distribution<double>(0.0, 1.0), p);
}

// The arguments of "name(a, b, ...)", split at the commas outside parentheses.
struct Form {
  std::string name;
  std::vector<std::string> arguments;
};

std::optional<Form> split_form(const std::string& text) {
  const auto open = text.find('(');
  if (open == std::string::npos || text.back() != ')') return std::nullopt;
  Form form;
  form.name = trim(text.substr(0, open));
  if (form.name.empty()) return std::nullopt;
  const std::string inside = text.substr(open + 1, text.size() - open - 2);
  int depth = 0;
  std::string current;
  for (const char c : inside) {
    if (c == '(') ++depth;
    if (c == ')' && --depth < 0) return std::nullopt;
    if (c == ',' && depth == 0) {
      form.arguments.push_back(trim(current));
      current.clear();
    } else {
      current += c;
    }
  }
  if (depth != 0) return std::nullopt;
  if (!trim(current).empty() || !form.arguments.empty()) form.arguments.push_back(trim(current));
  return form;
}

// Where a drawn key's messages start: "ORIGIN: 'NAME ~ FORM': ".
class Refusal {
 public:
  Refusal(std::string origin, std::string name) : origin_(std::move(origin)), name_(std::move(name)) {}
  [[noreturn]] void operator()(const std::string& what, const std::string& allowed = distribution_forms()) const {
    throw ConfigError(origin_ + ": " + (name_.empty() ? std::string() : "'" + printable(name_) + "': ") + what +
                      "; allowed: " + allowed);
  }

 private:
  std::string origin_, name_;
};

double number_argument(const std::string& text, const std::string& what, const Refusal& refuse) {
  const std::optional<double> v = parse_real(text);
  if (!v) refuse(what + " '" + printable(text) + "' is not a number");
  return *v;
}

long integer_argument(const std::string& text, const std::string& what, const Refusal& refuse) {
  const std::optional<long> v = parse_integer(text);
  if (!v) refuse(what + " '" + printable(text) + "' is not a whole number");
  return *v;
}

void expect_arguments(const Form& form, std::size_t low, std::size_t high, const std::string& shape,
                      const Refusal& refuse) {
  if (form.arguments.size() < low || form.arguments.size() > high)
    refuse(form.name + " takes " + shape + ", given " + std::to_string(form.arguments.size()) + " argument" +
           (form.arguments.size() == 1 ? "" : "s"));
}

Distribution parse_distribution(const std::string& text, const Refusal& refuse) {
  Distribution d;
  d.text = trim(text);
  const std::optional<Form> form = split_form(d.text);
  if (d.text.empty()) refuse("no distribution after '~'");
  if (!form) refuse("'" + printable(d.text) + "' is not of the form NAME(ARGUMENTS)");
  for (const auto& a : form->arguments)
    if (a.empty()) refuse("an empty argument in '" + printable(d.text) + "'");
  const std::string& name = form->name;
  if (name == "uniform") {
    expect_arguments(*form, 2, 2, "(LOW, HIGH)", refuse);
    d.kind = DistributionKind::uniform;
    d.a = number_argument(form->arguments[0], "LOW", refuse);
    d.b = number_argument(form->arguments[1], "HIGH", refuse);
    if (!(d.a < d.b)) refuse("uniform(LOW, HIGH) needs LOW < HIGH, given " + d.text);
  } else if (name == "normal") {
    if (form->arguments.size() != 2 && form->arguments.size() != 4)
      refuse("normal takes (MEAN, SD) or (MEAN, SD, LOW, HIGH), given " + std::to_string(form->arguments.size()) +
             " arguments");
    d.kind = DistributionKind::normal;
    d.a = number_argument(form->arguments[0], "MEAN", refuse);
    d.b = number_argument(form->arguments[1], "SD", refuse);
    if (!(d.b > 0.0)) refuse("normal needs SD > 0, given " + d.text);
    if (form->arguments.size() == 4) {
      d.low = number_argument(form->arguments[2], "LOW", refuse);
      d.high = number_argument(form->arguments[3], "HIGH", refuse);
      if (!(*d.low < *d.high)) refuse("a truncated normal needs LOW < HIGH, given " + d.text);
      // Beyond 8 SD the truncated mass underflows and the draw would not be defined.
      if (*d.high < d.a - 8.0 * d.b || *d.low > d.a + 8.0 * d.b)
        refuse("the truncation [LOW, HIGH] of " + d.text + " lies more than 8 SD from the mean");
    }
  } else if (name == "lognormal") {
    expect_arguments(*form, 2, 2, "(MU, SIGMA) of the normal log X", refuse);
    d.kind = DistributionKind::lognormal;
    d.a = number_argument(form->arguments[0], "MU", refuse);
    d.b = number_argument(form->arguments[1], "SIGMA", refuse);
    if (!(d.b > 0.0)) refuse("lognormal needs SIGMA > 0, given " + d.text);
  } else if (name == "choice") {
    if (form->arguments.empty()) refuse("choice needs at least one value");
    d.kind = DistributionKind::choice;
    d.choices = form->arguments;
  } else if (name == "integer") {
    expect_arguments(*form, 2, 2, "(FIRST, LAST)", refuse);
    d.kind = DistributionKind::integer;
    d.first = integer_argument(form->arguments[0], "FIRST", refuse);
    d.last = integer_argument(form->arguments[1], "LAST", refuse);
    if (d.last < d.first) refuse("integer(FIRST, LAST) needs FIRST <= LAST, given " + d.text);
    // The draw takes floor(u n): exact while n is at most 2^53.
    if (static_cast<double>(d.last) - static_cast<double>(d.first) >= 9007199254740992.0)
      refuse("integer(FIRST, LAST) holds more than 2^53 values");
  } else if (name == "sequence") {
    expect_arguments(*form, 1, 1, "(FIRST)", refuse);
    d.kind = DistributionKind::sequence;
    d.first = integer_argument(form->arguments[0], "FIRST", refuse);
  } else {
    refuse("unknown distribution '" + printable(name) + "'");
  }
  return d;
}

// The smallest and largest value a numeric distribution reaches.
std::pair<double, double> support(const Distribution& d) {
  switch (d.kind) {
    case DistributionKind::uniform: return {d.a, d.b};
    case DistributionKind::normal: return {d.low.value_or(-infinity), d.high.value_or(infinity)};
    case DistributionKind::lognormal: return {0.0, infinity};
    case DistributionKind::integer: return {static_cast<double>(d.first), static_cast<double>(d.last)};
    default: return {-infinity, infinity};
  }
}

// A numeric distribution must stay within the key's range (a 3-vector's bounds hold for each
// component), else some member would be refused only when drawn (an untruncated normal on a
// bounded key, a uniform past a bound).
void check_support(const Distribution& d, const ParameterSpec& spec, const std::string& name, const Refusal& refuse) {
  const auto [low, high] = support(d);
  // A uniform draws from the open interval (LOW, HIGH), a log-normal above 0: uniform(0, 360) suits a
  // key that takes 0 <= value < 360.
  const bool exclusive_low = d.kind == DistributionKind::uniform || d.kind == DistributionKind::lognormal;
  const bool exclusive_high = d.kind == DistributionKind::uniform;
  const bool below = spec.lower_open && !exclusive_low ? !(low > spec.lower) : low < spec.lower;
  const bool above = spec.upper_open && !exclusive_high ? !(high < spec.upper) : high > spec.upper;
  if (!below && !above) return;
  std::string reach = below ? (std::isinf(low) ? "has no lower bound" : "reaches " + format_real(low))
                            : (std::isinf(high) ? "has no upper bound" : "reaches " + format_real(high));
  refuse(d.text + " " + reach + ", and " + name + " takes " + spec.allowed(),
         std::string("a distribution within the key's range") +
             (d.kind == DistributionKind::normal ? ", such as a truncated normal(MEAN, SD, LOW, HIGH)" : ""));
}

}  // namespace

const char* distribution_forms() {
  return "uniform(LOW, HIGH), normal(MEAN, SD), normal(MEAN, SD, LOW, HIGH) (truncated), lognormal(MU, SIGMA) "
         "(of log X), choice(A, B, ...), integer(FIRST, LAST), sequence(FIRST) (member i takes FIRST + i); a "
         "3-vector key by component (initial.eta.x ~ uniform(-3, 3))";
}

DrawnValue draw_value(const Distribution& d, double u, std::size_t member) {
  DrawnValue v;
  switch (d.kind) {
    case DistributionKind::uniform: {
      // Strictly inside (LOW, HIGH): u * (HIGH - LOW) can round up to the whole width.
      double x = d.a + u * (d.b - d.a);
      if (!(x < d.b)) x = std::nextafter(d.b, d.a);
      if (!(x > d.a)) x = std::nextafter(d.a, d.b);
      v.text = format_real(x);
      break;
    }
    case DistributionKind::normal: {
      double x = 0.0;
      if (!d.low) {
        x = d.a + d.b * standard_normal_quantile(u);
      } else {
        const double p_low = standard_normal_cdf((*d.low - d.a) / d.b);
        const double p_high = standard_normal_cdf((*d.high - d.a) / d.b);
        const double p = std::clamp(p_low + u * (p_high - p_low), std::numeric_limits<double>::min(),
                                    1.0 - std::numeric_limits<double>::epsilon() / 2);
        x = std::clamp(d.a + d.b * standard_normal_quantile(p), *d.low, *d.high);
      }
      v.text = format_real(x);
      break;
    }
    case DistributionKind::lognormal: v.text = format_real(std::exp(d.a + d.b * standard_normal_quantile(u))); break;
    case DistributionKind::choice: {
      const auto n = d.choices.size();
      v.text = d.choices[std::min(static_cast<std::size_t>(u * static_cast<double>(n)), n - 1)];
      break;
    }
    case DistributionKind::integer: {
      const double n = static_cast<double>(d.last) - static_cast<double>(d.first) + 1.0;
      const long offset = static_cast<long>(std::min(std::floor(u * n), n - 1.0));
      v.integer = d.first + offset;
      v.text = std::to_string(*v.integer);
      break;
    }
    case DistributionKind::sequence:
      v.integer = d.first + static_cast<long>(member);
      v.text = std::to_string(*v.integer);
      break;
  }
  return v;
}

DrawnKey parse_drawn_key(const std::string& text, const ParameterSchema& schema, const std::string& origin) {
  const auto tilde = text.find('~');
  if (tilde == std::string::npos)
    Refusal(origin, "")("expected 'KEY ~ DISTRIBUTION', got '" + printable(text) + "'",
                        "KEY ~ " + std::string(distribution_forms()));
  DrawnKey drawn;
  drawn.name = trim(text.substr(0, tilde));
  drawn.origin = origin;
  const Refusal refuse(origin, drawn.name);
  if (drawn.name.empty()) Refusal(origin, "")("no key before '~' in '" + printable(text) + "'", "KEY ~ DISTRIBUTION");

  // The key, or a component of a 3-vector key ("initial.eta.x").
  const ParameterSpec* spec = schema.find(drawn.name);
  drawn.key = drawn.name;
  if (!spec) {
    const auto dot = drawn.name.rfind('.');
    const ParameterSpec* vector = dot == std::string::npos ? nullptr : schema.find(drawn.name.substr(0, dot));
    if (vector && vector->kind == ValueKind::vec3) {
      const std::string component = drawn.name.substr(dot + 1);
      const auto it = std::find(vector->components.begin(), vector->components.end(), component);
      std::string components;
      for (const auto& c : vector->components) components += (components.empty() ? "" : ", ") + vector->key + "." + c;
      if (it == vector->components.end()) refuse("'" + vector->key + "' has no component '" + printable(component) + "'", components);
      spec = vector;
      drawn.key = vector->key;
      drawn.component = static_cast<int>(it - vector->components.begin());
    } else {
      const auto nearest = schema.nearest(drawn.name);
      refuse("unknown key" + (nearest ? " (did you mean '" + *nearest + "'?)" : std::string()),
             "a config key (usvtrack keys lists every key), or a component of a 3-vector key");
    }
  } else if (spec->kind == ValueKind::vec3) {
    std::string components;
    for (const auto& c : spec->components) components += (components.empty() ? "" : ", ") + spec->key + "." + c;
    refuse("a 3-vector key is drawn by component", components);
  }

  drawn.distribution = parse_distribution(text.substr(tilde + 1), refuse);
  const Distribution& d = drawn.distribution;
  const ValueKind kind = drawn.component >= 0 ? ValueKind::real : spec->kind;
  switch (kind) {
    case ValueKind::real:
      if (d.kind == DistributionKind::sequence)
        refuse("sequence(FIRST) is for an integer key, and '" + drawn.name + "' is a real",
               "uniform, normal, lognormal, choice or integer");
      if (d.kind == DistributionKind::choice)
        for (const auto& c : d.choices) number_argument(c, "the choice", refuse);
      break;
    case ValueKind::integer:
      if (d.kind == DistributionKind::uniform || d.kind == DistributionKind::normal ||
          d.kind == DistributionKind::lognormal)
        refuse("'" + drawn.name + "' is an integer key and " + d.text + " draws reals",
               "integer(FIRST, LAST), sequence(FIRST) or choice(A, B, ...) of whole numbers");
      if (d.kind == DistributionKind::choice)
        for (const auto& c : d.choices) integer_argument(c, "the choice", refuse);
      break;
    default:
      if (d.kind != DistributionKind::choice)
        refuse("'" + drawn.name + "' takes " + spec->allowed() + ", not numbers drawn from " + d.text,
               "choice(A, B, ...) of its values");
  }
  if (d.kind != DistributionKind::choice && d.kind != DistributionKind::sequence)
    check_support(d, *spec, drawn.name, refuse);
  return drawn;
}

}  // namespace usv
