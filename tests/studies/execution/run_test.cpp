// One run's outcome: a run that measured nothing is never reported completed.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <filesystem>
#include <string>
#include <vector>

#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "tests/studies/cli_test_support.hpp"

using namespace usv;
namespace fs = std::filesystem;

namespace {
const std::string paper51 = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini";
}  // namespace

TEST_CASE("the metrics that are not finite numbers are named by column, and finite metrics name none") {
  RunMetrics m;
  m.duration = 1.0;
  CHECK(non_finite_metrics(m).empty());
  m.iae[1] = std::numeric_limits<double>::quiet_NaN();
  m.sup_abs_error_after_T[0] = std::numeric_limits<double>::infinity();
  m.convergence_time[2] = std::nullopt;  // censored: no value, not a bad one
  CHECK(non_finite_metrics(m) == "iae_y, sup_abs_error_after_T_x");
}

TEST_CASE("a run the solver fails at its first step keeps its integrals at their start, and names its failure") {
  // A gain of 1e300 makes the first Newton matrix non-finite: CVODE fails with h = 0, where its
  // interpolation of the integrals is 0/0.
  const Scenario scenario(load_scenario_values(paper51, {"controller.name=ftsmc", "ftsmc.xi1=1e300",
                                                         "simulation.duration=0.5", "output.timeseries=false"}));
  const RunRecord record = execute_run(scenario);
  CHECK(record.status == RunStatus::failed);
  CHECK_FALSE(record.failure_reason.empty());
  CHECK(record.simulation.t_final == 0.0);
  CHECK(non_finite_metrics(record.metrics).empty());
  CHECK(record.metrics.iae == Vec3::Zero());
  CHECK(record.metrics.itae == Vec3::Zero());
}

TEST_CASE("a run reports how much of it each anti-windup scheme in use acted and the largest correction it made") {
  const std::string paper52 = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.2.ini";
  auto run = [&](std::vector<std::string> overrides, bool series) {
    overrides.push_back("simulation.duration=4");
    overrides.push_back(std::string("output.timeseries=") + (series ? "true" : "false"));
    const Scenario scenario(load_scenario_values(paper52, overrides));
    const fs::path dir = usv::testing::scratch_path("anti-windup-activity");
    fs::remove_all(dir);
    fs::create_directories(dir);
    return execute_run(scenario, series ? dir.string() : "").metrics;
  };
  // Eq. (60)'s tanh withholds force at any command, so back-calculation acts at every sample; with a
  // hard clip it acts only while an axis is clipped, as conditional integration does with either.
  const RunMetrics back = run({"controller.name=ftsmc", "ftsmc.anti_windup=back_calculation"}, false);
  REQUIRE(back.anti_windup_active_fraction);
  CHECK(*back.anti_windup_active_fraction == 1.0);
  REQUIRE(back.anti_windup_largest_correction);
  CHECK(*back.anti_windup_largest_correction > 0.0);
  CHECK_FALSE(back.estimate_freeze_active_fraction);
  for (const char* partial : {"ftsmc.anti_windup=back_calculation saturation.model=clip", "ftsmc.anti_windup=conditional"}) {
    INFO(partial);
    std::vector<std::string> overrides{"controller.name=ftsmc"};
    const std::string text = partial;
    for (std::size_t a = 0, b; a < text.size(); a = b + 1) {
      b = text.find(' ', a);
      if (b == std::string::npos) b = text.size();
      overrides.push_back(text.substr(a, b - a));
    }
    const RunMetrics m = run(overrides, false);
    REQUIRE(m.anti_windup_active_fraction);
    CHECK(*m.anti_windup_active_fraction > 0.0);
    CHECK(*m.anti_windup_active_fraction < 1.0);
    CHECK(*m.anti_windup_largest_correction > 0.0);
  }
  // A larger gain drives the integral back harder.
  const RunMetrics harder = run({"controller.name=ftsmc", "ftsmc.anti_windup=back_calculation", "ftsmc.anti_windup_gain=50"}, false);
  REQUIRE(harder.anti_windup_largest_correction);
  CHECK(*harder.anti_windup_largest_correction > *back.anti_windup_largest_correction);
  // The time series path (every signal written) measures the same.
  const RunMetrics written = run({"controller.name=ftsmc", "ftsmc.anti_windup=back_calculation"}, true);
  CHECK(written.anti_windup_active_fraction == back.anti_windup_active_fraction);
  CHECK(written.anti_windup_largest_correction == back.anti_windup_largest_correction);
  // As written there is nothing to report; the freeze of an estimate is reported apart.
  const RunMetrics none = run({"controller.name=ftsmc"}, false);
  CHECK_FALSE(none.anti_windup_active_fraction);
  CHECK_FALSE(none.anti_windup_largest_correction);
  const RunMetrics frozen =
      run({"controller.name=adaptive-pt-ntsmc", "adaptive-pt-ntsmc.adaptation_when_saturated=freeze"}, false);
  CHECK_FALSE(frozen.anti_windup_active_fraction);
  REQUIRE(frozen.estimate_freeze_active_fraction);
  CHECK(*frozen.estimate_freeze_active_fraction > 0.0);
  CHECK(*frozen.estimate_freeze_largest_correction > 0.0);
}
