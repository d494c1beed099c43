#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "usvtrack/core/closed_loop.hpp"
#include "usvtrack/integrators/simulator.hpp"
#include "usvtrack/studies/setup/scenario.hpp"

using namespace usv;

namespace {

struct EnergySample {
  double t, kinetic, power;
};

// Records the kinetic energy nu^T M nu / 2 and the power nu^T (tau + d - D(nu) nu) at each sample.
class EnergyRecorder final : public SimulationObserver {
 public:
  explicit EnergyRecorder(const Scenario& sc) : sc_(sc), ydot_(sc.loop().size()) {}
  void on_sample(double t, const double* y) override {
    LoopSample s;
    sc_.loop().evaluate(t, y, ydot_.data(), s, nullptr, nullptr);
    const RigidBodyTerms p = sc_.plant().at(t, s.nu);
    samples.push_back({t, 0.5 * s.nu.dot(p.inertia * s.nu),
                       s.nu.dot(s.tau_applied + s.disturbance - p.damping * s.nu)});
  }
  std::vector<EnergySample> samples;

 private:
  const Scenario& sc_;
  std::vector<double> ydot_;
};

}  // namespace

TEST_CASE("C(nu) does no work: along a trajectory d/dt(nu^T M nu / 2) = nu^T (tau + d - D(nu) nu)") {
  const Scenario sc(load_scenario_values(USVTRACK_SOURCE_DIR "/configs/paper-5.1.ini",
                                         {"vessel.uncertainty=none", "simulation.duration=4", "solver.rtol=1e-10",
                                          "solver.atol=1e-12"}));
  EnergyRecorder rec(sc);
  const auto result = simulate(sc.loop(), sc.initial_state(), {0.0, 4.0, 1e-3}, sc.solver_options(), &rec);
  REQUIRE(result.completed);
  double worst = 0.0, scale = 0.0;
  for (std::size_t k = 1; k + 1 < rec.samples.size(); ++k) {
    const auto& a = rec.samples[k - 1];
    const auto& b = rec.samples[k + 1];
    const double dkdt = (b.kinetic - a.kinetic) / (b.t - a.t);
    worst = std::max(worst, std::abs(dkdt - rec.samples[k].power));
    scale = std::max(scale, std::abs(rec.samples[k].power));
  }
  CHECK(scale > 1.0);            // the loop does real work
  CHECK(worst < 1e-3 * scale);   // central differences at 1 ms agree to 0.1%
}

TEST_CASE("the closed-loop state is [eta, nu, controller states, IAE, ITAE, energy]") {
  const Scenario sc(load_scenario_values(USVTRACK_SOURCE_DIR "/configs/paper-5.1.ini", {}));
  const auto& loop = sc.loop();
  CHECK(loop.size() == 6 + loop.controller_state_count() + 9);
  const StateLayout& layout = loop.layout();
  const auto y0 = sc.initial_state();
  CHECK(layout.block(loop_state::eta).vec3(y0.data())[0] == -1.0);
  CHECK(layout.block(loop_state::eta).vec3(y0.data())[2] == Approx(-pi / 6));
  std::vector<double> ydot(loop.size());
  REQUIRE(loop.rhs(0.0, y0.data(), ydot.data()) == rhs_ok);
  // IAE' = |eta_e| and ITAE' = t |eta_e| at t = 0
  CHECK(layout.block(loop_state::iae).vec3(ydot.data())[1] == Approx(1.76));
  CHECK(layout.block(loop_state::itae).vec3(ydot.data())[1] == 0.0);
}

TEST_CASE("the loop's layout names every block of its state, in order and without gaps, the integrals last") {
  // FTSMC has three integral states; thrusters with a lag one force state per DOF.
  const Scenario sc(load_scenario_values(USVTRACK_SOURCE_DIR "/configs/paper-5.1.ini",
                                         {"controller.name=ftsmc", "actuator.time_constant=0.1"}));
  const auto& loop = sc.loop();
  const StateLayout& layout = loop.layout();
  const std::vector<std::pair<std::string, std::size_t>> expected{
      {loop_state::eta, 3},  {loop_state::nu, 3},   {loop_state::controller_state, 3}, {loop_state::actuator_state, 3},
      {loop_state::iae, 3},  {loop_state::itae, 3}, {loop_state::control_energy, 3}};
  REQUIRE(layout.blocks().size() == expected.size());
  std::size_t offset = 0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    INFO(expected[i].first);
    CHECK(layout.blocks()[i].name == expected[i].first);
    CHECK(layout.blocks()[i].offset == offset);
    CHECK(layout.blocks()[i].size == expected[i].second);
    offset += expected[i].second;
  }
  CHECK(layout.size() == loop.size());
  CHECK(layout.block(loop_state::iae).offset == loop.size() - loop.quadrature_size());

  // The right-hand side writes each block where the layout says: eta' = R(psi) nu, the energy's
  // integrand tau_applied^2 (the thrusters' force, their state, at t = 0).
  std::vector<double> y = sc.initial_state();
  double* nu = layout.block(loop_state::nu).in(y.data());
  nu[0] = 0.5;
  nu[1] = -0.25;
  double* force = layout.block(loop_state::actuator_state).in(y.data());
  force[0] = 2.0;
  force[1] = -3.0;
  force[2] = 0.5;
  std::vector<double> ydot(loop.size());
  REQUIRE(loop.rhs(0.0, y.data(), ydot.data()) == rhs_ok);
  const double psi = layout.block(loop_state::eta).vec3(y.data())[2];
  const Vec3 eta_dot = layout.block(loop_state::eta).vec3(ydot.data());
  CHECK(eta_dot[0] == Approx(std::cos(psi) * 0.5 + std::sin(psi) * 0.25));
  CHECK(eta_dot[1] == Approx(std::sin(psi) * 0.5 - std::cos(psi) * 0.25));
  const Vec3 energy_rate = layout.block(loop_state::control_energy).vec3(ydot.data());
  CHECK(energy_rate[0] == Approx(4.0));
  CHECK(energy_rate[1] == Approx(9.0));
  CHECK(energy_rate[2] == Approx(0.25));
}

TEST_CASE("a non-finite state is an unrecoverable right-hand-side error") {
  const Scenario sc(load_scenario_values(USVTRACK_SOURCE_DIR "/configs/paper-5.1.ini", {}));
  auto y = sc.initial_state();
  y[3] = std::nan("");
  std::vector<double> ydot(y.size());
  CHECK(sc.loop().rhs(0.1, y.data(), ydot.data()) == rhs_unrecoverable);
}
