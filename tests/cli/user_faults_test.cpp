// Faults in a user's code through the built CLI (core/user_code.hpp): the parts of
// tests/plugins/faulty_parts_plugin.cpp in `run`, `compare` and `sweep`, and the name rule
// (core/names.hpp) for a plugin's names and a compare's controller variants. A fault fails its run with
// exit status 1 and a message naming the part, its plugin and the call; the run's folder is whole
// (summary.json with status failed and the reason) or absent; no temporary file remains; a study's
// other runs complete.
#include <catch2/catch.hpp>

#include <stdlib.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/studies/child_process.hpp"
#include "tests/studies/cli_test_support.hpp"
#include "usvtrack/studies/storage/json_reader.hpp"

using namespace usv;
using namespace usv::testing;
namespace fs = std::filesystem;

namespace {

const std::string paper_51 = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini";
const std::string plugin = USVTRACK_TEST_FAULTY_PLUGIN;

std::string plugin_source() { return "(plugin '" + fs::canonical(plugin).string() + "')"; }

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  if (!fs::exists(dir, ec)) return names;
  for (const auto& e : fs::recursive_directory_iterator(dir)) names.push_back(fs::relative(e.path(), dir).string());
  std::sort(names.begin(), names.end());
  return names;
}

bool holds_temporary_file(const fs::path& dir) {
  for (const auto& name : entries(dir))
    if (fs::path(name).extension() == ".tmp") return true;
  return false;
}

struct Case {
  std::string what;
  Args settings;        // --controller or --set
  std::string message;  // what the error line holds after "usvtrack: "
  bool folder_whole;    // the run started: a whole folder; else nothing was written
};

}  // namespace

TEST_CASE("usvtrack run of a faulty plugin part exits 1 naming the part, its plugin and the call, its folder whole or absent") {
  const std::string from = "' " + plugin_source() + " failed in ";
  const std::vector<Case> cases{
      {"a factory that makes nothing", {"--controller", "fault-null-law"},
       "the run failed: controller 'fault-null-law" + from + "create(): it returned no controller (a null pointer)", false},
      {"a throwing constructor", {"--controller", "fault-throws-in-constructor"},
       "the run failed: controller 'fault-throws-in-constructor" + from + "create(): the gains do not fit in this boat",
       false},
      {"a throwing parameters()", {"--controller", "fault-throws-in-parameters"},
       "the run failed: controller 'fault-throws-in-parameters" + from + "parameters(): parameters are secret", false},
      {"throw 42 in compute", {"--controller", "fault-throws-int", "--set", "fault-throws-int.onset=0.5"},
       "controller 'fault-throws-int" + from + "compute() at t = ", true},
      {"a NaN tau", {"--controller", "fault-returns-nan", "--set", "fault-returns-nan.onset=0.5"},
       "controller 'fault-returns-nan" + from + "compute() at t = ", true},
      {"a throw at output samples only", {"--controller", "fault-throws-in-signals", "--set", "fault-throws-in-signals.onset=0.5"},
       "the run failed: at an output sample: controller 'fault-throws-in-signals" + from + "compute() at t = 0.5: no signal here",
       true},
      {"a throwing disturbance", {"--set", "disturbance.type=fault-throwing-load", "--set", "fault-throwing-load.onset=0.5"},
       "disturbance 'fault-throwing-load" + from + "force() at t = ", true},
      {"a reference factory that makes nothing", {"--set", "reference.type=fault-null-reference"},
       "the run failed: reference 'fault-null-reference" + from + "create(): it returned no reference (a null pointer)", false},
      {"a NaN inertia", {"--set", "vessel.model=fault-nan-vessel", "--set", "vessel.fault_onset=0.5"},
       "vessel model 'fault-nan-vessel" + from + "evaluate() of the plant at t = ", true},
  };
  const fs::path dir = scratch_path("user-faults-run");
  fs::create_directories(dir);
  int k = 0;
  for (const auto& c : cases) {
    INFO(c.what);
    const fs::path out = dir / std::to_string(k++);
    Args args{"run", "--plugin", plugin, "--config", paper_51, "--set", "simulation.duration=1", "--out", out.string()};
    args.insert(args.end(), c.settings.begin(), c.settings.end());
    const Ended e = run_to_end(args, dir / "log");
    INFO(e.output);
    CHECK(e.exited);
    CHECK(e.status == 1);
    CHECK(contains(e.output, "usvtrack: "));
    CHECK(contains(e.output, c.message));
    CHECK_FALSE(holds_temporary_file(dir));
    if (!c.folder_whole) {
      CHECK_FALSE(fs::exists(out));
      continue;
    }
    CHECK(entries(out) == std::vector<std::string>{".usvtrack", ".usvtrack-files", "summary.json", "timeseries.csv"});
    const JsonValue summary = read_json_file((out / "summary.json").string());
    CHECK(summary.find("status")->string() == "failed");
    CHECK(contains(summary.find("failure_reason")->string(), plugin_source()));
  }
}

