// The bad-input catalogue: the built CLI against every kind of bad input it can meet. Each case
// must end with exit status 2, exactly one error line on stderr that names the key or file, the
// value and what is allowed, nothing on stdout, and no output left behind. The value cases are
// derived from the schema, so a key added to the scenario, a controller or a disturbance is
// covered without touching this file.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "usvtrack/core/controller_registry.hpp"
#include "usvtrack/core/disturbance_registry.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/studies/storage/output_dir.hpp"
#include "usvtrack/studies/setup/scenario.hpp"

extern char** environ;

using namespace usv;

namespace {

namespace fs = std::filesystem;

const std::string paper51 = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini";
const std::string paper52 = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.2.ini";

// What a case must leave at its output path: nothing, or exactly what was there before.
enum class Leaves { nothing, unchanged };

struct BadCase {
  std::string kind;                // catalogue entry, for the counts
  std::vector<std::string> args;   // command line after the program name
  std::vector<std::string> names;  // every one must appear in the error message
  fs::path out;                    // the --out (or --export) path the case gives
  Leaves leaves = Leaves::nothing;
};

struct Outcome {
  int status = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_bytes(const fs::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << bytes;
}

// A fresh scratch folder for one test case.
fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("usvtrack-badinput-" + std::to_string(::getpid())) / name;
  std::error_code ec;
  fs::permissions(p, fs::perms::owner_all, fs::perm_options::add, ec);
  fs::remove_all(p, ec);
  fs::create_directories(p);
  return p;
}

// Runs every case's command line, a few at a time (each exits before simulating, so the
// time is process start-up), with stdout and stderr captured apart.
std::vector<Outcome> run_all(const std::vector<BadCase>& cases, const fs::path& dir) {
  constexpr std::size_t parallel = 4;
  std::vector<Outcome> outcomes(cases.size());
  std::map<pid_t, std::size_t> running;
  auto wait_one = [&] {
    int raw = 0;
    const pid_t pid = ::waitpid(-1, &raw, 0);
    auto it = running.find(pid);
    if (it == running.end()) return;
    const std::size_t i = it->second;
    running.erase(it);
    outcomes[i].status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    outcomes[i].out = slurp(dir / (std::to_string(i) + ".out"));
    outcomes[i].err = slurp(dir / (std::to_string(i) + ".err"));
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    while (running.size() >= parallel) wait_one();
    std::vector<std::string> words{USVTRACK_CLI};
    words.insert(words.end(), cases[i].args.begin(), cases[i].args.end());
    std::vector<char*> argv;
    for (auto& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    const std::string out_file = (dir / (std::to_string(i) + ".out")).string();
    const std::string err_file = (dir / (std::to_string(i) + ".err")).string();
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, 2, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc == 0) running[pid] = i;
  }
  while (!running.empty()) wait_one();
  return outcomes;
}

// Every file under p with its contents (folders as "<dir>"), to tell "unchanged" apart.
std::map<std::string, std::string> snapshot(const fs::path& p) {
  std::map<std::string, std::string> s;
  std::error_code ec;
  if (!fs::exists(p, ec)) return s;
  if (!fs::is_directory(p, ec)) {
    s[""] = slurp(p);
    return s;
  }
  s[""] = "<dir>";
  for (const auto& e : fs::recursive_directory_iterator(p, ec))
    s[fs::relative(e.path(), p).string()] = e.is_directory() ? "<dir>" : slurp(e.path());
  return s;
}

bool printable_line(const std::string& line) {
  for (unsigned char c : line)
    if (c < 0x20 || c == 0x7f) return false;
  return true;
}

// Runs the cases and checks each against the catalogue's rules; returns the count per kind.
std::map<std::string, int> check_catalogue(const std::vector<BadCase>& cases, const fs::path& dir) {
  std::vector<std::map<std::string, std::string>> before;
  for (const auto& c : cases) before.push_back(c.leaves == Leaves::unchanged ? snapshot(c.out) : decltype(snapshot(c.out)){});
  const auto outcomes = run_all(cases, dir);
  std::map<std::string, int> counts;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto& c = cases[i];
    const auto& r = outcomes[i];
    ++counts[c.kind];
    std::string command;
    for (const auto& a : c.args) command += " " + a;
    INFO(c.kind << ":" << command << "\nstatus " << r.status << "\nstderr: " << r.err << "\nstdout: " << r.out);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    // Exactly one line, the CLI's own, printable and of a readable length.
    CHECK(!r.err.empty());
    CHECK(r.err.back() == '\n');
    const std::string line = r.err.empty() ? "" : r.err.substr(0, r.err.size() - 1);
    CHECK(line.find('\n') == std::string::npos);
    CHECK(line.rfind("usvtrack: ", 0) == 0);
    CHECK(printable_line(line));
    CHECK(line.size() < 1200);
    for (const auto& name : c.names) CHECK(line.find(name) != std::string::npos);
    if (!c.out.empty()) {
      if (c.leaves == Leaves::nothing) {
        std::error_code ec;
        CHECK_FALSE(fs::exists(fs::symlink_status(c.out, ec)));
      } else {
        CHECK(snapshot(c.out) == before[i]);
      }
    }
  }
  return counts;
}

void report_counts(const std::string& title, const std::map<std::string, int>& counts) {
  int total = 0;
  std::ostringstream o;
  for (const auto& [kind, n] : counts) {
    o << "\n  " << kind << ": " << n;
    total += n;
  }
  WARN(title << ": " << total << " cases" << o.str());
}

// "section.name" -> section, name (sections do not contain a dot in the scenario schema's keys,
// the name part may).
std::pair<std::string, std::string> split_key(const std::string& key) {
  const auto dot = key.find('.');
  return {key.substr(0, dot), key.substr(dot + 1)};
}

std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream s(text);
  for (std::string part; std::getline(s, part, ',');) parts.push_back(part);
  return parts;
}

struct BadValue {
  std::string kind;
  std::string value;
};

// A value just beyond each finite end of the spec's range (the end itself when it is open).
std::vector<std::string> out_of_range(const ParameterSpec& s) {
  std::vector<std::string> values;
  if (std::isfinite(s.lower)) {
    if (s.lower_open) values.push_back(format_real(s.lower));
    values.push_back(format_real(s.lower - std::max(1.0, std::abs(s.lower))));
  }
  if (std::isfinite(s.upper)) {
    if (s.upper_open) values.push_back(format_real(s.upper));
    values.push_back(format_real(s.upper + std::max(1.0, std::abs(s.upper))));
  }
  return values;
}

