#include <catch2/catch.hpp>

#include <set>
#include <string>

#include "core/errors.hpp"
#include "studies/scenario.hpp"
#include "studies/study/grid.hpp"

using namespace usv;

TEST_CASE("a 3-vector grid takes its values separated by semicolons and keeps the commas of each vector") {
  const auto schema = scenario_schema();
  const GridAxis axis = parse_grid("initial.eta=-1,-2,-pi/6; -0.5,-6,pi/6;1,-2.5,-2*pi/3", schema);
  CHECK(axis.key == "initial.eta");
  REQUIRE(axis.values.size() == 3);
  CHECK(axis.values[0] == "-1,-2,-pi/6");
  CHECK(axis.values[1] == "-0.5,-6,pi/6");
  CHECK(axis.values[2] == "1,-2.5,-2*pi/3");
}

TEST_CASE("a scalar grid takes commas or semicolons, and an integer key an inclusive range") {
  const auto schema = scenario_schema();
  CHECK(parse_grid("pt-ntsmc.predefined_time=1,2;3", schema).values == std::vector<std::string>{"1", "2", "3"});
  const GridAxis steps = parse_grid("solver.max_steps=10..14", schema);
  CHECK(steps.values == std::vector<std::string>{"10", "11", "12", "13", "14"});
}

TEST_CASE("the product of grids has every combination once, the first grid varying slowest") {
  const auto schema = scenario_schema();
  const auto axes = parse_grids({"pt-ntsmc.predefined_time=1,2,3", "simulation.duration=5;6", "solver.rtol=1e-6,1e-7"},
                                schema);
  const auto points = cartesian_product(axes);
  REQUIRE(points.size() == 12);
  std::set<std::string> distinct;
  for (const auto& p : points) {
    REQUIRE(p.size() == 3);
    distinct.insert(p[0].second + "|" + p[1].second + "|" + p[2].second);
  }
  CHECK(distinct.size() == 12);
  CHECK(points[0][0].second == "1");
  CHECK(points[0][2].second == "1e-6");
  CHECK(points[1][2].second == "1e-7");  // the last grid changes first
  CHECK(points[1][0].second == "1");
  CHECK(points[4][0].second == "2");  // the first grid changes every 2 x 2 points
  CHECK(cartesian_product({}).size() == 1);
}

TEST_CASE("a bad grid is refused with the key, the value and what is allowed") {
  const auto schema = scenario_schema();
  try {
    parse_grid("pt-ntsmc.alhpa=1.2", schema);
    FAIL("an unknown key was accepted");
  } catch (const ConfigError& e) {
    CHECK_THAT(e.what(), Catch::Contains("pt-ntsmc.alhpa") && Catch::Contains("pt-ntsmc.alpha"));
  }
  try {
    parse_grid("pt-ntsmc.alpha=1.2,2.5", schema);
    FAIL("an out-of-range value was accepted");
  } catch (const ConfigError& e) {
    CHECK_THAT(e.what(), Catch::Contains("2.5") && Catch::Contains("1 < value < 2"));
  }
  CHECK_THROWS_AS(parse_grid("initial.eta=-1,-2", schema), ConfigError);  // a 3-vector needs three numbers
  CHECK_THROWS_AS(parse_grid("pt-ntsmc.alpha=1.2,,1.3", schema), ConfigError);
  CHECK_THROWS_AS(parse_grid("no-equals-sign", schema), ConfigError);
  CHECK_THROWS_AS(parse_grids({"solver.rtol=1e-6", "solver.rtol=1e-7"}, schema), ConfigError);
}
