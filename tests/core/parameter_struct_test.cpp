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

namespace {

struct Band {
  Vec3 band = Vec3::Constant(1e-3);
  template <class Archive>
  void serialize(Archive& a) {
    a.vec3_or_one("band", band, "1e-3", "a band per DOF", "m, m, rad").above(0);
  }
};

ParameterValues band_values(const std::map<std::string, std::string>& given) {
  ParameterSchema schema;
  schema.add_all(parameter_specs<Band>("s."));
  return ParameterValues::resolve(schema, given);
}

}  // namespace

TEST_CASE("a vector that takes one number for all three reads one value or three, and writes three equal ones back as one") {
  const auto specs = parameter_specs<Band>("s.");
  REQUIRE(specs.size() == 1);
  CHECK(specs[0].kind == ValueKind::vec3);
  CHECK(specs[0].one_for_all);
  CHECK(specs[0].allowed() == "three comma-separated real numbers (or one for all three), each 0 < value");

  const Band one = read_parameters<Band>(band_values({}), "s.");
  CHECK(one.band == Vec3::Constant(1e-3));
  CHECK(parameter_texts(one, "s.").at("s.band") == "0.001");
  const Band three = read_parameters<Band>(band_values({{"s.band", "1e-3, 2e-3, 5e-3"}}), "s.");
  CHECK(three.band == Vec3(1e-3, 2e-3, 5e-3));
  CHECK(parameter_texts(three, "s.").at("s.band") == "0.001,0.002,0.005");
  const ParameterReport report = parameter_report(three);
  REQUIRE(report.size() == 1);
  CHECK(report[0].numbers == std::vector<double>{1e-3, 2e-3, 5e-3});
  // Read back, the texts give the same values.
  CHECK(read_parameters<Band>(band_values(parameter_texts(three, "s.")), "s.").band == three.band);
}

TEST_CASE("a vector that takes one number for all three refuses two numbers, a bad one and one out of range, saying what it takes") {
  for (const std::string bad : {"1e-3,2e-3", "x", "-1", "1e-3,1e-3,0", "1,2,3,4"}) {
    INFO(bad);
    try {
      band_values({{"s.band", bad}});
      FAIL("accepted");
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      CHECK(what.find("s.band") != std::string::npos);
      CHECK(what.find("(or one for all three)") != std::string::npos);
    }
  }
  // A plain vector still takes three numbers only.
  ParameterSpec plain = vec3_param("v", "1,2,3", "plain");
  CHECK_FALSE(parse_vec3_value(plain, "1").has_value());
  CHECK(parse_vec3_value(plain, "1,2,3") == Vec3(1, 2, 3));
}