// The bad values of one key, derived from its spec.
std::vector<BadValue> bad_values(const ParameterSpec& s) {
  std::vector<BadValue> v;
  switch (s.kind) {
    case ValueKind::real:
    case ValueKind::integer:
      for (const auto& x : out_of_range(s)) v.push_back({"out of range", x});
      v.push_back({"wrong type: text for a number", "abc"});
      v.push_back({"wrong type: a vector for a scalar", "1,2,3"});
      if (s.kind == ValueKind::integer) v.push_back({"wrong type: a fraction for an integer", "2.5"});
      v.push_back({"NaN", "nan"});
      v.push_back({"infinite", "inf"});
      break;
    case ValueKind::vec3: {
      // One bad element among valid ones (the default's).
      // An optional vector (empty by default) takes its bad element among ones.
      // A vector that takes one number for all three has its default as one: its element thrice.
      auto parts = s.default_value.empty() ? std::vector<std::string>{"1", "1", "1"} : split_commas(s.default_value);
      if (s.one_for_all && parts.size() == 1) parts = {parts[0], parts[0], parts[0]};
      REQUIRE(parts.size() == 3);
      auto with_last = [&](const std::string& x) { return parts[0] + "," + parts[1] + "," + x; };
      for (const auto& x : out_of_range(s)) v.push_back({"out of range", with_last(x)});
      if (s.one_for_all) {
        for (const auto& x : out_of_range(s)) v.push_back({"out of range: the one number for all three", x});
        v.push_back({"wrong type: text for the one number", "abc"});
      } else {
        v.push_back({"wrong type: a scalar for a vector", "1"});
      }
      v.push_back({"wrong type: two elements for three", "1,2"});
      v.push_back({"wrong type: four elements for three", "1,2,3,4"});
      v.push_back({"wrong type: text for a number", with_last("abc")});
      v.push_back({"NaN", with_last("nan")});
      v.push_back({"infinite", with_last("inf")});
      v.push_back({"infinite", with_last("-1e999")});
      break;
    }
    case ValueKind::choice:
      v.push_back({"wrong type: an unknown name for a choice", "no-such-choice"});
      v.push_back({"wrong type: a number for a choice", "1"});
      v.push_back({"NaN", "nan"});
      break;
    case ValueKind::boolean:
      v.push_back({"wrong type: text for a boolean", "maybe"});
      v.push_back({"wrong type: a number for a boolean", "2"});
      v.push_back({"NaN", "nan"});
      break;
    case ValueKind::text:
      break;  // any text is a valid text; waves.file has its own cases below
  }
  if (!s.optional) v.push_back({"empty value", ""});
  return v;
}

// The keys of the built CLI with their "allowed" text, from `usvtrack keys`: the test executable
// registers test-only disturbances the CLI does not have, and the CLI is what is tested.
const std::map<std::string, std::string>& cli_keys() {
  static const std::map<std::string, std::string> keys = [] {
    const fs::path dir = fs::temp_directory_path() / ("usvtrack-badinput-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const auto r = run_all({BadCase{"", {"keys"}, {}, {}}}, dir);
    std::map<std::string, std::string> found;
    std::istringstream lines(r[0].out);
    std::string key;
    for (std::string line; std::getline(lines, line);) {
      if (!line.empty() && line[0] != ' ') key = line.substr(0, line.find(" = "));
      const auto at = line.find("    allowed: ");
      if (at == 0 && !key.empty()) found[key] = line.substr(13);
    }
    return found;
  }();
  return keys;
}

// Every key the catalogue covers: the scenario schema's, including every registered
// controller's and disturbance's own keys, as far as the CLI has them.
std::vector<ParameterSpec> catalogue_keys() {
  std::vector<ParameterSpec> specs;
  const ParameterSchema schema = scenario_schema();
  for (const auto& s : schema.specs())
    if (cli_keys().count(s.key)) specs.push_back(s);
  return specs;
}

// The key with one letter of its name doubled: one edit away from the key.
std::string misspelled(const std::string& key) {
  const auto [section, name] = split_key(key);
  std::string wrong = name;
  const std::size_t at = wrong.size() / 2;
  wrong.insert(at, 1, wrong[at]);
  return section + "." + wrong;
}

}  // namespace

TEST_CASE("the catalogue covers every key of the scenario schema, and the schema every registered plugin key") {
  const ParameterSchema schema = scenario_schema();
  for (const auto& name : ControllerRegistry::instance().names())
    for (const auto& spec : ControllerRegistry::instance().find(name)->parameters) CHECK(schema.find(name + "." + spec.key));
  for (const auto& s : DisturbanceRegistry::instance().all_parameter_specs()) CHECK(schema.find(s.key));
  // Every key the CLI lists has its spec here, so the value cases below reach all of them.
  REQUIRE(cli_keys().size() > 50);
  CHECK(catalogue_keys().size() == cli_keys().size());
}

TEST_CASE("every key refuses out-of-range, wrong-type, NaN and infinite values, naming key, value and range") {
  const fs::path dir = scratch("values");
  std::vector<BadCase> cases;
  int n = 0;
  for (const auto& spec : catalogue_keys()) {
    const auto values = bad_values(spec);
    for (std::size_t k = 0; k < values.size(); ++k) {
      const auto& bad = values[k];
      const fs::path out = dir / ("out" + std::to_string(n++));
      std::vector<std::string> names{spec.key, "allowed: " + cli_keys().at(spec.key)};
      if (!bad.value.empty()) names.push_back("'" + bad.value + "'");
      cases.push_back({"--set, " + bad.kind, {"run", "--config", paper51, "--set", spec.key + "=" + bad.value, "--out", out.string()},
                       names, out});
      // The same value from a config file: the message names the file and line too. One per key
      // and kind is enough for the file path through the reader.
      if (k == 0) {
        const auto [section, name] = split_key(spec.key);
        const fs::path ini = dir / ("config" + std::to_string(n) + ".ini");
        write_bytes(ini, "# a bad value\n[" + section + "]\n" + name + " = " + bad.value + "\n");
        auto file_names = names;
        file_names.push_back(ini.string() + ":3");
        cases.push_back({"config file, " + bad.kind, {"run", "--config", ini.string(), "--out", out.string()}, file_names, out});
      }
    }
  }
  // The other spellings of NaN and infinity, on one real and one vector key (the same parser
  // reads every key).
  for (const std::string value : {"NaN", "0/0", "-inf", "1e999", "-1e999", "1e308*10"}) {
    const fs::path out = dir / ("out" + std::to_string(n++));
    cases.push_back({"--set, NaN or infinite spelled otherwise",
                     {"run", "--config", paper51, "--set", "pt-ntsmc.b=" + value, "--out", out.string()},
                     {"pt-ntsmc.b", "'" + value + "'", "finite"}, out});
    cases.push_back({"--set, NaN or infinite spelled otherwise",
                     {"run", "--config", paper51, "--set", "initial.eta=0," + value + ",0", "--out", out.string()},
                     {"initial.eta", "'0," + value + ",0'", "finite"}, out});
  }
  // Integers the schema admits but that no wave model can hold.
  for (const std::string key : {"waves.frequency_bands", "waves.directions"}) {
    const fs::path out = dir / ("out" + std::to_string(n++));
    cases.push_back({"--set, out of range", {"run", "--config", paper52, "--set", key + "=1e12", "--out", out.string()},
                     {key, "'1e12'", "allowed"}, out});
  }
  report_counts("bad values", check_catalogue(cases, dir));
}

