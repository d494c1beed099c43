#pragma once
// A config read once: its path (as the user named it), its text, the keys it sets with their
// origins ("file.ini:12"), and the schema of every key, built once. A study resolves the values of
// all its runs from one ScenarioSource, so the file is read once per study, and the ranks of an MPI
// job build theirs from the text rank 0 read (from_text), not from the path: a config edited or
// deleted while a study runs changes none of its runs. resolve() is const and thread-safe.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "usvtrack/core/parameters.hpp"
#include "usvtrack/studies/setup/ini.hpp"

namespace usv {

// Where an override came from, by key, when not --set: {"controller.name", "--controller"}, so
// that a message names the option the user gave.
using OverrideOrigins = std::map<std::string, std::string>;

// A key set to an integer, applied as that integer: its decimal text is made here, where it enters
// the values, and nowhere else (a Monte Carlo study's seed; never text parsed back, never a double).
struct IntegerSetting {
  std::string key;
  long value = 0;
  std::string origin;  // names it in messages: "--seeds (the seed key)"
};

// A line NAME = FORMULA of the config's [claims] section: a claim that `usvtrack verify` checks on the
// run (studies/claims/claim_formula.hpp). The section is no scenario key: every command reads the
// config without it, and verify takes it from here.
inline constexpr const char* claims_section = "claims";
struct ConfigClaim {
  std::string name, formula;
  std::string origin;  // "file.ini:14"
};

class ScenarioSource {
 public:
  ScenarioSource();  // no config file: every key at its default
  // Reads config_path (empty: no file). Throws ConfigError as read_ini_file does.
  explicit ScenarioSource(const std::string& config_path);
  // The config whose text is `text`, read earlier from `config_path` (which names it in messages
  // and in summary.json; it is not opened). Throws ConfigError as parse_ini does.
  static ScenarioSource from_text(const std::string& config_path, std::string text);

  // The values of the config with these "key=value" overrides (named "--set KEY" unless origins
  // say otherwise), then the integer settings. Throws ConfigError naming the key, the value and
  // what is allowed.
  ParameterValues resolve(const std::vector<std::string>& overrides, const OverrideOrigins& origins = {},
                          const std::vector<IntegerSetting>& integers = {}) const;

  const ParameterSchema& schema() const { return schema_; }
  const std::string& path() const { return config_path_; }  // empty: no config file
  const std::string& text() const { return text_; }         // the bytes read
  bool sets(const std::string& key) const { return ini_.values.count(key) > 0; }
  // The [claims] section, in the order of the file.
  const std::vector<ConfigClaim>& claims() const { return claims_; }
  // Where the values come from, for config_source_note: the file and how many keys it sets.
  ValuesProvenance provenance(std::size_t keys_from_command_line) const;

 private:
  std::string config_path_;
  std::string text_;
  IniContents ini_;
  std::vector<ConfigClaim> claims_;
  ParameterSchema schema_;
};

}  // namespace usv
