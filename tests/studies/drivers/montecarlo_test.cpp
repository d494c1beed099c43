#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>

#include "usvtrack/studies/drivers/montecarlo.hpp"
#include "usvtrack/studies/execution/progress.hpp"
#include "tests/studies/cli_test_support.hpp"

using namespace usv;
using namespace usv::testing;
namespace fs = std::filesystem;

TEST_CASE("the progress line shows done/total, failures, elapsed and the remaining time at the mean rate") {
  const std::string line = ProgressLine::format("sweep", 25, 100, 2, 10.0);
  CHECK_THAT(line, Catch::Contains("25/100 done") && Catch::Contains("2 failed") && Catch::Contains("10.0 s elapsed") &&
                       Catch::Contains("~30.0 s left"));
  CHECK_THAT(ProgressLine::format("sweep", 100, 100, 0, 4.0), !Catch::Contains("left"));
}

TEST_CASE("montecarlo on a disturbance without a seed names the option that fixes it") {
  const auto out = scratch_path("montecarlo-no-seed");
  const auto r = run_cli(std::string("montecarlo --no-figures --config ") + USVTRACK_SOURCE_DIR +
                         "/configs/paper-5.1.ini --controller pt-ntsmc --seeds 3 --out " + out.string());
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("sinusoid.seed") && Catch::Contains("--seed-key"));
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("montecarlo runs one realization per seed and summarizes every metric with its 95% interval") {
  const auto out = scratch_path("montecarlo-waves");
  const auto r = run_cli(std::string("montecarlo --no-figures --config ") + USVTRACK_SOURCE_DIR +
                         "/configs/paper-5.2.ini --controller adaptive-pt-ntsmc --seeds 4 --first-seed 11"
                         " --set simulation.duration=1 --set output.timeseries=false --quiet --out " +
                         out.string());
  REQUIRE(r.status == 0);
  const std::string runs = read_text(out / "runs.csv");
  CHECK_THAT(runs, Catch::StartsWith("index,waves.seed,controller,status,reason,"));
  CHECK_THAT(runs, Catch::Contains("\n0,11,") && Catch::Contains("\n3,14,"));
  const CsvTable stats = read_csv_table(out / "statistics.csv");
  REQUIRE(stats.header.size() == 21);
  CHECK(stats.header[0] == "metric");
  auto row_of = [&](const std::string& metric) {
    for (std::size_t i = 0; i < stats.rows.size(); ++i)
      if (stats.rows[i][0] == metric) return i;
    FAIL("no row " << metric);
    return std::size_t{0};
  };
  // Different realizations give different loads: the spread of IAE is not zero, and the interval
  // of the mean holds the mean.
  const std::size_t iae = row_of("iae_x");
  CHECK(stats.cell(iae, "kind") == "value");
  CHECK(stats.number(iae, "n") == 4);
  CHECK(stats.number(iae, "std") > 0.0);
  CHECK(stats.number(iae, "mean_low") < stats.number(iae, "mean"));
  CHECK(stats.number(iae, "mean") < stats.number(iae, "mean_high"));
  // IAE is non-negative: its interval is the bootstrap's, inside the values' range.
  CHECK_THAT(stats.cell(iae, "interval_method"), Catch::Matches("bca|percentile"));
  CHECK(stats.number(iae, "resamples") == 2000);
  CHECK(stats.number(iae, "mean_low") >= stats.number(iae, "min"));
  CHECK(stats.number(iae, "mean_high") <= stats.number(iae, "max"));
  // 1 s is shorter than T = 3 s: no DOF settles, and the settled fraction says so with its interval.
  const std::size_t x = row_of("settling_time_x");
  CHECK(stats.cell(x, "kind") == "settling_time");
  CHECK(stats.number(x, "runs") == 4);
  CHECK(stats.number(x, "n") == 0);
  CHECK(stats.number(x, "fraction") == 0.0);
  CHECK(stats.number(x, "fraction_high") == Approx(3.8415 / (4 + 3.8415)).epsilon(1e-3));
  CHECK(stats.cell(x, "mean").empty());
  CHECK(stats.cell(x, "interval_method").empty());  // no settled run: no mean, no interval
  // Columns that are the same in every run are listed in statistics.md, not as rows.
  for (const auto& row : stats.rows) CHECK(row[0] != "duration");
  CHECK_THAT(read_text(out / "statistics.md"), Catch::Contains("The same in every completed run: duration = 1"));
}