TEST_CASE("unknown and misspelled keys are refused, and a misspelled key names the nearest valid key") {
  const fs::path dir = scratch("keys");
  std::vector<BadCase> cases;
  int n = 0;
  std::set<std::string> sections;
  for (const auto& spec : catalogue_keys()) {
    const fs::path out = dir / ("out" + std::to_string(n++));
    const std::string wrong = misspelled(spec.key);
    cases.push_back({"misspelled key (--set)", {"run", "--config", paper51, "--set", wrong + "=1", "--out", out.string()},
                     {"unknown key '" + wrong + "'", "did you mean '" + spec.key + "'?"}, out});
    const auto [section, name] = split_key(spec.key);
    if (sections.insert(section).second) {
      // A misspelled section, in a config file.
      const std::string wrong_section = section + section.back();
      const fs::path ini = dir / ("section" + std::to_string(n) + ".ini");
      write_bytes(ini, "[" + wrong_section + "]\n" + name + " = 1\n");
      cases.push_back({"misspelled section (config file)", {"run", "--config", ini.string(), "--out", out.string()},
                       {ini.string() + ":2", "unknown key '" + wrong_section + "." + name + "'",
                        "did you mean '" + spec.key + "'?"},
                       out});
      // A key of a known section that no spec declares: the message lists the section's keys.
      cases.push_back({"unknown key of a known section",
                       {"run", "--config", paper51, "--set", section + ".no_such_setting_at_all=1", "--out", out.string()},
                       {"unknown key '" + section + ".no_such_setting_at_all'", name}, out});
    }
  }
  const fs::path out = dir / "out-unknown";
  cases.push_back({"unknown section", {"run", "--config", paper51, "--set", "nosuch.key=1", "--out", out.string()},
                   {"unknown key 'nosuch.key'", "simulation"}, out});
  const fs::path ini = dir / "nosection.ini";
  write_bytes(ini, "duration = 5\n[solver]\nrtol = 1e-6\n");
  cases.push_back({"key before any section", {"run", "--config", ini.string(), "--out", out.string()},
                   {ini.string() + ":1", "'duration'", "did you mean 'simulation.duration'?"}, out});
  report_counts("unknown keys", check_catalogue(cases, dir));
}

TEST_CASE("malformed, missing, unreadable, truncated and corrupted config files are refused by file and line") {
  const fs::path dir = scratch("configs");
  std::vector<BadCase> cases;
  int n = 0;
  auto add_file = [&](const std::string& kind, const std::string& bytes, std::vector<std::string> names) {
    const fs::path ini = dir / ("c" + std::to_string(n) + ".ini");
    const fs::path out = dir / ("out" + std::to_string(n++));
    write_bytes(ini, bytes);
    for (auto& name : names)
      if (name.rfind(":", 0) == 0) name = ini.string() + name;  // ":3" -> "path:3"
    names.push_back(ini.string());
    cases.push_back({kind, {"run", "--config", ini.string(), "--out", out.string()}, names, out});
  };
  add_file("malformed: no '='", "[pt-ntsmc]\nalpha 1.2\n", {":2", "'alpha 1.2'", "key = value"});
  add_file("malformed: unterminated section header", "[pt-ntsmc\nalpha = 1.2\n", {":1", "'[pt-ntsmc'", "[name]"});
  add_file("malformed: text after a section header", "[pt-ntsmc] alpha = 1.2\n", {":1", "[name]"});
  add_file("malformed: empty section name", "[]\nalpha = 1.2\n", {":1", "allowed"});
  add_file("malformed: invalid section name", "[pt ntsmc]\nalpha = 1.2\n", {":1", "'pt ntsmc'", "allowed"});
  add_file("malformed: empty key", "[pt-ntsmc]\n= 1.2\n", {":2", "allowed"});
  add_file("malformed: invalid key", "[pt-ntsmc]\nal pha = 1.2\n", {":2", "'al pha'", "allowed"});
  add_file("malformed: duplicate key", "[pt-ntsmc]\nalpha = 1.2\nalpha = 1.3\n",
           {":3", "'pt-ntsmc.alpha'", "twice", ":2"});
  add_file("malformed: duplicate key in a repeated section", "[pt-ntsmc]\nalpha = 1.2\n[solver]\nrtol = 1e-6\n[pt-ntsmc]\nalpha = 1.3\n",
           {":6", "'pt-ntsmc.alpha'", "twice", ":2"});
  add_file("malformed: control characters in a value", "[pt-ntsmc]\nalpha = 1\x01\x02\x1b[2J\n", {":2", "pt-ntsmc.alpha", "allowed"});
  add_file("malformed: a 100 kB line", std::string(100000, 'x') + "\n", {":1", "key = value"});

  // Binary garbage, with and without NUL bytes (a fixed seed: the same bytes every time).
  std::mt19937 rng(20261213);
  std::uniform_int_distribution<int> byte(0, 255);
  std::string with_nul, without_nul;
  for (int i = 0; i < 4096; ++i) with_nul.push_back(static_cast<char>(byte(rng)));
  with_nul[7] = '\0';
  for (int i = 0; i < 4096; ++i) without_nul.push_back(static_cast<char>(1 + byte(rng) % 255));
  add_file("binary garbage: with NUL bytes", with_nul, {":1"});
  add_file("binary garbage: no NUL byte", without_nul, {":1"});

  // Truncated and corrupted copies of the paper's config.
  const std::string paper = slurp(paper51);
  REQUIRE(paper.find("[pt-ntsmc]") != std::string::npos);
  REQUIRE(paper.find("alpha = 27/19") != std::string::npos);
  auto line_of = [&](std::size_t pos) { return ":" + std::to_string(1 + std::count(paper.begin(), paper.begin() + pos, '\n')); };
  const std::size_t header = paper.find("[pt-ntsmc]"), alpha = paper.find("alpha = 27/19");
  add_file("truncated: inside a section header", paper.substr(0, header + 6), {line_of(header), "'[pt-nt'"});
  add_file("truncated: inside a key", paper.substr(0, alpha + 3), {line_of(alpha), "'alp'", "key = value"});
  add_file("truncated: inside a value", paper.substr(0, alpha + 11), {line_of(alpha), "pt-ntsmc.alpha", "'27/'", "allowed"});
  std::string corrupt = paper;
  corrupt[alpha + 6] = ':';
  add_file("corrupted: '=' replaced", corrupt, {line_of(alpha), "key = value"});
  corrupt = paper;
  corrupt[alpha + 12] = 'o';
  add_file("corrupted: a digit replaced by a letter", corrupt, {line_of(alpha), "pt-ntsmc.alpha", "'27/1o'", "allowed"});
  corrupt = paper;
  corrupt[alpha + 9] = '\0';
  add_file("corrupted: a NUL byte", corrupt, {line_of(alpha), "NUL"});
  corrupt = paper;
  corrupt[header] = '{';
  add_file("corrupted: a bracket replaced", corrupt, {line_of(header), "'{pt-ntsmc]'"});

  // Missing, a folder, unreadable, an empty name.
  const fs::path out = dir / "out-missing";
  cases.push_back({"missing file", {"run", "--config", (dir / "no-such.ini").string(), "--out", out.string()},
                   {(dir / "no-such.ini").string(), "missing"}, out});
  cases.push_back({"a directory for a file", {"run", "--config", dir.string(), "--out", out.string()},
                   {"'" + dir.string() + "'", "is a directory"}, out});
  cases.push_back({"empty file name", {"run", "--config", "", "--out", out.string()}, {"--config", "empty"}, out});
  const fs::path locked = dir / "locked.ini";
  std::ofstream(locked) << "[simulation]\nduration = 1\n";
  fs::permissions(locked, fs::perms::none);
  if (std::ifstream(locked).good()) {
    WARN("running with the right to read any file (root?): the unreadable-config case is skipped");
  } else {
    cases.push_back({"unreadable file", {"run", "--config", locked.string(), "--out", out.string()}, {locked.string()}, out});
  }
  report_counts("config files", check_catalogue(cases, dir));
  fs::permissions(locked, fs::perms::owner_all);
}

