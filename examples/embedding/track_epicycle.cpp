// Section 5.1 of the paper from the simulation library alone: Cybership II with the variations
// of eq. (56), the epicycle of eq. (55), the sinusoidal disturbance of eq. (54), no saturation,
// PT-NTSMC with T = 1 s, integrated for 50 s. Each part's parameters are its struct, set as C++
// values; ScenarioValues checks them against the keys the parts declare, as a config would be,
// and every part comes from its registry by name. The program prints IAE and ITAE (Table 2's
// columns) and the convergence events of the run.
#include <cstdio>
#include <string>

#include <usvtrack/core/actuator.hpp>
#include <usvtrack/core/closed_loop.hpp>
#include <usvtrack/core/controller_registry.hpp>
#include <usvtrack/core/disturbance_registry.hpp>
#include <usvtrack/core/errors.hpp>
#include <usvtrack/core/reference_registry.hpp>
#include <usvtrack/core/scenario_values.hpp>
#include <usvtrack/core/vessel_registry.hpp>
#include <usvtrack/controllers/pt_ntsmc.hpp>
#include <usvtrack/integrators/simulator.hpp>
#include <usvtrack/models/cybership2.hpp>
#include <usvtrack/models/references.hpp>
#include <usvtrack/models/sinusoidal_disturbance.hpp>

int main() {
  using namespace usv;
  const std::string controller = "pt-ntsmc", disturbance = "sinusoid", reference = "epicycle",
                    vessel = "cybership2";
  // The keys of the four parts, as each declares them.
  ParameterSchema schema;
  schema.add_all(ControllerRegistry::instance().parameter_specs(*ControllerRegistry::instance().find(controller)));
  schema.add_all(DisturbanceRegistry::instance().parameter_specs(*DisturbanceRegistry::instance().find(disturbance)));
  schema.add_all(ReferenceRegistry::instance().parameter_specs(*ReferenceRegistry::instance().find(reference)));
  schema.add_all(VesselRegistry::instance().parameter_specs(*VesselRegistry::instance().find(vessel)));

  // The paper's values: eq. (56) at 20 %, eq. (55), eq. (54) with A = 10 N, w = c = 0.04, and
  // PT-NTSMC with T = T_c = 1 s, alpha = 27/19, b = 0.005, kappa = 0.008, delta = 4.1, l = 20,
  // rho = h = 0.01 and the sat switching of eq. (53).
  CybershipVesselParameters hull;
  hull.uncertainty = Uncertainty::eq56;
  hull.uncertainty_scale = 0.2;
  EpicycleParameters path_shape;  // scale 0.2, A1 = 20, A2 = 1.2, w1 = 6/50, w2 = 30/50
  const SinusoidParameters load_shape{10.0, 0.04, 0.04};
  PtNtsmcParameters law_gains;
  law_gains.manifold.predefined_time = 1.0;
  law_gains.manifold.settling_time = 1.0;  // T_c = T, as in section 5
  law_gains.manifold.alpha = 27.0 / 19.0;
  law_gains.disturbance_bound_l = 20.0;
  law_gains.switching.rho = 0.01;
  law_gains.switching.boundary_layer = 0.01;
  law_gains.switching.kind = Switching::sat;
  const Vec3 eta0(-1.0, -2.0, -pi / 6.0), nu0 = Vec3::Zero();
  SolverOptions solver;  // BDF, rtol 1e-7, atol 1e-9: the settings of configs/paper-5.1.ini
  solver.method = IntegrationMethod::bdf;
  try {
    ScenarioValues scenario(schema);
    scenario.set("vessel.", hull).set("reference.", path_shape).set("sinusoid.", load_shape);
    scenario.set("pt-ntsmc.", law_gains);
    const ParameterValues values = scenario.values();  // throws ConfigError for a value out of range

    const VesselModels vessels = make_vessel(vessel, values);  // plant with eq. (56), nominal model
    const auto path = make_reference(reference, values);
    const auto load = make_disturbance(disturbance, values);
    const IdealActuator actuator;
    const auto law = make_controller(controller, ControllerSetup{*vessels.nominal, *path, 0.0, eta0, nu0}, values);

    ClosedLoopOptions options;
    options.convergence_tolerance = Vec3::Constant(1e-3);
    const ClosedLoop loop(ClosedLoopParts{*vessels.plant, *load, *path, actuator, *law}, options);
    const SimulationResult result =
        simulate(loop, loop.initial_state(0.0, eta0, nu0), SimulationSpan{0.0, 50.0, 0.01}, solver);
    if (!result.completed) {
      std::fprintf(stderr, "track_epicycle: the run failed: %s at t = %g: %s\n",
                   result.failure ? result.failure->flag_name.c_str() : "interrupted",
                   result.failure ? result.failure->time : result.t_final,
                   result.failure ? result.failure->message.c_str() : "");
      return 1;
    }
    // The integrals are blocks of the state, taken by name from the loop's layout.
    const double* iae = loop.layout().block(loop_state::iae).in(result.y_final.data());
    const double* itae = loop.layout().block(loop_state::itae).in(result.y_final.data());
    std::printf("iae = %.17g %.17g %.17g\n", iae[0], iae[1], iae[2]);
    std::printf("itae = %.17g %.17g %.17g\n", itae[0], itae[1], itae[2]);
    std::printf("steps = %ld\n", result.stats.steps);
    for (const auto& e : result.events) std::printf("event %s at t = %.6f\n", e.name.c_str(), e.time);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "track_epicycle: %s\n", e.what());
    return 2;
  }
  return 0;
}
