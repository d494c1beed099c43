// studies/storage/finished_folder: a folder of output is read only when it is finished and no
// process writes it; otherwise the reader is told why (the pid, the missing tables and --resume).
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/storage/finished_folder.hpp"
#include "usvtrack/studies/storage/output_dir.hpp"
#include "tests/studies/cli_test_support.hpp"

using namespace usv;
using namespace usv::testing;
namespace fs = std::filesystem;

namespace {

const std::string paper_51 = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini";
const std::string paper_52 = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.2.ini";
const StudyFolderWords sweep_words{"--force", "--resume", "--sweep"};

// Short studies of each kind, made once, copied for each case that damages one.
const fs::path& finished_studies() {
  static const fs::path dir = [] {
    const fs::path d = scratch_path("finished-studies");
    const std::string quick = " --set simulation.duration=0.3 --set output.timeseries=false --no-figures --quiet";
    for (const std::string& command :
         {"sweep --config " + paper_51 + " --controller pt-ntsmc --grid pt-ntsmc.predefined_time=1,2,3" + quick +
              " --out " + (d / "sweep").string(),
          "compare --config " + paper_51 + " --controllers pt-ntsmc,ftsmc" + quick + " --out " + (d / "compare").string(),
          "montecarlo --config " + paper_52 + " --controller adaptive-pt-ntsmc --seeds 2" + quick + " --out " +
              (d / "montecarlo").string()}) {
      const auto r = run_cli(command);
      INFO(command << "\n" << r.output);
      REQUIRE(r.status == 0);
    }
    return d;
  }();
  return dir;
}

fs::path copy_of(const std::string& study, const std::string& name) {
  const fs::path to = scratch_path(name);
  fs::copy(finished_studies() / study, to, fs::copy_options::recursive);
  return to;
}

std::vector<std::string> folders_of(const FinishedFolder& f) {
  std::vector<std::string> folders;
  for (const auto& r : f.runs) folders.push_back(r.folder);
  return folders;
}

// Stands in for a running usvtrack: holds dir's lock, recording a pid, as a writer does.
struct HeldLock {
  explicit HeldLock(const fs::path& dir) {
    fd = ::open((dir / output_lock_name).c_str(), O_RDWR | O_CREAT, 0644);
    REQUIRE(fd >= 0);
    REQUIRE(::flock(fd, LOCK_EX | LOCK_NB) == 0);
    REQUIRE(::ftruncate(fd, 0) == 0);
    REQUIRE(::write(fd, "424242\n", 7) == 7);
  }
  ~HeldLock() { ::close(fd); }
  int fd = -1;
};

std::string refusal_of(const fs::path& dir) {
  try {
    open_finished_folder(dir.string(), sweep_words);
  } catch (const ConfigError& e) {
    return e.what();
  }
  FAIL("opened " << dir << ", which is not readable yet");
  return "";
}

}  // namespace

TEST_CASE("a finished sweep, comparison and Monte Carlo study open with the runs their study.json lists") {
  const FinishedFolder sweep = open_finished_folder((finished_studies() / "sweep").string(), sweep_words);
  CHECK(sweep.kind == FinishedKind::study);
  CHECK(sweep.study_kind == "sweep");
  CHECK(folders_of(sweep) == std::vector<std::string>{"runs/0", "runs/1", "runs/2"});
  const FinishedFolder compare = open_finished_folder((finished_studies() / "compare").string(), sweep_words);
  CHECK(compare.study_kind == "compare");
  CHECK(folders_of(compare) == std::vector<std::string>{"pt-ntsmc", "ftsmc"});
  CHECK(compare.runs[1].controller == "ftsmc");
  const FinishedFolder mc = open_finished_folder((finished_studies() / "montecarlo").string(), sweep_words, false);
  CHECK(mc.study_kind == "montecarlo");
  CHECK(mc.runs.empty());  // without its runs, study.json is not read
  // A folder holding them all (and a hidden one a --force set aside, which is not read).
  fs::create_directories(finished_studies() / ".replaced-1" / "old");
  { std::ofstream(finished_studies() / ".replaced-1" / "old" / "summary.json") << "{}"; }
  const FinishedFolder all = open_finished_folder(finished_studies().string(), sweep_words);
  CHECK(all.kind == FinishedKind::folder);
  CHECK(all.runs.size() == 3 + 2 + 2);
  CHECK(all.runs.front().folder == "compare/pt-ntsmc");
}

