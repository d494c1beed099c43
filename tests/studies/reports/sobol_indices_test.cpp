// Sobol indices by Saltelli's design (studies/reports/sobol_indices.cpp), on the Ishigami function.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "usvtrack/studies/drivers/ensemble_design.hpp"
#include "usvtrack/studies/reports/sobol_indices.hpp"

using namespace usv;

namespace {

constexpr double pi = 3.14159265358979323846;

// Ishigami: sin x1 + 7 sin^2 x2 + 0.1 x3^4 sin x1 on [-pi, pi]^3 (a = 7, b = 0.1).
double ishigami(double x1, double x2, double x3) {
  return std::sin(x1) + 7.0 * std::sin(x2) * std::sin(x2) + 0.1 * std::pow(x3, 4) * std::sin(x1);
}

// A and B from the two halves of a 6-dimensional Sobol design, and the mixes A_B^i.
std::vector<SaltelliPoint> ishigami_points(std::size_t n) {
  const std::vector<double> u = design_points(EnsembleDesign::sobol, n, 6, 9);
  std::vector<SaltelliPoint> points(n);
  const auto x = [&](std::size_t j, std::size_t d) { return -pi + 2.0 * pi * u[j * 6 + d]; };
  for (std::size_t j = 0; j < n; ++j) {
    const double a[3] = {x(j, 0), x(j, 1), x(j, 2)}, b[3] = {x(j, 3), x(j, 4), x(j, 5)};
    points[j].a = ishigami(a[0], a[1], a[2]);
    points[j].b = ishigami(b[0], b[1], b[2]);
    for (int i = 0; i < 3; ++i) {
      double m[3] = {a[0], a[1], a[2]};
      m[i] = b[i];
      points[j].mixed.push_back(ishigami(m[0], m[1], m[2]));
    }
  }
  return points;
}

}  // namespace

TEST_CASE("Saltelli's and Jansen's estimators give the Ishigami function's analytic Sobol indices") {
  const auto points = ishigami_points(8192);
  const double first[3] = {0.3139, 0.4424, 0.0}, total[3] = {0.5576, 0.4424, 0.2437};
  for (std::size_t i = 0; i < 3; ++i) {
    INFO("input " << i + 1);
    const SobolIndex s = sobol_index(points, i, 0.95, 300, 100 + i);
    REQUIRE(s.first);
    REQUIRE(s.total);
    CHECK(s.points == 8192);
    CHECK(*s.first == Approx(first[i]).margin(0.02));
    CHECK(*s.total == Approx(total[i]).margin(0.02));
    // The intervals hold the estimate and, with a little slack for the quasi-random design's own error, the truth.
    CHECK(*s.first_low <= *s.first);
    CHECK(*s.first_high >= *s.first);
    CHECK(*s.first_low - 0.01 <= first[i]);
    CHECK(*s.first_high + 0.01 >= first[i]);
    CHECK(*s.total_low - 0.01 <= total[i]);
    CHECK(*s.total_high + 0.01 >= total[i]);
    CHECK(s.resamples == 300);
  }
  // The variance of Ishigami is a^2/8 + b pi^4/5 + b^2 pi^8/18 + 1/2 = 13.8446.
  CHECK(sobol_index(points, 0, 0.95, 10, 1).variance == Approx(13.8446).epsilon(0.02));
}

TEST_CASE("an input that f does not read has zero indices, and one that is all of f equal first and total ones") {
  // f(A_B^1) = f(B): changing input 1 changes all of f; f(A_B^2) = f(A): input 2 changes nothing.
  // With A's and B's values the same set (a permutation), the estimators make S_1 = ST_1 exactly.
  std::vector<SaltelliPoint> points;
  for (int j = 0; j < 20; ++j) {
    const double a = j, b = (7 * j) % 20;
    points.push_back({a, b, {b, a}});
  }
  const SobolIndex all = sobol_index(points, 0, 0.95, 200, 1), none = sobol_index(points, 1, 0.95, 200, 1);
  REQUIRE(all.first);
  REQUIRE(none.first);
  CHECK(*all.first == Approx(*all.total));
  CHECK(*all.total > 0.5);
  CHECK(*none.first == 0.0);
  CHECK(*none.total == 0.0);
  CHECK(*none.first_low == 0.0);
  CHECK(*none.total_high == 0.0);
}

TEST_CASE("Sobol indices leave out the base points where a value is undefined, and need a variance") {
  std::vector<SaltelliPoint> points;
  for (int j = 0; j < 20; ++j) {
    const double b = (7 * j) % 20;
    points.push_back({static_cast<double>(j), b, {j % 3 == 0 ? std::nullopt : std::optional<double>(b)}});
  }
  points[1].a.reset();
  const SobolIndex s = sobol_index(points, 0, 0.95, 50, 1);
  CHECK(s.points == 12);  // j = 0, 3, ..., 18 (no mix) and j = 1 (no f(A)) left out
  CHECK(s.first);
  const std::vector<SaltelliPoint> flat(10, SaltelliPoint{2.0, 2.0, {2.0}});
  CHECK_FALSE(sobol_index(flat, 0, 0.95, 50, 1).first);  // V = 0: no index
  CHECK(sobol_index(flat, 0, 0.95, 50, 1).points == 10);
  CHECK_FALSE(sobol_index(points, 5, 0.95, 50, 1).first);  // no such input
  CHECK(sobol_index({points[2]}, 0, 0.95, 50, 1).points == 1);
  CHECK_FALSE(sobol_index({points[2]}, 0, 0.95, 50, 1).first);
}
