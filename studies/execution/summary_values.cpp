#include "usvtrack/studies/execution/summary_values.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "usvtrack/build_info.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"
#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/setup/plugin_loader.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/storage/file_checksum.hpp"
#include "usvtrack/studies/storage/json_reader.hpp"

namespace usv {

namespace {

constexpr const char* written_by_run = "allowed: a summary.json as usvtrack run writes it";

// What the summary is, and what the messages about it say first.
struct Summary {
  std::string path;
  std::string quoted;  // 'path', cut for messages
  JsonValue doc;
  std::string other_version;  // "usvtrack 0.3 (abc123)" when another build wrote it, else empty

  [[noreturn]] void refuse(const std::string& what) const { throw ConfigError(quoted + ": " + what); }
};

// A JSON value as a message quotes it, with its kind ("a number (2)").
std::string described(const JsonValue& v) {
  switch (v.kind()) {
    case JsonValue::Kind::null: return "null";
    case JsonValue::Kind::boolean: return std::string("a boolean (") + (v.boolean() ? "true" : "false") + ")";
    case JsonValue::Kind::number: return "a number (" + format_real(v.number()) + ")";
    case JsonValue::Kind::string: return "a string ('" + printable(v.string()) + "')";
    case JsonValue::Kind::array: return "an array";
    case JsonValue::Kind::object: return "an object";
  }
  return "a value";
}

// " (it is a number (2))" for an entry of the wrong kind; nothing for one that is absent.
std::string found_instead(const JsonValue* v) { return v ? " (it is " + described(*v) + ")" : std::string(); }

// "a, b, c and 4 more"
std::string first_few(const std::vector<std::string>& names, std::size_t shown = 5) {
  std::string text;
  for (std::size_t i = 0; i < names.size() && i < shown; ++i) text += (i ? ", " : "") + printable(names[i]);
  if (names.size() > shown) text += " and " + std::to_string(names.size() - shown) + " more";
  return text;
}

const std::string& text_entry(const Summary& s, const std::string& key) {
  const JsonValue* v = s.doc.find(key);
  if (!v || v->kind() != JsonValue::Kind::string)
    s.refuse("has no \"" + key + "\" text" + found_instead(v) + "; " + written_by_run);
  return v->string();
}

// Another version or revision may differ in its results: said, not refused.
void note_other_build(Summary& s) {
  const std::string& version = text_entry(s, "usvtrack_version");
  const std::string& revision = text_entry(s, "git_revision");
  const auto warn = [&](const char* what, const std::string& recorded, const std::string& current) {
    if (recorded != current)
      std::cerr << "usvtrack: warning: " << s.quoted << " was written by " << what << " " << printable(recorded)
                << ", this is " << current << "; the results may differ\n";
  };
  warn("usvtrack_version", version, build::version);
  warn("git_revision", revision, build::git_revision);
  if (version != build::version || revision != build::git_revision)
    s.other_version = "usvtrack " + printable(version) + " (" + printable(revision) + ")";
}

std::string plugin_options(const std::vector<std::string>& paths) {
  std::string text;
  for (const auto& p : paths) text += " --plugin " + shell_word(printable(p, 400));
  return text;
}

// The run's plugins must be the ones loaded now, matched by file name (a canonical path differs
// between machines): a plugin missing would leave its keys unknown or its names unregistered, one
// extra would add keys and defaults the run did not have.
void check_plugins(const Summary& s) {
  const JsonValue* list = s.doc.find("plugins");
  if (!list || !list->is_array())
    s.refuse("has no \"plugins\" array" + found_instead(list) +
             ": which plugins the run used is not recorded; " + written_by_run);
  std::vector<std::string> recorded;
  for (const auto& p : list->items()) {
    if (p.kind() != JsonValue::Kind::string || p.string().empty())
      s.refuse("\"plugins\" holds " + described(p) + "; allowed: the path of each plugin the run loaded");
    recorded.push_back(p.string());
  }
  const auto file_name = [](const std::string& p) { return std::filesystem::path(p).filename().string(); };
  std::set<std::string> recorded_names, loaded_names;
  for (const auto& p : recorded) recorded_names.insert(file_name(p));
  const std::vector<std::string> loaded = loaded_plugins();
  for (const auto& p : loaded) loaded_names.insert(file_name(p));
  std::vector<std::string> missing, extra;
  for (const auto& p : recorded)
    if (!loaded_names.count(file_name(p))) missing.push_back(p);
  for (const auto& p : loaded)
    if (!recorded_names.count(file_name(p))) extra.push_back(p);
  if (!missing.empty())
    s.refuse("the run used the plugin" + std::string(missing.size() > 1 ? "s " : " ") + first_few(missing) +
             ", not loaded by this command; load " + (recorded.size() > 1 ? "them" : "it") + " with" +
             plugin_options(recorded));
  if (!extra.empty())
    s.refuse("this command loaded the plugin" + std::string(extra.size() > 1 ? "s " : " ") + first_few(extra) +
             " that the run did not use; allowed: the run's plugins" +
             (recorded.empty() ? std::string(" (none)") : ":" + plugin_options(recorded)));
}

// The scenario: every key of this build's schema, each a string. A key it lacks would take its
// default silently, so the run would not be the one recorded.
std::map<std::string, std::string> scenario_values(const Summary& s, const ParameterSchema& schema,
                                                   std::map<std::string, std::string>& origins) {
  const JsonValue* scenario = s.doc.find("scenario");
  if (!scenario || !scenario->is_object())
    s.refuse("has no \"scenario\" object" + found_instead(scenario) + "; " +
             written_by_run);
  std::map<std::string, std::string> given;
  for (const auto& [key, v] : scenario->members()) {
    const ParameterSpec* spec = schema.find(key);
    if (!spec)
      s.refuse("scenario key '" + printable(key) + "' is not a key of this usvtrack (see usvtrack keys)" +
               (s.other_version.empty() ? std::string() : "; the summary was written by " + s.other_version));
    if (v.kind() != JsonValue::Kind::string)
      s.refuse("scenario." + key + " is " + described(v) +
               "; allowed: a string, as usvtrack run writes every value (for example \"2\" or \"-1,-2,0.5\")");
    if (v.string().empty() && spec->optional) continue;  // recorded as unset
    given[key] = v.string();
    origins[key] = s.quoted + " (scenario." + printable(key) + ")";
  }
  std::vector<std::string> missing;
  for (const auto& spec : schema.specs())
    if (!scenario->find(spec.key)) missing.push_back(spec.key);
  if (!missing.empty())
    s.refuse("its scenario lacks " + std::to_string(missing.size()) + " of the " + std::to_string(schema.specs().size()) +
             " keys of this usvtrack (" + first_few(missing) +
             "): a key it lacks would run with its default while the rerun's summary calls it the original's" +
             (s.other_version.empty() ? std::string() : "; it was written by " + s.other_version) +
             "; allowed: a summary.json whose scenario records every key, as usvtrack run writes it");
  return given;
}

// A count of config.*: a whole number >= 0 that a double holds exactly.
std::size_t count_entry(const Summary& s, const JsonValue& config, const char* key) {
  const JsonValue* n = config.find(key);
  if (!n || !n->is_number() || !(n->number() >= 0.0) || n->number() > 9007199254740992.0 ||
      std::floor(n->number()) != n->number())
    s.refuse(std::string("config.") + key + " is " + (n ? described(*n) : std::string("missing")) +
             "; allowed: a whole number >= 0 (how many keys the original run took from there)");
  return static_cast<std::size_t>(n->number());
}

// Where the original's values came from, which the rerun keeps: its config file and how many keys
// the file and the command line set.
ValuesProvenance original_provenance(const Summary& s) {
  const JsonValue* config = s.doc.find("config");
  if (!config || !config->is_object())
    s.refuse("has no \"config\" object" + found_instead(config) +
             ": where its values came from is not recorded; " + written_by_run);
  ValuesProvenance p;
  const JsonValue* file = config->find("file");
  if (!file || !(file->is_null() || (file->kind() == JsonValue::Kind::string && !file->string().empty())))
    s.refuse("config.file is " + (file ? described(*file) : std::string("missing")) +
             "; allowed: the path of the run's config file, or null for none");
  if (!file->is_null()) p.config_file = file->string();
  p.keys_from_file = count_entry(s, *config, "keys_from_file");
  p.keys_from_command_line = count_entry(s, *config, "keys_from_command_line");
  if (p.config_file.empty() && p.keys_from_file > 0)
    s.refuse("config.keys_from_file is " + std::to_string(p.keys_from_file) +
             " but config.file is null: keys from no file; allowed: 0 without a file");
  p.summary_file = s.path;
  return p;
}

// Every input file the scenario reads has its checksum recorded, and the file is unchanged.
void check_input_files(const Summary& s, const ParameterValues& values) {
  const JsonValue* files = s.doc.find("input_files");
  if (!files || !files->is_object())
    s.refuse("has no \"input_files\" object" + found_instead(files) + "; " +
             written_by_run);
  const std::vector<std::string> keys = input_file_keys(values);
  const std::set<std::string> reads(keys.begin(), keys.end());
  for (const auto& [key, entry] : files->members())
    if (!reads.count(key))
      s.refuse("input_files." + printable(key) + " is recorded, but its scenario reads no file under that key; allowed: " +
               (keys.empty() ? std::string("no entry") : "entries for " + first_few(keys)));
  for (const auto& key : keys) {
    const std::string& file = values.text(key);
    const JsonValue* entry = files->find(key);
    if (!entry || !entry->is_object())
      s.refuse("its scenario reads " + key + " = '" + printable(file, 400) +
               "' but input_files records no checksum of it, so a changed file could not be seen; " + written_by_run);
    const JsonValue* path = entry->find("path");
    if (!path || path->kind() != JsonValue::Kind::string || path->string() != file)
      s.refuse("input_files." + key + ".path is " + (path ? described(*path) : std::string("missing")) +
               ", not the scenario's " + key + " '" + printable(file, 400) + "'");
    const JsonValue* sha = entry->find("sha256");
    if (!sha || sha->kind() != JsonValue::Kind::string || sha->string().size() != 64 ||
        sha->string().find_first_not_of("0123456789abcdef") != std::string::npos)
      s.refuse("input_files." + key + ".sha256 is " + (sha ? described(*sha) : std::string("missing")) +
               "; allowed: 64 lower-case hex digits");
    const FileChecksum now = file_checksum(file);
    if (now.sha256 != sha->string())
      throw ConfigError(key + " = '" + printable(file, 400) + "' has changed since " + s.quoted + " was written: sha256 " +
                        now.sha256 + ", recorded " + sha->string() + "; allowed: the same file");
  }
}

}  // namespace

ParameterValues values_from_summary(const std::string& path) {
  Summary s{path, "'" + printable(path, 400) + "'", read_json_file(path), {}};
  if (!s.doc.is_object()) s.refuse("is " + described(s.doc) + ", not a JSON object; " + written_by_run);
  note_other_build(s);
  check_plugins(s);
  const ParameterSchema schema = scenario_schema();
  std::map<std::string, std::string> origins;
  const std::map<std::string, std::string> given = scenario_values(s, schema, origins);
  ParameterValues values = ParameterValues::resolve(schema, given, origins);
  values.set_provenance(original_provenance(s));
  check_input_files(s, values);
  return values;
}

}  // namespace usv
