#include "usvtrack/studies/setup/key_use.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

#include "usvtrack/core/controller_registry.hpp"
#include "usvtrack/core/disturbance_registry.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/reference_registry.hpp"
#include "usvtrack/core/text.hpp"
#include "usvtrack/core/vessel_registry.hpp"
#include "usvtrack/studies/setup/scenario.hpp"

namespace usv {

namespace {

std::string section_of(const std::string& key) { return key.substr(0, key.find('.')); }

bool is_property(const std::string& key) { return !key.empty() && key[0] == '@'; }

// Two texts of one key's value: equal as the key's kind reads them ("" is unset).
bool same_value(const ParameterSpec& spec, const std::string& a, const std::string& b) {
  if (a.empty() || b.empty()) return a.empty() && b.empty();
  switch (spec.kind) {
    case ValueKind::boolean: {
      const auto x = parse_bool(a), y = parse_bool(b);
      return x && y && *x == *y;
    }
    case ValueKind::real:
    case ValueKind::integer: {
      const auto x = parse_real(a), y = parse_real(b);
      return x && y && *x == *y;
    }
    case ValueKind::vec3: {
      const auto x = parse_vec3_value(spec, a), y = parse_vec3_value(spec, b);
      return x && y && *x == *y;
    }
    case ValueKind::choice:
    case ValueKind::text: break;
  }
  return a == b;
}

bool term_holds(const ParameterSchema& schema, const ParameterValues& values, const UseTerm& term) {
  const ParameterSpec* spec = schema.find(term.key);
  if (!spec) throw std::logic_error("a condition names '" + term.key + "', which is not a key");
  const std::string& now = values.text(term.key);
  const bool listed = std::any_of(term.values.begin(), term.values.end(),
                                  [&](const std::string& v) { return same_value(*spec, now, v); });
  return listed != term.negated;
}

std::string values_text(const std::vector<std::string>& values) {
  std::string text;
  for (const auto& v : values) text += (text.empty() ? "" : " or ") + (v.empty() ? std::string("unset") : v);
  return text;
}

std::string term_text(const UseTerm& term) {
  return term.key + (term.negated ? " other than " : " = ") + values_text(term.values);
}

// "A = x, or with B = y and C other than 0"
std::string conditions_text(const std::vector<UseClause>& clauses) {
  std::string text;
  for (const auto& clause : clauses) {
    std::string part;
    for (const auto& term : clause) part += (part.empty() ? "" : ", and ") + term_text(term);
    if (clause.size() > 1 && clauses.size() > 1) part = "(" + part + ")";
    text += (text.empty() ? "" : ", or with ") + part;
  }
  return text;
}

// "B = 'y', C = '0'": the run's value of every key the conditions name, once each.
std::string current_values_text(const ParameterValues& values, const std::vector<UseClause>& clauses) {
  std::vector<std::string> keys;
  for (const auto& clause : clauses)
    for (const auto& term : clause)
      if (std::find(keys.begin(), keys.end(), term.key) == keys.end()) keys.push_back(term.key);
  std::string text;
  for (const auto& key : keys) {
    const std::string& now = values.text(key);
    text += (text.empty() ? "" : ", ") + key + " = " + (now.empty() ? std::string("(unset)") : "'" + printable(now) + "'");
  }
  return text;
}

// A key of a shared section (vessel.*, reference.*) that a type other than the run's declares,
// whatever condition of its own the key has: why it does nothing, in the words of used_when.
template <class Factory>
std::optional<std::string> key_of_another_type(const Registry<Factory>& registry, const ParameterValues& values,
                                               const std::string& key) {
  const KindLayout& layout = registry.layout();
  if (key.rfind(layout.shared_section + ".", 0) != 0) return std::nullopt;
  const std::string selector = layout.shared_section + "." + layout.selector;
  const std::string& now = values.text(selector);
  for (const auto& factory : registry.all()) {
    if (factory.name == now) continue;
    for (const auto& spec : registry.parameter_specs(factory))
      if (spec.key == key)
        return "it acts only with " + selector + " = " + factory.name + ", and this run has " + selector + " = '" +
               printable(now) + "'";
  }
  return std::nullopt;
}

// The section rules, then the key's conditions, each term's key acting itself. `visiting` holds
// the keys whose conditions are being checked, so that a cycle of conditions ends.
std::optional<std::string> unused_reason(const ParameterSchema& schema, const ParameterValues& values,
                                         const std::string& key, std::set<std::string>& visiting) {
  if (key.find('.') == std::string::npos) return std::nullopt;
  const std::string section = section_of(key);
  const auto value_of = [&](const std::string& selector) {
    const auto it = values.all().find(selector);
    return it == values.all().end() ? std::string() : it->second;
  };
  const std::string controller = value_of("controller.name");
  const std::string disturbance = value_of("disturbance.type");
  if (ControllerRegistry::instance().find(section) && section != controller)
    return "it belongs to section [" + section + "], the controller " + section + ", and this run uses controller " +
           controller;
  if (DisturbanceRegistry::instance().find(section) && section != disturbance)
    return "it belongs to section [" + section + "], the disturbance " + section +
           ", and this run uses disturbance.type = " + disturbance;
  if (auto other = key_of_another_type(VesselRegistry::instance(), values, key)) return other;
  if (auto other = key_of_another_type(ReferenceRegistry::instance(), values, key)) return other;
  const ParameterSpec* spec = schema.find(key);
  if (!spec || spec->used_when.empty()) return std::nullopt;
  visiting.insert(key);
  std::optional<std::string> through;  // a clause whose values hold, but whose key acts on nothing
  for (const auto& clause : spec->used_when) {
    bool holds = true;
    for (const auto& term : clause) {
      if (!term_holds(schema, values, term)) {
        holds = false;
        break;
      }
    }
    if (!holds) continue;
    std::optional<std::string> inner;
    for (const auto& term : clause) {
      if (term.key == key || visiting.count(term.key)) continue;
      if ((inner = unused_reason(schema, values, term.key, visiting))) {
        inner = "it acts through " + term.key + " = '" + printable(values.text(term.key)) +
                "', which has no effect here: " + *inner;
        break;
      }
    }
    if (!inner) {
      visiting.erase(key);
      return std::nullopt;
    }
    if (!through) through = inner;
  }
  visiting.erase(key);
  if (through) return through;
  return "it acts only with " + conditions_text(spec->used_when) + ", and this run has " +
         current_values_text(values, spec->used_when);
}

}  // namespace

void resolve_conditions(std::vector<ParameterSpec>& specs, const RunPropertyDefinitions& properties) {
  std::set<std::string> keys;
  for (const auto& spec : specs) keys.insert(spec.key);
  for (auto& spec : specs) {
    const std::string section = section_of(spec.key);
    std::vector<UseClause> resolved;
    for (const auto& clause : spec.used_when) {
      // Each property term multiplies the clause by its definition's clauses.
      std::vector<UseClause> expanded{{}};
      for (const auto& term : clause) {
        if (!is_property(term.key)) {
          UseTerm full = term;
          if (full.key.find('.') == std::string::npos) full.key = section + "." + full.key;
          if (!keys.count(full.key))
            throw std::logic_error("key '" + spec.key + "' declares a condition on '" + full.key + "', which is not a key");
          for (auto& e : expanded) e.push_back(full);
          continue;
        }
        const auto it = properties.find(term.key);
        if (it == properties.end() || term.negated)
          throw std::logic_error("key '" + spec.key + "' declares a condition on the run property '" + term.key +
                                 "', which is not one (core/parameters.hpp, run_property)");
        std::vector<UseClause> product;
        for (const auto& e : expanded)
          for (const auto& definition : it->second) {
            UseClause joined = e;
            joined.insert(joined.end(), definition.begin(), definition.end());
            product.push_back(std::move(joined));
          }
        expanded = std::move(product);
      }
      resolved.insert(resolved.end(), expanded.begin(), expanded.end());
    }
    spec.used_when = std::move(resolved);
  }
}

std::string use_conditions_text(const ParameterSpec& spec) { return conditions_text(spec.used_when); }

std::optional<std::string> why_unused(const ParameterSchema& schema, const ParameterValues& values,
                                      const std::string& key) {
  std::set<std::string> visiting;
  return unused_reason(schema, values, key, visiting);
}

void OverrideUse::add(const std::string& item, const std::string& origin) {
  const std::string key = override_key(item);
  for (const auto& e : entries_)
    if (e.key == key) return;
  entries_.push_back({key, item, origin, "", false});
}

void OverrideUse::record(const ParameterSchema& schema, const ParameterValues& values) {
  for (auto& e : entries_) {
    if (e.used) continue;
    if (auto reason = why_unused(schema, values, e.key)) e.reason = *reason;
    else e.used = true;
  }
}

void OverrideUse::refuse_unused() const {
  for (const auto& e : entries_)
    if (!e.used)
      throw ConfigError(e.origin + " '" + printable(e.item) + "': key '" + printable(e.key) + "' has no effect: " +
                        e.reason + "; allowed: keys that act on the run (a config file may keep the others, an "
                        "explicit value may not)");
}

void refuse_unused_overrides(const ParameterSchema& schema, const ParameterValues& values,
                             const std::vector<std::string>& overrides, const std::string& origin) {
  OverrideUse use;
  for (const auto& item : overrides) use.add(item, origin);
  use.record(schema, values);
  use.refuse_unused();
}

}  // namespace usv
