// Studies that survive interruption: usvtrack is started as a child process, stopped by a
// signal (or killed) part-way, resumed with --resume, and its outputs are held byte for byte
// against the same study run without interruption.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "usvtrack/studies/storage/journal.hpp"
#include "tests/studies/child_process.hpp"
#include "tests/studies/cli_test_support.hpp"

using namespace usv;
using namespace usv::testing;
namespace fs = std::filesystem;

namespace {

const std::string paper_51 = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini";
const std::string paper_52 = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.2.ini";

// 30 short runs: 5 predefined times by 6 initial states, 4 s each, no time series (about a
// second on two workers: long enough to be stopped part-way).
Args sweep_of_30(const fs::path& out) {
  return {"sweep",
          "--config",
          paper_51,
          "--controller",
          "pt-ntsmc",
          "--grid",
          "pt-ntsmc.predefined_time=1,1.5,2,2.5,3",
          "--grid",
          "initial.eta=-1,-2,-pi/6;-0.5,-6,pi/6;1,-2.5,-2*pi/3;-1.5,-5,pi/3;1.5,-5.5,pi/4;0,-3,0",
          "--set",
          "simulation.duration=4",
          "--set",
          "output.timeseries=false",
          "--jobs",
          "2",
          "--out",
          out.string()};
}

Args with(Args args, const Args& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

// The runs the journal in dir records now (the study may be writing it).
JournalContents journal_of(const fs::path& dir) {
  if (!fs::exists(dir / "journal")) return {};
  return parse_journal(read_bytes(dir / "journal"), "journal");
}

// Waits until the child has journaled at least `runs` runs; false when it ended first.
bool wait_for_journal(pid_t pid, const fs::path& dir, std::size_t runs) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < give_up) {
    if (journal_of(dir).finished.size() >= runs) return true;
    int raw = 0;
    if (waitpid(pid, &raw, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

std::set<std::string> run_folders(const fs::path& dir) {
  std::set<std::string> names;
  if (fs::exists(dir / "runs"))
    for (const auto& e : fs::directory_iterator(dir / "runs")) names.insert(e.path().filename().string());
  return names;
}

}  // namespace

TEST_CASE("a sweep killed with SIGKILL part-way and resumed writes the runs.csv and study.json of an uninterrupted one") {
  const auto reference = scratch_path("resume-kill-reference"), out = scratch_path("resume-kill");
  const auto log = scratch_path("resume-kill.log");
  const Ended full = run_to_end(sweep_of_30(reference), log);
  REQUIRE(full.status == 0);

  const pid_t pid = spawn_cli(sweep_of_30(out), log);
  REQUIRE(pid > 0);
  const bool started = wait_for_journal(pid, out, 4);
  kill(pid, SIGKILL);
  const Ended killed = wait_for(pid, log);
  REQUIRE(started);
  REQUIRE(killed.signal == SIGKILL);
  const std::string journal_before = read_bytes(out / "journal");
  const JournalContents before = parse_journal(journal_before, "journal");
  INFO("journaled before the kill: " << before.finished.size());
  REQUIRE(before.finished.size() >= 4);
  REQUIRE(before.finished.size() < 30);  // killed mid-way
  CHECK_FALSE(fs::exists(out / "runs.csv"));  // an unfinished study writes no outputs

  const Ended resumed = run_to_end(with(sweep_of_30(out), {"--resume"}), log);
  INFO(resumed.output);
  REQUIRE(resumed.status == 0);
  CHECK(read_bytes(out / "runs.csv") == read_bytes(reference / "runs.csv"));
  CHECK(read_bytes(out / "study.json") == read_bytes(reference / "study.json"));
  // Only the missing runs ran again: the journal of the interrupted command is kept as it was
  // (less a torn last record) and the resumed one appended the others.
  const std::string journal_after = read_bytes(out / "journal");
  CHECK(journal_after.compare(0, before.valid_bytes, journal_before, 0, before.valid_bytes) == 0);
  CHECK(journal_of(out).finished.size() == 30);
  CHECK(run_folders(out) == run_folders(reference));
  for (const auto& name : run_folders(out)) CHECK(fs::exists(out / "runs" / name / "summary.json"));
  CHECK(read_text(out / "timings.csv").size() > 0);
}

TEST_CASE("SIGTERM stops a sweep after its runs in flight with exit status 143, and --resume completes it") {
  const auto reference = scratch_path("resume-term-reference"), out = scratch_path("resume-term");
  const auto log = scratch_path("resume-term.log");
  const Ended full = run_to_end(sweep_of_30(reference), log);
  REQUIRE(full.status == 0);

  const pid_t pid = spawn_cli(sweep_of_30(out), log);
  REQUIRE(pid > 0);
  const bool started = wait_for_journal(pid, out, 4);
  kill(pid, SIGTERM);
  const Ended stopped = wait_for(pid, log);
  REQUIRE(started);
  INFO(stopped.output);
  REQUIRE(stopped.exited);
  CHECK(stopped.status == 143);
  CHECK_THAT(stopped.output, Catch::Contains("SIGTERM") && Catch::Contains("--resume"));
  const JournalContents journal = journal_of(out);
  CHECK_FALSE(journal.torn_tail);
  REQUIRE(journal.finished.size() < 30);
  // The runs in flight finished: every run folder started is complete and journaled, and no
  // folder was left half written.
  std::set<std::string> journaled;
  for (const auto& [index, label] : journal.labels) journaled.insert(label);
  CHECK(run_folders(out) == journaled);
  for (const auto& name : run_folders(out)) CHECK(fs::exists(out / "runs" / name / "summary.json"));
  CHECK_FALSE(fs::exists(out / "runs.csv"));
  CHECK_FALSE(fs::exists(out / "study.json"));
  // The tables streamed while the runs came in were temporary files, removed on the way out.
  for (const char* name : {"runs.csv.tmp", "timings.csv.tmp", "study.json.tmp"}) CHECK_FALSE(fs::exists(out / name));

  const Ended resumed = run_to_end(with(sweep_of_30(out), {"--resume"}), log);
  INFO(resumed.output);
  REQUIRE(resumed.status == 0);
  CHECK(read_bytes(out / "runs.csv") == read_bytes(reference / "runs.csv"));
  CHECK(read_bytes(out / "study.json") == read_bytes(reference / "study.json"));
}

TEST_CASE("a second SIGINT ends a Monte Carlo study at once with status 130, and --resume still completes it") {
  // A small sea and 10 s runs (about 0.1 s each): the second signal finds runs in flight.
  const auto montecarlo = [](const fs::path& out) -> Args {
    return {"montecarlo", "--no-figures", "--config", paper_52, "--controller", "adaptive-pt-ntsmc", "--seeds", "16",
            "--set", "simulation.duration=10", "--set", "output.timeseries=false", "--set", "waves.frequency_bands=8",
            "--set", "waves.directions=4", "--jobs", "2", "--out", out.string()};
  };
  const auto reference = scratch_path("resume-int-reference"), out = scratch_path("resume-int");
  const auto log = scratch_path("resume-int.log");
  const Ended full = run_to_end(montecarlo(reference), log);
  REQUIRE(full.status == 0);

  const pid_t pid = spawn_cli(montecarlo(out), log);
  REQUIRE(pid > 0);
  const bool started = wait_for_journal(pid, out, 3);
  kill(pid, SIGINT);
  // The second signal only once the first has been handled (two pending SIGINTs are one).
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (read_text(log).find("stopping") == std::string::npos && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  kill(pid, SIGINT);
  const Ended stopped = wait_for(pid, log);
  REQUIRE(started);
  INFO(stopped.output);
  REQUIRE(stopped.exited);
  CHECK(stopped.status == 130);
  CHECK_THAT(stopped.output, Catch::Contains("stopped at once") && Catch::Contains("--resume"));
  // The runs in flight were discarded: every journaled run has its summary, and a folder the journal
  // does not record (unfinished, or finished as the process ended) is deleted and run again by --resume.
  const JournalContents journal = journal_of(out);
  REQUIRE(journal.finished.size() < 16);
  std::set<std::string> journaled;
  for (const auto& [index, label] : journal.labels) journaled.insert(label);
  for (const auto& name : journaled) CHECK(fs::exists(out / "runs" / name / "summary.json"));
  CHECK_FALSE(fs::exists(out / "statistics.csv"));

  const Ended resumed = run_to_end(with(montecarlo(out), {"--resume"}), log);
  INFO(resumed.output);
  REQUIRE(resumed.status == 0);
  for (const char* file : {"runs.csv", "study.json", "statistics.csv", "statistics.md"})
    CHECK(read_bytes(out / file) == read_bytes(reference / file));
  for (const auto& name : run_folders(out)) CHECK(fs::exists(out / "runs" / name / "summary.json"));
}

TEST_CASE("a compare resumed from a journal cut after its first run writes the tables of an uninterrupted one") {
  const Args compare{"compare", "--no-figures", "--config", paper_51, "--controllers", "pt-ntsmc,ftsmc,ai-ftsmc", "--set",
                     "simulation.duration=2", "--set", "output.timeseries=false", "--jobs", "1", "--out"};
  const auto reference = scratch_path("resume-compare-reference"), out = scratch_path("resume-compare");
  const auto log = scratch_path("resume-compare.log");
  REQUIRE(run_to_end(with(compare, {reference.string()}), log).status == 0);
  REQUIRE(run_to_end(with(compare, {out.string()}), log).status == 0);
  // What a kill during the second run's record leaves: the header, the first record and half
  // of the second; no tables.
  const std::string journal = read_bytes(out / "journal");
  REQUIRE(parse_journal(journal, "journal").finished.size() == 3);
  const std::size_t second = journal.find('\n', journal.find('\n') + 1) + 1;
  const std::size_t third = journal.find('\n', second) + 1;
  {
    std::ofstream cut(out / "journal", std::ios::binary | std::ios::trunc);
    cut << journal.substr(0, second + (third - second) / 2);
  }
  for (const char* file : {"metrics.csv", "table.md", "study.json", "timings.csv"}) fs::remove(out / file);
  const Ended resumed = run_to_end(with(compare, {out.string(), "--resume"}), log);
  INFO(resumed.output);
  REQUIRE(resumed.status == 0);
  CHECK_THAT(resumed.output, Catch::Contains("resuming: 1 of 3 runs"));
  for (const char* file : {"metrics.csv", "table.md", "study.json"})
    CHECK(read_bytes(out / file) == read_bytes(reference / file));
  CHECK(journal_of(out).finished.size() == 3);
}

TEST_CASE("a resume is refused for another study, a folder without a journal and with --force, naming what is wrong") {
  const auto out = scratch_path("resume-refused"), empty = scratch_path("resume-no-journal");
  const auto log = scratch_path("resume-refused.log");
  const Args sweep{"sweep", "--no-figures", "--config", paper_51, "--grid", "pt-ntsmc.predefined_time=1,2", "--set",
                   "simulation.duration=0.5", "--set", "output.timeseries=false", "--out", out.string()};
  REQUIRE(run_to_end(sweep, log).status == 0);
  const std::string journal = read_bytes(out / "journal");
  const std::string runs_csv = read_bytes(out / "runs.csv");

  // Other grid values: the same kind and number of runs, other resolved values.
  Args other = sweep;
  other[5] = "pt-ntsmc.predefined_time=1,3";
  const Ended a = run_to_end(with(other, {"--resume"}), log);
  CHECK(a.status == 2);
  CHECK_THAT(a.output, Catch::Contains("different study") && Catch::Contains((out / "journal").string()));
  // Another number of runs.
  other[5] = "pt-ntsmc.predefined_time=1,2,3";
  const Ended b = run_to_end(with(other, {"--resume"}), log);
  CHECK(b.status == 2);
  CHECK_THAT(b.output, Catch::Contains("a sweep of 2 runs, this is a sweep of 3 runs"));
  // A changed --set is another study too.
  Args longer = sweep;
  longer[7] = "simulation.duration=0.6";
  CHECK(run_to_end(with(longer, {"--resume"}), log).status == 2);
  // Nothing was touched by the refused attempts.
  CHECK(read_bytes(out / "journal") == journal);
  CHECK(read_bytes(out / "runs.csv") == runs_csv);

  const Ended c = run_to_end(with(sweep, {"--resume", "--force"}), log);
  CHECK(c.status == 2);
  CHECK_THAT(c.output, Catch::Contains("--resume and --force"));
  Args elsewhere = sweep;
  elsewhere.back() = empty.string();
  fs::create_directories(empty);
  const Ended d = run_to_end(with(elsewhere, {"--resume"}), log);
  CHECK(d.status == 2);
  CHECK_THAT(d.output, Catch::Contains("no study journal") && Catch::Contains(empty.string()));
  // Without --resume, a folder holding a study is not overwritten by accident.
  const Ended e = run_to_end(sweep, log);
  CHECK(e.status == 2);
  CHECK_THAT(e.output, Catch::Contains("--resume") && Catch::Contains("--force"));
  // Resuming a finished study runs nothing and writes the same outputs.
  const Ended f = run_to_end(with(sweep, {"--resume"}), log);
  CHECK(f.status == 0);
  CHECK(read_bytes(out / "journal") == journal);
  CHECK(read_bytes(out / "runs.csv") == runs_csv);
}

TEST_CASE("a reproduction stopped inside its second study resumes it and writes the same study files") {
  const auto plan = scratch_path("resume-plan.ini");
  {
    std::ofstream p(plan);
    p << "[reproduce]\nstudies = cmp, sw\n\n"
      << "[cmp]\ntitle = Compare\nkind = compare\nconfig = " << paper_51
      << "\ncontrollers = pt-ntsmc, ftsmc\nset.simulation.duration = 2\nset.output.timeseries = false\n\n"
      << "[sw]\ntitle = Sweep\nkind = sweep\nconfig = " << paper_51
      << "\ncontroller = pt-ntsmc\ngrid = pt-ntsmc.predefined_time=1;1.5;2;2.5\nset.simulation.duration = 2\n"
      << "set.output.timeseries = false\n";
  }
  const Args reproduce{"reproduce", "--plan", plan.string(), "--no-figures", "--jobs", "2", "--out"};
  const auto reference = scratch_path("resume-reproduce-reference"), out = scratch_path("resume-reproduce");
  const auto log = scratch_path("resume-reproduce.log");
  const Ended none = run_to_end(with(reproduce, {out.string(), "--resume"}), log);
  CHECK(none.status == 2);
  CHECK_THAT(none.output, Catch::Contains("no study journal") && Catch::Contains(out.string()));
  REQUIRE(run_to_end(with(reproduce, {reference.string()}), log).status == 0);
  REQUIRE(run_to_end(with(reproduce, {out.string()}), log).status == 0);
  // What a kill after two runs of the sweep leaves: the compare done, the sweep's journal with
  // two records, no sweep outputs and no REPORT.md.
  const std::string journal = read_bytes(out / "sw" / "journal");
  std::size_t keep = 0;
  for (int line = 0; line < 3; ++line) keep = journal.find('\n', keep) + 1;
  {
    std::ofstream cut(out / "sw" / "journal", std::ios::binary | std::ios::trunc);
    cut << journal.substr(0, keep);
  }
  for (const char* file : {"sw/runs.csv", "sw/study.json", "sw/timings.csv", "REPORT.md"}) fs::remove(out / file);
  const Ended resumed = run_to_end(with(reproduce, {out.string(), "--resume"}), log);
  INFO(resumed.output);
  REQUIRE(resumed.status == 0);
  CHECK_THAT(resumed.output, Catch::Contains("reproduce sw: resuming: 2 of 4 runs"));
  for (const char* file : {"cmp/metrics.csv", "cmp/table.md", "cmp/study.json", "sw/runs.csv", "sw/study.json"})
    CHECK(read_bytes(out / file) == read_bytes(reference / file));
  // REPORT.md differs only in its wall-clock line.
  const auto without_wall_time = [](std::string text) { return text.substr(0, text.find("Wall-clock time")); };
  CHECK(without_wall_time(read_text(out / "REPORT.md")) == without_wall_time(read_text(reference / "REPORT.md")));
  CHECK(journal_of(out / "sw").finished.size() == 4);
}

TEST_CASE("a study stopped while it is being prepared offers no resume, and leaves no folder behind") {
  // Three listed axes of 12 000 values each: their preparation (every value checked against the
  // scenario) takes seconds, and the grid of 1.7e12 runs would be refused for its size at its end,
  // so the study can only end by the signal or that refusal.
  auto values = [](double first, double step) {
    std::string list;
    for (int i = 0; i < 12000; ++i) list += (i ? "," : "") + std::to_string(first + step * i);
    return list;
  };
  const fs::path out = scratch_path("stopped-in-preparation"), log = scratch_path("stopped-in-preparation.log");
  const Args sweep{"sweep", "--config", paper_51, "--controller", "pt-ntsmc", "--no-figures",
                   "--grid", "pt-ntsmc.predefined_time=" + values(1.0, 1e-5),
                   "--grid", "pt-ntsmc.alpha=" + values(1.2, 1e-6),
                   "--grid", "pt-ntsmc.b=" + values(0.005, 1e-7), "--out", out.string()};
  const pid_t pid = spawn_cli(sweep, log);
  REQUIRE(pid > 0);
  REQUIRE(wait_for_path(pid, out / ".usvtrack"));  // the folder is locked: preparation begins
  kill(pid, SIGTERM);
  const Ended e = wait_for(pid, log);
  INFO(e.output);
  REQUIRE(e.exited);
  CHECK(e.status == 143);
  CHECK_THAT(e.output, Catch::Contains("before its first run") && Catch::Contains("nothing to resume"));
  CHECK(e.output.find("--resume") == std::string::npos);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("a Monte Carlo study of ten million seeds starts at once, and SIGTERM then offers to resume it") {
  // Preparation resolves the seed range by its two ends: the journal (written after it) appears
  // while the first runs go, not after ten million resolutions.
  const fs::path out = scratch_path("ten-million"), log = scratch_path("ten-million.log");
  const Args montecarlo{"montecarlo", "--config", paper_52, "--seeds", "10000000", "--set", "simulation.duration=0.5",
                        "--set", "output.errors=false", "--set", "output.max_bytes=1e15", "--no-figures", "--jobs", "1",
                        "--out", out.string()};
  const pid_t pid = spawn_cli(montecarlo, log);
  REQUIRE(pid > 0);
  const bool started = wait_for_journal(pid, out, 1);
  kill(pid, SIGTERM);
  const Ended e = wait_for(pid, log);
  REQUIRE(started);
  INFO(e.output);
  REQUIRE(e.exited);
  CHECK(e.status == 143);
  CHECK_THAT(e.output, Catch::Contains("of 10000000 runs") && Catch::Contains("--resume"));
  const JournalContents journal = journal_of(out);
  CHECK(journal.header.runs == 10000000);
  CHECK(run_folders(out).count("0000000") == 1);  // seven digits: the width of the study's size
}

namespace {

// Six short runs with time series (each about 60 kB), so that a file-size limit fails the runs'
// files before the journal's.
Args sweep_with_series(const fs::path& out) {
  return {"sweep", "--config", paper_51, "--controller", "pt-ntsmc", "--grid", "pt-ntsmc.predefined_time=1,1.2,1.4",
          "--grid", "simulation.duration=0.5,3", "--no-figures", "--quiet", "--jobs", "1", "--out", out.string()};
}

std::string shell_line(const Args& args) {
  std::string line = "exec '" + std::string(USVTRACK_CLI) + "'";
  for (const auto& a : args) line += " '" + a + "'";
  return line;
}

}  // namespace

TEST_CASE("a run whose files the system failed is not journaled, and --resume runs it again") {
  const fs::path reference = scratch_path("io-retry-reference"), out = scratch_path("io-retry");
  const fs::path log = scratch_path("io-retry.log");
  REQUIRE(run_to_end(sweep_with_series(reference), log).status == 0);
  // A file-size limit of 40 kB stands in for a full disk: the 3 s runs' timeseries.csv fail (EFBIG).
  const std::string command =
      "ulimit -f 40; trap '' XFSZ; " + shell_line(sweep_with_series(out)) + " > '" + log.string() + "' 2>&1";
  const int raw = std::system(command.c_str());
  const std::string output = read_text(log);
  INFO(output);
  CHECK(WIFEXITED(raw));
  CHECK(WEXITSTATUS(raw) == 4);
  CHECK(output.find("could not be written") != std::string::npos);
  CHECK(output.find("--resume") != std::string::npos);
  const JournalContents journal = journal_of(out);
  REQUIRE(journal.has_header);
  CHECK(journal.finished.size() < 6);
  for (const auto& [index, result] : journal.finished) CHECK(result.status == RunStatus::completed);
  CHECK_FALSE(fs::exists(out / "runs.csv"));
  const Ended resumed = run_to_end(with(sweep_with_series(out), {"--resume"}), log);
  INFO(resumed.output);
  REQUIRE(resumed.status == 0);
  CHECK(read_bytes(out / "runs.csv") == read_bytes(reference / "runs.csv"));
  CHECK(read_bytes(out / "study.json") == read_bytes(reference / "study.json"));
}

TEST_CASE("a resumed study runs again the journaled runs whose folders no longer hold what they wrote") {
  const fs::path reference = scratch_path("resume-check-reference"), out = scratch_path("resume-check");
  const fs::path log = scratch_path("resume-check.log");
  REQUIRE(run_to_end(sweep_with_series(reference), log).status == 0);
  REQUIRE(run_to_end(sweep_with_series(out), log).status == 0);
  fs::remove_all(out / "runs" / "1");
  { std::ofstream(out / "runs" / "2" / "summary.json", std::ios::app) << "\n"; }
  fs::remove(out / "runs" / "4" / "timeseries.csv");
  { std::ofstream(out / "runs" / "5" / "timeseries.csv", std::ios::in | std::ios::out) << "#"; }  // same size
  const Ended resumed = run_to_end(with(sweep_with_series(out), {"--resume"}), log);
  INFO(resumed.output);
  REQUIRE(resumed.status == 0);
  CHECK(resumed.output.find("4 journaled runs run again") != std::string::npos);
  CHECK(resumed.output.find("run 1 (runs/1): the folder is missing") != std::string::npos);
  CHECK(resumed.output.find("run 2 (runs/2): summary.json differs from what was written") != std::string::npos);
  CHECK(resumed.output.find("run 4 (runs/4): timeseries.csv is missing") != std::string::npos);
  CHECK(resumed.output.find("run 5 (runs/5): timeseries.csv differs from what was written (sha256)") != std::string::npos);
  for (const char* run : {"1", "2", "4", "5"}) {
    INFO("run " << run);
    CHECK(fs::exists(out / "runs" / run / "summary.json"));  // its timing differs from the reference's
    CHECK(read_bytes(out / "runs" / run / "timeseries.csv") == read_bytes(reference / "runs" / run / "timeseries.csv"));
  }
  CHECK(read_bytes(out / "runs.csv") == read_bytes(reference / "runs.csv"));
  CHECK(journal_of(out).finished.size() == 6);
  // Whole again: a second --resume runs nothing.
  const Ended again = run_to_end(with(sweep_with_series(out), {"--resume"}), log);
  CHECK(again.status == 0);
  CHECK(again.output.find("run again") == std::string::npos);
}

TEST_CASE("a study whose folder is deleted or moved while it runs stops at once and makes nothing again") {
  for (const bool moved : {false, true}) {
    const fs::path out = scratch_path(moved ? "gone-moved" : "gone-deleted"), elsewhere = scratch_path("gone-elsewhere");
    const fs::path log = scratch_path("gone.log");
    Args slow = with(sweep_of_30(out), {"--set", "simulation.duration=300", "--no-figures", "--quiet"});
    for (auto& a : slow)
      if (a == "simulation.duration=4") a = "simulation.output_interval=0.01";
    for (auto& a : slow)
      if (a == "2") a = "1";  // --jobs 1
    const pid_t pid = spawn_cli(slow, log);
    REQUIRE(pid > 0);
    REQUIRE(wait_for_journal(pid, out, 1));
    std::error_code ec;
    if (moved)
      fs::rename(out, elsewhere);
    else  // rm -rf as a user would, racing the files the run in flight writes
      for (int tries = 0; tries < 100 && (fs::remove_all(out, ec), ec); ++tries) {
      }
    const auto start = std::chrono::steady_clock::now();
    const Ended e = wait_for(pid, log);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    INFO(e.output);
    CHECK(e.status == 4);
    CHECK(e.output.find("was deleted or moved while the command wrote into it; the study stopped") != std::string::npos);
    CHECK(seconds < 20);  // one run in flight at most, not the 29 left
    CHECK_FALSE(fs::exists(out));
    fs::remove_all(elsewhere);
  }
}