TEST_CASE("a study whose tables are missing did not finish: refused with its journal's count and --resume") {
  for (const auto& [study, table] : {std::pair<std::string, std::string>{"sweep", "study.json"},
                                     {"sweep", "runs.csv"},
                                     {"compare", "table.md"},
                                     {"montecarlo", "statistics.md"}}) {
    const fs::path dir = copy_of(study, "unfinished-" + study);
    fs::remove(dir / table);
    const std::string message = refusal_of(dir);
    INFO(message);
    CHECK(message.find("holds a " + study + " that did not finish") != std::string::npos);
    CHECK(message.find(table + " is not written") != std::string::npos);
    CHECK(message.find("its journal records ") != std::string::npos);
    CHECK(message.find("--resume") != std::string::npos);
  }
  // Stopped before its tables were begun: only the journal and the run folders.
  const fs::path dir = copy_of("sweep", "unfinished-journal-only");
  for (const char* file : {"runs.csv", "timings.csv", "study.json"}) fs::remove(dir / file);
  const std::string message = refusal_of(dir);
  CHECK(message.find("its journal records 3 of 3 runs, and runs.csv, timings.csv, study.json are not written") !=
        std::string::npos);
  // Python's words for the same.
  try {
    open_finished_folder(dir.string(), StudyFolderWords{"force=True", "resume=True", "folder"});
    FAIL("opened an unfinished study");
  } catch (const ConfigError& e) {
    CHECK(std::string(e.what()).rfind("folder '", 0) == 0);
    CHECK(std::string(e.what()).find("resume=True") != std::string::npos);
  }
}

TEST_CASE("a folder another process writes is refused naming its pid, and so is one inside it or holding it") {
  const fs::path dir = copy_of("sweep", "held-sweep");
  {
    const HeldLock writer(dir);
    CHECK(refusal_of(dir).find("'" + dir.string() + "' is being written by another usvtrack (pid 424242)") !=
          std::string::npos);
    // A folder inside it: a study of a reproduction that runs.
    CHECK(refusal_of(dir / "runs").find("is inside '" + dir.string() + "', which is being written by another usvtrack "
                                        "(pid 424242)") != std::string::npos);
  }
  CHECK(open_finished_folder(dir.string(), sweep_words).runs.size() == 3);
  // A run being written in a folder of runs made one by one.
  const fs::path runs = scratch_path("held-run-of-many");
  fs::create_directories(runs / "a");
  { std::ofstream(runs / "a" / "summary.json") << "{}"; }
  fs::create_directories(runs / "b");
  const HeldLock run(runs / "b");
  CHECK(refusal_of(runs).find("its folder '" + (runs / "b").string() + "' is being written by another usvtrack "
                              "(pid 424242)") != std::string::npos);
}

TEST_CASE("this process's own lock on a folder does not keep it from reading that folder") {
  const fs::path dir = copy_of("compare", "own-lock");
  prepare_output_dir(dir.string(), OutputMode::resume);
  CHECK(open_finished_folder(dir.string(), sweep_words).runs.size() == 2);
  release_output_dirs();
}

TEST_CASE("a run folder left without its summary.json, or a reproduction without REPORT.md, did not finish") {
  const fs::path runs = scratch_path("killed-run-of-many");
  fs::create_directories(runs / "a");
  { std::ofstream(runs / "a" / "summary.json") << "{}"; }
  fs::create_directories(runs / "b");
  { std::ofstream(runs / "b" / output_lock_name) << "1\n"; }
  { std::ofstream(runs / "b" / "timeseries.csv.tmp") << "t\n0\n"; }
  const std::string message = refusal_of(runs);
  CHECK(message.find("its folder '" + (runs / "b").string() + "' holds no summary.json") != std::string::npos);
  CHECK(message.find("did not finish") != std::string::npos);
  // A reproduction: a marked folder of study folders, finished only with its REPORT.md.
  const fs::path reproduction = scratch_path("unfinished-reproduction");
  fs::create_directories(reproduction);
  { std::ofstream(reproduction / output_lock_name) << "1\n"; }
  fs::copy(finished_studies() / "sweep", reproduction / "cases", fs::copy_options::recursive);
  fs::remove(reproduction / "cases" / output_lock_name);
  CHECK(refusal_of(reproduction).find("holds a reproduction that did not finish (no REPORT.md is written)") !=
        std::string::npos);
  { std::ofstream(reproduction / "REPORT.md") << "# Reproduction\n"; }
  const FinishedFolder done = open_finished_folder(reproduction.string(), sweep_words);
  CHECK(done.kind == FinishedKind::reproduction);
  CHECK(folders_of(done) == std::vector<std::string>{"cases/runs/0", "cases/runs/1", "cases/runs/2"});
}