TEST_CASE("missing, unreadable, truncated and corrupted wave files are refused by file, line and column") {
  const fs::path dir = scratch("waves");
  // A small exported sea: 3 frequency bands, 2 directions.
  const fs::path good = dir / "good.csv";
  {
    const BadCase export_case{"", {"waves", "--config", paper52, "--set", "waves.frequency_bands=3", "--set",
                                   "waves.directions=2", "--export", good.string()}, {}, {}};
    const auto r = run_all({export_case}, dir);
    REQUIRE(r[0].status == 0);
  }
  const std::string text = slurp(good);
  const std::size_t header = text.find("i,j,omega,theta,amplitude,phase\n");
  REQUIRE(header != std::string::npos);
  const std::size_t first_row = header + 32;
  const std::size_t second_row = text.find('\n', first_row) + 1;
  auto line_of = [&](std::size_t pos) { return "line " + std::to_string(1 + std::count(text.begin(), text.begin() + pos, '\n')); };
  const std::string row_line = line_of(first_row);
  auto row = [&](const std::string& cells) {  // the file with its first row replaced
    return text.substr(0, first_row) + cells + "\n" + text.substr(second_row);
  };
  std::vector<BadCase> cases;
  int n = 0;
  auto add = [&](const std::string& kind, const fs::path& file, std::vector<std::string> names) {
    const fs::path out = dir / ("out" + std::to_string(n++));
    names.push_back("wave file '" + file.string() + "'");
    cases.push_back({kind, {"run", "--config", paper52, "--set", "waves.file=" + file.string(), "--out", out.string()},
                     names, out});
  };
  auto add_file = [&](const std::string& kind, const std::string& bytes, std::vector<std::string> names) {
    const fs::path file = dir / ("w" + std::to_string(n) + ".csv");
    write_bytes(file, bytes);
    add(kind, file, std::move(names));
  };
  add("missing file", dir / "no-such.csv", {"cannot be opened"});
  add("a directory for a file", dir, {"is a directory"});
  add_file("empty file", "", {"no header"});
  add_file("truncated: comments only", text.substr(0, header), {"no header"});
  add_file("truncated: header only", text.substr(0, first_row), {"no components"});
  add_file("truncated: inside a row", text.substr(0, second_row + 20), {line_of(second_row), "6 comma-separated cells"});
  add_file("truncated: inside the omega cell", text.substr(0, second_row + 15), {line_of(second_row), "6 comma-separated cells"});
  add_file("truncated: after a whole row", text.substr(0, second_row), {"declares 6 components but holds 1"});
  add_file("corrupted: misspelled header", text.substr(0, header) + "i,j,omega,theta,amplitude,phse\n" + text.substr(first_row),
           {line_of(header), "'i,j,omega,theta,amplitude,phse'", "expected the header"});
  add_file("corrupted: component count", text.substr(0, header - 2) + "x\n" + text.substr(header), {"component count", "'x'"});
  add_file("corrupted: text for a number", row("0,0,abc,1,0.001,0.5"), {row_line, "column 3 (omega)", "'abc'", "number"});
  add_file("corrupted: NaN", row("0,0,nan,1,0.001,0.5"), {row_line, "column 3 (omega)", "'nan'", "finite"});
  add_file("corrupted: infinite", row("0,0,1,1,inf,0.5"), {row_line, "column 5 (amplitude)", "'inf'", "finite"});
  add_file("corrupted: out of range (omega < 0)", row("0,0,-1,1,0.001,0.5"), {row_line, "column 3 (omega)", "'-1'", ">= 0"});
  add_file("corrupted: out of range (theta)", row("0,0,1,7,0.001,0.5"), {row_line, "column 4 (theta)", "'7'", "[0, 2 pi)"});
  add_file("corrupted: out of range (amplitude < 0)", row("0,0,1,1,-0.001,0.5"), {row_line, "column 5 (amplitude)", "'-0.001'", ">= 0"});
  add_file("corrupted: out of range (phase)", row("0,0,1,1,0.001,-0.5"), {row_line, "column 6 (phase)", "'-0.5'", "[0, 2 pi)"});
  add_file("corrupted: out of range (index < 0)", row("-1,0,1,1,0.001,0.5"), {row_line, "column 1 (i)", "'-1'", ">= 0"});
  add_file("corrupted: a fraction for an index", row("0,0.5,1,1,0.001,0.5"), {row_line, "column 2 (j)", "'0.5'", "whole"});
  add_file("corrupted: seven cells", row("0,0,1,1,0.001,0.5,9"), {row_line, "6 comma-separated cells"});
  add_file("corrupted: a NUL byte", row(std::string("0,0,1\0,1,0.001,0.5", 18)), {row_line, "column 3 (omega)"});
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> byte(0, 255);
  std::string garbage;
  for (int i = 0; i < 2048; ++i) garbage.push_back(static_cast<char>(byte(rng)));
  add_file("binary garbage", garbage, {"line 1"});
  add_file("binary garbage after the header", text.substr(0, first_row) + garbage, {row_line});
  const fs::path locked = dir / "locked.csv";
  write_bytes(locked, text);
  fs::permissions(locked, fs::perms::none);
  if (std::ifstream(locked).good()) {
    WARN("running with the right to read any file (root?): the unreadable wave file case is skipped");
  } else {
    add("unreadable file", locked, {"cannot be opened"});
  }
  report_counts("wave files", check_catalogue(cases, dir));
  fs::permissions(locked, fs::perms::owner_all);
}

