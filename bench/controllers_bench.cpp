// The control computation of each built-in controller, alone, at a state of the paper-5.1 run.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "usvtrack/core/closed_loop.hpp"
#include "usvtrack/core/notation.hpp"
#include "usvtrack/studies/setup/scenario.hpp"

namespace {

void BM_control(benchmark::State& state, const std::string& controller) {
  const usv::Scenario scenario(usv::load_scenario_values(
      USVTRACK_SOURCE_DIR "/configs/paper-5.1.ini", {"output.timeseries=false", "controller.name=" + controller}));
  const auto& loop = scenario.loop();
  const std::vector<double> y = scenario.initial_state();
  const usv::Vec3 eta(y[0], y[1], y[2]), nu(y[3], y[4], y[5]);
  const usv::Vec3 eta_dot = usv::rotation(eta[2]) * nu;
  std::vector<double> state_derivative(loop.controller_state_count() + 1);
  double t = 0.3;
  for (auto _ : state) {
    const usv::ReferenceSample ref = scenario.reference().at(t);
    usv::ControlInput in{t, eta, nu, eta_dot, ref, loop.layout().block(usv::loop_state::controller_state).in(y.data())};
    usv::ControlOutput out;
    out.state_derivative = state_derivative.data();
    scenario.controller().compute(in, out);
    benchmark::DoNotOptimize(out.tau.data());
    t += 1e-9;
  }
}

BENCHMARK_CAPTURE(BM_control, pt_ntsmc, std::string("pt-ntsmc"));
BENCHMARK_CAPTURE(BM_control, adaptive_pt_ntsmc, std::string("adaptive-pt-ntsmc"));
BENCHMARK_CAPTURE(BM_control, ftsmc, std::string("ftsmc"));
BENCHMARK_CAPTURE(BM_control, ai_ftsmc, std::string("ai-ftsmc"));

}  // namespace

BENCHMARK_MAIN();
