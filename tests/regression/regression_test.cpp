// The published numbers do not move unnoticed: every case of tests/regression/cases.txt is run
// afresh and its metrics compared with the summary kept in tests/regression/answers/NAME.json
// (scripts/update_regression_answers.sh rewrites them after an intended change, and records why
// in tests/regression/answers/REASONS.md; the last test below holds the answers to that record).
//
// Tolerance: |fresh - answer| <= 1e-6 |answer| + absolute floor. The runs are deterministic,
// so on one build the difference is zero; another compiler, optimization level or libm moves
// roundoff, which the adaptive integrator (rtol = 1e-8) turns into changes of a small multiple
// of rtol. 1e-6 is 100 times that, and 100 times finer than the four digits the paper prints
// (IAE 0.4090): a change that moves a published digit, or a solver setting that shifts results
// by more than rtol, fails here. The floor (1e-9 in SI units, ten times solver.atol) covers
// quantities near zero, such as the final tracking error.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/storage/json_reader.hpp"

using namespace usv;

namespace {

const std::string source_dir = USVTRACK_SOURCE_DIR;
constexpr double relative_tolerance = 1e-6;
constexpr double absolute_floor = 1e-9;

struct RegressionCase {
  std::string name, config;
  std::vector<std::string> overrides;
};

std::vector<RegressionCase> regression_cases() {
  std::ifstream in(source_dir + "/tests/regression/cases.txt");
  std::vector<RegressionCase> cases;
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    RegressionCase c;
    if (!(words >> c.name) || c.name[0] == '#') continue;
    words >> c.config;
    c.config = source_dir + "/" + c.config;
    for (std::string kv; words >> kv;) c.overrides.push_back(kv);
    cases.push_back(c);
  }
  return cases;
}

RegressionCase case_named(const std::string& name) {
  for (const auto& c : regression_cases())
    if (c.name == name) return c;
  FAIL("no case " << name << " in tests/regression/cases.txt");
  return {};
}

// The quantities a published table or figure rests on, by their path in summary.json.
const std::vector<std::string> compared_paths{
    "metrics.iae",        "metrics.itae",           "metrics.control_energy",     "metrics.convergence_time",
    "metrics.duration",   "metrics.convergence_time_overall", "final_state.eta", "final_state.nu",
    "final_state.eta_e",  "final_state.controller_state"};

