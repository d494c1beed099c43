#include <catch2/catch.hpp>

#include <sstream>
#include <string>

#include "usvtrack/studies/storage/json_reader.hpp"
#include "usvtrack/studies/storage/json_writer.hpp"

using namespace usv;

namespace {
// The text as a key and as a value, read back by the strict reader (RFC 8259 or an error).
std::string written_and_read_back(const std::string& text) {
  std::ostringstream out;
  JsonWriter(out).begin_object().key(text).value(text).end_object();
  const JsonValue v = parse_json(out.str(), "written.json");
  const JsonValue* member = v.find(text);
  REQUIRE(member != nullptr);
  return member->string();
}
}  // namespace

TEST_CASE("the JSON writer escapes every control character and keeps UTF-8 text as it is") {
  std::string controls;
  for (int c = 1; c < 0x20; ++c) controls += static_cast<char>(c);
  controls += "\"\\/\x7f";
  CHECK(written_and_read_back(controls) == controls);
  const std::string utf8 = "\xc3\xa9\xe2\x82\xac\xf0\x9f\x98\x80 psi_d";  // é € 😀
  CHECK(written_and_read_back(utf8) == utf8);
}

TEST_CASE("the JSON writer writes JSON even when a string is not UTF-8, with U+FFFD in place of the bad bytes") {
  const std::string replacement = "\xef\xbf\xbd";
  for (const std::string& bad : {std::string("a\xff" "b"), std::string("\xc0\xaf"), std::string("\x80"),
                                 std::string("\xed\xa0\x80"), std::string("ok\xe2\x82")}) {
    INFO(bad);
    std::ostringstream out;
    JsonWriter(out).begin_object().key("k").value(bad).end_object();
    const JsonValue v = parse_json(out.str(), "written.json");
    const std::string read = v.find("k")->string();
    CHECK(read.find(replacement) != std::string::npos);
    CHECK(read.find('\xff') == std::string::npos);
  }
  std::ostringstream out;
  JsonWriter(out).begin_object().key("k").value(std::string("a\xff" "b")).end_object();
  CHECK(parse_json(out.str(), "written.json").find("k")->string() == "a" + replacement + "b");
}
