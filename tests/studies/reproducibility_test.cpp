// The same scenario gives byte-identical outputs: summary.json differs between two runs only
// in its "timing" object (wall-clock time), whatever the number of study workers, and a
// summary alone is enough to redo its run (usvtrack run --from).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/studies/cli_test_support.hpp"

using namespace usv::testing;
namespace fs = std::filesystem;

namespace {

const std::string source_dir = USVTRACK_SOURCE_DIR;
const std::string paper_51 = "--config " + source_dir + "/configs/paper-5.1.ini";
const std::string paper_52 = "--config " + source_dir + "/configs/paper-5.2.ini";
// Section 5.2 shortened: the wave loads (2500 components) act from the first step.
const std::string short_waves = paper_52 + " --set simulation.duration=0.5";

// The summary without its "timing" member, the one part that depends on the machine's load.
std::string without_timing(const std::string& summary) {
  const std::size_t key = summary.find("\"timing\": {");
  if (key == std::string::npos) return summary;
  const std::size_t close = summary.find('}', key);
  const std::size_t comma = summary.rfind(',', key);
  REQUIRE(close != std::string::npos);
  REQUIRE(comma != std::string::npos);
  return summary.substr(0, comma) + summary.substr(close + 1);
}

// A rerun's summary names the summary it was rerun from (config.from_summary, one line); the
// rest of its account of where the values came from is the original's.
std::string without_rerun_source(const std::string& summary) {
  const std::size_t key = summary.find("\"from_summary\": ");
  REQUIRE(key != std::string::npos);
  const std::size_t line = summary.rfind('\n', key), end = summary.find('\n', key);
  REQUIRE(line != std::string::npos);
  REQUIRE(end != std::string::npos);
  return summary.substr(0, line) + summary.substr(end);
}

std::string summary_of(const fs::path& dir) {
  const std::string text = read_text(dir / "summary.json");
  REQUIRE(text.find("\"timing\": {") != std::string::npos);
  return text;
}

void run_twice_and_compare(const std::string& name, const std::string& scenario) {
  const fs::path first = scratch_path(name + "-1"), second = scratch_path(name + "-2");
  const auto a = run_cli("run " + scenario + " --out " + first.string());
  const auto b = run_cli("run " + scenario + " --out " + second.string());
  INFO(a.output << b.output);
  REQUIRE(a.status == 0);
  REQUIRE(b.status == 0);
  const std::string sa = summary_of(first), sb = summary_of(second);
  CHECK(without_timing(sa) == without_timing(sb));
  CHECK(without_timing(sa) != sa);  // the timing object was there and was removed
  CHECK(read_text(first / "timeseries.csv") == read_text(second / "timeseries.csv"));
}

void sweep_with_one_and_two_workers(const std::string& name, const std::string& scenario, const std::string& grid,
                                    int runs) {
  const fs::path serial = scratch_path(name + "-j1"), parallel = scratch_path(name + "-j2");
  const std::string common = "sweep --no-figures " + scenario + " " + grid + " --set output.timeseries=false --quiet --out ";
  const auto a = run_cli(common + serial.string() + " --jobs 1");
  const auto b = run_cli(common + parallel.string() + " --jobs 2");
  INFO(a.output << b.output);
  REQUIRE(a.status == 0);
  REQUIRE(b.status == 0);
  int compared = 0;
  for (const auto& entry : fs::directory_iterator(serial / "runs")) {
    const fs::path other = parallel / "runs" / entry.path().filename();
    INFO(entry.path().filename());
    REQUIRE(fs::exists(other / "summary.json"));
    CHECK(without_timing(summary_of(entry.path())) == without_timing(summary_of(other)));
    ++compared;
  }
  CHECK(compared == runs);
  CHECK(read_text(serial / "runs.csv") == read_text(parallel / "runs.csv"));
}

}  // namespace

TEST_CASE("two runs of section 5.1 write byte-identical summaries apart from the timing object") {
  run_twice_and_compare("repeat-5.1", paper_51 + " --set simulation.duration=3");
}

TEST_CASE("two runs of the wave scenario of section 5.2 write byte-identical summaries apart from timing") {
  run_twice_and_compare("repeat-5.2", short_waves);
}

TEST_CASE("a sweep of section 5.1 writes the same run summaries with one worker as with two") {
  sweep_with_one_and_two_workers("sweep-5.1", paper_51 + " --controller pt-ntsmc --set simulation.duration=1.5",
                                 "--grid 'pt-ntsmc.predefined_time=1;1.2;1.4;1.6'", 4);
}

TEST_CASE("a sweep over wave seeds of section 5.2 writes the same run summaries with one worker as with two") {
  sweep_with_one_and_two_workers("sweep-5.2", paper_52 + " --controller adaptive-pt-ntsmc --set simulation.duration=0.3",
                                 "--grid waves.seed=1..3", 3);
}

