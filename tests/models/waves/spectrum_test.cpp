#include <catch2/catch.hpp>

#include <cmath>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/types.hpp"
#include "usvtrack/models/waves/spectrum.hpp"

using namespace usv::waves;

namespace {

// Golden-section search for the maximum of a unimodal function on [a, b].
template <class F>
double argmax(F f, double a, double b) {
  const double r = (std::sqrt(5.0) - 1.0) / 2.0;
  double c = b - r * (b - a), d = a + r * (b - a);
  for (int it = 0; it < 200; ++it) {
    if (f(c) > f(d)) b = d; else a = c;
    c = b - r * (b - a);
    d = a + r * (b - a);
  }
  return 0.5 * (a + b);
}

// Composite Simpson rule.
template <class F>
double integrate(F f, double a, double b, int n = 20000) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += f(a + i * h) * (i % 2 ? 4.0 : 2.0);
  return s * h / 3.0;
}

}  // namespace

TEST_CASE("the ITTC spectrum peaks at its closed-form frequency (4 B / 5)^(1/4)", "[waves]") {
  for (double tp : {0.55, 1.0, 8.0}) {
    const WaveSpectrum s({SpectrumKind::ittc, 0.02, tp, 3.3});
    const double b = 691.0 / std::pow(tp, 4);  // eq. (13)
    const double closed = std::pow(0.8 * b, 0.25);
    CHECK(s.peak_frequency() == Approx(closed).epsilon(1e-14));
    const double found = argmax([&](double w) { return s.density(w); }, 0.2 * closed, 5.0 * closed);
    CHECK(found == Approx(closed).epsilon(1e-6));
  }
}

TEST_CASE("the Pierson-Moskowitz and JONSWAP spectra peak at 2 pi / T_p", "[waves]") {
  for (auto kind : {SpectrumKind::pierson_moskowitz, SpectrumKind::jonswap}) {
    const WaveSpectrum s({kind, 0.02, 0.55, 3.3});
    const double wp = 2.0 * usv::pi / 0.55;
    CHECK(s.peak_frequency() == Approx(wp).epsilon(1e-14));
    CHECK(argmax([&](double w) { return s.density(w); }, 0.5 * wp, 2.0 * wp) == Approx(wp).epsilon(1e-6));
  }
}

TEST_CASE("the zeroth moments are 173 H^2 / (4 * 691) for ITTC and H_s^2 / 16 for Pierson-Moskowitz", "[waves]") {
  // int A w^-5 exp(-B w^-4) dw = A / (4 B): for eq. (13) that is 173 H^2 / (4 * 691).
  const double h = 0.02;
  const WaveSpectrum ittc({SpectrumKind::ittc, h, 0.55, 3.3});
  const WaveSpectrum pm({SpectrumKind::pierson_moskowitz, h, 0.55, 3.3});
  const WaveSpectrum jonswap({SpectrumKind::jonswap, h, 0.55, 3.3});
  auto m0 = [](const WaveSpectrum& s) { return integrate([&](double w) { return s.density(w); }, 0.0, 400.0, 200000); };
  CHECK(m0(ittc) == Approx(173.0 * h * h / (4.0 * 691.0)).epsilon(1e-6));
  CHECK(m0(pm) == Approx(h * h / 16.0).epsilon(1e-6));
  CHECK(m0(jonswap) == Approx(h * h / 16.0).epsilon(1e-6));
}

TEST_CASE("JONSWAP's zeroth moment is H_s^2 / 16 for any peak enhancement, where 1 - 0.287 ln(gamma) drifts", "[waves]") {
  const double h = 0.03, tp = 0.7;
  auto m0 = [](const WaveSpectrum& s) { return integrate([&](double w) { return s.density(w); }, 0.0, 400.0, 400000); };
  for (double gamma : {1.0, 2.0, 3.3, 7.0, 10.0, 20.0}) {
    INFO("gamma = " << gamma);
    CHECK(m0(WaveSpectrum({SpectrumKind::jonswap, h, tp, gamma})) == Approx(h * h / 16.0).epsilon(1e-6));
  }
  // The approximate factor, against the exact mean of the peak factor: 7% off at gamma = 10.
  CHECK(jonswap_enhancement_mean(1.0) == 1.0);
  CHECK((1.0 - 0.287 * std::log(10.0)) * jonswap_enhancement_mean(10.0) == Approx(0.93).margin(0.01));
  CHECK((1.0 - 0.287 * std::log(20.0)) * jonswap_enhancement_mean(20.0) == Approx(0.61).margin(0.02));
}

TEST_CASE("the ITTC spectrum's period is its mean period: the peak lies at 1.2958 T, and T1 = 2 pi m0 / m1 equals T", "[waves]") {
  const double h = 0.02, t = 0.55;
  const WaveSpectrum ittc({SpectrumKind::ittc, h, t, 3.3});
  CHECK(2.0 * usv::pi / ittc.peak_frequency() == Approx(1.2958 * t).epsilon(1e-4));
  const double m0 = integrate([&](double w) { return ittc.density(w); }, 0.0, 400.0, 400000);
  const double m1 = integrate([&](double w) { return w * ittc.density(w); }, 0.0, 400.0, 400000);
  CHECK(2.0 * usv::pi * m0 / m1 == Approx(t).epsilon(1e-3));
}

TEST_CASE("the spectrum is zero and finite at and below zero frequency", "[waves]") {
  const WaveSpectrum s({SpectrumKind::ittc, 0.02, 0.55, 3.3});
  CHECK(s.density(0.0) == 0.0);
  CHECK(s.density(-1.0) == 0.0);
  CHECK(s.density(1e-300) == 0.0);
  CHECK(std::isfinite(s.density(1e300)));
}

TEST_CASE("the spreading function integrates to one over a half circle centred on the main direction", "[waves]") {
  const double main = 0.5 * usv::pi;
  CHECK(integrate([&](double t) { return spreading(t, main); }, 0.0, usv::pi) == Approx(1.0).epsilon(1e-10));
  CHECK(spreading(main, main) == Approx(2.0 / usv::pi));
  CHECK(spreading(main + 0.3, main) == Approx(spreading(main - 0.3, main)));
  CHECK(spreading(main + 0.5 * usv::pi + 0.01, main) == 0.0);
  // Wraps across 0: a main direction of 10 deg spreads to 350 deg too.
  CHECK(spreading(2.0 * usv::pi - 0.1, 0.1) == Approx(2.0 / usv::pi * std::cos(0.2) * std::cos(0.2)));
}

TEST_CASE("a non-positive wave height or period is rejected with a clear error", "[waves]") {
  CHECK_THROWS_AS(WaveSpectrum({SpectrumKind::ittc, 0.0, 0.55, 3.3}), usv::ConfigError);
  CHECK_THROWS_AS(WaveSpectrum({SpectrumKind::ittc, -0.02, 0.55, 3.3}), usv::ConfigError);
  CHECK_THROWS_AS(WaveSpectrum({SpectrumKind::ittc, 0.02, 0.0, 3.3}), usv::ConfigError);
  CHECK_THROWS_WITH(WaveSpectrum({SpectrumKind::pierson_moskowitz, 0.02, -1.0, 3.3}),
                    Catch::Contains("peak period"));
  CHECK_THROWS_WITH(WaveSpectrum({SpectrumKind::jonswap, 0.02, 0.55, 0.5}), Catch::Contains("gamma"));
}
