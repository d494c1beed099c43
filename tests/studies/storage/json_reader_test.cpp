#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/storage/json_writer.hpp"
#include "usvtrack/studies/storage/json_reader.hpp"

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

TEST_CASE("the JSON reader is strict: what RFC 8259 does not allow is refused, naming the source") {
  // Each of these was once read as a value: numbers JSON does not have, bad escapes, text that is
  // not UTF-8, a number no double holds, a member given twice (which one wins?).
  const std::vector<std::pair<std::string, std::string>> refused{
      {"+1", "offset"},
      {"007", "offset"},
      {".5", "offset"},
      {"1.", "offset"},
      {"0x10", "offset"},
      {"NaN", "offset"},
      {"Infinity", "offset"},
      {"\"\\uzzzz\"", "offset"},
      {"\"\\udc00\"", "offset"},            // a lone low surrogate
      {"\"\\ud800x\"", "offset"},           // a high surrogate without its pair
      {"\"\xff\"", "offset"},               // not UTF-8
      {"\"\xc0\xaf\"", "offset"},           // an overlong encoding of '/'
      {"\"a\tb\"", "offset"},               // a raw control character in a string
      {"1e999", "beyond the range of a double"},
      {"[-1e400]", "beyond the range of a double"},
      {"{\"a\": 1, \"a\": 2}", "'a' is given twice"},
      {"{\"x\": {\"b\": 1, \"b\": 1}}", "'b' is given twice"},
      {"[1,]", "offset"},
      {"{\"a\": 1} // comment", "offset"},
      {"", "offset"}};
  for (const auto& [text, expected] : refused) {
    INFO(text);
    try {
      parse_json(text, "strict.json");
      FAIL_CHECK("accepted");
    } catch (const ConfigError& e) {
      CHECK_THAT(e.what(), Catch::Contains("strict.json") && Catch::Contains(expected));
    }
  }
}

TEST_CASE("the JSON reader takes escapes and surrogate pairs to UTF-8 and bounds the nesting") {
  CHECK(parse_json("\"\\u00e9\\u20ac\\ud83d\\ude00\\/\"", "t").string() == "\xc3\xa9\xe2\x82\xac\xf0\x9f\x98\x80/");
  CHECK(parse_json("\"\xc3\xa9\"", "t").string() == "\xc3\xa9");
  CHECK(parse_json("-0.0", "t").number() == 0.0);
  CHECK(std::signbit(parse_json("-0.0", "t").number()));
  CHECK(parse_json("1e308", "t").number() == 1e308);
  CHECK(parse_json("4.9e-324", "t").number() == 4.9e-324);
  CHECK(parse_json("  {\"a\" : [ ]}\n", "t").find("a")->items().empty());
  const std::string deep(256, '['), close(256, ']');
  CHECK(parse_json(deep + close, "t").is_array());
  CHECK_THROWS_WITH(parse_json("[" + deep + close + "]", "t"), Catch::Contains("nesting deeper than 256"));
  // A message quotes a long token cut to a readable length.
  const std::string long_token = "\"" + std::string(100000, 'k') + "\\q\"";
  try {
    parse_json(long_token, "long.json");
    FAIL("accepted a bad escape");
  } catch (const ConfigError& e) {
    CHECK(std::string(e.what()).size() < 600);
  }
}