TEST_CASE("conflicting, repeated, incomplete or stray command-line options are refused before anything is written") {
  const fs::path dir = scratch("options");
  std::vector<BadCase> cases;
  int n = 0;
  auto add = [&](const std::string& kind, std::vector<std::string> args, std::vector<std::string> names) {
    const fs::path out = dir / ("out" + std::to_string(n++));
    for (auto& a : args)
      if (a == "OUT") a = out.string();
    cases.push_back({kind, args, names, out});
  };
  add("--force without --out", {"run", "--config", paper51, "--force"}, {"'--out'", "required"});
  add("--out given twice", {"run", "--config", paper51, "--out", "OUT", "--out", "OUT"}, {"'--out'", "more than once"});
  add("--config given twice", {"run", "--config", paper51, "--config", paper51, "--out", "OUT"}, {"'--config'", "more than once"});
  add("an unknown option", {"run", "--config", paper51, "--frobnicate", "--out", "OUT"}, {"'--frobnicate'"});
  add("a stray argument", {"run", "--config", paper51, "stray", "--out", "OUT"}, {"'stray'"});
  add("--set without key=value", {"run", "--config", paper51, "--set", "justtext", "--out", "OUT"}, {"'justtext'", "key=value"});
  add("--set with an empty key", {"run", "--config", paper51, "--set", "=1", "--out", "OUT"}, {"'=1'", "key=value"});
  add("--out empty", {"run", "--config", paper51, "--out", ""}, {"--out", "empty"});
  add("--set of one key twice", {"run", "--config", paper51, "--set", "pt-ntsmc.b=0.1", "--set", "pt-ntsmc.b=0.2", "--out", "OUT"},
      {"'pt-ntsmc.b'", "twice", "pt-ntsmc.b=0.1", "pt-ntsmc.b=0.2", "each key once"});
  add("compare with --set controller.name", {"compare", "--config", paper51, "--controllers", "pt-ntsmc", "--set",
      "controller.name=ftsmc", "--out", "OUT"}, {"controller.name=ftsmc", "--controllers"});
  add("--controller and --set controller.name", {"sweep", "--config", paper51, "--controller", "pt-ntsmc", "--set",
      "controller.name=ftsmc", "--grid", "pt-ntsmc.alpha=1.2,1.3", "--out", "OUT"},
      {"'controller.name'", "--controller pt-ntsmc", "--set controller.name=ftsmc"});
  add("a key in --grid and in --set", {"sweep", "--config", paper51, "--set", "pt-ntsmc.alpha=1.4", "--grid",
      "pt-ntsmc.alpha=1.2,1.3", "--out", "OUT"}, {"'pt-ntsmc.alpha'", "--grid", "--set pt-ntsmc.alpha=1.4"});
  add("--set of the Monte Carlo seed key", {"montecarlo", "--config", paper52, "--seeds", "2", "--set", "waves.seed=7",
      "--out", "OUT"}, {"waves.seed=7", "'waves.seed'", "--first-seed"});
  add("an unknown controller", {"run", "--config", paper51, "--controller", "no-such", "--out", "OUT"},
      {"controller.name", "'no-such'", "pt-ntsmc"});
  add("--quiet with --progress", {"compare", "--config", paper51, "--controllers", "pt-ntsmc", "--quiet", "--progress", "--out", "OUT"},
      {"--quiet", "--progress"});
  add("--jobs out of range", {"sweep", "--config", paper51, "--grid", "pt-ntsmc.alpha=1.2,1.3", "--jobs", "-1", "--out", "OUT"},
      {"--jobs", "-1", "allowed"});
  add("--jobs not a number", {"sweep", "--config", paper51, "--grid", "pt-ntsmc.alpha=1.2,1.3", "--jobs", "many", "--out", "OUT"},
      {"--jobs", "'many'"});
  add("a grid value out of range", {"sweep", "--config", paper51, "--grid", "pt-ntsmc.alpha=1.2,5", "--out", "OUT"},
      {"pt-ntsmc.alpha", "'5'", "1 < value < 2"});
  add("a grid on an unknown key", {"sweep", "--config", paper51, "--grid", "pt-ntsmc.alhpa=1.2,1.3", "--out", "OUT"},
      {"pt-ntsmc.alhpa", "pt-ntsmc.alpha"});
  add("--seeds 0", {"montecarlo", "--config", paper52, "--seeds", "0", "--out", "OUT"}, {"--seeds", "at least 1"});
  add("--seed-key an unknown key", {"montecarlo", "--config", paper52, "--seeds", "2", "--seed-key", "waves.sed", "--out", "OUT"},
      {"--seed-key", "'waves.sed'"});
  add("--seed-key a key that is not a seed", {"montecarlo", "--config", paper51, "--seeds", "2", "--seed-key", "pt-ntsmc.alpha", "--out", "OUT"},
      {"pt-ntsmc.alpha", "allowed"});
  add("an ensemble draw without '~'", {"ensemble", "--config", paper52, "--members", "2", "--vary",
      "waves.seed=3", "--out", "OUT"}, {"--vary 'waves.seed=3'", "KEY ~ DISTRIBUTION"});
  add("an ensemble draw of an unknown distribution", {"ensemble", "--config", paper52, "--members", "2", "--vary",
      "waves.significant_height ~ beta(1, 2)", "--out", "OUT"}, {"'waves.significant_height'", "'beta'", "uniform(LOW, HIGH)"});
  add("an ensemble draw of reals for an integer key", {"ensemble", "--config", paper52, "--members", "2", "--vary",
      "waves.seed ~ normal(5, 1)", "--out", "OUT"}, {"'waves.seed'", "integer key", "integer(FIRST, LAST)"});
  add("an ensemble without members", {"ensemble", "--config", paper52, "--members", "0", "--vary",
      "waves.seed ~ sequence(1)", "--out", "OUT"}, {"--members 0", "at least 1"});
  add("an ensemble of one controller to compare", {"ensemble", "--config", paper52, "--members", "2", "--vary",
      "waves.seed ~ sequence(1)", "--controllers", "ftsmc", "--out", "OUT"}, {"--controllers", "at least two"});
  add("a Saltelli ensemble of a sequence draw", {"ensemble", "--config", paper52, "--members", "2", "--design",
      "saltelli", "--vary", "waves.seed ~ sequence(1)", "--out", "OUT"}, {"'waves.seed'", "saltelli", "integer(FIRST, LAST)"});
  add("an ensemble of an unknown design", {"ensemble", "--config", paper52, "--members", "2", "--design", "sobel",
      "--vary", "waves.seed ~ sequence(1)", "--out", "OUT"}, {"--design 'sobel'", "saltelli"});
  add("verify --sweep with --config", {"verify", "--sweep", dir.string(), "--config", paper51, "--out", "OUT"},
      {"--sweep", "--config"});
  add("verify of a claim that does not parse", {"verify", "--config", paper51, "--claim", "c=abs(e_x) <=", "--out", "OUT"},
      {"--claim", "claim 'c'", "at character 12", "expected a signal, a number or '('"});
  add("verify of a claim naming an unknown signal", {"verify", "--config", paper51, "--claim",
      "c=always abs(e_q) <= 1", "--out", "OUT"}, {"claim 'c'", "unknown signal 'e_q'", "nearest: e_x"});
  add("verify of a claim without '='", {"verify", "--config", paper51, "--claim", "always e_x <= 1", "--out", "OUT"},
      {"--claim 'always e_x <= 1'", "NAME=FORMULA"});
  add("verify of a claim in a window of no parameter", {"verify", "--config", paper51, "--claim",
      "c=always[0, e_x] e_y <= 1", "--out", "OUT"}, {"claim 'c'", "unknown parameter", "'e_x'"});
  add("verify of a law without the manifold and without claims", {"verify", "--config", paper51, "--controller", "ftsmc",
      "--out", "OUT"}, {"'ftsmc'", "manifold", "--claim NAME=FORMULA"});
  add("compare without --controllers", {"compare", "--config", paper51, "--out", "OUT"}, {"'--controllers'", "required"});
  add("compare with an unknown controller", {"compare", "--config", paper51, "--controllers", "pt-ntsmc,nope", "--out", "OUT"},
      {"'nope'", "pt-ntsmc"});
  add("waves --export under a regular file", {"waves", "--config", paper52, "--export", "/etc/passwd/waves.csv"},
      {"'/etc/passwd/waves.csv'"});
  report_counts("options", check_catalogue(cases, dir));
}

