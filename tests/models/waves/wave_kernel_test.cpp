#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <random>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/types.hpp"
#include "usvtrack/models/waves/wave_kernel.hpp"
#include "usvtrack/models/waves/wave_loads.hpp"

using namespace usv::waves;
using usv::Vec3;

namespace {

// Sum over components of |first-order term| and |drift term|, per DOF: the scale a relative
// error of a sum of signed terms is measured against.
WaveLoads absolute_sums(const WaveRealization& r, const VesselDimensions& d, WavePhase phase, double t,
                        const Vec3& eta, const Vec3& nu) {
  WaveLoads s;
  for (std::size_t c = 0; c < r.size(); ++c) {
    const double k = r.omega[c] * r.omega[c] / d.gravity, chi = eta.z() - r.theta[c];
    const double arg = phase_argument(phase, r.omega[c], r.theta[c], r.phase[c], t, eta, nu, d.gravity);
    s.first_order += first_order_component(k, r.amplitude[c], chi, arg, d).cwiseAbs();
    s.drift += drift_component(k, r.amplitude[c], chi, d).cwiseAbs();
  }
  return s;
}

struct State {
  double t;
  Vec3 eta, nu;
};

std::vector<State> sample_states(int n) {
  std::mt19937_64 gen(99);
  auto u = [&](double a, double b) { return a + (b - a) * static_cast<double>(gen() >> 11) * 0x1.0p-53; };
  std::vector<State> states;
  for (int i = 0; i < n; ++i)
    states.push_back({u(0.0, 200.0), {u(-5, 5), u(-5, 5), u(-8, 8)}, {u(-1.5, 1.5), u(-1, 1), u(-1, 1)}});
  // Head, beam and following seas for the main direction (90 deg), at rest and moving.
  for (double psi : {0.5 * usv::pi, 0.0, -0.5 * usv::pi, usv::pi})
    for (double u0 : {0.0, 0.8}) states.push_back({12.3, {0.0, 0.0, psi}, {u0, 0.0, 0.0}});
  states.push_back({1000.0, {3.0, 4.0, 0.3}, {1.0, 0.2, 0.0}});  // long time: large phase arguments
  return states;
}

}  // namespace

TEST_CASE("the vectorised kernel agrees with the scalar loop to 1e-12 relative", "[waves]") {
  const WaveRealization r = make_realization(RealizationSettings{});
  const VesselDimensions d;
  const WaveKernel kernel(r, d);
  CHECK(kernel.components() == 2500);
  for (auto phase : {WavePhase::encounter, WavePhase::spatial})
    for (const auto& s : sample_states(40)) {
      const WaveLoads fast = kernel.evaluate(phase, s.t, s.eta, s.nu);
      const WaveLoads ref = reference_wave_loads(r, d, phase, s.t, s.eta, s.nu);
      const WaveLoads scale = absolute_sums(r, d, phase, s.t, s.eta, s.nu);
      for (int a = 0; a < 3; ++a) {
        CHECK(std::abs(fast.first_order[a] - ref.first_order[a]) <= 1e-12 * scale.first_order[a]);
        CHECK(std::abs(fast.drift[a] - ref.drift[a]) <= 1e-12 * scale.drift[a]);
      }
    }
}

TEST_CASE("skipping weak components keeps the kernel within its stated error bound", "[waves]") {
  const WaveRealization r = make_realization(RealizationSettings{});
  const VesselDimensions d;
  const WaveKernel full(r, d);
  for (double tol : {1e-6, 1e-4, 1e-2}) {
    const WaveKernel skipping(r, d, tol);
    CHECK(skipping.active_components() < full.active_components());
    for (int a = 0; a < 3; ++a) CHECK(skipping.skip_bound()[a] <= tol * full.largest_load()[a]);
    for (const auto& s : sample_states(30)) {
      const WaveLoads a = skipping.evaluate(WavePhase::encounter, s.t, s.eta, s.nu);
      const WaveLoads b = full.evaluate(WavePhase::encounter, s.t, s.eta, s.nu);
      const WaveLoads scale = absolute_sums(r, d, WavePhase::encounter, s.t, s.eta, s.nu);
      for (int i = 0; i < 3; ++i) {
        CHECK(std::abs(a.first_order[i] - b.first_order[i]) <= skipping.skip_bound()[i] + 1e-12 * scale.first_order[i]);
        CHECK(a.drift[i] == b.drift[i]);
      }
    }
  }
}

