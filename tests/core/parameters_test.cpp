#include <catch2/catch.hpp>

#include <cmath>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/parameters.hpp"

using namespace usv;

TEST_CASE("numeric values accept pi, fractions and scientific notation") {
  CHECK(*parse_real("-pi/6") == Approx(-pi / 6));
  CHECK(*parse_real("27/19") == Approx(27.0 / 19.0));
  CHECK(*parse_real("1e-3") == Approx(1e-3));
  CHECK(*parse_real(" 2*(3+1) ") == Approx(8.0));
  CHECK(*parse_real("-2*pi") == Approx(-2 * pi));
}

TEST_CASE("malformed, NaN and infinite numeric values are rejected") {
  for (const char* bad : {"", "nan", "NaN", "inf", "-inf", "1e999", "1/0", "abc", "1..2", "1e", "(1", "1)", "--",
                          "0x10", "1 2", "2pi"})
    CHECK_FALSE(parse_real(bad).has_value());
}

TEST_CASE("a 3-vector needs exactly three finite numbers") {
  CHECK(parse_vec3("-1, -2, -pi/6").has_value());
  CHECK_FALSE(parse_vec3("1,2").has_value());
  CHECK_FALSE(parse_vec3("1,2,3,4").has_value());
  CHECK_FALSE(parse_vec3("1,nan,3").has_value());
}

TEST_CASE("real numbers are formatted so that they read back exactly") {
  for (double v : {0.1, 1.0 / 3.0, 2.8718, -1e-300, 50.0, 6.02214076e23}) CHECK(std::stod(format_real(v)) == v);
  CHECK(format_real(50.0) == "50");
}

namespace {
ParameterSchema alpha_schema() {
  ParameterSchema schema;
  auto alpha = real_param("ctl.alpha", "1.5", "alpha");
  schema.add(below(above(alpha, 1.0), 2.0));
  schema.add(choice_param("ctl.switching", "sat", {"sat", "sign"}, "switching"));
  return schema;
}
}  // namespace

TEST_CASE("resolving fills defaults and checks ranges, naming the key, value and allowed range") {
  const auto schema = alpha_schema();
  CHECK(ParameterValues::resolve(schema, {}).real("ctl.alpha") == 1.5);
  try {
    ParameterValues::resolve(schema, {{"ctl.alpha", "2"}}, {{"ctl.alpha", "paper.ini:3"}});
    FAIL("an alpha of 2 was accepted");
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    CHECK(msg.find("paper.ini:3") != std::string::npos);
    CHECK(msg.find("ctl.alpha") != std::string::npos);
    CHECK(msg.find("'2'") != std::string::npos);
    CHECK(msg.find("1 < value < 2") != std::string::npos);
  }
  CHECK_THROWS_AS(ParameterValues::resolve(schema, {{"ctl.switching", "tanh"}}), ConfigError);
}

TEST_CASE("an unknown key is refused with the nearest valid key suggested") {
  try {
    ParameterValues::resolve(alpha_schema(), {{"ctl.alhpa", "1.2"}});
    FAIL("a misspelled key was accepted");
  } catch (const ConfigError& e) {
    CHECK(std::string(e.what()).find("did you mean 'ctl.alpha'") != std::string::npos);
  }
}

TEST_CASE("integers are read as integers, exactly, and checked against their bounds as integers") {
  CHECK(parse_integer("9007199254740993") == 9007199254740993L);  // 2^53 + 1: no double holds it
  CHECK(parse_integer(" -42 ") == -42L);
  CHECK(parse_integer("+7") == 7L);
  for (const char* bad : {"", "1e6", "2.5", "1.0", "0x10", "- 4", "4-", "abc", "99999999999999999999"})
    CHECK_FALSE(parse_integer(bad));
  ParameterSchema schema;
  auto seed = int_param("w.seed", "1", "seed");
  schema.add(below(above(seed, 0.0, false), 9007199254740992.0, false));  // 2^53
  const auto resolved = [&](const std::string& v) { return ParameterValues::resolve(schema, {{"w.seed", v}}); };
  CHECK(resolved("9007199254740992").integer("w.seed") == 9007199254740992L);
  CHECK(resolved("1000000000000001").integer("w.seed") == 1000000000000001L);  // above 1e15, within 2^53
  // The message states the bound the check applies.
  CHECK_THROWS_WITH(resolved("9007199254740993"),
                    Catch::Contains("out of range") && Catch::Contains("value <= 9007199254740992"));
  CHECK_THROWS_WITH(resolved("99999999999999999999"), Catch::Contains("out of range"));
  CHECK_THROWS_WITH(resolved("1e3"), Catch::Contains("is not an integer"));
}

TEST_CASE("a value allowed besides the range is accepted, and the range still refuses its neighbours") {
  ParameterSchema schema;
  auto lag = real_param("a.lag", "0", "lag", "s");
  schema.add(also_allowing(above(lag, 1e-6, false), 0.0));
  CHECK(schema.find("a.lag")->allowed() == "0, or a real number 1e-06 <= value");
  const auto resolved = [&](const std::string& v) { return ParameterValues::resolve(schema, {{"a.lag", v}}); };
  CHECK(resolved("0").real("a.lag") == 0.0);
  CHECK(resolved("-0").real("a.lag") == 0.0);
  CHECK(resolved("1e-6").real("a.lag") == 1e-6);
  CHECK_THROWS_WITH(resolved("5e-7"), Catch::Contains("out of range") && Catch::Contains("0, or a real number 1e-06"));
  CHECK_THROWS_AS(resolved("1e-300"), ConfigError);
  CHECK_THROWS_AS(resolved("-1"), ConfigError);
}
