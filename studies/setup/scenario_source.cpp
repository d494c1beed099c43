#include "usvtrack/studies/setup/scenario_source.hpp"

#include <algorithm>
#include <cstdlib>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/input_file.hpp"
#include "usvtrack/core/text.hpp"
#include "usvtrack/studies/setup/scenario.hpp"

namespace usv {

namespace {

// The [claims] section is verify's (NAME = FORMULA lines), not the scenario's keys: taken out of the
// keys, in the order of the file.
std::vector<ConfigClaim> take_claims(IniContents& ini) {
  const std::string prefix = std::string(claims_section) + ".";
  std::vector<ConfigClaim> out;
  for (auto it = ini.values.begin(); it != ini.values.end();) {
    if (it->first.compare(0, prefix.size(), prefix) != 0) {
      ++it;
      continue;
    }
    out.push_back({it->first.substr(prefix.size()), it->second, ini.origins[it->first]});
    ini.origins.erase(it->first);
    it = ini.values.erase(it);
  }
  auto line_of = [](const std::string& origin) {
    const auto colon = origin.rfind(':');
    return colon == std::string::npos ? 0L : std::strtol(origin.c_str() + colon + 1, nullptr, 10);
  };
  std::stable_sort(out.begin(), out.end(),
                   [&](const ConfigClaim& a, const ConfigClaim& b) { return line_of(a.origin) < line_of(b.origin); });
  return out;
}

}  // namespace

ScenarioSource::ScenarioSource() : schema_(scenario_schema()) {}

ScenarioSource::ScenarioSource(const std::string& config_path) : config_path_(config_path), schema_(scenario_schema()) {
  if (config_path.empty()) return;
  text_ = read_input_file(config_path, {"config file", "an INI file", config_file_max_bytes, ""});
  ini_ = parse_ini(text_, config_path);
  claims_ = take_claims(ini_);
}

ScenarioSource ScenarioSource::from_text(const std::string& config_path, std::string text) {
  ScenarioSource source;
  source.config_path_ = config_path;
  source.text_ = std::move(text);
  if (!config_path.empty()) source.ini_ = parse_ini(source.text_, config_path);
  source.claims_ = take_claims(source.ini_);
  return source;
}

ParameterValues ScenarioSource::resolve(const std::vector<std::string>& overrides, const OverrideOrigins& origins,
                                        const std::vector<IntegerSetting>& integers) const {
  IniContents ini = ini_;
  for (const auto& item : overrides) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw ConfigError("--set '" + printable(item) + "': expected key=value, for example --set pt-ntsmc.predefined_time=2");
    const std::string key = item.substr(0, eq);
    ini.values[key] = item.substr(eq + 1);
    const auto origin = origins.find(key);
    ini.origins[key] = origin != origins.end() ? origin->second : "--set " + printable(key);
  }
  for (const auto& setting : integers) {
    ini.values[setting.key] = std::to_string(setting.value);
    ini.origins[setting.key] = setting.origin;
  }
  ParameterValues values = ParameterValues::resolve(schema_, ini.values, ini.origins);
  values.set_provenance(provenance(overrides.size() + integers.size()));
  return values;
}

ValuesProvenance ScenarioSource::provenance(std::size_t keys_from_command_line) const {
  ValuesProvenance provenance;
  provenance.config_file = config_path_;
  provenance.keys_from_file = ini_.values.size();
  provenance.keys_from_command_line = keys_from_command_line;
  return provenance;
}

}  // namespace usv