TEST_CASE("an explicit key that acts on nothing in the run is refused, saying why and what would make it act") {
  const fs::path dir = scratch("keys-without-effect");
  std::vector<BadCase> cases;
  int n = 0;
  auto add = [&](const std::string& kind, std::vector<std::string> args, std::vector<std::string> names) {
    const fs::path out = dir / ("out" + std::to_string(n++));
    for (auto& a : args)
      if (a == "OUT") a = out.string();
    names.push_back("has no effect");
    cases.push_back({kind, args, names, out});
  };
  // Anti-windup acts on what the actuators withhold: nothing without limits (section 5.1), and
  // back-calculation also on a thruster lag.
  add("anti-windup variant without saturation", {"compare", "--config", paper51, "--controllers",
      "ftsmc,ftsmc[anti_windup=conditional]", "--out", "OUT"},
      {"ftsmc[anti_windup=conditional]", "'ftsmc.anti_windup'", "saturation.enabled = true", "saturation.enabled = 'false'"});
  add("anti-windup gain without saturation", {"run", "--config", paper51, "--controller", "ai-ftsmc", "--set",
      "ai-ftsmc.anti_windup=back_calculation", "--set", "ai-ftsmc.anti_windup_gain=2", "--out", "OUT"},
      {"'ai-ftsmc.anti_windup'", "actuator.time_constant other than 0"});
  add("conditional integration under a lag without limits", {"run", "--config", paper51, "--controller", "ftsmc",
      "--set", "actuator.time_constant=0.1", "--set", "ftsmc.anti_windup=conditional", "--out", "OUT"},
      {"'ftsmc.anti_windup'", "actuator.time_constant = '0.1'"});
  add("a freeze without saturation", {"sweep", "--config", paper51, "--controller", "adaptive-pt-ntsmc", "--grid",
      "adaptive-pt-ntsmc.adaptation_when_saturated=continue,freeze", "--out", "OUT"},
      {"--grid", "'adaptive-pt-ntsmc.adaptation_when_saturated'", "saturation.enabled = true"});
  add("a saturation threshold with back-calculation", {"run", "--config", paper52, "--controller", "ftsmc", "--set",
      "ftsmc.anti_windup=back_calculation", "--set", "ftsmc.saturation_threshold=0.9", "--out", "OUT"},
      {"'ftsmc.saturation_threshold'", "ftsmc.anti_windup = conditional"});
  add("a freeze of an estimate that does not adapt", {"run", "--config", paper52, "--set",
      "adaptive-pt-ntsmc.varsigma=0", "--set", "adaptive-pt-ntsmc.adaptation_when_saturated=freeze", "--out", "OUT"},
      {"adaptation_when_saturated", "adaptive-pt-ntsmc.varsigma other than 0"});
  // Other sections' switches: a term switched off takes its keys with it.
  add("a rate limit without a lag", {"run", "--config", paper52, "--set", "actuator.rate_limit=100,100,100", "--out", "OUT"},
      {"'actuator.rate_limit'", "actuator.time_constant other than 0"});
  add("switching without its gain", {"run", "--config", paper51, "--controller", "ftsmc", "--set", "ftsmc.beta=0",
      "--set", "ftsmc.switching=sign", "--out", "OUT"}, {"'ftsmc.switching'", "ftsmc.beta other than 0"});
  add("a boundary layer through switching without its gain", {"run", "--config", paper51, "--controller", "ftsmc",
      "--set", "ftsmc.beta=0", "--set", "ftsmc.boundary_layer=0.1", "--out", "OUT"},
      {"'ftsmc.boundary_layer'", "acts through ftsmc.switching"});
  add("a frequency of a zero amplitude", {"run", "--config", paper51, "--set", "sinusoid.amplitude=0", "--set",
      "sinusoid.frequency=0.1", "--out", "OUT"}, {"'sinusoid.frequency'", "sinusoid.amplitude other than 0"});
  add("an epicycle's second rate without its amplitude", {"run", "--config", paper51, "--set", "reference.a2=0",
      "--set", "reference.w2=1", "--out", "OUT"}, {"'reference.w2'", "reference.a2 other than 0"});
  add("direction bands of a long-crested sea", {"run", "--config", paper52, "--set", "waves.crest=long", "--set",
      "waves.directions=10", "--out", "OUT"}, {"'waves.directions'", "waves.crest = short"});
  add("first-order keys under the drift alone", {"montecarlo", "--config", paper52, "--seeds", "2", "--set",
      "waves.loads=drift", "--set", "waves.kernel_precision=single", "--out", "OUT"},
      {"'waves.kernel_precision'", "waves.loads = both or first-order"});
  add("Anderson depth of an explicit method", {"run", "--config", paper51, "--set", "solver.method=rk4", "--set",
      "solver.nonlinear_solver=fixed_point", "--set", "solver.anderson_depth=2", "--out", "OUT"},
      {"'solver.nonlinear_solver'", "solver.method"});
  add("the seed of a sea read from a file (waves)", {"waves", "--config", paper52, "--set", "waves.file=/dev/null",
      "--seed", "3", "--export", "OUT"}, {"--seed", "'waves.seed'", "waves.file"});
  add("a key the exported sea does not read (waves)", {"waves", "--config", paper52, "--set",
      "simulation.duration=3", "--export", "OUT"}, {"'simulation.duration'", "[waves]"});
  report_counts("keys without effect", check_catalogue(cases, dir));
}

