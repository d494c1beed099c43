#include <catch2/catch.hpp>

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/execution/grid.hpp"
#include "usvtrack/studies/execution/run_list.hpp"

using namespace usv;

TEST_CASE("a 3-vector grid takes its values separated by semicolons and keeps the commas of each vector") {
  const auto schema = scenario_schema();
  const GridAxis axis = parse_grid("initial.eta=-1,-2,-pi/6; -0.5,-6,pi/6;1,-2.5,-2*pi/3", schema);
  CHECK(axis.key == "initial.eta");
  REQUIRE(axis.size() == 3);
  CHECK(axis.value(0) == "-1,-2,-pi/6");
  CHECK(axis.value(1) == "-0.5,-6,pi/6");
  CHECK(axis.value(2) == "1,-2.5,-2*pi/3");
}

TEST_CASE("a scalar grid takes commas or semicolons, and an integer key an inclusive range") {
  const auto schema = scenario_schema();
  CHECK(parse_grid("pt-ntsmc.predefined_time=1,2;3", schema).values() == std::vector<std::string>{"1", "2", "3"});
  const GridAxis steps = parse_grid("solver.max_steps=10..14", schema);
  CHECK(steps.values() == std::vector<std::string>{"10", "11", "12", "13", "14"});
}

TEST_CASE("the product of grids has every combination once, the first grid varying slowest") {
  const auto schema = scenario_schema();
  const auto axes = parse_grids({"pt-ntsmc.predefined_time=1,2,3", "simulation.duration=5;6", "solver.rtol=1e-6,1e-7"},
                                schema);
  const std::size_t count = grid_size(axes);
  REQUIRE(count == 12);
  std::vector<std::vector<std::pair<std::string, std::string>>> points;
  for (std::size_t i = 0; i < count; ++i) points.push_back(grid_point(axes, i));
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
  CHECK(points[11][0].second == "3");
  CHECK(grid_size({}) == 1);
  CHECK(grid_point({}, 0).empty());
}

TEST_CASE("an integer range is held as its two ends and gives every value between them in order") {
  const auto schema = scenario_schema();
  // Listed values and ranges mix on one axis, in the order given.
  const GridAxis axis = parse_grid("waves.seed=7, 1..3, 20..1000019", schema);
  REQUIRE(axis.size() == 1 + 3 + 1000000);
  CHECK(axis.pieces().size() == 3);  // not a million texts
  CHECK(axis.value(0) == "7");
  CHECK(axis.value(1) == "1");
  CHECK(axis.value(3) == "3");
  CHECK(axis.value(4) == "20");
  CHECK(axis.value(500004) == "500020");
  CHECK(axis.value(1000003) == "1000019");
  // The ends are checked against the key's bounds, which hold for every value between.
  CHECK_THROWS_AS(parse_grid("solver.max_steps=0..5", schema), ConfigError);
}

TEST_CASE("the runs of a grid study are built by index with zero-padded labels and their own folders") {
  const auto schema = scenario_schema();
  const StudyRuns runs =
      StudyRuns::grid(parse_grids({"pt-ntsmc.predefined_time=1,2", "waves.seed=1..500"}, schema));
  REQUIRE(runs.size() == 1000);
  const StudyRunSpec first = runs.at(0), later = runs.at(537);
  CHECK(first.label == "000");
  CHECK(first.subdir == "runs/000");
  // A listed value is set as its text, a range's value as its integer.
  CHECK(first.overrides == std::vector<std::string>{"pt-ntsmc.predefined_time=1"});
  CHECK(first.integers == std::vector<std::pair<std::string, long>>{{"waves.seed", 1}});
  CHECK(later.label == "537");
  CHECK(later.subdir == "runs/537");
  // 537 = 1 x 500 + 37: the second predefined time, the 38th seed.
  CHECK(later.parameters ==
        std::vector<std::pair<std::string, std::string>>{{"pt-ntsmc.predefined_time", "2"}, {"waves.seed", "38"}});
  CHECK(runs.at(999).label == "999");
  CHECK(StudyRuns::grid({}).size() == 1);  // no axes: one run of the config as it is
}

TEST_CASE("a grid with more points than can be counted is refused") {
  const auto schema = scenario_schema();
  const auto axes = parse_grids({"waves.seed=1..4000000000", "solver.max_steps=1..4000000000",
                                 "solver.max_order=1..2"}, schema);
  CHECK_THROWS_AS(grid_size(axes), ConfigError);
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

TEST_CASE("a grid's errors name where it was given: --grid, or the line of a plan") {
  const ParameterSchema schema = scenario_schema();
  CHECK_THROWS_WITH(parse_grid("pt-ntsmc.alpha=1.2,5", schema), Catch::Contains("--grid pt-ntsmc.alpha"));
  const std::string plan = "reproduce.ini:12 (grid)";
  CHECK_THROWS_WITH(parse_grid("pt-ntsmc.alpha=1.2,5", schema, plan),
                    Catch::Contains(plan + " pt-ntsmc.alpha") && !Catch::Contains("--grid pt-ntsmc"));
  CHECK_THROWS_WITH(parse_grid("pt-ntsmc.alhpa=1", schema, plan), Catch::StartsWith(plan + ": unknown key"));
  CHECK_THROWS_WITH(parse_grids({"waves.seed=1..3", "waves.seed=4"}, schema, plan),
                    Catch::StartsWith(plan + ": key 'waves.seed' is given twice"));
}
