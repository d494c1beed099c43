#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/setup/scenario_source.hpp"
#include "tests/studies/cli_test_support.hpp"

using namespace usv;
namespace fs = std::filesystem;

TEST_CASE("a scenario source holds the text it read and resolves from it after the file is gone") {
  const fs::path path = usv::testing::scratch_path("source.ini");
  {
    std::ofstream out(path);
    out << "[simulation]\nduration = 0.7\n";
  }
  const ScenarioSource source(path.string());
  fs::remove(path);
  CHECK(source.text() == "[simulation]\nduration = 0.7\n");
  CHECK(source.sets("simulation.duration"));
  CHECK_FALSE(source.sets("simulation.output_interval"));
  const ParameterValues values = source.resolve({"output.timeseries=false"});
  CHECK(values.real("simulation.duration") == 0.7);
  CHECK(values.provenance().config_file == path.string());
  CHECK(values.provenance().keys_from_file == 1);
  CHECK(values.provenance().keys_from_command_line == 1);
  // The same text under the same name is the same source, whether read or received.
  CHECK(ScenarioSource::from_text(path.string(), source.text()).resolve({}).all() == source.resolve({}).all());
}

TEST_CASE("an integer setting enters the values as that integer, after the overrides, named by its origin") {
  const ScenarioSource none;
  const long top = 9007199254740992L;
  const ParameterValues values = none.resolve({"waves.seed=3"}, {}, {{"waves.seed", top, "--seeds (the seed key)"}});
  CHECK(values.text("waves.seed") == "9007199254740992");
  CHECK(values.integer("waves.seed") == top);
  CHECK_THROWS_WITH(none.resolve({}, {}, {{"waves.seed", top + 1, "--seeds (the seed key)"}}),
                    Catch::Contains("--seeds (the seed key)") && Catch::Contains("9007199254740993"));
}

TEST_CASE("A config's [claims] section is verify's: its lines are kept in file order and are no scenario keys") {
  const ScenarioSource source = ScenarioSource::from_text(
      "c.ini", "[simulation]\nduration = 2\n[claims]\nsettled = always[T, t_end] abs(e_x) <= tol_x  # x settles\n"
               "bounded = always abs(e_y) <= 5\n[solver]\nrtol = 1e-6\n");
  REQUIRE(source.claims().size() == 2);
  CHECK(source.claims()[0].name == "settled");
  CHECK(source.claims()[0].formula == "always[T, t_end] abs(e_x) <= tol_x");
  CHECK(source.claims()[0].origin == "c.ini:4");
  CHECK(source.claims()[1].name == "bounded");
  CHECK_FALSE(source.sets("claims.settled"));
  const ParameterValues values = source.resolve({});  // no unknown key claims.settled
  CHECK(values.real("simulation.duration") == 2.0);
  CHECK(values.real("solver.rtol") == 1e-6);
}
