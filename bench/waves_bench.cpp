// Cost of one evaluation of the section 3 wave loads (2500 components, paper-5.2 sea):
// the straightforward scalar loop with libm against the vectorised kernel, with and without
// skipping of negligible components. docs/PERFORMANCE.md records the output.
#include <benchmark/benchmark.h>

#include <cmath>

#include "usvtrack/models/waves/wave_kernel.hpp"
#include "usvtrack/models/waves/wave_loads.hpp"
#include "usvtrack/models/waves/wave_realization.hpp"

namespace {

using namespace usv::waves;

const WaveRealization& paper_sea() {
  static const WaveRealization r = make_realization(RealizationSettings{});  // Hs 0.02 m, Tp 0.55 s, 50 x 50
  return r;
}

// A state met along the paper's trajectory: moving at 0.4 m/s, heading 0.7 rad, t = 23.4 s.
const usv::Vec3 eta{1.3, -0.4, 0.7};
const usv::Vec3 nu{0.35, 0.19, 0.05};

void BM_wave_loads_scalar_libm(benchmark::State& state) {
  const VesselDimensions dims;
  double t = 23.4;
  for (auto _ : state) {
    benchmark::DoNotOptimize(t);
    const WaveLoads l = reference_wave_loads(paper_sea(), dims, WavePhase::encounter, t, eta, nu);
    benchmark::DoNotOptimize(l);
  }
  state.counters["components"] = static_cast<double>(paper_sea().size());
}
BENCHMARK(BM_wave_loads_scalar_libm)->Unit(benchmark::kMicrosecond);

void kernel_bench(benchmark::State& state, double tolerance) {
  const WaveKernel kernel(paper_sea(), VesselDimensions{}, tolerance);
  double t = 23.4;
  for (auto _ : state) {
    benchmark::DoNotOptimize(t);
    const WaveLoads l = kernel.evaluate(WavePhase::encounter, t, eta, nu);
    benchmark::DoNotOptimize(l);
  }
  state.counters["active"] = static_cast<double>(kernel.active_components());
  state.SetLabel(kernel.instruction_set());
}

// Argument p: skip_tolerance = 10^-p (p = 0: every component evaluated).
void BM_wave_kernel(benchmark::State& state) {
  kernel_bench(state, state.range(0) == 0 ? 0.0 : std::pow(10.0, -static_cast<double>(state.range(0))));
}
BENCHMARK(BM_wave_kernel)->ArgName("skip_exp")->Arg(0)->Arg(6)->Arg(4)->Arg(3)->Arg(2)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