TEST_CASE("a sweep and a compare with faulty plugin runs complete their good runs and journal the faulty ones as failed") {
  const fs::path dir = scratch_path("user-faults-study");
  fs::create_directories(dir);
  // The sweep: the fault from 0.3 s, or never within the run (100 s); on two workers.
  const fs::path sweep = dir / "sweep";
  const Ended s = run_to_end({"sweep", "--plugin", plugin, "--config", paper_51, "--controller", "fault-throws-int",
                              "--set", "simulation.duration=1", "--grid", "fault-throws-int.onset=0.3,100,0.6,100",
                              "--jobs", "2", "--no-figures", "--out", sweep.string()},
                             dir / "sweep.log");
  CHECK(s.status == 1);
  const CsvTable runs = read_csv_table(sweep / "runs.csv");
  REQUIRE(runs.rows.size() == 4);
  for (std::size_t i = 0; i < 4; ++i) {
    INFO("run " << i);
    const bool faulty = i % 2 == 0;
    CHECK(runs.cell(i, "status") == (faulty ? "failed" : "completed"));
    if (faulty) CHECK(contains(runs.cell(i, "reason"), "controller 'fault-throws-int' " + plugin_source() + " failed in compute()"));
    CHECK(fs::exists(sweep / "runs" / std::to_string(i) / "summary.json"));
  }
  // The compare: two good laws around parts that fail while built and while running.
  const fs::path compare = dir / "compare";
  const Ended c = run_to_end({"compare", "--plugin", plugin, "--config", paper_51, "--set", "simulation.duration=1",
                              "--controllers", "pt-ntsmc,fault-throws-in-constructor,fault-returns-nan,fault-null-law,ftsmc",
                              "--jobs", "2", "--no-figures", "--out", compare.string()},
                             dir / "compare.log");
  CHECK(c.status == 1);
  const CsvTable metrics = read_csv_table(compare / "metrics.csv");
  REQUIRE(metrics.rows.size() == 5);
  CHECK(metrics.cell(0, "status") == "completed");
  CHECK(metrics.cell(4, "status") == "completed");
  for (std::size_t i = 1; i <= 3; ++i) {
    CHECK(metrics.cell(i, "status") == "failed");
    CHECK(contains(metrics.cell(i, "reason"), plugin_source()));
  }
  CHECK(contains(metrics.cell(1, "reason"), "failed in create(): the gains do not fit in this boat"));
  CHECK(contains(metrics.cell(3, "reason"), "failed in create(): it returned no controller"));
  // Built or not: a run that failed while built has no folder, one that failed running a whole one.
  CHECK_FALSE(fs::exists(compare / "fault-throws-in-constructor"));
  CHECK_FALSE(fs::exists(compare / "fault-null-law"));
  CHECK(fs::exists(compare / "fault-returns-nan" / "summary.json"));
  CHECK(fs::exists(compare / "pt-ntsmc" / "summary.json"));
  CHECK_FALSE(holds_temporary_file(dir));
  const std::string journal = read_bytes(compare / "journal");
  CHECK(std::count(journal.begin(), journal.end(), '\n') == 6);  // its header and the five runs
}