TEST_CASE("the per-component bounds hold: no first-order term exceeds its bound at any state", "[waves]") {
  // The skipping guarantee rests on |X_ij| <= |a_X|, |Y_ij| <= |a_Y| min(1, kB/2),
  // |N_ij| <= |a_N| min(1/2, kL/6); the sum of the bounds is largest_load().
  const WaveRealization r = make_realization(RealizationSettings{});
  const VesselDimensions d;
  const WaveKernel kernel(r, d);
  for (const auto& s : sample_states(20)) {
    const WaveLoads scale = absolute_sums(r, d, WavePhase::encounter, s.t, s.eta, s.nu);
    for (int a = 0; a < 3; ++a) CHECK(scale.first_order[a] <= kernel.largest_load()[a]);
  }
}

TEST_CASE("the kernel gives bit-identical loads for the same seed", "[waves]") {
  RealizationSettings s;
  s.seed = 321;
  const VesselDimensions d;
  const WaveKernel a(make_realization(s), d), b(make_realization(s), d);
  for (const auto& st : sample_states(10)) {
    const WaveLoads la = a.evaluate(WavePhase::encounter, st.t, st.eta, st.nu);
    const WaveLoads lb = b.evaluate(WavePhase::encounter, st.t, st.eta, st.nu);
    CHECK(la.first_order == lb.first_order);
    CHECK(la.drift == lb.drift);
  }
  s.seed = 322;
  const WaveKernel c(make_realization(s), d);
  CHECK(c.evaluate(WavePhase::encounter, 5.0, Vec3(0, 0, 0.3), Vec3(0.5, 0, 0)).first_order !=
        a.evaluate(WavePhase::encounter, 5.0, Vec3(0, 0, 0.3), Vec3(0.5, 0, 0)).first_order);
}

TEST_CASE("a component with zero frequency contributes nothing and produces no NaN in the kernel", "[waves]") {
  WaveRealization r;
  r.push(0, 0, 0.0, 1.0, 0.0, 0.5);
  r.push(0, 1, 0.0, 2.0, 0.01, 0.5);  // a file may give an amplitude at omega = 0: k = 0, C = 0
  r.push(1, 0, 8.0, 0.5 * usv::pi, 0.002, 1.0);
  const VesselDimensions d;
  const WaveKernel kernel(r, d);
  for (double psi : {0.0, 0.5 * usv::pi, usv::pi}) {
    const WaveLoads l = kernel.evaluate(WavePhase::encounter, 2.0, Vec3(0, 0, psi), Vec3(0.4, 0, 0));
    CHECK(l.total().allFinite());
    const WaveLoads ref = reference_wave_loads(r, d, WavePhase::encounter, 2.0, Vec3(0, 0, psi), Vec3(0.4, 0, 0));
    for (int a = 0; a < 3; ++a) CHECK(l.first_order[a] == Approx(ref.first_order[a]).epsilon(1e-12).margin(1e-15));
  }
}

TEST_CASE("at head and following seas, where F is exactly zero, the kernel takes the sinc limit", "[waves]") {
  // theta = 0 and psi = 0 or pi give sin(chi) and the kernel's F exactly zero: sin F / F must
  // be its limit 1 (X of eq. 15 then carries the full sin E), with nothing infinite or NaN.
  WaveRealization r;
  r.push(0, 0, 3.0, 0.0, 0.01, 0.4);
  r.push(1, 0, 5.5, 0.0, 0.004, 2.1);
  r.push(2, 0, 9.0, 0.0, 0.001, 5.0);
  const VesselDimensions d;
  const WaveKernel kernel(r, d);
  for (double psi : {0.0, usv::pi})
    for (double t : {0.7, 31.0}) {
      const Vec3 eta(0.0, 0.0, psi), nu(0.6, 0.0, 0.0);
      const WaveLoads l = kernel.evaluate(WavePhase::encounter, t, eta, nu);
      REQUIRE(l.total().allFinite());
      const WaveLoads ref = reference_wave_loads(r, d, WavePhase::encounter, t, eta, nu);
      const WaveLoads scale = absolute_sums(r, d, WavePhase::encounter, t, eta, nu);
      REQUIRE(scale.first_order.x() > 1e-3);  // X is not zero there: sinc F = 1 carries it
      // 2^-500 stands in for the exact zero of F, so Y (zero in the scalar loop) may be of order 1e-148 N.
      for (int a = 0; a < 3; ++a)
        CHECK(std::abs(l.first_order[a] - ref.first_order[a]) <= 1e-12 * scale.first_order[a] + 1e-100);
    }
}

