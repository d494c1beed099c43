#include "usvtrack/core/scenario_values.hpp"

namespace usv {

ScenarioValues& ScenarioValues::set(const std::string& key, std::string text) {
  put(key, std::move(text), "the value set for '" + printable(key) + "'");
  return *this;
}

void ScenarioValues::put(const std::string& key, std::string text, std::string origin) {
  texts_[key] = std::move(text);
  origins_[key] = std::move(origin);
}

ParameterValues ScenarioValues::values() const { return ParameterValues::resolve(schema_, texts_, origins_); }

}  // namespace usv