TEST_CASE("a run redone from its summary.json alone writes the same summary") {
  const fs::path first = scratch_path("from-first"), again = scratch_path("from-again");
  const auto a = run_cli("run " + paper_51 + " --controller ftsmc --set simulation.duration=2 --set ftsmc.mu=0.8 "
                         "--set initial.eta=0.5,-1,0.2 --out " + first.string());
  REQUIRE(a.status == 0);
  const auto b = run_cli("run --from " + (first / "summary.json").string() + " --out " + again.string());
  INFO(b.output);
  REQUIRE(b.status == 0);
  CHECK(b.output.find("warning") == std::string::npos);
  const std::string original = summary_of(first), redone = summary_of(again);
  CHECK(without_timing(original) == without_timing(without_rerun_source(redone)));
  CHECK(redone.find("\"ftsmc.mu\": \"0.8\"") != std::string::npos);
  CHECK(read_text(first / "timeseries.csv") == read_text(again / "timeseries.csv"));
}

TEST_CASE("a wave run redone from its summary gives the same summary") {
  const fs::path first = scratch_path("from-waves-first"), again = scratch_path("from-waves-again");
  REQUIRE(run_cli("run " + short_waves + " --set waves.seed=7 --out " + first.string()).status == 0);
  const auto b = run_cli("run --from " + (first / "summary.json").string() + " --out " + again.string());
  INFO(b.output);
  REQUIRE(b.status == 0);
  CHECK(without_timing(summary_of(first)) == without_timing(without_rerun_source(summary_of(again))));
}

TEST_CASE("run --from refuses --config, --set and --controller with a message naming both options") {
  const fs::path first = scratch_path("from-exclusive");
  REQUIRE(run_cli("run " + paper_51 + " --set simulation.duration=0.2 --out " + first.string()).status == 0);
  const std::string from = " --from " + (first / "summary.json").string();
  for (const std::string& other : {paper_51, std::string("--set simulation.duration=1"), std::string("--controller ftsmc")}) {
    const fs::path out = scratch_path("from-exclusive-out");
    const auto r = run_cli("run" + from + " " + other + " --out " + out.string());
    INFO(r.output);
    CHECK(r.status == 2);
    CHECK(r.output.find("--from and --") != std::string::npos);
    CHECK(r.output.find("exclude each other") != std::string::npos);
    CHECK_FALSE(fs::exists(out / "summary.json"));
  }
}

TEST_CASE("a summary written by another revision is rerun with a warning naming both revisions") {
  const fs::path first = scratch_path("from-other-rev"), again = scratch_path("from-other-rev-again");
  REQUIRE(run_cli("run " + paper_51 + " --set simulation.duration=0.5 --out " + first.string()).status == 0);
  std::string text = read_text(first / "summary.json");
  const std::string key = "\"git_revision\": \"";
  const std::size_t at = text.find(key) + key.size();
  const std::size_t end = text.find('"', at);
  const std::string revision = text.substr(at, end - at);
  text.replace(at, end - at, "0123456789ab");
  { std::ofstream(first / "edited.json") << text; }
  const auto r = run_cli("run --from " + (first / "edited.json").string() + " --out " + again.string());
  INFO(r.output);
  CHECK(r.status == 0);
  CHECK(r.output.find("warning") != std::string::npos);
  CHECK(r.output.find("0123456789ab") != std::string::npos);
  CHECK(r.output.find(revision) != std::string::npos);
  // Same scenario, same build: the same numbers (the summary records this build's revision).
  CHECK(without_timing(summary_of(first)) == without_timing(without_rerun_source(summary_of(again))));
}

TEST_CASE("a summary that read a wave file records its checksum, and a changed file is refused on rerun") {
  const fs::path dir = scratch_path("from-wave-file");
  fs::create_directories(dir);
  const fs::path sea = dir / "sea.csv";
  const auto exported = run_cli("waves " + paper_52 + " --set waves.frequency_bands=5 --set waves.directions=4 --export " +
                                sea.string());
  INFO(exported.output);
  REQUIRE(exported.status == 0);
  const fs::path first = dir / "first", again = dir / "again", changed = dir / "changed";
  const auto a = run_cli("run " + paper_52 + " --set simulation.duration=0.3 --set waves.file=" + sea.string() +
                         " --out " + first.string());
  INFO(a.output);
  REQUIRE(a.status == 0);
  const std::string summary = summary_of(first);
  CHECK(summary.find("\"input_files\": {") != std::string::npos);
  CHECK(summary.find("\"sha256\": \"") != std::string::npos);
  // Unchanged file: the rerun matches.
  const auto b = run_cli("run --from " + (first / "summary.json").string() + " --out " + again.string());
  INFO(b.output);
  REQUIRE(b.status == 0);
  CHECK(without_timing(summary) == without_timing(without_rerun_source(summary_of(again))));
  // One more comment line changes the bytes: refused, nothing written.
  { std::ofstream(sea, std::ios::app) << "# edited\n"; }
  const auto c = run_cli("run --from " + (first / "summary.json").string() + " --out " + changed.string());
  INFO(c.output);
  CHECK(c.status == 2);
  CHECK(c.output.find("waves.file") != std::string::npos);
  CHECK(c.output.find("has changed") != std::string::npos);
  CHECK_FALSE(fs::exists(changed / "summary.json"));
}
