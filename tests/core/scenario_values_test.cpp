#include <catch2/catch.hpp>

#include <string>

#include "usvtrack/core/disturbance_registry.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/reference_registry.hpp"
#include "usvtrack/core/scenario_values.hpp"
#include "usvtrack/core/vessel_registry.hpp"
#include "usvtrack/integrators/solver_options.hpp"
#include "usvtrack/models/cybership2.hpp"
#include "usvtrack/models/references.hpp"
#include "usvtrack/models/sinusoidal_disturbance.hpp"
#include "tests/support/same_values.hpp"

using namespace usv;

namespace {

// The keys of a program on the simulation library alone: the epicycle, the sinusoid, Cybership II
// and the solver (examples/embedding builds the same).
ParameterSchema embedded_schema() {
  ParameterSchema schema;
  const auto& references = ReferenceRegistry::instance();
  const auto& disturbances = DisturbanceRegistry::instance();
  const auto& vessels = VesselRegistry::instance();
  schema.add_all(references.parameter_specs(*references.find("epicycle")));
  schema.add_all(disturbances.parameter_specs(*disturbances.find("sinusoid")));
  schema.add_all(vessels.parameter_specs(*vessels.find("cybership2")));
  schema.add_all(parameter_specs<SolverOptions>("solver."));
  return schema;
}

}  // namespace

TEST_CASE("values made from structs are the values of the same settings written as config text") {
  EpicycleParameters epicycle;
  epicycle.a2 = 0.0;  // the main circle alone
  epicycle.w1 = 0.25;
  SinusoidParameters sinusoid;
  sinusoid.amplitude = 4.5;
  sinusoid.yaw_rate = -0.1;
  CybershipVesselParameters vessel;
  vessel.uncertainty_scale = 0.35;
  SolverOptions solver;
  solver.method = IntegrationMethod::adams;
  solver.rtol = 1e-6;
  solver.max_steps = 250000;
  solver.nonlinear_solver = NonlinearSolver::fixed_point;
  solver.anderson_depth = 2;

  ScenarioValues from_structs(embedded_schema());
  from_structs.set("reference.", epicycle).set("sinusoid.", sinusoid).set("vessel.", vessel).set("solver.", solver);
  const ParameterValues made = from_structs.values();
  const ParameterValues written = ParameterValues::resolve(
      embedded_schema(), {{"reference.a2", "0"}, {"reference.w1", "1/4"}, {"sinusoid.amplitude", "4.5"},
                          {"sinusoid.yaw_rate", "-0.1"}, {"vessel.uncertainty_scale", "0.35"},
                          {"solver.method", "adams"}, {"solver.rtol", "1e-6"}, {"solver.max_steps", "250000"},
                          {"solver.nonlinear_solver", "fixed_point"}, {"solver.anderson_depth", "2"}});
  test::check_same_values(embedded_schema(), made, written);

  // and each struct reads back from them as it was set
  CHECK(parameter_texts(read_parameters<SolverOptions>(made, "solver."), "solver.") == parameter_texts(solver, "solver."));
  CHECK(read_parameters<EpicycleParameters>(made, "reference.").w1 == 0.25);
  CHECK(read_parameters<SolverOptions>(made, "solver.").method == IntegrationMethod::adams);
}

TEST_CASE("values from structs are checked by the schema: a value out of range or an unknown key is refused") {
  SinusoidParameters negative;
  negative.amplitude = -1.0;
  ScenarioValues bad(embedded_schema());
  bad.set("sinusoid.", negative);
  CHECK_THROWS_WITH(bad.values(), Catch::Contains("sinusoid.amplitude") && Catch::Contains("'-1'") &&
                                      Catch::Contains("0 <= value") && Catch::Contains("the struct set at 'sinusoid.'"));

  ScenarioValues unknown(embedded_schema());
  unknown.set("reference.", CircleParameters{});  // the schema holds the epicycle's keys alone
  CHECK_THROWS_AS(unknown.values(), ConfigError);
  CHECK_THROWS_WITH(unknown.values(), Catch::Contains("unknown key 'reference.center_x'"));

  // a check between fields comes with reading the struct back, as from a config
  SolverOptions bdf_order_9;
  bdf_order_9.max_order = 9;
  ScenarioValues order(embedded_schema());
  order.set("solver.", bdf_order_9);
  const ParameterValues v = order.values();  // each value in its range
  CHECK_THROWS_WITH(read_parameters<SolverOptions>(v, "solver."), Catch::Contains("solver.max_order") && Catch::Contains("5"));
}

TEST_CASE("a key set by itself replaces what a struct set for it, and the keys not set take their defaults") {
  ScenarioValues v(embedded_schema());
  v.set("solver.", SolverOptions{}).set("solver.method", "erk").set("solver.erk_pair", "fehlberg_8");
  const ParameterValues values = v.values();
  const SolverOptions read = read_parameters<SolverOptions>(values, "solver.");
  CHECK(read.method == IntegrationMethod::erk);
  CHECK(read.explicit_pair == ExplicitPair::fehlberg_8);
  CHECK(values.text("reference.w1") == "6/50");  // not set: the declared default
  CHECK(read_parameters<EpicycleParameters>(values, "reference.").w1 == 6.0 / 50.0);
}
