#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/studies/cli_test_support.hpp"
#include "usvtrack/studies/storage/csv_text.hpp"
#include "usvtrack/studies/storage/json_reader.hpp"

using namespace usv;
using namespace usv::testing;

namespace {

// Labels a table may hold: commas and quotes (a controller variant, a failure reason, a path),
// line breaks, a quote alone, quotes at both ends, and texts that need nothing.
const std::vector<std::string> labels{
    "ftsmc[anti_windup=clamp,integral_limit=(1,1,0.5)]",
    "he said \"no\", twice",
    "\"",
    "\"quoted\"",
    "two\nlines, and \"a quote\"",
    "carriage\r\nreturn",
    "plain label; with 'single' quotes",
    "",
};

}  // namespace

TEST_CASE("a cell with a comma, a quote, CR or LF is enclosed in quotes with its quotes doubled, any other as it is") {
  CHECK(csv_text("pt-ntsmc") == "pt-ntsmc");
  CHECK(csv_text("") == "");
  CHECK(csv_text("a;b 'c'") == "a;b 'c'");
  CHECK(csv_text("a,b") == "\"a,b\"");
  CHECK(csv_text("say \"hi\"") == "\"say \"\"hi\"\"\"");
  CHECK(csv_text("\"") == "\"\"\"\"");
  CHECK(csv_text("one\ntwo") == "\"one\ntwo\"");
  CHECK(csv_text("one\rtwo") == "\"one\rtwo\"");
  CHECK(csv_line({"a", "b,c", "-1.5", ""}) == "a,\"b,c\",-1.5,\n");
}

TEST_CASE("a table of csv_line reads back cell for cell with an RFC 4180 reader") {
  std::string text = csv_line({"run", "iae_x"});
  for (std::size_t i = 0; i < labels.size(); ++i) text += csv_line({labels[i], std::to_string(i)});
  const auto records = csv_records(text);
  REQUIRE(records.size() == labels.size() + 1);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    INFO(labels[i]);
    REQUIRE(records[i + 1].size() == 2);
    CHECK(records[i + 1][0] == labels[i]);
    CHECK(records[i + 1][1] == std::to_string(i));
  }
}

TEST_CASE("labels with commas and quotes read back as written with Python's csv module and pandas") {
  const auto dir = scratch_path("csv-text");
  std::filesystem::create_directories(dir);
  {
    std::ofstream table(dir / "table.csv", std::ios::binary);
    table << csv_line({"run", "iae_x"});
    for (std::size_t i = 0; i < labels.size(); ++i) table << csv_line({labels[i], std::to_string(0.25 * double(i))});
  }
  // Both readers' labels and numbers, as JSON (pandas keeps "" as "" with keep_default_na=False).
  {
    std::ofstream script(dir / "read.py");
    script << "import csv, json, sys\n"
              "import pandas\n"
              "path = sys.argv[1]\n"
              "with open(path, newline='') as f:\n"
              "    rows = list(csv.DictReader(f))\n"
              "frame = pandas.read_csv(path, dtype={'run': str}, keep_default_na=False)\n"
              "json.dump({'csv': [r['run'] for r in rows], 'csv_numbers': [float(r['iae_x']) for r in rows],\n"
              "           'pandas': list(frame['run']), 'pandas_numbers': [float(v) for v in frame['iae_x']]},\n"
              "          open(sys.argv[2], 'w'))\n";
  }
  const CliResult read = run_command("/usr/bin/python3 " + (dir / "read.py").string() + " " + (dir / "table.csv").string() +
                                     " " + (dir / "read.json").string());
  INFO(read.output);
  REQUIRE(read.status == 0);
  const JsonValue got = read_json_file((dir / "read.json").string());
  for (const char* reader : {"csv", "pandas"}) {
    INFO(reader);
    const auto& items = got.find(reader)->items();
    const auto& numbers = got.find(std::string(reader) + "_numbers")->items();
    REQUIRE(items.size() == labels.size());
    REQUIRE(numbers.size() == labels.size());
    for (std::size_t i = 0; i < labels.size(); ++i) {
      CHECK(items[i].string() == labels[i]);
      CHECK(numbers[i].number() == 0.25 * double(i));
    }
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("csv_cells reads back every cell csv_line wrote", "[csv]") {
  const std::vector<std::string> cells{"plain", "a, b", "say \"hi\"", "", "\"", "x,\"y\",z", "1e-3"};
  std::string line = usv::csv_line(cells);
  line.pop_back();  // the '\n'
  CHECK(usv::csv_cells(line) == cells);
  CHECK(usv::csv_cells("a,b\r") == std::vector<std::string>{"a", "b"});  // a line a Windows editor ended
  CHECK(usv::csv_cells("") == std::vector<std::string>{""});
}
