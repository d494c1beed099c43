// Scenarios from config files and overrides: explicit keys that would do nothing are refused.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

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

TEST_CASE("anti-windup keys act only where the actuators can withhold force: limits, or a lag for back-calculation") {
  for (const std::string c : {"ftsmc", "ai-ftsmc"}) {
    INFO(c);
    const std::string name = "controller.name=" + c;
    // Section 5.1 has neither saturation nor a thruster lag: the depth of saturation and the deficit are zero.
    const auto conditional = unused(paper51, {name, c + ".anti_windup=conditional"}, c + ".anti_windup");
    REQUIRE(conditional);
    CHECK_THAT(*conditional, Catch::Contains("saturation.enabled = true") &&
                                 Catch::Contains("saturation.enabled = 'false'") &&
                                 Catch::Contains("actuator.time_constant other than 0"));
    CHECK(unused(paper51, {name, c + ".anti_windup=back_calculation"}, c + ".anti_windup"));
    CHECK(unused(paper51, {name}, c + ".anti_windup"));  // none is a choice only where another scheme acts
    CHECK_FALSE(unused(paper51, {name, c + ".anti_windup=clamp", c + ".integral_limit=1,1,1"}, c + ".anti_windup"));
    CHECK_FALSE(unused(paper51, {name, c + ".anti_windup=conditional", "saturation.enabled=true"}, c + ".anti_windup"));
    // A lag without limits: back-calculation has a deficit to act on, conditional integration none.
    CHECK_FALSE(unused(paper51, {name, c + ".anti_windup=back_calculation", "actuator.time_constant=0.1"},
                       c + ".anti_windup"));
    CHECK(unused(paper51, {name, c + ".anti_windup=conditional", "actuator.time_constant=0.1"}, c + ".anti_windup"));
    // The gain acts through the scheme, and so needs what the scheme needs.
    const auto gain = unused(paper51, {name, c + ".anti_windup=back_calculation"}, c + ".anti_windup_gain");
    REQUIRE(gain);
    CHECK_THAT(*gain, Catch::Contains("acts through " + c + ".anti_windup = 'back_calculation'"));
    CHECK_FALSE(unused(paper51, {name, c + ".anti_windup=back_calculation", "saturation.enabled=on"},
                       c + ".anti_windup_gain"));
    // The threshold and band shape the depth of saturation: conditional integration (or the freeze) only.
    CHECK(unused(paper52, {name}, c + ".saturation_threshold"));
    CHECK(unused(paper52, {name, c + ".anti_windup=back_calculation"}, c + ".saturation_band"));
    CHECK_FALSE(unused(paper52, {name, c + ".anti_windup=conditional"}, c + ".saturation_band"));
    CHECK(unused(paper51, {name, c + ".anti_windup=conditional"}, c + ".saturation_threshold"));
  }
  // The adaptive estimates: the freeze needs limits, and an estimate that adapts (varsigma > 0).
  CHECK(unused(paper51, {"controller.name=adaptive-pt-ntsmc"}, "adaptive-pt-ntsmc.adaptation_when_saturated"));
  CHECK_FALSE(unused(paper52, {}, "adaptive-pt-ntsmc.adaptation_when_saturated"));
  CHECK(unused(paper52, {"adaptive-pt-ntsmc.varsigma=0"}, "adaptive-pt-ntsmc.adaptation_when_saturated"));
  CHECK(unused(paper52, {"adaptive-pt-ntsmc.varsigma=0.0", "adaptive-pt-ntsmc.adaptation_when_saturated=freeze"},
               "adaptive-pt-ntsmc.saturation_threshold"));
  CHECK_FALSE(unused(paper52, {"adaptive-pt-ntsmc.adaptation_when_saturated=freeze"},
                     "adaptive-pt-ntsmc.saturation_threshold"));
  CHECK(unused(paper51, {"controller.name=ai-ftsmc", "ai-ftsmc.adaptation_when_saturated=freeze"},
               "ai-ftsmc.saturation_band"));
}

TEST_CASE("keys whose term is switched off by another value act on nothing, also through a chain of keys") {
  CHECK(unused(paper51, {"controller.name=ftsmc", "ftsmc.beta=0"}, "ftsmc.switching"));    // no switching term
  CHECK(unused(paper51, {"controller.name=ftsmc", "ftsmc.beta=0"}, "ftsmc.boundary_layer"));  // through switching
  CHECK_FALSE(unused(paper51, {"controller.name=ftsmc"}, "ftsmc.boundary_layer"));
  CHECK(unused(paper51, {"sinusoid.amplitude=0"}, "sinusoid.frequency"));
  CHECK_FALSE(unused(paper51, {"sinusoid.amplitude=0"}, "sinusoid.yaw_rate"));
  CHECK(unused(paper51, {"reference.a2=0"}, "reference.w2"));
  CHECK(unused(paper51, {"reference.type=circle", "reference.a2=1"}, "reference.w2"));  // another type still wins
  CHECK(unused(paper52, {"waves.crest=long"}, "waves.directions"));
  CHECK(unused(paper52, {"waves.crest=long"}, "waves.direction_selection"));
  CHECK_FALSE(unused(paper52, {"waves.crest=long"}, "waves.main_direction"));
  CHECK(unused(paper52, {"waves.loads=drift"}, "waves.breadth"));
  CHECK(unused(paper52, {"waves.loads=drift"}, "waves.kernel_precision"));
  CHECK_FALSE(unused(paper52, {"waves.loads=drift"}, "waves.length"));
  CHECK(unused(paper52, {"waves.file=/dev/null", "waves.spectrum=jonswap"}, "waves.peak_enhancement"));
  CHECK(unused(paper51, {"solver.nonlinear_solver=fixed_point", "solver.method=rk4"}, "solver.anderson_depth"));
  CHECK_FALSE(unused(paper51, {"solver.nonlinear_solver=fixed_point"}, "solver.anderson_depth"));
  CHECK(unused(paper52, {}, "actuator.rate_limit"));
  CHECK(unused(paper52, {"actuator.time_constant=0.0"}, "actuator.rate_limit"));  // 0.0 is the real 0
  CHECK_FALSE(unused(paper52, {"actuator.time_constant=0.05"}, "actuator.rate_limit"));
}

