// The scenario's own sections as structs: declared once, read once, and a scenario made from
// structs is the scenario of the same settings written as config text.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "usvtrack/core/controller_registry.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/controllers/pt_ntsmc.hpp"
#include "usvtrack/core/scenario_values.hpp"
#include "usvtrack/models/cybership2.hpp"
#include "usvtrack/models/references.hpp"
#include "usvtrack/models/sinusoidal_disturbance.hpp"
#include "usvtrack/models/thruster_dynamics.hpp"
#include "usvtrack/models/waves/wave_parameters.hpp"
#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/setup/ini.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/setup/scenario_settings.hpp"
#include "tests/support/same_values.hpp"

using namespace usv;

namespace {

const std::string paper51 = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini";
const std::string paper52 = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.2.ini";

template <class P>
void check_defaults_declared(const char* prefix) {
  INFO("the struct of " << prefix);
  CHECK(parameter_texts(P{}, prefix) == parameter_texts(default_parameters<P>(), prefix));
}

// The controllers' sections as the config writes them, for the keys of the controllers a test sets
// no struct for.
void set_controller_sections(ScenarioValues& v, const std::string& config) {
  const auto controllers = ControllerRegistry::instance().names();
  for (const auto& [key, text] : read_ini_file(config).values)
    for (const auto& name : controllers)
      if (key.rfind(name + ".", 0) == 0) v.set(key, text);
}

void check_same_run(const ParameterValues& a, const ParameterValues& b) {
  const RunRecord ra = execute_run(Scenario(a), "", {});
  const RunRecord rb = execute_run(Scenario(b), "", {});
  REQUIRE(ra.status == RunStatus::completed);
  REQUIRE(rb.status == RunStatus::completed);
  CHECK(ra.metrics.iae == rb.metrics.iae);
  CHECK(ra.simulation.y_final == rb.simulation.y_final);
  CHECK(ra.simulation.stats.steps == rb.simulation.stats.steps);
}

}  // namespace

TEST_CASE("each of the scenario's own sections has as its struct's defaults the ones it declares to the schema") {
  check_defaults_declared<SimulationSettings>(scenario_section::simulation);
  check_defaults_declared<SolverOptions>(scenario_section::solver);
  check_defaults_declared<InitialState>(scenario_section::initial);
  check_defaults_declared<SaturationSettings>(scenario_section::saturation);
  check_defaults_declared<ActuatorSettings>(scenario_section::actuator);
  check_defaults_declared<OutputSettings>(scenario_section::output);
}

TEST_CASE("section 5.1 made from its structs is the scenario of configs/paper-5.1.ini, and runs the same") {
  ScenarioSettings settings;  // 50 s sampled every 0.01 s, BDF at 1e-7 and 1e-9, eta(0) = (-1, -2, -pi/6)
  settings.simulation.duration = 1.0;
  ScenarioValues v(scenario_schema());
  set_scenario_settings(v, settings)
      .set("vessel.model", "cybership2")
      .set("vessel.", CybershipVesselParameters{})  // eq. (56)
      .set("reference.type", "epicycle")
      .set("reference.", EpicycleParameters{})  // eq. (55)
      .set("disturbance.type", "sinusoid")
      .set("sinusoid.", SinusoidParameters{10.0, 0.04, 0.04})  // eq. (54)
      .set("controller.name", "pt-ntsmc");
  set_controller_sections(v, paper51);
  v.set("pt-ntsmc.", PtNtsmcParameters{});  // its defaults are section 5.1's: T = 1 s, alpha = 27/19, ...
  const ParameterValues from_structs = v.values();
  const ParameterValues from_text = load_scenario_values(paper51, {"simulation.duration=1"});
  test::check_same_values(scenario_schema(), from_structs, from_text);
  check_same_run(from_structs, from_text);
}

TEST_CASE("every struct read from configs/paper-5.2.ini gives back the config's values, and the same run") {
  const ParameterValues from_text = load_scenario_values(paper52, {"simulation.duration=0.5"});
  ScenarioValues v(scenario_schema());
  set_scenario_settings(v, read_scenario_settings(from_text))
      .set("vessel.", read_parameters<CybershipVesselParameters>(from_text, "vessel."))
      .set("reference.", read_parameters<EpicycleParameters>(from_text, "reference."))
      .set("disturbance.type", from_text.text("disturbance.type"))
      .set("waves.", read_parameters<waves::WaveParameters>(from_text, "waves."))
      .set("controller.name", from_text.text("controller.name"));
  set_controller_sections(v, paper52);
  const ParameterValues from_structs = v.values();
  test::check_same_values(scenario_schema(), from_structs, from_text);
  check_same_run(from_structs, from_text);
}

TEST_CASE("the scenario reads its own sections once, into its settings and the parts built from them") {
  const Scenario s(load_scenario_values(paper52, {"simulation.duration=2", "simulation.output_interval=0.5",
                                                  "solver.method=erk", "solver.erk_pair=bogacki_shampine_3",
                                                  "actuator.time_constant=0.05", "actuator.rate_limit=100,100,40",
                                                  "output.errors=true", "initial.nu=0.1,0,0"}));
  const ScenarioSettings& settings = s.settings();
  CHECK(settings.simulation.duration == 2.0);
  CHECK(s.span().t_final == 2.0);
  CHECK(s.span().output_interval == 0.5);
  CHECK(s.settling_options().hold == Approx(0.4));  // a fifth of the run, below 5 s
  CHECK(s.solver_options().method == IntegrationMethod::erk);
  CHECK(s.solver_options().explicit_pair == ExplicitPair::bogacki_shampine_3);
  CHECK(s.solver_options().rtol == 1e-6);  // the config's
  CHECK(s.nu0() == Vec3(0.1, 0.0, 0.0));
  CHECK(settings.output.errors);
  REQUIRE(settings.actuator.rate_limit);
  CHECK(*settings.actuator.rate_limit == Vec3(100.0, 100.0, 40.0));
  CHECK(s.actuator().state_size() == 3);  // thrusters with a lag
  CHECK(s.actuator().limits() == Vec3(50.0, 50.0, 30.0));  // behind the saturation of the config
}

TEST_CASE("conditions between the fields of a section are refused naming the keys, as the config gave them") {
  const auto refused = [](const std::vector<std::string>& overrides) -> std::string {
    try {
      const Scenario scenario(load_scenario_values(paper51, overrides));
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  };
  CHECK_THAT(refused({"simulation.output_interval=1e-300", "output.timeseries=false"}),
             Catch::Contains("simulation.output_interval") && Catch::Contains("1e-300") &&
                 Catch::Contains("simulation.duration = 50") && Catch::Contains("at most 1e12"));
  CHECK_THAT(refused({"solver.max_order=6"}), Catch::Contains("solver.max_order' = 6") && Catch::Contains("bdf, 5"));
  CHECK(refused({"solver.max_order=6", "solver.method=adams"}).empty());
  CHECK_THAT(refused({"actuator.rate_limit=10,10,10"}),
             Catch::Contains("actuator.rate_limit") && Catch::Contains("actuator.time_constant = 0"));
  // the estimate of a study's output reads the same section, so such a grid is refused before any run
  CHECK_THROWS_WITH(estimated_run_output(load_scenario_values(paper51, {"simulation.output_interval=1e-300"})),
                    Catch::Contains("at most 1e12"));
}
