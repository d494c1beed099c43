// Scenarios from config files and overrides: explicit keys that would do nothing are refused.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "tests/studies/cli_test_support.hpp"

using namespace usv;
using namespace usv::testing;
namespace fs = std::filesystem;

namespace {
const std::string paper51 = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini";
const std::string paper52 = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.2.ini";

std::optional<std::string> unused(const std::string& config, const std::vector<std::string>& overrides,
                                  const std::string& key) {
  return why_unused(scenario_schema(), load_scenario_values(config, overrides), key);
}
}  // namespace

TEST_CASE("a key of a controller or disturbance the run does not use has no effect, and the reason names both") {
  const auto other_controller = unused(paper52, {}, "pt-ntsmc.rho");  // paper-5.2 runs adaptive-pt-ntsmc
  REQUIRE(other_controller);
  CHECK_THAT(*other_controller, Catch::Contains("[pt-ntsmc]") && Catch::Contains("adaptive-pt-ntsmc"));
  const auto other_disturbance = unused(paper51, {}, "waves.seed");  // paper-5.1 runs the sinusoid
  REQUIRE(other_disturbance);
  CHECK_THAT(*other_disturbance, Catch::Contains("disturbance.type = sinusoid"));
  CHECK_FALSE(unused(paper52, {}, "adaptive-pt-ntsmc.varsigma"));
  CHECK_FALSE(unused(paper52, {}, "waves.seed"));
  CHECK_FALSE(unused(paper52, {}, "simulation.duration"));
}

TEST_CASE("a key that acts only with another value of a key of its section has no effect otherwise") {
  CHECK(unused(paper51, {}, "reference.radius"));  // epicycle
  CHECK_FALSE(unused(paper51, {"reference.type=circle"}, "reference.radius"));
  CHECK(unused(paper51, {}, "saturation.limits"));  // section 5.1 has no saturation
  CHECK_FALSE(unused(paper52, {}, "saturation.limits"));
  CHECK(unused(paper51, {}, "solver.step"));  // bdf
  CHECK(unused(paper51, {"solver.method=rk4"}, "solver.rtol"));
  CHECK(unused(paper51, {}, "solver.erk_pair"));  // bdf
  CHECK_FALSE(unused(paper51, {"solver.method=erk"}, "solver.erk_pair"));
  CHECK_FALSE(unused(paper51, {"solver.method=erk"}, "solver.rtol"));  // erk is adaptive
  CHECK_FALSE(unused(paper51, {"solver.method=erk"}, "solver.quadrature_error_control"));
  CHECK(unused(paper51, {"solver.method=erk"}, "solver.max_order"));  // and explicit: no order or Newton settings
  CHECK(unused(paper51, {"solver.method=erk"}, "solver.nonlinear_solver"));
  CHECK(unused(paper51, {"pt-ntsmc.switching=sign"}, "pt-ntsmc.boundary_layer"));
  CHECK(unused(paper52, {"controller.name=ftsmc"}, "ftsmc.anti_windup_gain"));
  CHECK_FALSE(unused(paper52, {"controller.name=ftsmc", "ftsmc.anti_windup=back_calculation"}, "ftsmc.anti_windup_gain"));
  CHECK(unused(paper52, {"waves.file=/dev/null"}, "waves.seed"));  // a file replaces the generated sea
  CHECK_FALSE(unused(paper52, {"waves.file=/dev/null"}, "waves.loads"));
}

TEST_CASE("run, sweep and montecarlo refuse an explicit key without effect with exit status 2 and write nothing") {
  const auto out = scratch_path("unused-keys");
  const auto sweep = run_cli("sweep --no-figures --config " + paper51 +
                             " --controller pt-ntsmc --grid adaptive-pt-ntsmc.predefined_time=1,2 --out " + out.string());
  CHECK(sweep.status == 2);
  CHECK_THAT(sweep.output, Catch::Contains("--grid") && Catch::Contains("adaptive-pt-ntsmc.predefined_time") &&
                               Catch::Contains("[adaptive-pt-ntsmc]") && Catch::Contains("controller pt-ntsmc"));
  CHECK_FALSE(fs::exists(out));
  const auto run = run_cli("run --config " + paper52 + " --set pt-ntsmc.rho=0.1 --out " + out.string());
  CHECK(run.status == 2);
  CHECK_THAT(run.output, Catch::Contains("--set 'pt-ntsmc.rho=0.1'") && Catch::Contains("has no effect"));
  CHECK_FALSE(fs::exists(out));
  const auto mc = run_cli("montecarlo --no-figures --config " + paper52 + " --seeds 2 --set waves.file=/dev/null --out " + out.string());
  CHECK(mc.status == 2);
  CHECK_THAT(mc.output, Catch::Contains("waves.seed") && Catch::Contains("waves.file"));
  CHECK_FALSE(fs::exists(out));
  const auto variant = run_cli("compare --no-figures --config " + paper52 + " --controllers 'ftsmc[anti_windup_gain=2]' --out " +
                               out.string());
  CHECK(variant.status == 2);
  CHECK_THAT(variant.output, Catch::Contains("ftsmc.anti_windup = back_calculation"));
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("a config file may keep sections the run does not use, and a key acting on one compared run is accepted") {
  const auto out = scratch_path("used-keys");
  // paper-5.2.ini holds [pt-ntsmc], [ftsmc] and [ai-ftsmc] beside the adaptive law it runs.
  const auto file = run_cli("run --config " + paper52 + " --set simulation.duration=0.1 --set output.timeseries=false "
                            "--out " + (out / "run").string());
  CHECK(file.status == 0);
  // ftsmc.beta acts on the FTSMC run of the comparison only: it does something in the study.
  const auto compare = run_cli("compare --no-figures --config " + paper52 + " --controllers ftsmc,ai-ftsmc --set ftsmc.beta=2 "
                               "--set simulation.duration=0.1 --quiet --out " + (out / "compare").string());
  CHECK(compare.status == 0);
}
