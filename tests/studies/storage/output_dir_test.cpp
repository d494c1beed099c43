// studies/output_dir: one writer per output folder and every folder inside it (a flock on
// DIR/.usvtrack naming its pid), and --force replacing exactly what usvtrack wrote, committed once
// the new output stands and put back when it does not, even after the process died.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/storage/atomic_file.hpp"
#include "usvtrack/studies/storage/output_dir.hpp"
#include "tests/studies/child_process.hpp"
#include "tests/studies/cli_test_support.hpp"

using namespace usv;
using namespace usv::testing;
namespace fs = std::filesystem;

namespace {

const std::string paper_51 = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini";

std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) names.insert(e.path().filename().string());
  return names;
}

const std::set<std::string> sweep_files{output_lock_name, output_record_name, "journal", "runs", "runs.csv", "study.json",
                                        "timings.csv"};

// Every file under dir with its bytes, to tell that a refused command touched nothing (the lock file
// aside: it holds the pid of the last process that held it).
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().filename() != output_lock_name) files[fs::relative(it->path(), dir).string()] = it->is_regular_file() ? read_bytes(it->path()) : std::string("/");
  return files;
}

Args run_of(const fs::path& out, const Args& more = {}) {
  Args args{"run", "--config", paper_51, "--set", "simulation.duration=0.3", "--out", out.string()};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

// A run long enough to be caught while it writes (about a minute; the tests end it long before).
Args slow_run_of(const fs::path& out, const Args& more = {}) {
  Args args{"run", "--config", paper_51, "--set", "simulation.duration=100000", "--set", "output.max_bytes=1e12",
            "--set", "simulation.output_interval=1", "--out", out.string()};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

// A sweep over n predefined times, short runs without time series.
Args sweep_of(int n, const fs::path& out, const Args& more = {}) {
  std::string times;
  for (int i = 0; i < n; ++i) times += (i ? "," : "") + std::to_string(1.0 + 0.1 * i);
  Args args{"sweep", "--config", paper_51, "--controller", "pt-ntsmc", "--grid", "pt-ntsmc.predefined_time=" + times,
            "--set", "simulation.duration=0.5", "--set", "output.timeseries=false", "--no-figures", "--quiet",
            "--out", out.string()};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

}  // namespace

TEST_CASE("an output folder held by another writer is refused naming its pid, and is free once it is released") {
  const fs::path out = scratch_path("locked");
  fs::create_directories(out);
  // Stand in for a running usvtrack: hold the lock and record a pid, as a writer does.
  const int fd = ::open((out / output_lock_name).c_str(), O_RDWR | O_CREAT, 0644);
  REQUIRE(fd >= 0);
  REQUIRE(::flock(fd, LOCK_EX | LOCK_NB) == 0);
  REQUIRE(::write(fd, "424242\n", 7) == 7);
  const fs::path log = scratch_path("locked.log");
  for (const Args& extra : {Args{"--force"}, Args{}}) {
    const Ended e = run_to_end(sweep_of(2, out, extra), log);
    INFO(e.output);
    CHECK(e.status == 2);
    CHECK(e.output.find("being written by another usvtrack (pid 424242)") != std::string::npos);
  }
  CHECK(names_in(out) == std::set<std::string>{output_lock_name});
  ::close(fd);  // the holder ends
  const Ended free = run_to_end(sweep_of(2, out), log);
  INFO(free.output);
  CHECK(free.status == 0);
  CHECK(fs::exists(out / "runs.csv"));
}

TEST_CASE("two studies started on one folder: the second is refused while the first writes, for --force and --resume") {
  const fs::path out = scratch_path("two-writers");
  const fs::path first_log = scratch_path("two-writers-1.log"), log = scratch_path("two-writers-2.log");
  Args slow = sweep_of(4, out, {"--jobs", "1"});
  for (auto& a : slow)
    if (a == "simulation.duration=0.5") a = "simulation.duration=100000";
  const pid_t first = spawn_cli(slow, first_log);
  REQUIRE(first > 0);
  REQUIRE(wait_for_path(first, out / "journal"));
  const std::string pid = std::to_string(first);
  const Ended forced = run_to_end(sweep_of(2, out, {"--force"}), log);
  CHECK(forced.status == 2);
  CHECK(forced.output.find("(pid " + pid + ")") != std::string::npos);
  Args resume = slow;
  resume.push_back("--resume");
  const Ended resumed = run_to_end(resume, log);
  CHECK(resumed.status == 2);
  CHECK(resumed.output.find("(pid " + pid + ")") != std::string::npos);
  // Neither touched the first one's files.
  CHECK(fs::exists(out / "runs.csv.tmp"));
  ::kill(first, SIGKILL);
  wait_for(first, first_log);
  // Its lock went with it: the study resumes (with the short runs it is a different study, so the
  // check is that the lock no longer refuses, not that the study completes).
  const Ended after = run_to_end(sweep_of(2, out, {"--force"}), log);
  INFO(after.output);
  CHECK(after.status == 0);
}

TEST_CASE("a --force over a larger earlier study replaces it whole: no stale runs, and verify counts the new ones") {
  const fs::path out = scratch_path("force-larger");
  const fs::path log = scratch_path("force-larger.log");
  REQUIRE(run_to_end(sweep_of(12, out), log).status == 0);
  CHECK(names_in(out / "runs").size() == 12);
  CHECK(names_in(out / "runs").count("00") == 1);  // two digits for 12 runs
  // A file of the user's among them stops the replacement, named, and nothing is touched.
  { std::ofstream(out / "runs" / "05" / "notes-from-before.txt") << "an odd run"; }
  const auto before = snapshot(out);
  const Ended refused = run_to_end(sweep_of(3, out, {"--force"}), log);
  CHECK(refused.status == 2);
  CHECK(refused.output.find("runs/05/notes-from-before.txt (not written by usvtrack)") != std::string::npos);
  CHECK(snapshot(out) == before);
  fs::remove(out / "runs" / "05" / "notes-from-before.txt");
  const Ended e = run_to_end(sweep_of(3, out, {"--force"}), log);
  INFO(e.output);
  REQUIRE(e.status == 0);
  CHECK(names_in(out / "runs") == std::set<std::string>{"0", "1", "2"});  // one digit for 3 runs
  CHECK(names_in(out) == sweep_files);
  CHECK(read_csv_table(out / "runs.csv").rows.size() == 3);
  const fs::path claims = scratch_path("force-larger-verify");
  const auto verified = run_cli("verify --sweep " + out.string() + " --out " + claims.string());
  INFO(verified.output);
  CHECK(verified.status == 0);
  CHECK(read_text(claims / "claims.md").find("- runs: 3\n") != std::string::npos);
}

TEST_CASE("a --force never replaces a folder that holds no usvtrack output, and an empty one needs no --force") {
  const fs::path out = scratch_path("not-ours");
  fs::create_directories(out / "data");
  { std::ofstream(out / "data" / "thesis.tex") << "months of work"; }
  CHECK_THROWS_WITH(prepare_output_dir(out.string(), OutputMode::replace),
                    Catch::Contains("holds what usvtrack did not write: data/thesis.tex (not written by usvtrack)"));
  CHECK_THROWS_WITH(prepare_output_dir(out.string(), OutputMode::fresh), Catch::Contains("--force"));
  CHECK(names_in(out) == std::set<std::string>{"data"});
  CHECK(read_text(out / "data" / "thesis.tex") == "months of work");
  const fs::path empty = scratch_path("empty-out");
  fs::create_directories(empty);
  CHECK_NOTHROW(prepare_output_dir(empty.string(), OutputMode::fresh));
  CHECK(fs::exists(empty / output_lock_name));
}

TEST_CASE("what --force set aside goes back when the command it made way for is refused") {
  const fs::path out = scratch_path("force-put-back");
  const fs::path log = scratch_path("force-put-back.log");
  REQUIRE(run_to_end(sweep_of(2, out), log).status == 0);
  const std::string runs = read_text(out / "runs.csv");
  // A key that acts on no run is refused after the folder is prepared.
  const Ended e = run_to_end(sweep_of(2, out, {"--force", "--set", "ftsmc.beta=2"}), log);
  INFO(e.output);
  CHECK(e.status == 2);
  CHECK(read_text(out / "runs.csv") == runs);
  CHECK(names_in(out) == sweep_files);
}

TEST_CASE("a released output folder is unlocked, a replacement not committed comes back, and one committed stays") {
  const fs::path out = scratch_path("released");
  const auto write = [&](const std::string& text) {
    AtomicFile f((out / "summary.json").string());
    f.write(text);
    f.commit();
  };
  prepare_output_dir(out.string(), OutputMode::fresh);
  write("{\"first\": 1}\n");
  // While held, a second preparation by this process is refused like any other writer's.
  CHECK_THROWS_AS(prepare_output_dir(out.string(), OutputMode::replace), ConfigError);
  commit_output_dirs();
  release_output_dirs();

  prepare_output_dir(out.string(), OutputMode::replace);
  std::set<std::string> aside;
  for (const auto& name : names_in(out))
    if (name.rfind(".replaced-", 0) == 0) aside.insert(name);
  CHECK(aside.size() == 1);  // the previous summary.json, set aside while the new output is written
  CHECK(replacing_output_dir(out.string()));
  write("{\"second\": 2}\n");
  release_output_dirs();  // not committed: the call that replaced it did not finish
  CHECK(read_text(out / "summary.json") == "{\"first\": 1}\n");
  CHECK(names_in(out) == std::set<std::string>{output_lock_name, output_record_name, "summary.json"});

  prepare_output_dir(out.string(), OutputMode::replace);
  write("{\"third\": 3}\n");
  commit_output_dirs();
  CHECK_FALSE(replacing_output_dir(out.string()));
  release_output_dirs();
  CHECK(read_text(out / "summary.json") == "{\"third\": 3}\n");
  CHECK(names_in(out) == std::set<std::string>{output_lock_name, output_record_name, "summary.json"});
  // Unlocked: another process can take the lock now.
  const int fd = ::open((out / output_lock_name).c_str(), O_RDWR);
  REQUIRE(fd >= 0);
  CHECK(::flock(fd, LOCK_EX | LOCK_NB) == 0);
  ::close(fd);
}

TEST_CASE("a replacement rolled back removes what the command wrote and keeps what someone added meanwhile") {
  const fs::path out = scratch_path("rolled-back");
  prepare_output_dir(out.string(), OutputMode::fresh);
  {
    AtomicFile f((out / "REPORT.md").string());
    f.write("# old\n");
    f.commit();
  }
  commit_output_dirs();
  release_output_dirs();
  prepare_output_dir(out.string(), OutputMode::replace);
  fs::create_directories(out / "runs");
  make_output_subfolder(out.string(), "runs/0");
  {
    AtomicFile f((out / "runs" / "0" / "summary.json").string());
    f.write("{}\n");
    f.commit();
  }
  { std::ofstream(out / "my-notes.txt") << "typed during the run"; }
  const auto restored = roll_back_output_dirs();
  CHECK(restored == std::vector<std::string>{out.string()});
  CHECK(names_in(out) == std::set<std::string>{output_lock_name, output_record_name, "REPORT.md", "my-notes.txt"});
  CHECK(read_text(out / "REPORT.md") == "# old\n");
  release_output_dirs();
}

TEST_CASE("a replacement with --force is refused over anything usvtrack did not write, naming it, and changes nothing") {
  const fs::path log = scratch_path("foreign.log");
  // A folder of the user's own: a report with usvtrack's file names among their images.
  const fs::path theirs = scratch_path("foreign-theirs");
  fs::create_directories(theirs / "images");
  { std::ofstream(theirs / "REPORT.md") << "# my report"; }
  { std::ofstream(theirs / "journal") << "lab journal"; }
  { std::ofstream(theirs / "images" / "plot.png") << "png"; }
  // A run's output with a file and a folder the user added, and one with a file of the run's edited.
  const fs::path added = scratch_path("foreign-added"), edited = scratch_path("foreign-edited");
  for (const auto& out : {added, edited}) REQUIRE(run_to_end(run_of(out), log).status == 0);
  { std::ofstream(added / "notes.txt") << "looks good"; }
  fs::create_directories(added / "analysis");
  { std::ofstream(added / "analysis" / "fit.csv") << "a,b"; }
  { std::ofstream(edited / "summary.json", std::ios::app) << " "; }
  const std::vector<std::pair<fs::path, std::vector<std::string>>> cases{
      {theirs, {"REPORT.md (not written by usvtrack)", "journal (not written by usvtrack)", "images/plot.png"}},
      {added, {"notes.txt (not written by usvtrack)", "analysis/fit.csv (not written by usvtrack)"}},
      {edited, {"summary.json (changed since usvtrack wrote it)"}}};
  for (const auto& [out, named] : cases) {
    const auto before = snapshot(out);
    for (const Args& command : {run_of(out, {"--force"}), sweep_of(2, out, {"--force"})}) {
      const Ended e = run_to_end(command, log);
      INFO(command[0] << " --force --out " << out << "\n" << e.output);
      CHECK(e.status == 2);
      for (const auto& name : named) CHECK(e.output.find(name) != std::string::npos);
      CHECK(snapshot(out) == before);
    }
  }
}

TEST_CASE("two signals during the first run of a --force study put the previous output back") {
  const fs::path out = scratch_path("force-interrupted");
  const fs::path log = scratch_path("force-interrupted.log");
  REQUIRE(run_to_end(sweep_of(2, out), log).status == 0);
  const auto before = snapshot(out);
  Args slow = sweep_of(2, out, {"--force", "--jobs", "1"});
  for (auto& a : slow)
    if (a == "simulation.duration=0.5") a = "simulation.duration=100000";
  const pid_t pid = spawn_cli(slow, log);
  REQUIRE(pid > 0);
  REQUIRE(wait_for_path(pid, out / (".replaced-" + std::to_string(pid))));  // the old output is aside
  REQUIRE(wait_for_path(pid, out / "runs" / "0" / output_record_name));    // and the first run has begun
  ::kill(pid, SIGTERM);
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (read_text(log).find("stopping") == std::string::npos && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ::kill(pid, SIGTERM);
  const Ended e = wait_for(pid, log);
  INFO(e.output);
  CHECK(e.status == 143);
  CHECK(e.output.find("nothing of it is kept; the previous output of '" + out.string() + "' is back") != std::string::npos);
  CHECK(e.output.find("--resume") == std::string::npos);
  CHECK(snapshot(out) == before);
}

TEST_CASE("a replacement whose process was killed is undone by the next command that prepares the folder") {
  const fs::path out = scratch_path("force-killed");
  const fs::path log = scratch_path("force-killed.log");
  REQUIRE(run_to_end(run_of(out), log).status == 0);
  const auto before = snapshot(out);
  const pid_t pid = spawn_cli(slow_run_of(out, {"--force"}), log);
  REQUIRE(pid > 0);
  REQUIRE(wait_for_path(pid, out / "timeseries.csv.tmp"));
  ::kill(pid, SIGKILL);
  wait_for(pid, log);
  CHECK(names_in(out).count(".replaced-" + std::to_string(pid)) == 1);
  // Any command on the folder finds the unfinished replacement first; this one is then refused as
  // the previous output is back (it needs --force).
  const Ended e = run_to_end(run_of(out), log);
  INFO(e.output);
  CHECK(e.status == 2);
  CHECK(e.output.find("the replacement begun by process " + std::to_string(pid) + " did not finish; its previous output is back") !=
        std::string::npos);
  CHECK(snapshot(out) == before);
}

TEST_CASE("a folder inside one another usvtrack writes is refused, and so is --force of a folder that holds one") {
  const fs::path out = scratch_path("nested-lock");
  const fs::path log = scratch_path("nested-lock.log"), second = scratch_path("nested-lock-2.log");
  const pid_t pid = spawn_cli(slow_run_of(out / "inner"), log);
  REQUIRE(pid > 0);
  REQUIRE(wait_for_path(pid, out / "inner" / "timeseries.csv.tmp"));
  const std::string holder = "pid " + std::to_string(pid);
  const Ended inside = run_to_end(run_of(out / "inner" / "deeper"), second);
  CHECK(inside.status == 2);
  CHECK(inside.output.find("is inside '" + (out / "inner").string() + "', which another usvtrack (" + holder + ")") !=
        std::string::npos);
  const Ended around = run_to_end(run_of(out, {"--force"}), second);
  CHECK(around.status == 2);
  CHECK(around.output.find("inner (being written by usvtrack " + holder + ")") != std::string::npos);
  ::kill(pid, SIGKILL);
  wait_for(pid, log);
  CHECK_FALSE(fs::exists(out / "inner" / "deeper"));
}