TEST_CASE("inputs that never end or are too large, unknown bundled configs and values that cannot work are refused") {
  const fs::path dir = scratch("inputs-and-values");
  std::vector<BadCase> cases;
  int n = 0;
  auto add = [&](const std::string& kind, std::vector<std::string> args, std::vector<std::string> names) {
    const fs::path out = dir / ("out" + std::to_string(n++));
    for (auto& a : args)
      if (a == "OUT") a = out.string();
    cases.push_back({kind, args, names, out});
  };
  // Files that never end, or hold far more than any input of their kind.
  add("a device as the config", {"run", "--config", "/dev/zero", "--out", "OUT"},
      {"config file '/dev/zero'", "character device", "never end"});
  add("a device as a reproduce plan", {"reproduce", "--plan", "/dev/urandom", "--out", "OUT"},
      {"'/dev/urandom'", "character device"});
  add("a device as a wave file", {"run", "--config", paper52, "--set", "waves.file=/dev/zero", "--out", "OUT"},
      {"wave file '/dev/zero'", "character device"});
  add("a device as a summary (run --from)", {"run", "--from", "/dev/zero", "--out", "OUT"},
      {"'/dev/zero'", "character device"});
  const fs::path big = dir / "big.ini";
  write_bytes(big, "[simulation]\nduration = 1\n" + std::string(4'100'000, '#') + "\n");
  add("a config above the cap", {"run", "--config", big.string(), "--out", "OUT"},
      {"'" + big.string() + "'", "larger than 4 MB"});
  // Configs by name: the bundled ones, and where they are when a path is missing.
  add("an unknown bundled config", {"run", "--config", "paper-9.9", "--out", "OUT"},
      {"'paper-9.9'", "bundled", "paper-5.1", "paper-5.2"});
  add("a missing config path", {"sweep", "--config", (dir / "gone.ini").string(), "--grid", "pt-ntsmc.alpha=1.2,1.3",
      "--out", "OUT"}, {"gone.ini", "missing", "bundled configs are in", "paper-5.1"});
  // Each error names the option the user gave.
  add("--first-seed out of the seed's range", {"montecarlo", "--config", paper52, "--seeds", "2", "--first-seed", "-5",
      "--out", "OUT"}, {"--first-seed -5", "'waves.seed'", "'-5'", "0 <= value"});
  add("--seeds past the seed's range", {"montecarlo", "--config", paper52, "--seeds", "10", "--first-seed",
      "9007199254740990", "--out", "OUT"}, {"--seeds 10", "9007199254740999", "value <= 9007199254740992"});
  add("--seed-key of a key that is not an integer", {"montecarlo", "--config", paper52, "--seeds", "2", "--seed-key",
      "waves.peak_period", "--out", "OUT"}, {"--seed-key", "'waves.peak_period'", "not an integer key"});
  add("--seed out of range (waves)", {"waves", "--config", paper52, "--seed", "-1", "--export", "OUT"},
      {"--seed", "'waves.seed'", "'-1'"});
  add("--controller unknown (sweep)", {"sweep", "--config", paper51, "--controller", "no-such", "--grid",
      "pt-ntsmc.alpha=1.2,1.3", "--out", "OUT"}, {"--controller", "'no-such'", "pt-ntsmc"});
  // Integers: the message's bound is the one the check applies, past 1e15 as well.
  add("an integer past its bound", {"run", "--config", paper52, "--set", "waves.seed=9007199254740993", "--out", "OUT"},
      {"'9007199254740993'", "out of range", "value <= 9007199254740992"});
  add("an integer written as a real", {"run", "--config", paper52, "--set", "waves.seed=1e3", "--out", "OUT"},
      {"'1e3'", "not an integer"});
  // Values that cannot work: refused by the schema, with the reason in `usvtrack keys`.
  add("a thruster lag too short to resolve", {"run", "--config", paper52, "--set", "actuator.time_constant=1e-300",
      "--out", "OUT"}, {"'1e-300'", "0, or a real number 1e-06 <= value"});
  add("a run that ends where it starts", {"run", "--config", paper51, "--set", "simulation.duration=1e-15", "--out", "OUT"},
      {"simulation.duration", "1e-12 <= value"});
  add("an output grid sampled for ever", {"run", "--config", paper51, "--set", "simulation.output_interval=1e-300",
      "--set", "output.timeseries=false", "--out", "OUT"}, {"simulation.output_interval", "at most 1e12"});
  add("a BDF order above 5", {"run", "--config", paper51, "--set", "solver.max_order=9", "--out", "OUT"},
      {"solver.max_order", "5", "adams"});
  // The wave export is held to output.max_bytes, before the sea is made.
  add("a wave export above output.max_bytes", {"waves", "--config", paper52, "--set", "output.max_bytes=1e5",
      "--export", "OUT"}, {"waves --export", "output.max_bytes", "waves.frequency_bands"});
  report_counts("inputs and values", check_catalogue(cases, dir));
}

TEST_CASE("an output path that exists and is not empty, or cannot be written, is refused and left as it was") {
  const fs::path dir = scratch("outputs");
  std::vector<BadCase> cases;
  const std::vector<std::string> quick{"--set", "simulation.duration=0.01", "--set", "output.timeseries=false"};
  auto run_args = [&](const fs::path& out, bool force) {
    std::vector<std::string> args{"run", "--config", paper51};
    args.insert(args.end(), quick.begin(), quick.end());
    if (force) args.push_back("--force");
    args.push_back("--out");
    args.push_back(out.string());
    return args;
  };
  const fs::path full = dir / "full";
  fs::create_directories(full / "sub");
  write_bytes(full / "keep.txt", "data");
  write_bytes(full / "sub" / "more.txt", "more");
  cases.push_back({"exists and is not empty", run_args(full, false), {"'" + full.string() + "'", "not empty", "--force"}, full,
                   Leaves::unchanged});
  const fs::path file = dir / "a-file";
  write_bytes(file, "not a folder");
  cases.push_back({"exists and is a file", run_args(file, false), {"'" + file.string() + "'", "not a directory"}, file,
                   Leaves::unchanged});
  cases.push_back({"exists and is a file (--force)", run_args(file, true), {"'" + file.string() + "'", "not a directory"}, file,
                   Leaves::unchanged});
  cases.push_back({"under a regular file", run_args("/etc/passwd/x", false), {"'/etc/passwd/x'", "cannot be created"},
                   "/etc/passwd/x"});
  cases.push_back({"under a regular file", run_args(file / "x" / "y", true), {"'" + (file / "x" / "y").string() + "'"},
                   file / "x"});
  for (const std::string command : {"sweep", "montecarlo", "compare", "verify"}) {
    std::vector<std::string> args{command, "--config", command == "montecarlo" ? paper52 : paper51};
    if (command == "sweep") args.insert(args.end(), {"--grid", "pt-ntsmc.alpha=1.2,1.3"});
    if (command == "montecarlo") args.insert(args.end(), {"--seeds", "2"});
    if (command == "compare") args.insert(args.end(), {"--controllers", "pt-ntsmc"});
    args.insert(args.end(), {"--out", full.string()});
    cases.push_back({"exists and is not empty (" + command + ")", args, {"'" + full.string() + "'", "--force"}, full,
                     Leaves::unchanged});
  }
  const fs::path readonly = dir / "read-only";
  fs::create_directories(readonly);
  fs::permissions(readonly, fs::perms::owner_read | fs::perms::owner_exec);
  if (::access(readonly.c_str(), W_OK) == 0) {
    WARN("running with the right to write anywhere (root?): the read-only output cases are skipped");
  } else {
    cases.push_back({"read-only folder", run_args(readonly / "run", false), {"'" + (readonly / "run").string() + "'"},
                     readonly / "run"});
    cases.push_back({"read-only, empty --out", run_args(readonly, true), {"'" + readonly.string() + "'", "not writable"}, readonly,
                     Leaves::unchanged});
  }
  // --force replaces what a usvtrack command wrote, never a folder of other files.
  for (const std::string command : {"run", "sweep"}) {
    std::vector<std::string> args = command == "run" ? run_args(full, true)
                                                     : std::vector<std::string>{"sweep", "--config", paper51, "--grid",
                                                                                "pt-ntsmc.alpha=1.2,1.3", "--force", "--out",
                                                                                full.string()};
    cases.push_back({"--force over a folder of other files (" + command + ")", args,
                     {"'" + full.string() + "'", "holds what usvtrack did not write", "keep.txt"}, full, Leaves::unchanged});
  }
  // A folder another usvtrack is writing (its lock held, its pid recorded): refused naming the pid.
  const fs::path busy = dir / "busy";
  fs::create_directories(busy);
  write_bytes(busy / "summary.json", "{}");
  const int lock = ::open((busy / output_lock_name).c_str(), O_RDWR | O_CREAT, 0644);
  REQUIRE(lock >= 0);
  REQUIRE(::flock(lock, LOCK_EX | LOCK_NB) == 0);
  REQUIRE(::write(lock, "31337\n", 6) == 6);
  cases.push_back({"a folder another usvtrack writes", run_args(busy, true), {"'" + busy.string() + "'", "pid 31337"}, busy,
                   Leaves::unchanged});
  cases.push_back({"a folder another usvtrack writes (sweep --resume)",
                   {"sweep", "--config", paper51, "--grid", "pt-ntsmc.alpha=1.2,1.3", "--resume", "--out", busy.string()},
                   {"'" + busy.string() + "'"}, busy, Leaves::unchanged});
  // Outputs larger than output.max_bytes, by the estimate made before anything is written.
  const fs::path big_run = dir / "big-run", big_sweep = dir / "big-sweep", big_montecarlo = dir / "big-montecarlo";
  cases.push_back({"an output above output.max_bytes (run)",
                   {"run", "--config", paper51, "--set", "simulation.duration=1e9", "--out", big_run.string()},
                   {"would write about", "timeseries.csv", "output.max_bytes = 4 GB", "output.timeseries = false"}, big_run});
  cases.push_back({"an output above output.max_bytes (sweep)",
                   {"sweep", "--config", paper51, "--grid", "simulation.duration=1e6,2e6", "--out", big_sweep.string()},
                   {"the study of 2 runs", "output.max_bytes"}, big_sweep});
  cases.push_back({"an output above output.max_bytes (montecarlo)",
                   {"montecarlo", "--config", paper52, "--seeds", "10000000", "--out", big_montecarlo.string()},
                   {"the study of 10000000 runs", "summary.json", "fewer runs", "output.max_bytes"}, big_montecarlo});
  report_counts("output paths", check_catalogue(cases, dir));
  ::close(lock);
  fs::permissions(readonly, fs::perms::owner_all);
}

