// One run's outcome: a run that measured nothing is never reported completed.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/setup/scenario.hpp"

using namespace usv;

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
