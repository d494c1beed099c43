#include <catch2/catch.hpp>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "tests/studies/cli_test_support.hpp"

using namespace usv::testing;
namespace fs = std::filesystem;

namespace {

const std::string config = std::string("--config ") + USVTRACK_SOURCE_DIR + "/configs/paper-5.1.ini";
// A cheap scenario: 0.3 s of simulation, no time series.
const std::string cheap = " --set simulation.duration=0.3 --set output.timeseries=false --quiet";

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace

TEST_CASE("a sweep of 100 runs writes the same runs.csv with two workers as with one") {
  const auto serial = scratch_path("sweep-100-serial"), parallel = scratch_path("sweep-100-parallel");
  const std::string grids =
      " --grid pt-ntsmc.predefined_time=1,1.2,1.4,1.6,1.8,2,2.2,2.4,2.6,2.8"
      " --grid 'initial.eta=-1,-2,-pi/6;-0.5,-6,pi/6;1,-2.5,-2*pi/3;-1.5,-5,pi/3;1.5,-5.5,pi/4;"
      "0,-3,0;-2,-2,0.3;2,-4,-0.3;0.5,-5,1;-0.5,-2.5,-1'";
  const auto a = run_cli("sweep --no-figures " + config + " --controller pt-ntsmc" + grids + cheap + " --jobs 1 --out " +
                         serial.string());
  REQUIRE(a.status == 0);
  const auto b = run_cli("sweep --no-figures " + config + " --controller pt-ntsmc" + grids + cheap + " --jobs 2 --out " +
                         parallel.string());
  REQUIRE(b.status == 0);
  const std::string csv = read_text(serial / "runs.csv");
  CHECK(csv == read_text(parallel / "runs.csv"));
  const auto lines = lines_of(csv);
  REQUIRE(lines.size() == 101);  // header and one row per run
  // A 3-vector is three columns of numbers ("-pi/6" evaluated), so that the table loads anywhere.
  CHECK_THAT(lines[0], Catch::StartsWith("index,pt-ntsmc.predefined_time,initial.eta.x,initial.eta.y,initial.eta.psi,"
                                         "controller,status,reason"));
  // Rows are in run order, the last grid varying fastest.
  CHECK_THAT(lines[1], Catch::StartsWith("0,1,-1,-2,-0.5235987755982988,pt-ntsmc,completed"));
  CHECK_THAT(lines[2], Catch::StartsWith("1,1,-0.5,-6,0.5235987755982988,"));
  CHECK_THAT(lines[11], Catch::StartsWith("10,1.2,-1,-2,-0.5235987755982988,"));
  // Timings live apart: one row per run in timings.csv, no wall time in runs.csv.
  CHECK(lines_of(read_text(parallel / "timings.csv")).size() == 101);
  CHECK_THAT(lines[0], !Catch::Contains("wall"));
  CHECK(fs::exists(parallel / "runs" / "99" / "summary.json"));  // folders numbered 00-99
  CHECK(fs::exists(parallel / "study.json"));
}

TEST_CASE("a run that fails inside a sweep is recorded with its reason and the other runs still run") {
  const auto out = scratch_path("sweep-failure");
  // T = 0.05 s has no solution of eq. (41) (the scenario cannot be built); one solver step per
  // output interval makes CVODE give up (a solver failure).
  const auto r = run_cli("sweep --no-figures " + config +
                         " --controller pt-ntsmc --grid pt-ntsmc.predefined_time=0.05,1 --grid solver.max_steps=1,100000" +
                         cheap + " --jobs 2 --out " + out.string());
  CHECK(r.status == 1);
  CHECK_THAT(r.output, Catch::Contains("3 of 4 runs failed"));
  const auto lines = lines_of(read_text(out / "runs.csv"));
  REQUIRE(lines.size() == 5);
  CHECK_THAT(lines[1], Catch::StartsWith("0,0.05,1,pt-ntsmc,failed,") && Catch::Contains("eq. (41)"));
  CHECK_THAT(lines[2], Catch::StartsWith("1,0.05,100000,pt-ntsmc,failed,") && Catch::Contains("eq. (41)"));
  // CVODE's message has a comma: the reason is quoted (RFC 4180).
  CHECK_THAT(lines[3], Catch::StartsWith("2,1,1,pt-ntsmc,failed,\"CV_TOO_MUCH_WORK"));
  const CsvTable table = read_csv_table(out / "runs.csv");
  REQUIRE(table.rows.size() == 4);
  CHECK(table.rows[2].size() == table.header.size());
  CHECK_THAT(table.cell(2, "reason"), Catch::StartsWith("CV_TOO_MUCH_WORK") && Catch::Contains(", mxstep steps"));
  // 0.3 s is shorter than T = 1 s: completed, not converged, and whether it converges within T
  // cannot be told from it (an empty cell).
  CHECK_THAT(lines[4], Catch::StartsWith("3,1,100000,pt-ntsmc,completed,,"));
  const auto header = split_cells(lines[0]), row = split_cells(lines[4]);
  REQUIRE(header.size() == row.size());
  auto cell = [&](const std::string& column) {
    const auto it = std::find(header.begin(), header.end(), column);
    REQUIRE(it != header.end());
    return row[static_cast<std::size_t>(it - header.begin())];
  };
  CHECK(cell("converged") == "0");
  CHECK(cell("converged_within_T") == "");
  CHECK(cell("censored_x") == "1");
  CHECK(cell("convergence_time_x") == "");
}

TEST_CASE("a sweep refuses a bad grid before it writes anything") {
  const auto out = scratch_path("sweep-bad-grid");
  const auto r = run_cli("sweep --no-figures " + config + " --grid pt-ntsmc.alpha=1.2,3 --out " + out.string());
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("pt-ntsmc.alpha") && Catch::Contains("1 < value < 2"));
  CHECK_FALSE(fs::exists(out));
  const auto help = run_cli("sweep --help");
  CHECK(help.status == 0);
  CHECK_THAT(help.output, Catch::Contains("separated by ';'") && Catch::Contains("initial.eta"));
}

TEST_CASE("the progress line goes to stderr only when asked for outside a terminal") {
  const auto quiet = scratch_path("sweep-progress-quiet"), loud = scratch_path("sweep-progress-forced");
  const std::string base = "sweep --no-figures " + config +
                           " --grid pt-ntsmc.predefined_time=1,2,3 --set simulation.duration=0.3"
                           " --set output.timeseries=false --jobs 2 --out ";
  // Not a terminal here (a pipe): silent by default.
  const auto a = run_cli(base + quiet.string());
  CHECK(a.status == 0);
  CHECK_THAT(a.output, !Catch::Contains("done"));
  const auto b = run_cli(base + loud.string() + " --progress");
  CHECK(b.status == 0);
  CHECK_THAT(b.output, Catch::Contains("sweep: 3/3 done, 0 failed") && Catch::Contains("s elapsed"));
}
