#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "tests/studies/cli_test_support.hpp"

using namespace usv::testing;
namespace fs = std::filesystem;

namespace {

const std::string config_path = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini";

std::vector<std::string> split_csv_simple(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  for (char c : line + ",") {
    if (c == ',') {
      cells.push_back(cell);
      cell.clear();
    } else {
      cell += c;
    }
  }
  return cells;
}

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  double get(std::size_t row, const std::string& column) const {
    const auto it = std::find(header.begin(), header.end(), column);
    REQUIRE(it != header.end());
    return std::stod(rows.at(row).at(static_cast<std::size_t>(it - header.begin())));
  }
};

Table read_csv(const fs::path& path) {
  Table t;
  std::istringstream in(read_text(path));
  std::string line;
  std::getline(in, line);
  t.header = split_csv_simple(line);
  while (std::getline(in, line)) t.rows.push_back(split_csv_simple(line));
  return t;
}

}  // namespace

TEST_CASE("compare reproduces Table 2's PT-NTSMC IAE and matches a standalone run of each controller") {
  const auto out = scratch_path("compare-5.1");
  const auto r = run_cli("compare --no-figures --config " + config_path + " --controllers pt-ntsmc,ai-ftsmc --quiet --out " +
                         out.string());
  REQUIRE(r.status == 0);
  const Table t = read_csv(out / "metrics.csv");
  REQUIRE(t.rows.size() == 2);
  CHECK(t.rows[0][0] == "pt-ntsmc");
  CHECK(t.rows[1][0] == "ai-ftsmc");
  // Table 2 of the paper: 0.4090 0.6701 0.2006 (the length is not stated; IAE barely depends on it).
  CHECK(t.get(0, "iae_x") == Approx(0.4090).epsilon(0.02));
  CHECK(t.get(0, "iae_y") == Approx(0.6701).epsilon(0.02));
  CHECK(t.get(0, "iae_psi") == Approx(0.2006).epsilon(0.02));
  CHECK(t.get(0, "convergence_time_overall") < t.get(0, "predefined_time"));

  // The same scenario as `usvtrack run` with that controller: identical numbers.
  const auto single = scratch_path("compare-5.1-single");
  REQUIRE(run_cli("run --config " + config_path + " --controller ai-ftsmc --out " + single.string()).status == 0);
  const std::string summary = read_text(single / "summary.json");
  const std::string compared = read_text(out / "ai-ftsmc" / "summary.json");
  auto metrics_of = [](const std::string& json) { return json.substr(json.find("\"metrics\""), 400); };
  CHECK(metrics_of(summary) == metrics_of(compared));

  const std::string table = read_text(out / "table.md");
  CHECK_THAT(table, Catch::Contains("| PT-NTSMC | 0.408") && Catch::Contains("| AI-FTSMC |") &&
                        Catch::Contains("IAE_psi (rad s)") && Catch::Contains("within T"));
}

TEST_CASE("peak |tau| and the chattering index are those of the applied tau on the output grid") {
  const auto out = scratch_path("compare-effort");
  REQUIRE(run_cli("compare --no-figures --config " + config_path +
                  " --controllers pt-ntsmc --set simulation.duration=3 --quiet --out " + out.string())
              .status == 0);
  const Table series = read_csv(out / "pt-ntsmc" / "timeseries.csv");
  const Table metrics = read_csv(out / "metrics.csv");
  const char* axes[3] = {"X", "Y", "N"};
  for (const char* axis : axes) {
    const std::string column = std::string("tau_") + axis;
    double peak = 0.0, variation = 0.0;
    for (std::size_t k = 0; k < series.rows.size(); ++k) {
      const double tau = series.get(k, column);
      peak = std::max(peak, std::abs(tau));
      if (k > 0) variation += std::abs(tau - series.get(k - 1, column));
    }
    CHECK(metrics.get(0, std::string("peak_tau_") + axis) == Approx(peak).epsilon(1e-12));
    CHECK(metrics.get(0, std::string("chattering_index_") + axis) == Approx(variation / 3.0).epsilon(1e-9));
  }
}

TEST_CASE("compare refuses an unknown or repeated controller before it writes anything") {
  const auto out = scratch_path("compare-bad");
  const auto r = run_cli("compare --no-figures --config " + config_path + " --controllers pt-ntsmc,no-such --out " + out.string());
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("no-such") && Catch::Contains("pt-ntsmc"));
  CHECK_FALSE(fs::exists(out / "metrics.csv"));
  const auto twice = run_cli("compare --no-figures --config " + config_path + " --controllers pt-ntsmc,pt-ntsmc --out " +
                             out.string());
  CHECK(twice.status == 2);
  CHECK_THAT(twice.output, Catch::Contains("twice"));
}