namespace {

// Normalised autocorrelation of x at lag (in samples).
double autocorrelation(const std::vector<double>& x, std::size_t lag) {
  const std::size_t n = x.size() - lag;
  double mean_a = 0, mean_b = 0;
  for (std::size_t i = 0; i < n; ++i) {
    mean_a += x[i];
    mean_b += x[i + lag];
  }
  mean_a /= n;
  mean_b /= n;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = x[i] - mean_a, b = x[i + lag] - mean_b;
    sab += a * b;
    saa += a * a;
    sbb += b * b;
  }
  return sab / std::sqrt(saa * sbb);
}

std::vector<double> sway_signal(BandSelection selection, double duration, double dt) {
  RealizationSettings s;
  s.frequency_selection = selection;
  const WaveKernel kernel(make_realization(s), VesselDimensions{});
  std::vector<double> y;
  for (double t = 0.0; t < duration; t += dt)
    y.push_back(kernel.evaluate(WavePhase::encounter, t, Vec3(0, 0, 0.3), Vec3::Zero()).first_order.y());
  return y;
}

}  // namespace

TEST_CASE("random in-band frequencies leave no period shorter than the run, while band edges repeat (Remark 1)", "[waves]") {
  // Band-edge frequencies are multiples of d_omega = 7 pi / 25, so the load repeats every
  // 2 pi / d_omega = 50 / 7 s. Drawn in the band they are not commensurate.
  const double period = 2.0 * usv::pi / (7.0 * usv::pi / 25.0);
  const double dt = period / 360.0, duration = 40.0;  // the period falls on the sampling grid
  const auto lag_of = [&](double seconds) { return static_cast<std::size_t>(std::lround(seconds / dt)); };
  const auto edge = sway_signal(BandSelection::band_edge, duration, dt);
  CHECK(autocorrelation(edge, lag_of(period)) > 0.999);
  CHECK(autocorrelation(edge, lag_of(2 * period)) > 0.999);

  const auto random = sway_signal(BandSelection::random_in_band, duration, dt);
  double largest = 0.0;
  // A period would show as an autocorrelation of 1. The load is dominated by the few bands
  // near the peak, so near-recurrences of 0.8 or so are expected; none may come close to 1,
  // at any lag from half the band-edge period to half the run.
  for (std::size_t lag = lag_of(0.5 * period); lag <= lag_of(duration / 2); ++lag)
    largest = std::max(largest, autocorrelation(random, lag));
  INFO("largest autocorrelation of the random in-band load: " << largest);
  CHECK(largest < 0.95);
  CHECK(autocorrelation(random, lag_of(period)) < 0.95);
}

namespace {

// USVTRACK_WAVE_KERNEL forces a variant; without it the kernel takes the best the machine has,
// so the others would never run here. Calls body(variant) for each variant this machine runs
// and returns how many there were.
template <class Body>
int for_each_runnable_variant(Body&& body) {
  int checked = 0;
  for (const auto& variant : WaveKernel::variants()) {
    if (!WaveKernel::variant_supported(variant)) {
      WARN("this machine does not run the " << variant << " variant: not checked here");
      continue;
    }
    INFO(variant);
    body(variant);
    ++checked;
  }
  return checked;
}

// The kernel built in the given variant (the variable is set for the construction only).
WaveKernel kernel_in_variant(const std::string& variant, const WaveRealization& r, const VesselDimensions& d,
                             KernelPrecision precision = KernelPrecision::double_precision) {
  ::setenv("USVTRACK_WAVE_KERNEL", variant.c_str(), 1);
  WaveKernel kernel(r, d, 0.0, precision);
  ::unsetenv("USVTRACK_WAVE_KERNEL");
  return kernel;
}

}  // namespace

