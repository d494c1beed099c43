#include <catch2/catch.hpp>

#include <sstream>

#include "core/errors.hpp"
#include "studies/json_writer.hpp"
#include "studies/verify/json_reader.hpp"

using namespace usv;

TEST_CASE("the JSON reader reads back what the JSON writer writes, numbers to the same double") {
  std::ostringstream out;
  JsonWriter j(out);
  j.begin_object();
  j.key("third").value(1.0 / 3.0);
  j.key("tiny").value(-4.9e-324);
  j.key("nan").value(std::nan(""));
  j.key("text").value("a \"quoted\"\nline");
  j.key("list").array({1.5, -2.0, 1e300});
  j.key("flag").value(true);
  j.key("nested").begin_object().key("n").value(7L).end_object();
  j.end_object();
  const JsonValue v = parse_json(out.str(), "test");
  CHECK(v.find("third")->number() == 1.0 / 3.0);
  CHECK(v.find("tiny")->number() == -4.9e-324);
  CHECK(v.find("nan")->is_null());
  CHECK_FALSE(v.optional_number("nan"));
  CHECK(v.find("text")->string() == "a \"quoted\"\nline");
  REQUIRE(v.find("list")->items().size() == 3);
  CHECK(v.find("list")->items()[2].number() == 1e300);
  CHECK(v.find("flag")->boolean());
  CHECK(*v.find("nested")->optional_number("n") == 7.0);
  CHECK(v.find("absent") == nullptr);
}

TEST_CASE("malformed JSON is refused with the source and the offset") {
  CHECK_THROWS_WITH(parse_json("{\"a\": 1,}", "x.json"), Catch::Contains("x.json") && Catch::Contains("offset"));
  CHECK_THROWS_AS(parse_json("[1, 2", "x.json"), ConfigError);
  CHECK_THROWS_AS(parse_json("{\"a\": 1} extra", "x.json"), ConfigError);
  CHECK_THROWS_AS(parse_json("{\"a\": 1.2.3}", "x.json"), ConfigError);
}