TEST_CASE("a Monte Carlo study of 10 s paper-5.2 runs reports the heading as not settled, never a time at the run's end") {
  // Under waves the heading error rides at the band's edge; as written before the settling hold,
  // 10 s runs reported it settled about 0.2 s before their end.
  const auto out = scratch_path("montecarlo-censored");
  const auto r = run_cli(std::string("montecarlo --no-figures --config ") + USVTRACK_SOURCE_DIR +
                         "/configs/paper-5.2.ini --seeds 4 --set simulation.duration=10 --quiet --out " + out.string());
  REQUIRE(r.status == 0);
  const CsvTable runs = read_csv_table(out / "runs.csv");
  REQUIRE(runs.rows.size() == 4);
  for (std::size_t i = 0; i < runs.rows.size(); ++i) {
    CHECK(runs.cell(i, "censored_psi") == "1");
    CHECK(runs.cell(i, "convergence_time_psi").empty());
    CHECK(runs.number(i, "tolerance_crossings_psi") > 10);
    CHECK(runs.number(i, "sup_abs_error_after_T_psi") > 1e-3);  // the honest figure: above the band
    CHECK(runs.cell(i, "converged_within_T") == "0");
    CHECK(runs.number(i, "convergence_time_x") < 3.0);  // x settles before T and stays
  }
  const std::string md = read_text(out / "statistics.md");
  CHECK_THAT(md, Catch::Contains("| psi | 0 of 4 (0.0%) |") && Catch::Contains("| x | 4 of 4 (100.0%) |"));
}

TEST_CASE("montecarlo writes the realizations' time series only when asked for them") {
  const std::string base = std::string("montecarlo --no-figures --config ") + USVTRACK_SOURCE_DIR +
                           "/configs/paper-5.2.ini --seeds 2 --set simulation.duration=0.2 --quiet --out ";
  const auto summaries_only = scratch_path("montecarlo-no-series");
  REQUIRE(run_cli(base + summaries_only.string()).status == 0);
  for (const char* run : {"0", "1"}) {
    CHECK(fs::exists(summaries_only / "runs" / run / "summary.json"));
    CHECK_FALSE(fs::exists(summaries_only / "runs" / run / "timeseries.csv"));
  }
  const auto with_series = scratch_path("montecarlo-series");
  REQUIRE(run_cli(base + with_series.string() + " --set output.timeseries=true").status == 0);
  for (const char* run : {"0", "1"}) CHECK(fs::exists(with_series / "runs" / run / "timeseries.csv"));
  // Writing the series does not change a metric.
  CHECK(read_text(summaries_only / "runs.csv") == read_text(with_series / "runs.csv"));
}

TEST_CASE("each statistics row's interval stays inside its metric's range and names its method") {
  // A saturated fraction above 0 in one run of 40: Student's t ran below 0 for it.
  MetricSamples samples;
  for (int i = 0; i < 40; ++i) {
    StudyRunResult r;
    r.status = RunStatus::completed;
    r.t_final = 10.0;
    r.metrics.saturated_fraction = {i == 7 ? 0.02 : 0.0, 0.0, i % 2 ? 0.5 : 0.25};
    r.metrics.iae = Vec3(1.0 + i, 2.0, 3.0);
    r.metrics.converged_within_T = i % 4 == 0;
    r.metrics.convergence_time = {std::optional<double>(1.0 + 0.1 * i), std::nullopt, std::nullopt};
    samples.add(r);
  }
  CsvTable stats;
  auto records = csv_records(statistics_csv(samples));
  stats.header = records.front();
  stats.rows.assign(records.begin() + 1, records.end());
  auto row_of = [&](const std::string& metric) {
    for (std::size_t i = 0; i < stats.rows.size(); ++i)
      if (stats.rows[i][0] == metric) return i;
    FAIL("no row " << metric);
    return std::size_t{0};
  };
  const std::size_t sat = row_of("saturated_fraction_X");
  CHECK(stats.cell(sat, "interval_method") == "bca");
  CHECK(stats.number(sat, "mean_low") >= 0.0);
  CHECK(stats.number(sat, "mean_high") <= 0.02);
  const std::size_t half = row_of("saturated_fraction_N");
  CHECK(stats.number(half, "mean_low") >= 0.25);
  CHECK(stats.number(half, "mean_high") <= 0.5);
  CHECK(stats.cell(row_of("iae_x"), "interval_method") == "bca");
  CHECK(stats.cell(row_of("converged_within_T"), "interval_method") == "wilson");
  CHECK(stats.cell(row_of("converged_within_T"), "resamples").empty());
  const std::size_t settle = row_of("settling_time_x");
  CHECK(stats.cell(settle, "interval_method") == "bca");  // the settled runs' mean; the fraction is Wilson's
  CHECK(stats.number(settle, "mean_low") >= 1.0);
  // The same samples give the same table: each row's resamples are seeded.
  CHECK(statistics_csv(samples) == statistics_csv(samples));
  const std::string md = statistics_markdown(samples);
  CHECK_THAT(md, Catch::Contains("BCa bootstrap (2000 resamples, seed 1"));
  CHECK_THAT(md, Catch::Contains("| saturated_fraction_X | 40 |"));
}