TEST_CASE("every variant of the kernel this machine runs agrees with the scalar loop to 1e-12 relative", "[waves]") {
  const WaveRealization r = make_realization(RealizationSettings{});
  const VesselDimensions d;
  const int checked = for_each_runnable_variant([&](const std::string& variant) {
    const WaveKernel kernel = kernel_in_variant(variant, r, d);
    CHECK(kernel.variant() == variant);
    for (const auto& s : sample_states(20)) {
      const WaveLoads fast = kernel.evaluate(WavePhase::encounter, s.t, s.eta, s.nu);
      const WaveLoads ref = reference_wave_loads(r, d, WavePhase::encounter, s.t, s.eta, s.nu);
      const WaveLoads scale = absolute_sums(r, d, WavePhase::encounter, s.t, s.eta, s.nu);
      for (int a = 0; a < 3; ++a) CHECK(std::abs(fast.first_order[a] - ref.first_order[a]) <= 1e-12 * scale.first_order[a]);
    }
  });
  CHECK(checked >= 1);
  CHECK(WaveKernel(r, d).variant() == WaveKernel::instruction_set());  // the default: the best one
  ::setenv("USVTRACK_WAVE_KERNEL", "sse9", 1);
  CHECK_THROWS_AS(WaveKernel(r, d), usv::ConfigError);
  ::unsetenv("USVTRACK_WAVE_KERNEL");
}

namespace {

// The states of sample_states and, at the largest times the argument reduction allows
// (phase arguments below 1.6e6 rad: omega t < 1.6e6 at 14 pi rad/s for t = 3.5e4 s at rest),
// a few at rest and slowly moving.
std::vector<State> single_precision_states(int n) {
  std::vector<State> states = sample_states(n);
  for (double psi : {0.0, 0.5 * usv::pi, 2.1})
    for (double t : {3.0e4, 3.5e4}) states.push_back({t, {0.5, -0.3, psi}, {0.0, 0.0, 0.0}});
  states.push_back({3.0e4, {2.0, 1.0, 0.4}, {0.02, 0.01, 0.0}});
  return states;
}

}  // namespace

TEST_CASE("the single-precision kernel stays within its rounding bound of the double kernel and the scalar loop on every variant", "[waves]") {
  // rounding_bound() adds up, per component, the float errors of E, F, the reductions, the
  // polynomials, the sinc and yaw factors and the products (wave_kernel.cpp); it holds at every
  // state, so it must cover the distance at head, beam and following seas (E or F exactly zero)
  // and at the largest times as well.
  const WaveRealization r = make_realization(RealizationSettings{});
  const VesselDimensions d;
  const WaveKernel dbl(r, d);
  CHECK(dbl.rounding_bound() == Vec3::Zero());
  const int checked = for_each_runnable_variant([&](const std::string& variant) {
    const WaveKernel single = kernel_in_variant(variant, r, d, KernelPrecision::single_precision);
    REQUIRE(single.variant() == variant);
    CHECK(single.precision() == KernelPrecision::single_precision);
    CHECK(single.active_components() == dbl.active_components());
    for (int a = 0; a < 3; ++a) {
      // The stated bound (help text of waves.kernel_precision, docs/PERFORMANCE.md).
      CHECK(single.rounding_bound()[a] > 0.0);
      CHECK(single.rounding_bound()[a] <= 2e-5 * dbl.largest_load()[a]);
    }
    for (auto phase : {WavePhase::encounter, WavePhase::spatial})
      for (const auto& s : single_precision_states(30)) {
        const WaveLoads fast = single.evaluate(phase, s.t, s.eta, s.nu);
        const WaveLoads exact = dbl.evaluate(phase, s.t, s.eta, s.nu);
        const WaveLoads ref = reference_wave_loads(r, d, phase, s.t, s.eta, s.nu);
        const WaveLoads scale = absolute_sums(r, d, phase, s.t, s.eta, s.nu);
        REQUIRE(fast.first_order.allFinite());
        for (int a = 0; a < 3; ++a) {
          // The double kernel is within 1e-12 of the sum of |terms| of exact arithmetic.
          CHECK(std::abs(fast.first_order[a] - exact.first_order[a]) <= single.rounding_bound()[a] + 1e-12 * scale.first_order[a]);
          CHECK(std::abs(fast.first_order[a] - ref.first_order[a]) <= single.rounding_bound()[a] + 1e-12 * scale.first_order[a]);
        }
        CHECK(fast.drift == exact.drift);  // the drift part is computed alike in both
      }
  });
  CHECK(checked >= 1);
}