TEST_CASE("user text of 100 kB in any option or file is quoted cut to a readable length, the cut marked") {
  const fs::path dir = scratch("long-text");
  const std::string k(100000, 'k');
  const std::string cut = "[100000 bytes, cut]";
  std::vector<BadCase> cases;
  int n = 0;
  auto add = [&](const std::string& kind, std::vector<std::string> args, std::vector<std::string> names = {}) {
    const fs::path out = dir / ("out" + std::to_string(n++));
    for (auto& a : args)
      if (a == "OUT") a = out.string();
    names.push_back("bytes, cut]");
    cases.push_back({kind, args, names, out});
  };
  add("--set of a long unknown key", {"run", "--config", paper51, "--set", k + "=1", "--out", "OUT"}, {cut});
  add("--set of a long value", {"run", "--config", paper51, "--set", "simulation.duration=" + k, "--out", "OUT"},
      {"simulation.duration", cut});
  add("--set of long text without '='", {"run", "--config", paper51, "--set", k, "--out", "OUT"}, {"key=value"});
  add("--set of a long choice", {"run", "--config", paper51, "--set", "saturation.model=" + k, "--out", "OUT"},
      {"saturation.model"});
  add("--controller of a long name", {"run", "--config", paper51, "--controller", k, "--out", "OUT"}, {"controller"});
  add("--config of a long path", {"run", "--config", "/" + k, "--out", "OUT"});
  add("--from of a long path", {"run", "--from", "/" + k, "--out", "OUT"});
  add("--out of a long path", {"run", "--config", paper51, "--out", dir.string() + "/" + k});
  add("--plugin of a long path", {"run", "--plugin", "/" + k + ".so", "--config", paper51, "--out", "OUT"});
  add("--grid of a long key", {"sweep", "--config", paper51, "--grid", k + "=1,2", "--out", "OUT"});
  add("--grid of a long value", {"sweep", "--config", paper51, "--grid", "pt-ntsmc.alpha=1.2," + k, "--out", "OUT"},
      {"pt-ntsmc.alpha"});
  add("--controllers with a long name", {"compare", "--config", paper51, "--controllers", "pt-ntsmc," + k, "--out", "OUT"});
  add("a long controller variant", {"compare", "--config", paper51, "--controllers", "pt-ntsmc[" + k + "=1]", "--out", "OUT"});
  add("--seed-key of a long key", {"montecarlo", "--config", paper52, "--seeds", "2", "--seed-key", k, "--out", "OUT"},
      {"--seed-key"});
  add("--jobs of long text", {"sweep", "--config", paper51, "--grid", "pt-ntsmc.alpha=1.2,1.3", "--jobs", k, "--out", "OUT"},
      {"--jobs"});
  add("a long unknown option", {"run", "--config", paper51, "--" + k, "--out", "OUT"});
  add("a long stray argument", {"run", "--config", paper51, k, "--out", "OUT"});
  add("--set waves.file of a long path", {"run", "--config", paper52, "--set", "waves.file=/" + k, "--out", "OUT"},
      {"wave file"});
  add("a long command", {k}, {"unknown command", "allowed: compare"});
  // Files that hold long text: a config line, a key, a section, a value; a wave file line.
  const std::vector<std::pair<std::string, std::string>> files{
      {"a config line without '='", "[simulation]\n" + k + "\n"},
      {"a config key", "[simulation]\n" + k + " = 1\n"},
      {"a config section", "[" + k + "]\nx = 1\n"},
      {"a config value", "[simulation]\nduration = " + k + "\n"},
      {"a config key that is unknown", "[simulation]\n" + k + "x = 1\n"}};
  for (const auto& [kind, text] : files) {
    const fs::path ini = dir / ("long" + std::to_string(n) + ".ini");
    write_bytes(ini, text);
    add(kind, {"run", "--config", ini.string(), "--out", "OUT"}, {ini.string()});
  }
  const fs::path sea = dir / "long-sea.csv";
  write_bytes(sea, "i,j,omega,theta,amplitude,phase\n" + k + "\n");
  add("a wave file line", {"run", "--config", paper52, "--set", "waves.file=" + sea.string(), "--out", "OUT"},
      {sea.string()});
  report_counts("long text", check_catalogue(cases, dir));
}
