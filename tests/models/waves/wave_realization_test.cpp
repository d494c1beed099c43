#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/types.hpp"
#include "usvtrack/models/waves/wave_realization.hpp"

using namespace usv::waves;

namespace {

template <class F>
double integrate(F f, double a, double b, int n = 200000) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += f(a + i * h) * (i % 2 ? 4.0 : 2.0);
  return s * h / 3.0;
}

// int_0^w_max S dw * int_theta_min^theta_max phi dtheta: the truncated directional spectrum.
double truncated_variance(const RealizationSettings& s) {
  const WaveSpectrum spectrum(s.spectrum);
  const double m0 = integrate([&](double w) { return spectrum.density(w); }, 0.0, s.frequency_max);
  if (s.crest == CrestKind::long_crested) return m0;
  return m0 * integrate([&](double t) { return spreading(t, s.main_direction); }, s.direction_min, s.direction_max);
}

}  // namespace

TEST_CASE("the realized variance matches the integral of the truncated directional spectrum within 1%", "[waves]") {
  RealizationSettings s;  // the paper's sea: Hs 0.02 m, Tp 0.55 s, 50 x 50, 25-155 deg
  const double expected = truncated_variance(s);
  // Band centres: the midpoint rule of the double integral.
  s.frequency_selection = BandSelection::band_centre;
  CHECK(realized_variance(make_realization(s)) == Approx(expected).epsilon(0.01));
  s.crest = CrestKind::long_crested;
  CHECK(realized_variance(make_realization(s)) == Approx(truncated_variance(s)).epsilon(0.01));
}

TEST_CASE("random in-band frequencies give an unbiased realized variance: the mean over 200 seeds is within 1%", "[waves]") {
  // One uniform draw per band is a stratified estimate of the integral: its mean is exact,
  // a single realization scatters around it (the spread is printed for the record).
  RealizationSettings s;
  const double expected = truncated_variance(s);
  double sum = 0.0, lowest = 1e300, highest = 0.0;
  const int seeds = 200;
  for (int seed = 1; seed <= seeds; ++seed) {
    s.seed = static_cast<std::uint64_t>(seed);
    const double v = realized_variance(make_realization(s));
    sum += v;
    lowest = std::min(lowest, v);
    highest = std::max(highest, v);
  }
  INFO("single realizations: " << lowest / expected << " to " << highest / expected << " of the integral");
  CHECK(sum / seeds == Approx(expected).epsilon(0.01));
  CHECK(lowest > 0.8 * expected);
  CHECK(highest < 1.2 * expected);
}

TEST_CASE("each representative frequency lies in its band and each direction in its range (Remark 1)", "[waves]") {
  RealizationSettings s;
  s.direction_selection = BandSelection::random_in_band;
  const WaveRealization r = make_realization(s);
  REQUIRE(r.size() == 2500);
  const double d_omega = 7.0 * usv::pi / 25.0, d_theta = 13.0 * usv::pi / 900.0;  // section 3's intervals
  for (std::size_t c = 0; c < r.size(); ++c) {
    CHECK(r.omega[c] >= r.band[c] * d_omega);
    CHECK(r.omega[c] < (r.band[c] + 1) * d_omega * (1 + 1e-15));
    CHECK(r.theta[c] >= s.direction_min + r.direction[c] * d_theta * (1 - 1e-15));
    CHECK(r.theta[c] < s.direction_min + (r.direction[c] + 1) * d_theta * (1 + 1e-15));
    CHECK(r.phase[c] >= 0.0);
    CHECK(r.phase[c] < 2.0 * usv::pi);
    CHECK(r.band[c] * 50 + r.direction[c] == static_cast<int>(c));
  }
}

TEST_CASE("band-edge and band-centre selections place frequencies at the upper edge and the middle of each band", "[waves]") {
  RealizationSettings s;
  const double d_omega = s.frequency_max / 50;
  s.frequency_selection = BandSelection::band_edge;
  const WaveRealization edge = make_realization(s);
  s.frequency_selection = BandSelection::band_centre;
  const WaveRealization centre = make_realization(s);
  for (std::size_t c = 0; c < edge.size(); c += 50) {
    CHECK(edge.omega[c] == Approx((edge.band[c] + 1) * d_omega).epsilon(1e-14));
    CHECK(centre.omega[c] == Approx((centre.band[c] + 0.5) * d_omega).epsilon(1e-14));
  }
}

TEST_CASE("the same seed gives the same realization and another seed another one", "[waves]") {
  RealizationSettings s;
  s.seed = 17;
  const WaveRealization a = make_realization(s), b = make_realization(s);
  CHECK(a.omega == b.omega);
  CHECK(a.phase == b.phase);
  CHECK(a.amplitude == b.amplitude);
  s.seed = 18;
  const WaveRealization c = make_realization(s);
  CHECK(a.phase != c.phase);
  CHECK(a.omega != c.omega);
}

TEST_CASE("the uniform source is mt19937_64 mapped as (x >> 11) * 2^-53", "[waves]") {
  // The standard fixes the 10000th output of a default-seeded std::mt19937_64.
  UniformSource u(5489u);
  double value = 0.0;
  for (int i = 0; i < 10000; ++i) value = u.next();
  CHECK(value == static_cast<double>(9981545732273789042ull >> 11) * 0x1.0p-53);
}

TEST_CASE("a long-crested sea has one direction, the main one, carrying the whole spectrum", "[waves]") {
  RealizationSettings s;
  s.crest = CrestKind::long_crested;
  const WaveRealization r = make_realization(s);
  REQUIRE(r.size() == 50);
  for (std::size_t c = 0; c < r.size(); ++c) CHECK(r.theta[c] == s.main_direction);
}

TEST_CASE("bad realization settings are rejected before anything is made", "[waves]") {
  RealizationSettings s;
  s.frequency_bands = 0;
  CHECK_THROWS_WITH(make_realization(s), Catch::Contains("frequency_bands"));
  s = {};
  s.directions = 0;
  CHECK_THROWS_WITH(make_realization(s), Catch::Contains("directions"));
  s = {};
  s.direction_min = -0.1;
  CHECK_THROWS_WITH(make_realization(s), Catch::Contains("[0, 360)"));
  s = {};
  s.main_direction = 2.0 * usv::pi;
  CHECK_THROWS_AS(make_realization(s), usv::ConfigError);
  s = {};
  s.direction_max = s.direction_min;
  CHECK_THROWS_WITH(make_realization(s), Catch::Contains("empty"));
  s = {};
  s.frequency_max = 0.0;
  CHECK_THROWS_AS(make_realization(s), usv::ConfigError);
  s = {};
  s.spectrum.significant_height = 0.0;
  CHECK_THROWS_AS(make_realization(s), usv::ConfigError);
}