TEST_CASE("at head and following seas the single-precision kernel takes the sinc limit within its bound", "[waves]") {
  WaveRealization r;
  r.push(0, 0, 3.0, 0.0, 0.01, 0.4);
  r.push(1, 0, 5.5, 0.0, 0.004, 2.1);
  r.push(2, 0, 9.0, 0.0, 0.001, 5.0);
  r.push(3, 0, 0.0, 1.0, 0.0, 0.5);  // zero frequency: k = 0, E = F = 0, no amplitude
  const VesselDimensions d;
  const WaveKernel single(r, d, 0.0, KernelPrecision::single_precision);
  for (double psi : {0.0, usv::pi, 0.5 * usv::pi})
    for (double t : {0.7, 31.0}) {
      const Vec3 eta(0.0, 0.0, psi), nu(0.6, 0.0, 0.0);
      const WaveLoads l = single.evaluate(WavePhase::encounter, t, eta, nu);
      REQUIRE(l.total().allFinite());
      const WaveLoads ref = reference_wave_loads(r, d, WavePhase::encounter, t, eta, nu);
      const WaveLoads scale = absolute_sums(r, d, WavePhase::encounter, t, eta, nu);
      for (int a = 0; a < 3; ++a)
        CHECK(std::abs(l.first_order[a] - ref.first_order[a]) <= single.rounding_bound()[a] + 1e-12 * scale.first_order[a]);
    }
}

TEST_CASE("skipping weak components works in single precision: both bounds add", "[waves]") {
  const WaveRealization r = make_realization(RealizationSettings{});
  const VesselDimensions d;
  const WaveKernel full(r, d);
  for (double tol : {1e-4, 1e-2}) {
    const WaveKernel single(r, d, tol, KernelPrecision::single_precision), skipping(r, d, tol);
    // The same components are left out; the rounding bound sums over the kept ones only.
    CHECK(single.active_components() == skipping.active_components());
    CHECK(single.skip_bound() == skipping.skip_bound());
    const WaveKernel single_full(r, d, 0.0, KernelPrecision::single_precision);
    for (int a = 0; a < 3; ++a) CHECK(single.rounding_bound()[a] < single_full.rounding_bound()[a]);
    for (const auto& s : sample_states(20)) {
      const WaveLoads a = single.evaluate(WavePhase::encounter, s.t, s.eta, s.nu);
      const WaveLoads b = full.evaluate(WavePhase::encounter, s.t, s.eta, s.nu);
      const WaveLoads scale = absolute_sums(r, d, WavePhase::encounter, s.t, s.eta, s.nu);
      for (int i = 0; i < 3; ++i)
        CHECK(std::abs(a.first_order[i] - b.first_order[i]) <=
              single.skip_bound()[i] + single.rounding_bound()[i] + 1e-12 * scale.first_order[i]);
    }
  }
}

TEST_CASE("the single-precision kernel refuses a sea beyond the range of its float reduction, naming the key", "[waves]") {
  // omega = 250 rad/s: k L / 2 = 250^2 / 9.8 * 0.6125 = 3906 rad > 3000.
  WaveRealization r;
  r.push(0, 0, 3.0, 0.5, 0.01, 0.4);
  r.push(1, 0, 250.0, 0.5, 1e-6, 1.0);
  const VesselDimensions d;
  CHECK_NOTHROW(WaveKernel(r, d));
  CHECK_THROWS_WITH(WaveKernel(r, d, 0.0, KernelPrecision::single_precision),
                    Catch::Contains("kernel_precision") && Catch::Contains("3000") && Catch::Contains("double"));
}
