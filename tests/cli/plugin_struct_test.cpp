// A plugin's parameters are a struct (core/parameter_struct.hpp): one field added to it is listed by
// `usvtrack keys`, reported in summary.json and read into the law, and nothing else changes. The same
// source, tests/plugins/typed_law_plugin.cpp, is built as two plugins: "typed-law", and "typed-law-plus",
// whose struct has the field active_axes more (its member and its serialize line, under a compile
// definition). tests/python/test_parameters.py checks what the Python module shows of it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "tests/studies/cli_test_support.hpp"
#include "usvtrack/studies/storage/json_reader.hpp"

using namespace usv;
using namespace usv::testing;
namespace fs = std::filesystem;

namespace {

const std::string paper_51 = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini";
const std::string base_plugin = USVTRACK_TEST_TYPED_PLUGIN;
const std::string plus_plugin = USVTRACK_TEST_TYPED_PLUS_PLUGIN;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// `text` with every occurrence of `from` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

// The added key as `usvtrack keys` lists it: its default, description and bounds.
const std::string added_key =
    "typed-law-plus.active_axes = 3\n"
    "    the axes the law acts on, from x: 1 (x), 2 (x, y) or 3\n"
    "    allowed: an integer 1 <= value <= 3\n";

// A 3 s run of the law on section 5.1; its folder.
fs::path run_law(const std::string& plugin, const std::string& law, const std::string& name, const std::string& sets) {
  const fs::path out = scratch_path("plugin-struct-" + name);
  const CliResult r = run_cli("run --plugin " + plugin + " --config " + paper_51 + " --controller " + law +
                              " --set simulation.duration=3 " + sets + " --out " + out.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  return out;
}

// The largest |tau_cmd_N| of a run's time series.
double largest_yaw_moment(const fs::path& run) {
  const CsvTable t = read_csv_table(run / "timeseries.csv");
  double largest = 0.0;
  for (std::size_t i = 0; i < t.rows.size(); ++i) largest = std::max(largest, std::abs(t.number(i, "tau_cmd_N")));
  return largest;
}

}  // namespace

TEST_CASE("a field added to a plugin's struct is listed by usvtrack keys with its default, description and bounds") {
  const CliResult plus = run_cli("keys --plugin " + plus_plugin);
  const CliResult base = run_cli("keys --plugin " + base_plugin);
  REQUIRE(plus.status == 0);
  REQUIRE(base.status == 0);
  CHECK(contains(plus.output, added_key));
  CHECK_FALSE(contains(base.output, "active_axes"));
  // Nothing else differs: without the added key, and with the law named alike, the lists are one.
  CHECK(replaced(replaced(plus.output, added_key, ""), "typed-law-plus", "typed-law") == base.output);
  // The struct's other kinds as `keys` lists them: a vector, a choice of an enum, an optional real.
  CHECK(contains(base.output, "typed-law.kp = 25, 25, 25\n    proportional gains per axis x, y, psi [1/s^2]\n"
                              "    allowed: three comma-separated real numbers, each 0 < value\n"));
  CHECK(contains(base.output, "typed-law.feedforward = model\n"));
  CHECK(contains(base.output, "    allowed: one of: model, none\n"));
  CHECK(contains(base.output, "typed-law.force_limit = \n"));
  CHECK(contains(base.output, "    allowed: a real number 0 < value (or empty for unset)\n"));
}

TEST_CASE("a field added to a plugin's struct is in summary.json and a --set value of it reaches the law") {
  const fs::path as_is = run_law(plus_plugin, "typed-law-plus", "default", "");
  const fs::path two_axes = run_law(plus_plugin, "typed-law-plus", "two-axes", "--set typed-law-plus.active_axes=2");
  const fs::path base = run_law(base_plugin, "typed-law", "base", "");

  const JsonValue summary = read_json_file((as_is / "summary.json").string());
  REQUIRE(summary.find("controller_parameters")->find("active_axes"));
  CHECK(summary.find("controller_parameters")->find("active_axes")->number() == 3.0);
  CHECK(summary.find("scenario")->find("typed-law-plus.active_axes")->string() == "3");
  const JsonValue set = read_json_file((two_axes / "summary.json").string());
  CHECK(set.find("controller_parameters")->find("active_axes")->number() == 2.0);
  CHECK(set.find("scenario")->find("typed-law-plus.active_axes")->string() == "2");
  // The law reads it: with 2 axes it commands no yaw moment, with 3 it does.
  CHECK(largest_yaw_moment(two_axes) == 0.0);
  CHECK(largest_yaw_moment(as_is) > 1.0);
  // At its default the field changes nothing: the law without it writes the same time series.
  CHECK(read_text(as_is / "timeseries.csv") == read_text(base / "timeseries.csv"));

  // The plugin without the field reports none of it and has no such key.
  const JsonValue without = read_json_file((base / "summary.json").string());
  CHECK_FALSE(without.find("controller_parameters")->find("active_axes"));
  CHECK_FALSE(without.find("scenario")->find("typed-law.active_axes"));
  const CliResult unknown = run_cli("run --plugin " + base_plugin + " --controller typed-law --set typed-law.active_axes=2 "
                                    "--out " + scratch_path("plugin-struct-unknown").string());
  CHECK(unknown.status == 2);
  CHECK(contains(unknown.output, "unknown key 'typed-law.active_axes'"));
}

TEST_CASE("a field added to a plugin's struct is read as its kind and checked against its bounds") {
  const std::string run = "run --plugin " + plus_plugin + " --controller typed-law-plus --out " +
                          scratch_path("plugin-struct-refused").string() + " --set typed-law-plus.active_axes=";
  for (const std::string value : {"4", "0", "-1"}) {
    const CliResult r = run_cli(run + value);
    INFO(value << ": " << r.output);
    CHECK(r.status == 2);
    CHECK(contains(r.output, "key 'typed-law-plus.active_axes' = '" + value +
                                 "' is out of range; allowed: an integer 1 <= value <= 3"));
  }
  for (const std::string value : {"2.5", "2.0", "two"}) {
    const CliResult r = run_cli(run + value);
    INFO(value << ": " << r.output);
    CHECK(r.status == 2);
    CHECK(contains(r.output, "key 'typed-law-plus.active_axes' = '" + value + "' is not an integer"));
  }
}
