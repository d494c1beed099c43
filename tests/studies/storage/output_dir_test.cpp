// studies/output_dir: one writer per output folder (a flock on DIR/.usvtrack naming its pid), and
// --force replacing a previous output as a whole, or putting it back when nothing replaced it.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "usvtrack/core/errors.hpp"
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
  { std::ofstream(out / "notes-from-before.txt") << "stale"; }
  const Ended e = run_to_end(sweep_of(3, out, {"--force"}), log);
  INFO(e.output);
  REQUIRE(e.status == 0);
  CHECK(names_in(out / "runs") == std::set<std::string>{"0", "1", "2"});  // one digit for 3 runs
  CHECK(names_in(out) == std::set<std::string>{output_lock_name, "journal", "runs", "runs.csv", "study.json", "timings.csv"});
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
  CHECK_THROWS_WITH(prepare_output_dir(out.string(), OutputMode::replace), Catch::Contains("holds no usvtrack output"));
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
  CHECK(names_in(out) == std::set<std::string>{output_lock_name, "journal", "runs", "runs.csv", "study.json", "timings.csv"});
}

TEST_CASE("a released output folder is unlocked, its replaced contents are gone, and the same process may write it again") {
  const fs::path out = scratch_path("released");
  fs::remove_all(out);
  prepare_output_dir(out.string(), OutputMode::fresh);
  { std::ofstream(out / "summary.json") << "{}\n"; }
  // While held, a second preparation by this process is refused like any other writer's.
  CHECK_THROWS_AS(prepare_output_dir(out.string(), OutputMode::replace), ConfigError);
  release_output_dirs();
  prepare_output_dir(out.string(), OutputMode::replace);
  std::set<std::string> aside;
  for (const auto& name : names_in(out))
    if (name.rfind(".replaced-", 0) == 0) aside.insert(name);
  CHECK(aside.size() == 1);  // the previous summary.json, set aside while the new output is written
  release_output_dirs();
  CHECK(names_in(out) == std::set<std::string>{output_lock_name});
  // Unlocked: another process can take the lock now.
  const int fd = ::open((out / output_lock_name).c_str(), O_RDWR);
  REQUIRE(fd >= 0);
  CHECK(::flock(fd, LOCK_EX | LOCK_NB) == 0);
  ::close(fd);
}
