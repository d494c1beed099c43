// studies/execution/summary_values: run --from takes a summary only when it describes the whole
// run (every key, as strings; the plugins; where the values came from; the input files' checksums),
// and otherwise refuses it with exit status 2, naming what is missing or wrong, writing nothing.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/studies/cli_test_support.hpp"

using namespace usv::testing;
namespace fs = std::filesystem;

namespace {

const std::string paper_51 = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini";
const std::string paper_52 = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.2.ini";

// text with `from` (which must occur exactly once) replaced by `to`.
std::string edited(const std::string& text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  REQUIRE(text.find(from, at + 1) == std::string::npos);
  return text.substr(0, at) + to + text.substr(at + from.size());
}

// A short run of section 5.1 (0.5 s) and its summary's text.
const std::string& section_51_summary() {
  static const std::string text = [] {
    const fs::path dir = scratch_path("summary-values-original");
    const auto r = run_cli("run --config " + paper_51 + " --set simulation.duration=0.5 --out " + dir.string());
    INFO(r.output);
    REQUIRE(r.status == 0);
    return read_text(dir / "summary.json");
  }();
  return text;
}

// run --from of the summary text (written to a file), with more options; must be refused with
// exit status 2, one line naming the summary, and no output folder.
std::string refusal(const std::string& name, const std::string& summary, const std::string& options = "") {
  const fs::path file = scratch_path(name + ".json"), out = scratch_path(name + "-out");
  { std::ofstream(file) << summary; }
  const auto r = run_cli("run --from " + file.string() + options + " --out " + out.string());
  INFO(name << ": " << r.output);
  CHECK(r.status == 2);
  CHECK(r.output.find("'" + file.string() + "'") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  return r.output;
}

bool says(const std::string& output, const std::string& words) { return output.find(words) != std::string::npos; }

}  // namespace

TEST_CASE("a summary whose scenario lacks keys is refused, naming them, or how many and the first few", "[run_from]") {
  const std::string& s = section_51_summary();
  // One key missing: named.
  const std::string one = refusal("lacks-one", edited(s, "\"simulation.duration\": \"0.5\",\n", ""));
  CHECK(says(one, "lacks 1 of the "));
  CHECK(says(one, "(simulation.duration)"));
  // Two, from two sections.
  const std::string two = refusal(
      "lacks-two", edited(edited(s, "\"solver.rtol\": \"1e-7\",\n", ""), "\"pt-ntsmc.alpha\": \"27/19\",\n", ""));
  CHECK(says(two, "lacks 2 of the "));
  CHECK(says(two, "pt-ntsmc.alpha"));
  CHECK(says(two, "solver.rtol"));
  // All of them ("scenario": {}): how many and the first five.
  const std::size_t open = s.find("\"scenario\": {");
  const std::size_t close = s.find("},\n", open);
  const std::string empty = refusal("lacks-all", s.substr(0, open) + "\"scenario\": {" + s.substr(close));
  CHECK(says(empty, "and "));
  CHECK(says(empty, " more)"));
  // Written by another revision: the message says so, since keys added since are not in it.
  const std::string other = refusal(
      "lacks-other-revision",
      edited(edited(s, "\"simulation.duration\": \"0.5\",\n", ""), "\"git_revision\": \"", "\"git_revision\": \"0ld"));
  CHECK(says(other, "it was written by usvtrack"));
}

TEST_CASE("a scenario value that is not a string is refused, naming the key and what it is", "[run_from]") {
  const std::string& s = section_51_summary();
  const std::string duration = "\"simulation.duration\": \"0.5\"";
  CHECK(says(refusal("number-value", edited(s, duration, "\"simulation.duration\": 0.5")),
             "scenario.simulation.duration is a number (0.5)"));
  CHECK(says(refusal("boolean-value", edited(s, "\"saturation.enabled\": \"false\"", "\"saturation.enabled\": false")),
             "scenario.saturation.enabled is a boolean (false)"));
  CHECK(says(refusal("null-value", edited(s, duration, "\"simulation.duration\": null")),
             "scenario.simulation.duration is null"));
  CHECK(says(refusal("array-value", edited(s, duration, "\"simulation.duration\": [0.5]")),
             "scenario.simulation.duration is an array"));
  // A string of the wrong form is refused by the key's own rule, naming the summary as its origin.
  CHECK(says(refusal("text-value", edited(s, duration, "\"simulation.duration\": \"half\"")), "simulation.duration"));
}

TEST_CASE("a summary whose record of where its values came from is missing or malformed is refused", "[run_from]") {
  const std::string& s = section_51_summary();
  const std::size_t open = s.find("  \"config\": {");
  const std::size_t close = s.find("},\n", open) + 3;
  CHECK(says(refusal("no-config", s.substr(0, open) + s.substr(close)), "has no \"config\" object"));
  const std::string counts = "\"keys_from_file\": ";
  const std::size_t at = s.find(counts) + counts.size();
  const std::string recorded = s.substr(at, s.find(',', at) - at);
  for (const char* bad : {"1.5", "-1", "\"3\"", "1e300", "null"}) {
    const std::string out = refusal("count", edited(s, counts + recorded, counts + std::string(bad)));
    CHECK(says(out, "config.keys_from_file is "));
    CHECK(says(out, "allowed: a whole number >= 0"));
  }
  const std::string file_line = s.substr(s.find("\"file\": \""), s.find(",\n", s.find("\"file\": \"")) - s.find("\"file\": \""));
  CHECK(says(refusal("file-number", edited(s, file_line, "\"file\": 3")), "config.file is a number (3)"));
  // Keys from a file, but no file: the counts contradict the record.
  CHECK(says(refusal("keys-without-file", edited(s, file_line, "\"file\": null")), "keys from no file"));
  CHECK(says(refusal("plugins-not-array", edited(s, "\"plugins\": []", "\"plugins\": {}")), "has no \"plugins\" array"));
  CHECK(says(refusal("not-an-object", "[1, 2]"), "not a JSON object"));
}

TEST_CASE("a rerun loads the plugins its run used, no fewer and no more", "[run_from]") {
  const std::string plugin = USVTRACK_TEST_PD_PLUGIN;
  const fs::path first = scratch_path("summary-plugin-run");
  const auto r = run_cli("run --plugin " + plugin + " --controller pd --config " + paper_51 +
                         " --set simulation.duration=0.3 --out " + first.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  const std::string with_plugin = read_text(first / "summary.json");
  const std::string missing = refusal("plugin-missing", with_plugin);
  CHECK(says(missing, "not loaded by this command; load it with --plugin " + plugin));
  // Recorded elsewhere (another machine's path): matched by its file name.
  const fs::path again = scratch_path("summary-plugin-again");
  const fs::path moved = scratch_path("summary-plugin-moved.json");
  { std::ofstream(moved) << edited(with_plugin, "\"" + plugin + "\"", "\"/elsewhere/" + fs::path(plugin).filename().string() + "\""); }
  const auto rerun = run_cli("run --from " + moved.string() + " --plugin " + plugin + " --out " + again.string());
  INFO(rerun.output);
  CHECK(rerun.status == 0);
  // A plugin the run did not use adds keys and defaults it did not have.
  const std::string extra = refusal("plugin-extra", section_51_summary(), " --plugin " + plugin);
  CHECK(says(extra, "that the run did not use; allowed: the run's plugins (none)"));
}

TEST_CASE("a summary records the checksum of every input file its scenario reads, and only of those", "[run_from]") {
  const fs::path dir = scratch_path("summary-input-files");
  fs::create_directories(dir);
  const fs::path sea = dir / "sea.csv";
  REQUIRE(run_cli("waves --config " + paper_52 + " --set waves.frequency_bands=3 --set waves.directions=2 --export " +
                  sea.string()).status == 0);
  const auto r = run_cli("run --config " + paper_52 + " --set simulation.duration=0.2 --set waves.file=" + sea.string() +
                         " --out " + (dir / "run").string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  const std::string s = read_text(dir / "run" / "summary.json");
  const std::size_t open = s.find("\"input_files\": {");
  const std::size_t close = s.find("\n  },\n", open) + 4;
  const std::string none = s.substr(0, open) + "\"input_files\": {}" + s.substr(close);
  CHECK(says(refusal("no-checksum", none), "input_files records no checksum of it"));
  CHECK(says(refusal("other-path", edited(s, "\"path\": \"" + sea.string() + "\"", "\"path\": \"/tmp/other.csv\"")),
             "input_files.waves.file.path is a string ('/tmp/other.csv'), not the scenario's waves.file"));
  const std::string sha = "\"sha256\": \"";
  const std::size_t at = s.find(sha) + sha.size();
  CHECK(says(refusal("short-checksum", s.substr(0, at) + "abc" + s.substr(at + 64)), "allowed: 64 lower-case hex digits"));
  // A checksum for a file the scenario does not read.
  const std::string& plain = section_51_summary();
  CHECK(says(refusal("checksum-of-nothing",
                     edited(plain, "\"input_files\": {}", "\"input_files\": {\"waves.file\": {\"path\": \"x\"}}")),
             "its scenario reads no file under that key"));
}
