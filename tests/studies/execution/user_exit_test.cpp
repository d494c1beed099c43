// User code that ends the process (studies/execution/user_exit.hpp): the built usvtrack runs the laws
// of tests/plugins/faulty_parts_plugin.cpp that call exit() or abort(), and must never exit 0 as if
// it had succeeded: it says which part, call and run, leaves no temporary file and no half-written run
// folder, and a study finishes with --resume.
#include <catch2/catch.hpp>

#include "usvtrack/studies/storage/output_record.hpp"

#include <signal.h>
#include <stdlib.h>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "tests/studies/child_process.hpp"
#include "tests/studies/cli_test_support.hpp"
#include "usvtrack/studies/storage/journal.hpp"

using namespace usv;
using namespace usv::testing;
namespace fs = std::filesystem;

namespace {

const std::string paper_51 = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini";
const std::string plugin = USVTRACK_TEST_FAULTY_PLUGIN;

std::string plugin_source() { return "(plugin '" + fs::canonical(plugin).string() + "')"; }

// fault-exits calls exit(status) while this is set (the child inherits it).
class ExitStatusInLaw {
 public:
  explicit ExitStatusInLaw(const char* status) { setenv("USVTRACK_TEST_EXIT_STATUS", status, 1); }
  ~ExitStatusInLaw() { unsetenv("USVTRACK_TEST_EXIT_STATUS"); }
  ExitStatusInLaw(const ExitStatusInLaw&) = delete;
  ExitStatusInLaw& operator=(const ExitStatusInLaw&) = delete;
};

Args run_of(const std::string& controller, const fs::path& out, const Args& more = {}) {
  Args args{"run", "--plugin", plugin, "--config", paper_51, "--controller", controller,
            "--set", "simulation.duration=1", "--out", out.string()};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

std::vector<fs::path> temporary_files_under(const fs::path& dir) {
  std::vector<fs::path> found;
  std::error_code ec;
  if (!fs::exists(dir, ec)) return found;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().extension() == ".tmp") found.push_back(e.path());
  return found;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::set<std::string> entries_of(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

// A compare of two good laws around a faulty one and one that calls exit() while the variable is set.
Args compare_into(const fs::path& out, const Args& more = {}) {
  Args args{"compare", "--plugin", plugin, "--config", paper_51, "--set", "simulation.duration=1",
            "--set", "fault-exits.onset=0.5",
            "--controllers", "pt-ntsmc,fault-throws-int,fault-exits,ftsmc", "--no-figures", "--out", out.string()};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

}  // namespace

TEST_CASE("exit() or quick_exit() inside a plugin's law ends the run with status 5, names the part, the call and the run, and leaves nothing") {
  const fs::path dir = scratch_path("user-exit-run");
  const fs::path out = dir / "out";
  fs::create_directories(dir);
  for (const char* status : {"0", "3"}) {
    INFO("exit(" << status << ")");
    const ExitStatusInLaw exits(status);
    const Ended e = run_to_end(run_of("fault-exits", out, {"--set", "fault-exits.onset=0.5"}), dir / "log");
    CHECK(e.exited);
    CHECK(e.status == 5);
    CHECK(contains(e.output, "usvtrack: controller 'fault-exits' " + plugin_source() + " called exit(" + status +
                                 ") in compute() at t = "));
    CHECK(contains(e.output, "during the run into '" + out.string() + "'"));
    CHECK(contains(e.output, std::string("the process ends with status 5, not ") + status));
    CHECK_FALSE(fs::exists(out));  // made by the run, removed with nothing of it inside
    CHECK(temporary_files_under(dir).empty());
  }
  setenv("USVTRACK_TEST_QUICK_EXIT", "1", 1);
  const ExitStatusInLaw exits("0");
  const Ended quick = run_to_end(run_of("fault-exits", out, {"--set", "fault-exits.onset=0.5"}), dir / "log");
  unsetenv("USVTRACK_TEST_QUICK_EXIT");
  CHECK(quick.status == 5);
  CHECK(contains(quick.output, "controller 'fault-exits' " + plugin_source() + " called quick_exit() in compute() at t = "));
  CHECK_FALSE(fs::exists(out));
  CHECK(temporary_files_under(dir).empty());
}

TEST_CASE("exit() inside a plugin's law under --force puts back the output it was to replace") {
  const fs::path dir = scratch_path("user-exit-force");
  const fs::path out = dir / "out";
  fs::create_directories(dir);
  REQUIRE(run_to_end(run_of("fault-exits", out), dir / "first.log").status == 0);  // no exit: a zero-force run
  const std::string summary = read_bytes(out / "summary.json");
  const std::string series = read_bytes(out / "timeseries.csv");
  const ExitStatusInLaw exits("0");
  const Ended e = run_to_end(run_of("fault-exits", out, {"--force", "--set", "fault-exits.onset=0.25"}), dir / "log");
  CHECK(e.status == 5);
  CHECK(read_bytes(out / "summary.json") == summary);
  CHECK(read_bytes(out / "timeseries.csv") == series);
  CHECK(temporary_files_under(dir).empty());
  for (const auto& entry : fs::directory_iterator(out))
    CHECK(entry.path().filename().string().rfind(".replaced-", 0) != 0);
}

TEST_CASE("exit(0) inside a plugin's factory ends the command with status 5 before anything is written") {
  const fs::path dir = scratch_path("user-exit-create");
  fs::create_directories(dir);
  const Ended e = run_to_end(run_of("fault-exits-in-constructor", dir / "out"), dir / "log");
  CHECK(e.status == 5);
  CHECK(contains(e.output, "controller 'fault-exits-in-constructor' " + plugin_source() + " called exit(0) in create()"));
  CHECK_FALSE(fs::exists(dir / "out"));
}

TEST_CASE("abort() or a crash inside a plugin's law is reported, its temporary files removed, and the process ends by that signal") {
  const fs::path dir = scratch_path("user-abort");
  fs::create_directories(dir);
  const struct {
    const char* law;
    int signal;
    const char* said;
  } faults[] = {{"fault-aborts", SIGABRT, "SIGABRT (abort) in compute() at t = "},
                {"fault-crashes", SIGSEGV, "SIGSEGV (invalid memory access) in compute() at t = "}};
  for (const auto& fault : faults) {
    INFO(fault.law);
    const fs::path out = dir / fault.law;
    const Ended e = run_to_end(run_of(fault.law, out, {"--set", std::string(fault.law) + ".onset=0.5"}), dir / "log");
    CHECK_FALSE(e.exited);
    CHECK(e.signal == fault.signal);
    CHECK(contains(e.output, "controller '" + std::string(fault.law) + "' " + plugin_source() + " raised " + fault.said));
    CHECK(temporary_files_under(dir).empty());
    // What a signal leaves: the folder and its lock, nothing of the run.
    for (const auto& entry : fs::directory_iterator(out)) CHECK(is_bookkeeping_name(entry.path().filename().string()));
  }
  // A destructor that throws: std::terminate, then abort, once the run is written. The command does
  // not end as a success, and says whose destructor it was.
  const fs::path out = dir / "destructor";
  const Ended e = run_to_end(run_of("fault-throws-in-destructor", out), dir / "log");
  CHECK(e.signal == SIGABRT);
  CHECK(contains(e.output, "controller 'fault-throws-in-destructor' " + plugin_source() +
                               " raised SIGABRT (abort) in its destructor"));
  CHECK(fs::exists(out / "summary.json"));
}

TEST_CASE("a study whose plugin law calls exit() stops with status 5, keeps its finished runs, and --resume finishes it") {
  const fs::path dir = scratch_path("user-exit-study");
  fs::create_directories(dir);
  // The same study without the exit, for the outputs a resumed study must write.
  const fs::path whole = dir / "whole";
  REQUIRE(run_to_end(compare_into(whole, {"--jobs", "2"}), dir / "whole.log").status == 1);  // fault-throws-int fails
  const fs::path out = dir / "out";
  {
    const ExitStatusInLaw exits("0");
    const Ended e = run_to_end(compare_into(out, {"--jobs", "2"}), dir / "stopped.log");
    CHECK(e.status == 5);
    CHECK(contains(e.output, "controller 'fault-exits' " + plugin_source() + " called exit(0) in compute()"));
    CHECK(contains(e.output, "during run 'fault-exits' (folder '" + (out / "fault-exits").string() + "')"));
    CHECK(contains(e.output, "The study's finished runs are journaled in '" + (out / "journal").string() +
                                 "': the same command with --resume"));
  }
  CHECK(temporary_files_under(dir).empty());
  CHECK_FALSE(fs::exists(out / "metrics.csv"));
  // Every run folder left is whole; those of the journaled runs are there, the exiting run's is gone.
  // (A run that finished on the other worker as the process ended may be whole and not journaled:
  // --resume runs it again.)
  const JournalContents journal = parse_journal(read_bytes(out / "journal"), "journal");
  const std::vector<std::string> folders{"pt-ntsmc", "fault-throws-int", "fault-exits", "ftsmc"};
  for (std::size_t i = 0; i < folders.size(); ++i) {
    INFO(folders[i]);
    const std::set<std::string> whole{output_record_name, "summary.json", "timeseries.csv"};
    if (journal.finished.count(i)) {
      CHECK(entries_of(out / folders[i]) == whole);
    } else if (fs::exists(out / folders[i])) {
      // A run in flight on the other worker, made before the writes closed: its record alone, or whole.
      const auto left = entries_of(out / folders[i]);
      std::string listed;
      for (const auto& name : left) listed += " " + name;
      INFO("left:" << listed);
      CHECK((left == whole || left == std::set<std::string>{output_record_name}));
    }
  }
  CHECK_FALSE(journal.finished.count(2));
  CHECK_FALSE(fs::exists(out / "fault-exits"));

  const Ended resumed = run_to_end(compare_into(out, {"--jobs", "1", "--resume"}), dir / "resumed.log");
  CHECK(resumed.status == 1);  // fault-throws-int failed, the other three completed
  CHECK(read_bytes(out / "metrics.csv") == read_bytes(whole / "metrics.csv"));
  CHECK(read_bytes(out / "table.md") == read_bytes(whole / "table.md"));
  const CsvTable metrics = read_csv_table(out / "metrics.csv");
  REQUIRE(metrics.rows.size() == 4);
  CHECK(metrics.cell(0, "status") == "completed");
  CHECK(metrics.cell(1, "status") == "failed");
  CHECK(metrics.cell(2, "status") == "completed");
  CHECK(metrics.cell(3, "status") == "completed");
}
