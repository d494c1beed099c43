#include "usvtrack/studies/drivers/falsify_space.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"

namespace usv {

const char* search_range_forms() {
  return "KEY=LOW,HIGH, KEY ~ uniform(LOW, HIGH), or KEY ~ integer(FIRST, LAST) for an integer key (a 3-vector key "
         "by component: initial.eta.x=-10,10)";
}

SearchKey parse_search_key(const std::string& text, const ParameterSchema& schema, const std::string& option) {
  const std::string origin = option + " '" + printable(text) + "'";
  std::string form = text;
  // KEY=LOW,HIGH is KEY ~ uniform(LOW, HIGH) (integer(LOW, HIGH) for an integer key).
  if (text.find('~') == std::string::npos) {
    const auto eq = text.find('=');
    const auto comma = text.find(',', eq == std::string::npos ? 0 : eq);
    if (eq == std::string::npos || comma == std::string::npos)
      throw ConfigError(origin + ": expected a range; allowed: " + search_range_forms());
    const std::string name = trim(text.substr(0, eq));
    const std::string low = trim(text.substr(eq + 1, comma - eq - 1)), high = trim(text.substr(comma + 1));
    if (low.empty() || high.empty())
      throw ConfigError(origin + ": an empty bound; allowed: " + search_range_forms());
    const ParameterSpec* spec = schema.find(name);
    const bool integer = spec && spec->kind == ValueKind::integer;
    form = name + " ~ " + (integer ? "integer(" : "uniform(") + low + ", " + high + ")";
  }
  SearchKey key;
  try {
    key.drawn = parse_drawn_key(form, schema, origin);
  } catch (const ConfigError& e) {
    // The ensemble's message lists its distributions; a range takes the forms of a range.
    std::string message = e.what();
    const auto allowed = message.find("; allowed: uniform(LOW, HIGH), normal");
    if (allowed != std::string::npos) message = message.substr(0, allowed) + "; allowed: " + search_range_forms();
    throw ConfigError(message);
  }
  const Distribution& d = key.drawn.distribution;
  if (d.kind == DistributionKind::uniform) {
    key.low = d.a;
    key.high = d.b;
  } else if (d.kind == DistributionKind::integer) {
    if (!(d.first < d.last))
      throw ConfigError(origin + ": integer(" + std::to_string(d.first) + ", " + std::to_string(d.last) +
                        ") holds one value; allowed: FIRST < LAST");
    key.low = static_cast<double>(d.first);
    key.high = static_cast<double>(d.last);
    key.integer = true;
  } else {
    throw ConfigError(origin + ": a search range is an interval, not " + d.text + "; allowed: " + search_range_forms());
  }
  return key;
}

SearchSpace::SearchSpace(std::vector<SearchKey> keys, const ParameterValues& base, const std::string& option)
    : keys_(std::move(keys)) {
  if (keys_.empty())
    throw ConfigError(option + ": no key to search; allowed: one or more " + option + " " + search_range_forms());
  std::set<std::string> seen;
  for (const auto& k : keys_) {
    if (!seen.insert(k.drawn.name).second)
      throw ConfigError(k.drawn.origin + ": '" + k.drawn.name + "' is searched twice; allowed: one range per key");
    if (k.drawn.component >= 0 &&
        std::none_of(vectors_.begin(), vectors_.end(), [&](const auto& v) { return v.first == k.drawn.key; }))
      vectors_.emplace_back(k.drawn.key, base.vec3(k.drawn.key));
  }
}

double SearchSpace::value(std::size_t k, double u) const {
  const SearchKey& key = keys_[k];
  u = std::clamp(u, 0.0, 1.0);
  // The bounds exactly at the box's faces (a + u (b - a) can miss b by an ulp).
  double x = u >= 1.0 ? key.high : u <= 0.0 ? key.low : key.low + u * (key.high - key.low);
  if (key.integer) x = std::round(x);
  return std::clamp(x, key.low, key.high);
}

std::vector<std::string> SearchSpace::texts(const std::vector<double>& unit) const {
  std::vector<std::string> out;
  for (std::size_t k = 0; k < keys_.size(); ++k) {
    const double x = value(k, unit[k]);
    out.push_back(keys_[k].integer ? std::to_string(static_cast<long>(x)) : format_real(x));
  }
  return out;
}

std::vector<std::string> SearchSpace::overrides(const std::vector<double>& unit) const {
  const std::vector<std::string> values = texts(unit);
  std::vector<std::string> out;
  std::vector<std::pair<std::string, std::array<std::string, 3>>> vectors;
  for (const auto& [key, at_base] : vectors_) {
    std::array<std::string, 3> c;
    for (int i = 0; i < 3; ++i) c[i] = format_real(at_base[i]);
    vectors.emplace_back(key, c);
  }
  for (std::size_t k = 0; k < keys_.size(); ++k) {
    const DrawnKey& d = keys_[k].drawn;
    if (d.component < 0) {
      out.push_back(d.key + "=" + values[k]);
      continue;
    }
    for (auto& [key, c] : vectors)
      if (key == d.key) c[d.component] = values[k];
  }
  for (const auto& [key, c] : vectors) out.push_back(key + "=" + c[0] + "," + c[1] + "," + c[2]);
  return out;
}

}  // namespace usv
