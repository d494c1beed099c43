// The [wind] section: Blendermann's loads against hand computations, the NORSOK gust spectrum and its
// harmonics (models/environment/wind.hpp).
#include <catch2/catch.hpp>

#include <cmath>

#include "usvtrack/models/environment/wind.hpp"

using namespace usv;

namespace {
WindParameters steady(double speed, double direction) {
  WindParameters p;
  p.speed = speed;
  p.direction = direction;
  p.gust = GustSpectrum::none;
  return p;
}
}  // namespace

TEST_CASE("a beam wind on a vessel at rest pushes it sideways with C_Y = CD_t and yaws it by s_L / L_oa") {
  // 2 m/s towards east on a vessel heading north: the wind comes from port, gamma_rw = 90 degrees.
  const WindDisturbance wind(steady(2.0, 90.0));
  const Vec3 tau = wind.force(0.0, Vec3::Zero(), Vec3::Zero());
  const double q = 0.5 * 1.225 * 2.0 * 2.0;  // 2.45 Pa
  CHECK(tau[0] == Approx(0.0).margin(1e-15));
  CHECK(tau[1] == Approx(q * 0.90 * 0.0980));           // 0.21609 N
  CHECK(tau[2] == Approx(q * 0.90 * 0.214 * 0.0980));   // (s_L / L_oa) C_Y A_L L_oa = 0.04624326 N m
  CHECK(tau[1] == Approx(0.21609));
  double signals[5];
  wind.signals(0.0, Vec3::Zero(), Vec3::Zero(), signals);
  CHECK(signals[3] == 2.0);
  CHECK(signals[4] == Approx(pi / 2));
}

TEST_CASE("the wind load at 45 and 135 degrees off the bow is Blendermann's formula evaluated by hand") {
  // gamma_rw = 45 degrees: the wind blows towards 135 degrees on a vessel heading north at rest.
  // CD_l = 0.55 * 0.0449 / 0.0980 = 0.25199; den = 1 - 0.55 / 2 * (1 - 0.25199 / 0.90) * sin^2(90 deg) = 0.80200
  const Vec3 bow = WindDisturbance(steady(2.0, 135.0)).force(0.0, Vec3::Zero(), Vec3::Zero());
  CHECK(bow[0] == Approx(-0.053344228339328933).epsilon(1e-12));  // 2.45 * -0.55 cos(45) / den * A_F
  CHECK(bow[1] == Approx(0.19052281593556633).epsilon(1e-12));    // 2.45 * 0.90 sin(45) / den * A_L
  CHECK(bow[2] == Approx(0.07457471594020858).epsilon(1e-12));    // 2.45 (0.214/1.255 + 0.18 pi/4) C_Y A_L L_oa
  // 135 degrees (towards 45 degrees): the stern's CD_l,AF = 0.80, den = 0.83700
  const Vec3 stern = WindDisturbance(steady(2.0, 45.0)).force(0.0, Vec3::Zero(), Vec3::Zero());
  CHECK(stern[0] == Approx(0.07434714736775681).epsilon(1e-12));
  CHECK(stern[1] == Approx(0.18255619147650756).epsilon(1e-12));
  CHECK(stern[2] == Approx(0.00667764167016195).epsilon(1e-12));
  // the mirror image: from starboard, the side force and the yaw moment change sign
  const Vec3 mirrored = WindDisturbance(steady(2.0, 225.0)).force(0.0, Vec3::Zero(), Vec3::Zero());
  CHECK(mirrored[0] == Approx(bow[0]));
  CHECK(mirrored[1] == Approx(-bow[1]));
  CHECK(mirrored[2] == Approx(-bow[2]));
}

TEST_CASE("the wind load follows the relative wind: a head wind brakes, a vessel moving with the wind feels none") {
  const WindDisturbance wind(steady(1.5, 0.0));  // towards north
  // heading south into it: gamma_rw = 0, C_X = -CD_l,AF(bow) = -0.55
  const Vec3 head = wind.force(0.0, Vec3{0, 0, pi}, Vec3::Zero());
  CHECK(head[0] == Approx(0.5 * 1.225 * 1.5 * 1.5 * -0.55 * 0.0449));
  CHECK(head[1] == Approx(0.0).margin(1e-15));
  // heading north at 1.5 m/s: no relative wind
  CHECK(wind.force(0.0, Vec3::Zero(), Vec3{1.5, 0, 0}).norm() < 1e-15);
  // surging at 0.5 m/s into the head wind: V_rw = 2 m/s
  const Vec3 faster = wind.force(0.0, Vec3{0, 0, pi}, Vec3{0.5, 0, 0});
  CHECK(faster[0] == Approx(0.5 * 1.225 * 4.0 * -0.55 * 0.0449));
}

TEST_CASE("the gust harmonics carry the variance of the Froude-scaled NORSOK spectrum over their band") {
  WindParameters p;
  p.speed = 1.8;  // 15 m/s at full scale for 1:70
  const auto gusts = gust_components(p);
  REQUIRE(gusts.size() == 200);
  double realised = 0.0;
  for (const auto& g : gusts) realised += 0.5 * g.amplitude * g.amplitude;
  // the integral of S_model(f) = S(f / sqrt(70)) / 70^1.5 over [0.005, 2] Hz, by Simpson's rule in log f
  const double root = std::sqrt(70.0), u = root * 1.8;
  const int n = 20000;
  const double a = std::log(0.005), b = std::log(2.0), h = (b - a) / n;
  double integral = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double f = std::exp(a + i * h);
    const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    integral += w * f * norsok_spectrum(u, f / root) / (70.0 * root);
  }
  integral *= h / 3.0;
  CHECK(realised == Approx(integral).epsilon(0.02));
  // the time series of the gusts has that variance too
  const WindDisturbance wind(p);
  double sum = 0.0, sum2 = 0.0;
  const int samples = 200000;
  for (int i = 0; i < samples; ++i) {
    const double g = wind.speed_at(i * 0.05) - 1.8;
    sum += g;
    sum2 += g * g;
  }
  CHECK(sum2 / samples - (sum / samples) * (sum / samples) == Approx(realised).epsilon(0.05));
}

TEST_CASE("the NORSOK spectrum is the standard's formula at 10 m") {
  // S(f) = 320 (U/10)^2 / (1 + f~^0.468)^(5/(3 0.468)), f~ = 172 f (U/10)^(-3/4): at U = 10, f = 1/172 Hz, f~ = 1
  CHECK(norsok_spectrum(10.0, 1.0 / 172.0) == Approx(320.0 / std::pow(2.0, 5.0 / (3.0 * 0.468))));
  CHECK(norsok_spectrum(20.0, 0.0) == Approx(320.0 * 4.0));
}

TEST_CASE("the gusts are the same for the same seed and differ for another") {
  WindParameters p;
  p.speed = 1.0;
  const auto a = gust_components(p), b = gust_components(p);
  p.gust_seed = 2;
  const auto c = gust_components(p);
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].frequency == b[i].frequency);
    CHECK(a[i].phase == b[i].phase);
  }
  CHECK(a[0].phase != c[0].phase);
  p.speed = 0.0;
  CHECK(gust_components(p).empty());
}

TEST_CASE("a gust band whose lowest frequency is not below its highest is refused naming both keys") {
  WindParameters p;
  p.speed = 1.0;
  p.gust_frequency_min = 3.0;
  CHECK_THROWS_WITH(p.check("wind."),
                    Catch::Contains("wind.gust_frequency_min") && Catch::Contains("wind.gust_frequency_max"));
  p.gust = GustSpectrum::none;
  CHECK_NOTHROW(p.check("wind."));
}
