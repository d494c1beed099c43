#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "tests/controllers/reported_keys.hpp"
#include "usvtrack/controllers/pt_ntsmc.hpp"
#include "usvtrack/integrators/simulator.hpp"
#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/setup/scenario.hpp"

using namespace usv;

namespace {

const std::string paper_51 = USVTRACK_SOURCE_DIR "/configs/paper-5.1.ini";

struct Sample {
  double t;
  Vec3 s;
  Vec3 eta_e;
};

class SlidingRecorder final : public SimulationObserver {
 public:
  explicit SlidingRecorder(const Scenario& sc) : sc_(sc), ydot_(sc.loop().size()) {}
  void on_sample(double t, const double* y) override {
    LoopSample s;
    sc_.loop().evaluate(t, y, ydot_.data(), s, nullptr, nullptr);
    samples.push_back({t, s.sliding, s.eta_e});
  }
  std::vector<Sample> samples;

 private:
  const Scenario& sc_;
  std::vector<double> ydot_;
};

}  // namespace

TEST_CASE("along the nominal closed loop ds/dt = 0: s stays at its initial zero") {
  // No disturbance and no parameter variation: the equivalent control (31) alone keeps s = 0.
  // Checked up to just before T, where the manifold's non-Lipschitz end game begins.
  {
    const Scenario sc(load_scenario_values(
        paper_51, {"disturbance.type=none", "vessel.uncertainty=none", "simulation.duration=0.9",
                   "solver.rtol=1e-10", "solver.atol=1e-12"}));
    SlidingRecorder rec(sc);
    SolverOptions opt = sc.solver_options();
    const auto result = simulate(sc.loop(), sc.initial_state(), {0.0, 0.9, 0.001}, opt, &rec);
    REQUIRE(result.completed);
    double max_s = 0.0, max_ds = 0.0;
    for (std::size_t k = 1; k + 1 < rec.samples.size(); ++k) {
      max_s = std::max(max_s, rec.samples[k].s.cwiseAbs().maxCoeff());
      const Vec3 ds = (rec.samples[k + 1].s - rec.samples[k - 1].s) / (rec.samples[k + 1].t - rec.samples[k - 1].t);
      max_ds = std::max(max_ds, ds.cwiseAbs().maxCoeff());
    }
    CHECK(max_s < 1e-6);
    CHECK(max_ds < 1e-4);
  }
}

TEST_CASE("on paper-5.1 the PT-NTSMC errors reach the tolerance before the predefined time T = 1 s") {
  const Scenario sc(load_scenario_values(paper_51, {"simulation.duration=3", "output.timeseries=false"}));
  const RunRecord r = execute_run(sc);
  REQUIRE(r.status == RunStatus::completed);
  REQUIRE(r.metrics.convergence_time_overall);
  CHECK(*r.metrics.convergence_time_overall < 1.0);
  // and they stay there: only one crossing per DOF
  for (int i = 0; i < 3; ++i) CHECK(r.metrics.tolerance_crossings[i] == 1);
  // the predefined-time event is located exactly at T
  bool found = false;
  for (const auto& e : r.simulation.events)
    if (e.name == "predefined_time") {
      found = true;
      CHECK(std::abs(e.time - 1.0) < 1e-9);
    }
  CHECK(found);
}

TEST_CASE("on paper-5.1 PT-NTSMC reproduces Table 2's IAE within 2%") {
  const Scenario sc(load_scenario_values(paper_51, {"simulation.duration=20", "output.timeseries=false"}));
  const RunRecord r = execute_run(sc);
  REQUIRE(r.status == RunStatus::completed);
  const Vec3 table2(0.4090, 0.6701, 0.2006);
  for (int i = 0; i < 3; ++i) CHECK(std::abs(r.metrics.iae[i] / table2[i] - 1.0) < 0.02);
}

TEST_CASE("PT-NTSMC reports every resolved key of its section with the value it was given") {
  usv::testing::check_reported_keys("pt-ntsmc", {"pt-ntsmc.settling_time=1.5", "pt-ntsmc.switching=sign", "pt-ntsmc.rho=0.02"});
}