const JsonValue* at_path(const JsonValue& doc, const std::string& path) {
  const JsonValue* v = &doc;
  std::size_t start = 0;
  while (v && start <= path.size()) {
    const std::size_t dot = path.find('.', start);
    v = v->find(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return v;
}

// Flattens a number, a null or an array of them into (label, value) pairs; null is NaN.
std::vector<std::pair<std::string, double>> numbers_of(const JsonValue* v, const std::string& path) {
  std::vector<std::pair<std::string, double>> out;
  if (!v) return out;
  auto number = [](const JsonValue& x) { return x.is_null() ? std::nan("") : x.number(); };
  if (v->is_array()) {
    for (std::size_t i = 0; i < v->items().size(); ++i)
      out.emplace_back(path + "[" + std::to_string(i) + "]", number(v->items()[i]));
  } else {
    out.emplace_back(path, number(*v));
  }
  return out;
}

void compare_with_answer(const RegressionCase& c) {
  const std::string answer_path = source_dir + "/tests/regression/answers/" + c.name + ".json";
  const JsonValue answer = read_json_file(answer_path);
  const Scenario scenario(load_scenario_values(c.config, c.overrides));
  const RunRecord record = execute_run(scenario);
  std::ostringstream text;
  write_summary_json(text, scenario, record);
  const JsonValue fresh = parse_json(text.str(), "fresh summary of " + c.name);

  // A config that differs from the answer's (a changed default) is the likely cause of any
  // move below: name it.
  std::ostringstream config_changes;
  const JsonValue* old_scenario = answer.find("scenario");
  REQUIRE(old_scenario != nullptr);
  for (const auto& [key, value] : fresh.find("scenario")->members()) {
    // A key the answer lacks is new (or test-only, like fault-injection.*): its default is
    // meant to change nothing.
    const JsonValue* before = old_scenario->find(key);
    if (before && before->string() != value.string())
      config_changes << "\n  " << key << ": answer " << before->string() << ", now " << value.string();
  }
  if (!config_changes.str().empty()) WARN(c.name << ": the resolved config differs from the answer's:" << config_changes.str());

  CHECK(fresh.find("status")->string() == answer.find("status")->string());
  std::size_t compared = 0;
  for (const auto& path : compared_paths) {
    INFO(c.name << ": " << path);
    REQUIRE(at_path(answer, path) != nullptr);
    REQUIRE(at_path(fresh, path) != nullptr);
    const auto then = numbers_of(at_path(answer, path), path);
    const auto now = numbers_of(at_path(fresh, path), path);
    REQUIRE(then.size() == now.size());  // controller_state may be empty (PT-NTSMC has none)
    for (std::size_t i = 0; i < then.size(); ++i) {
      ++compared;
      const double a = then[i].second, b = now[i].second;
      if (std::isnan(a) || std::isnan(b)) {
        if (std::isnan(a) != std::isnan(b))
          FAIL_CHECK(c.name << ": " << then[i].first << " was " << (std::isnan(a) ? "null" : std::to_string(a))
                            << ", now " << (std::isnan(b) ? "null" : std::to_string(b)));
        continue;
      }
      const double allowed = relative_tolerance * std::abs(a) + absolute_floor;
      if (std::abs(b - a) > allowed) {
        std::ostringstream msg;
        msg.precision(17);
        msg << c.name << ": " << then[i].first << " moved from " << a << " to " << b << " (by " << (b - a)
            << ", relative " << (a != 0.0 ? (b - a) / std::abs(a) : b - a) << "; allowed " << allowed
            << "). If intended, run scripts/update_regression_answers.sh";
        FAIL_CHECK(msg.str());
      }
    }
  }
  CHECK(compared >= 20);
}

}  // namespace

TEST_CASE("the regression cases list the paper's scenarios and every one has an answer") {
  const auto cases = regression_cases();
  REQUIRE(cases.size() == 4);
  for (const auto& c : cases) {
    INFO(c.name);
    CHECK(std::ifstream(source_dir + "/tests/regression/answers/" + c.name + ".json").good());
  }
}

TEST_CASE("section 5.1 with PT-NTSMC reproduces its stored IAE, ITAE, energy, convergence times and final state") {
  compare_with_answer(case_named("paper-5.1-pt-ntsmc"));
}

TEST_CASE("section 5.1 with FTSMC reproduces its stored metrics and final state") {
  compare_with_answer(case_named("paper-5.1-ftsmc"));
}

TEST_CASE("section 5.1 with AI-FTSMC reproduces its stored metrics and final state") {
  compare_with_answer(case_named("paper-5.1-ai-ftsmc"));
}

TEST_CASE("section 5.2 (10 s) with adaptive PT-NTSMC reproduces its stored metrics and final state") {
  compare_with_answer(case_named("paper-5.2-adaptive-pt-ntsmc-10s"));
}

namespace {

// FNV-1a 64 over the answer files in name order, each preceded by its name and a newline: the
// digest scripts/regression_answers.py records in REASONS.md.
std::string answers_digest() {
  namespace fs = std::filesystem;
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(source_dir + "/tests/regression/answers"))
    if (e.path().extension() == ".json") names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  std::uint64_t h = 14695981039346656037ull;
  const auto mix = [&](const std::string& bytes) {
    for (unsigned char c : bytes) {
      h ^= c;
      h *= 1099511628211ull;
    }
  };
  for (const auto& name : names) {
    std::ifstream in(source_dir + "/tests/regression/answers/" + name, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    mix(name + "\n");
    mix(bytes.str());
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

}  // namespace

TEST_CASE("the regression answers are the ones the last entry of their REASONS.md records, with a reason") {
  std::ifstream in(source_dir + "/tests/regression/answers/REASONS.md");
  REQUIRE(in.good());
  std::string last_digest, last_reason;
  const std::string digest_label = "Digest of the answers: ", reason_label = "Reason: ";
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(digest_label, 0) == 0) last_digest = line.substr(digest_label.size());
    if (line.rfind(reason_label, 0) == 0) last_reason = line.substr(reason_label.size());
  }
  INFO("answers changed without scripts/update_regression_answers.sh --reason \"...\"");
  CHECK(last_reason.find_first_not_of(' ') != std::string::npos);
  CHECK(last_digest == answers_digest());
}
