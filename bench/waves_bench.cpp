// Cost of one evaluation of the section 3 wave loads (2500 components, paper-5.2 sea):
// the straightforward scalar loop with libm against the vectorised kernel, with and without
// skipping of negligible components, in double and in single precision (waves.kernel_precision).
// docs/PERFORMANCE.md records the output.
#include <benchmark/benchmark.h>

#include <algorithm>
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

void kernel_bench(benchmark::State& state, double tolerance,
                  KernelPrecision precision = KernelPrecision::double_precision) {
  const WaveKernel kernel(paper_sea(), VesselDimensions{}, tolerance, precision);
  double t = 23.4;
  for (auto _ : state) {
    benchmark::DoNotOptimize(t);
    const WaveLoads l = kernel.evaluate(WavePhase::encounter, t, eta, nu);
    benchmark::DoNotOptimize(l);
  }
  state.counters["active"] = static_cast<double>(kernel.active_components());
  state.SetLabel(kernel.variant());
}

// Argument p: skip_tolerance = 10^-p (p = 0: every component evaluated).
void BM_wave_kernel(benchmark::State& state) {
  kernel_bench(state, state.range(0) == 0 ? 0.0 : std::pow(10.0, -static_cast<double>(state.range(0))));
}
BENCHMARK(BM_wave_kernel)->ArgName("skip_exp")->Arg(0)->Arg(6)->Arg(4)->Arg(3)->Arg(2)->Unit(benchmark::kMicrosecond);

// The single-precision kernel at the same state. error_rel: its largest distance from the double
// kernel over X, Y, N, as a fraction of that DOF's sum of |terms| at this state; bound_rel: the
// same for its stated bound rounding_bound().
void BM_wave_kernel_single(benchmark::State& state) {
  const double tolerance = state.range(0) == 0 ? 0.0 : std::pow(10.0, -static_cast<double>(state.range(0)));
  kernel_bench(state, tolerance, KernelPrecision::single_precision);
  const VesselDimensions dims;
  const WaveKernel single(paper_sea(), dims, tolerance, KernelPrecision::single_precision);
  const WaveKernel dbl(paper_sea(), dims, tolerance);
  const WaveLoads a = single.evaluate(WavePhase::encounter, 23.4, eta, nu);
  const WaveLoads b = dbl.evaluate(WavePhase::encounter, 23.4, eta, nu);
  usv::Vec3 scale = usv::Vec3::Zero();
  const WaveRealization& r = paper_sea();
  for (std::size_t c = 0; c < r.size(); ++c) {
    const double k = r.omega[c] * r.omega[c] / dims.gravity;
    const double arg = phase_argument(WavePhase::encounter, r.omega[c], r.theta[c], r.phase[c], 23.4, eta, nu, dims.gravity);
    scale += first_order_component(k, r.amplitude[c], eta.z() - r.theta[c], arg, dims).cwiseAbs();
  }
  double error = 0.0, bound = 0.0;
  for (int i = 0; i < 3; ++i) {
    error = std::max(error, std::abs(a.first_order[i] - b.first_order[i]) / scale[i]);
    bound = std::max(bound, single.rounding_bound()[i] / scale[i]);
  }
  state.counters["error_rel"] = error;
  state.counters["bound_rel"] = bound;
}
BENCHMARK(BM_wave_kernel_single)->ArgName("skip_exp")->Arg(0)->Arg(3)->Arg(2)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
