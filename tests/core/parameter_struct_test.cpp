#include <catch2/catch.hpp>

#include <optional>
#include <string>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/parameter_struct.hpp"

using namespace usv;

namespace {

struct FileOrSeed {
  std::optional<std::string> file;
  long seed = 1;
  template <class Archive>
  void serialize(Archive& a) {
    a.optional_text("file", file, "a file to read instead (empty: generate)");
    a.integer("seed", seed, "1", "seed").at_least(0).used_when("file", {""});
  }
};

struct Named {
  std::string name;
  template <class Archive>
  void serialize(Archive& a) {
    a.text("name", name, "", "a name");
  }
};

ParameterValues resolved(const std::map<std::string, std::string>& given) {
  ParameterSchema schema;
  schema.add_all(parameter_specs<FileOrSeed>("gen."));
  return ParameterValues::resolve(schema, given);
}

}  // namespace

TEST_CASE("an optional text is declared unset by default, read as unset or its text, and written back as a config would") {
  const auto specs = parameter_specs<FileOrSeed>("gen.");
  REQUIRE(specs.size() == 2);
  CHECK(specs[0].key == "gen.file");
  CHECK(specs[0].kind == ValueKind::text);
  CHECK(specs[0].optional);
  CHECK(specs[0].default_value.empty());

  const FileOrSeed unset = read_parameters<FileOrSeed>(resolved({}), "gen.");
  CHECK_FALSE(unset.file);
  CHECK(parameter_texts(unset, "gen.").at("gen.file").empty());
  CHECK(parameter_report(unset).size() == 1);  // an unset optional field is left out of the report

  const FileOrSeed given = read_parameters<FileOrSeed>(resolved({{"gen.file", "sea.csv"}}), "gen.");
  REQUIRE(given.file);
  CHECK(*given.file == "sea.csv");
  CHECK(parameter_texts(given, "gen.").at("gen.file") == "sea.csv");
  const ParameterReport report = parameter_report(given);
  REQUIRE(report.size() == 2);
  CHECK(report[0].name == "file");
  CHECK(report[0].text == "sea.csv");
}

TEST_CASE("a plain text without a value is refused, where an optional text is simply unset") {
  ParameterSchema schema;
  schema.add_all(parameter_specs<Named>("n."));
  CHECK_THROWS_AS(ParameterValues::resolve(schema, {}), ConfigError);
  CHECK_NOTHROW(resolved({{"gen.file", ""}}));
}