TEST_CASE("a key's conditions may name another section's key and properties of the run, which expand to keys") {
  std::vector<ParameterSpec> specs{bool_param("power.on", "false", "power"),
                                   real_param("power.level", "0", "level"),
                                   choice_param("gear.mode", "a", {"a", "b"}, "mode"),
                                   real_param("gear.ratio", "1", "ratio")};
  used_when(specs[3], {{when("mode", {"b"}), property("@powered")}});
  const RunPropertyDefinitions properties{
      {"@powered", {{when("power.on", {"true"})}, {unless("power.level", {"0"})}}}};
  resolve_conditions(specs, properties);
  // mode = b and (on, or level != 0): two clauses, each with the section's key made full.
  REQUIRE(specs[3].used_when.size() == 2);
  CHECK(specs[3].used_when[0].size() == 2);
  CHECK(specs[3].used_when[0][0].key == "gear.mode");
  CHECK(specs[3].used_when[0][1].key == "power.on");
  CHECK(specs[3].used_when[1][1].key == "power.level");
  CHECK(specs[3].used_when[1][1].negated);
  ParameterSchema schema;
  schema.add_all(specs);
  auto values = [&](std::map<std::string, std::string> given) { return ParameterValues::resolve(schema, given); };
  CHECK(why_unused(schema, values({{"gear.mode", "b"}}), "gear.ratio"));
  CHECK_FALSE(why_unused(schema, values({{"gear.mode", "b"}, {"power.on", "yes"}}), "gear.ratio"));
  CHECK_FALSE(why_unused(schema, values({{"gear.mode", "b"}, {"power.level", "0.5"}}), "gear.ratio"));
  CHECK(why_unused(schema, values({{"gear.mode", "b"}, {"power.level", "0e3"}}), "gear.ratio"));
  CHECK(why_unused(schema, values({{"gear.mode", "a"}, {"power.on", "true"}}), "gear.ratio"));
  // A condition on no key, or on no property, is a declaration error.
  std::vector<ParameterSpec> bad{real_param("gear.ratio", "1", "ratio")};
  used_when(bad[0], "nothing", {"x"});
  CHECK_THROWS_AS(resolve_conditions(bad, properties), std::logic_error);
  used_when(bad[0], {{property("@unknown")}});
  CHECK_THROWS_AS(resolve_conditions(bad, properties), std::logic_error);
}

TEST_CASE("compare refuses an anti-windup variant without saturation, and a config file may hold such keys") {
  const auto out = scratch_path("anti-windup-keys");
  const auto variant = run_cli("compare --no-figures --quiet --config " + paper51 +
                               " --controllers 'ftsmc,ftsmc[anti_windup=conditional]' --out " + (out / "cmp").string());
  CHECK(variant.status == 2);
  CHECK_THAT(variant.output, Catch::Contains("ftsmc.anti_windup") && Catch::Contains("has no effect") &&
                                 Catch::Contains("saturation.enabled = true"));
  CHECK_FALSE(fs::exists(out / "cmp"));
  const auto gain = run_cli("run --config " + paper51 + " --controller ai-ftsmc --set ai-ftsmc.anti_windup=clamp "
                            "--set ai-ftsmc.integral_limit=1,1,1 --set ai-ftsmc.saturation_threshold=2 --out " +
                            (out / "run").string());
  CHECK(gain.status == 2);
  CHECK_THAT(gain.output, Catch::Contains("ai-ftsmc.saturation_threshold") && Catch::Contains("has no effect"));
  CHECK_FALSE(fs::exists(out / "run"));
  // The same key in a config file: kept, as sections for other settings are.
  fs::create_directories(out);
  const fs::path ini = out / "kept.ini";
  std::ofstream(ini) << "[simulation]\nduration = 0.1\n[output]\ntimeseries = false\n[controller]\nname = ftsmc\n"
                        "[ftsmc]\nanti_windup = conditional\n";
  const auto kept = run_cli("run --config " + ini.string() + " --out " + (out / "kept").string());
  CHECK(kept.status == 0);
}