TEST_CASE("a plugin name or key outside the name rule, or a plugin throwing 42 at load, is refused with exit 2 naming why") {
  const fs::path dir = scratch_path("user-faults-names");
  fs::create_directories(dir);
  const std::string rule = "allowed: 1 to 64 characters: ASCII letters, digits, '-' and '_', the first a letter or digit";
  const std::vector<std::pair<std::string, std::string>> bad_names{
      {"../../escape", "it starts with '.'"}, {"a/b", "it contains '/'"}, {".hidden", "it starts with '.'"},
      {"-rf", "it starts with '-'"},          {"bell\x07", "it contains '\\x07'"}, {"a b", "it contains ' '"},
      {std::string(65, 'n'), "it has 65 characters, more than 64"}, {"", "it is empty"}};
  for (const auto& [name, problem] : bad_names) {
    INFO(name);
    setenv("USVTRACK_TEST_PLUGIN_NAME", name.c_str(), 1);
    const Ended e = run_to_end({"list", "--plugin", USVTRACK_TEST_ENV_NAMED_PLUGIN}, dir / "log");
    CHECK(e.status == 2);
    CHECK(contains(e.output, "is not allowed: " + problem + "; " + rule));
  }
  unsetenv("USVTRACK_TEST_PLUGIN_NAME");
  for (const auto& [key, problem] : bad_names) {
    if (key.empty()) continue;
    INFO(key);
    setenv("USVTRACK_TEST_PLUGIN_KEY", key.c_str(), 1);
    const Ended e = run_to_end({"list", "--plugin", USVTRACK_TEST_ENV_NAMED_PLUGIN}, dir / "log");
    CHECK(e.status == 2);
    CHECK(contains(e.output, "controller 'env-named' declares the key '"));
    CHECK(contains(e.output, "which is not allowed: " + problem));
  }
  unsetenv("USVTRACK_TEST_PLUGIN_KEY");
  setenv("USVTRACK_TEST_PLUGIN_THROW", "1", 1);
  const Ended thrown = run_to_end({"list", "--plugin", USVTRACK_TEST_ENV_NAMED_PLUGIN}, dir / "log");
  unsetenv("USVTRACK_TEST_PLUGIN_THROW");
  CHECK(thrown.status == 2);
  CHECK(contains(thrown.output, "declaring its controllers failed: it threw an exception of type 'int' (not a std::exception)"));
  const Ended fine = run_to_end({"list", "--plugin", USVTRACK_TEST_ENV_NAMED_PLUGIN}, dir / "log");
  CHECK(fine.status == 0);
  CHECK(contains(fine.output, "env-named"));
}

TEST_CASE("a compare's controller variant whose name or key is outside the name rule is refused before any folder is made") {
  const fs::path dir = scratch_path("user-faults-variants");
  fs::create_directories(dir);
  const std::vector<std::pair<std::string, std::string>> bad{
      {"../../escape", "controller name '../../escape' is not allowed: it starts with '.'"},
      {"ftsmc[../x=1]", "key '../x'"},
      {"ftsmc[a/b=1]", "key 'a/b' is not allowed: it contains '/'"},
      {"-ftsmc", "controller name '-ftsmc' is not allowed: it starts with '-'"},
      {"ft\x01smc", "controller name 'ft\\x01smc' is not allowed: it contains '\\x01'"},
      {"ftsmc[anti_windup=" + std::string(300, 'v') + "]", "would make a run folder name of 318 characters; allowed: at most 255"}};
  for (const auto& [entry, message] : bad) {
    INFO(entry);
    const fs::path out = dir / "out";
    const Ended e = run_to_end({"compare", "--config", paper_51, "--controllers", "pt-ntsmc," + entry, "--out", out.string()},
                               dir / "log");
    CHECK(e.status == 2);
    CHECK(contains(e.output, message));
    CHECK_FALSE(fs::exists(out));
    CHECK_FALSE(fs::exists(dir / "x"));
    CHECK_FALSE(fs::exists(dir.parent_path() / "escape"));
  }
}

TEST_CASE("a plugin's law runs behind the guard to the same bytes as in-tree, and verify finds its manifold") {
  // tests/plugins/manifold_law_plugin.cpp makes the framework's PT-NTSMC under another name.
  const fs::path dir = scratch_path("user-faults-manifold");
  fs::create_directories(dir);
  const Args common{"--config", paper_51, "--set", "simulation.duration=3", "--no-figures"};
  Args in_tree{"verify", "--controller", "pt-ntsmc", "--out", (dir / "in-tree").string()};
  Args plugged{"verify", "--plugin", USVTRACK_TEST_MANIFOLD_PLUGIN, "--controller", "plugin-pt-ntsmc", "--out",
               (dir / "plugin").string()};
  in_tree.insert(in_tree.end(), common.begin(), common.end());
  plugged.insert(plugged.end(), common.begin(), common.end());
  REQUIRE(run_to_end(in_tree, dir / "in-tree.log").status == 0);
  const Ended e = run_to_end(plugged, dir / "plugin.log");
  INFO(e.output);
  REQUIRE(e.status == 0);
  CHECK(read_bytes(dir / "plugin" / "timeseries.csv") == read_bytes(dir / "in-tree" / "timeseries.csv"));
  // The claims are the same, word for word, but for the controller's name.
  std::string ours = read_bytes(dir / "plugin" / "claims.json");
  const std::string name = "\"plugin-pt-ntsmc\"";
  REQUIRE(ours.find(name) != std::string::npos);
  ours.replace(ours.find(name), name.size(), "\"pt-ntsmc\"");
  CHECK(ours == read_bytes(dir / "in-tree" / "claims.json"));
}
