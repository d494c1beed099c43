#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>

#include "studies/study/progress.hpp"
#include "studies/study/statistics.hpp"
#include "tests/studies/cli_test_support.hpp"

using namespace usv;
using namespace usv::testing;
namespace fs = std::filesystem;

TEST_CASE("quantiles interpolate linearly between order statistics") {
  const std::vector<double> sorted{1, 2, 3, 4, 5};
  CHECK(quantile(sorted, 0.0) == 1.0);
  CHECK(quantile(sorted, 1.0) == 5.0);
  CHECK(quantile(sorted, 0.5) == 3.0);
  CHECK(quantile(sorted, 0.25) == 2.0);
  CHECK(quantile(sorted, 0.1) == Approx(1.4));  // position 0.4 between 1 and 2
  CHECK(quantile({7.0}, 0.95) == 7.0);
}

TEST_CASE("the sample statistics are the mean, the n - 1 standard deviation and the order statistics") {
  const SampleStatistics s = describe({4, 2, 8, 6});
  CHECK(s.count == 4);
  CHECK(s.mean == Approx(5.0));
  CHECK(s.standard_deviation == Approx(std::sqrt(20.0 / 3.0)));  // squares 1+9+9+1 over n - 1
  CHECK(s.min == 2.0);
  CHECK(s.max == 8.0);
  CHECK(s.median == Approx(5.0));
  CHECK(describe({}).count == 0);
  CHECK(describe({3.0}).standard_deviation == 0.0);
  // A large common offset does not destroy the spread.
  CHECK(describe({1e9 + 1, 1e9 + 3}).standard_deviation == Approx(std::sqrt(2.0)));
}

TEST_CASE("the progress line shows done/total, failures, elapsed and the remaining time at the mean rate") {
  const std::string line = ProgressLine::format("sweep", 25, 100, 2, 10.0);
  CHECK_THAT(line, Catch::Contains("25/100 done") && Catch::Contains("2 failed") && Catch::Contains("10.0 s elapsed") &&
                       Catch::Contains("~30.0 s left"));
  CHECK_THAT(ProgressLine::format("sweep", 100, 100, 0, 4.0), !Catch::Contains("left"));
}

TEST_CASE("montecarlo on a disturbance without a seed names the option that fixes it") {
  const auto out = scratch_path("montecarlo-no-seed");
  const auto r = run_cli(std::string("montecarlo --config ") + USVTRACK_SOURCE_DIR +
                         "/configs/paper-5.1.ini --controller pt-ntsmc --seeds 3 --out " + out.string());
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("sinusoid.seed") && Catch::Contains("--seed-key"));
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("montecarlo runs one realization per seed and summarizes every metric over them") {
  const auto out = scratch_path("montecarlo-waves");
  const auto r = run_cli(std::string("montecarlo --config ") + USVTRACK_SOURCE_DIR +
                         "/configs/paper-5.2.ini --controller adaptive-pt-ntsmc --seeds 4 --first-seed 11"
                         " --set simulation.duration=1 --set output.timeseries=false --quiet --out " +
                         out.string());
  REQUIRE(r.status == 0);
  const std::string runs = read_text(out / "runs.csv");
  CHECK_THAT(runs, Catch::StartsWith("index,waves.seed,controller,status,reason,"));
  CHECK_THAT(runs, Catch::Contains("\n0,11,") && Catch::Contains("\n3,14,"));
  const std::string stats = read_text(out / "statistics.csv");
  CHECK_THAT(stats, Catch::StartsWith("metric,count,mean,std,min,q05,q25,median,q75,q95,max\n"));
  CHECK_THAT(stats, Catch::Contains("\niae_x,4,") && Catch::Contains("\nchattering_index_N,4,"));
  // Different realizations give different loads: the spread of IAE is not zero.
  const auto line = stats.substr(stats.find("\niae_x,4,") + 9);
  const double mean = std::stod(line), std_dev = std::stod(line.substr(line.find(',') + 1));
  CHECK(mean > 0.0);
  CHECK(std_dev > 0.0);
}

TEST_CASE("montecarlo writes the realizations' time series only when asked for them") {
  const std::string base = std::string("montecarlo --config ") + USVTRACK_SOURCE_DIR +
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
