#include <catch2/catch.hpp>

#include <cmath>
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
  const auto y0 = sc.initial_state();
  CHECK(y0[0] == -1.0);
  CHECK(y0[2] == Approx(-pi / 6));
  std::vector<double> ydot(loop.size());
  REQUIRE(loop.rhs(0.0, y0.data(), ydot.data()) == rhs_ok);
  // IAE' = |eta_e| and ITAE' = t |eta_e| at t = 0
  CHECK(ydot[loop.iae_offset() + 1] == Approx(1.76));
  CHECK(ydot[loop.itae_offset() + 1] == 0.0);
}

TEST_CASE("a non-finite state is an unrecoverable right-hand-side error") {
  const Scenario sc(load_scenario_values(USVTRACK_SOURCE_DIR "/configs/paper-5.1.ini", {}));
  auto y = sc.initial_state();
  y[3] = std::nan("");
  std::vector<double> ydot(y.size());
  CHECK(sc.loop().rhs(0.1, y.data(), ydot.data()) == rhs_unrecoverable);
}
