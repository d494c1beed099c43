#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/drivers/ensemble_design.hpp"

using namespace usv;

TEST_CASE("every design is reproducible from its seed, and another seed gives other points") {
  for (const auto design : {EnsembleDesign::random, EnsembleDesign::latin_hypercube, EnsembleDesign::sobol}) {
    const auto a = design_points(design, 16, 3, 7);
    CHECK(a == design_points(design, 16, 3, 7));
    CHECK(a != design_points(design, 16, 3, 8));
    REQUIRE(a.size() == 48);
    CHECK(std::all_of(a.begin(), a.end(), [](double u) { return u > 0.0 && u < 1.0; }));
  }
}

TEST_CASE("a Latin hypercube puts one member in each of the N strata of every dimension") {
  const std::size_t n = 20, d = 4;
  const auto points = design_points(EnsembleDesign::latin_hypercube, n, d, 3);
  for (std::size_t j = 0; j < d; ++j) {
    std::set<std::size_t> strata;
    for (std::size_t i = 0; i < n; ++i) strata.insert(static_cast<std::size_t>(points[i * d + j] * n));
    CHECK(strata.size() == n);
  }
}

TEST_CASE("a Sobol design fills the unit square more evenly than independent draws") {
  // The largest empty-cell count of an 8 x 8 grid over 64 points: a (0, m, 2)-net in base 2 with a
  // digital shift leaves none empty; independent draws leave about 64 e^-1 = 24 of them.
  const auto empty_cells = [](const std::vector<double>& p) {
    std::set<int> filled;
    for (std::size_t i = 0; i < p.size(); i += 2) filled.insert(int(p[i] * 8) * 8 + int(p[i + 1] * 8));
    return 64 - static_cast<int>(filled.size());
  };
  CHECK(empty_cells(design_points(EnsembleDesign::sobol, 64, 2, 5)) == 0);
  CHECK(empty_cells(design_points(EnsembleDesign::random, 64, 2, 5)) > 10);
}

TEST_CASE("a design is named by its word, and an unknown word lists the allowed ones") {
  CHECK(parse_ensemble_design("lhs", "--design") == EnsembleDesign::latin_hypercube);
  CHECK(parse_ensemble_design("sobol", "--design") == EnsembleDesign::sobol);
  CHECK(std::string(design_name(EnsembleDesign::random)) == "random");
  CHECK_THROWS_WITH(parse_ensemble_design("halton", "--design"),
                    Catch::Contains("--design 'halton'") && Catch::Contains("random") && Catch::Contains("lhs") &&
                        Catch::Contains("sobol"));
}

TEST_CASE("Saltelli's design puts A, B and A with each coordinate from B at every base point") {
  const std::size_t d = 3, n = 8;
  const auto p = design_points(EnsembleDesign::saltelli, saltelli_members(n, d), d, 4);
  REQUIRE(p.size() == n * (d + 2) * d);
  CHECK(saltelli_members(n, d) == 40);
  // A and B are the two halves of the Sobol design of 2d dimensions from the same seed.
  const auto ab = design_points(EnsembleDesign::sobol, n, 2 * d, 4);
  for (std::size_t j = 0; j < n; ++j) {
    const auto at = [&](std::size_t r, std::size_t i) { return p[(j * (d + 2) + r) * d + i]; };
    for (std::size_t i = 0; i < d; ++i) {
      CHECK(at(0, i) == ab[j * 2 * d + i]);
      CHECK(at(1, i) == ab[j * 2 * d + d + i]);
      for (std::size_t m = 0; m < d; ++m) CHECK(at(2 + m, i) == (i == m ? at(1, i) : at(0, i)));
    }
  }
  CHECK(parse_ensemble_design("saltelli", "--design") == EnsembleDesign::saltelli);
  CHECK(std::string(design_name(EnsembleDesign::saltelli)) == "saltelli");
}
