#include <catch2/catch.hpp>

#include <string>
#include <utility>
#include <vector>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/names.hpp"

using namespace usv;

TEST_CASE("the name rule takes letters, digits, '-' and '_' from a letter or digit, up to 64 characters") {
  for (const std::string& name : std::vector<std::string>{"pt-ntsmc", "a", "Z9", "ai_ftsmc", "0-start", std::string(64, 'k')}) {
    INFO(name);
    CHECK(name_problem(name).empty());
    CHECK_NOTHROW(check_name("controller name", name));
  }
}

TEST_CASE("the name rule refuses path separators, dots, a leading dash, control characters, blanks and long names") {
  const std::pair<std::string, std::string> refused[] = {
      {"", "it is empty"},
      {"../../escape", "it starts with '.'"},
      {"..", "it starts with '.'"},
      {".hidden", "it starts with '.'"},
      {"a/b", "it contains '/'"},
      {"a\\b", "it contains '\\'"},
      {"-rf", "it starts with '-'"},
      {"_x", "it starts with '_'"},
      {"a.b", "it contains '.'"},
      {"tab\there", "it contains '\\x09'"},
      {std::string("nul\0here", 8), "it contains '\\x00'"},
      {"new\nline", "it contains '\\x0a'"},
      {"a b", "it contains ' '"},
      {"caf\xc3\xa9", "it contains '\\xc3'"},
      {std::string(65, 'k'), "it has 65 characters, more than 64"},
      {std::string(100000, 'k'), "it has 100000 characters, more than 64"},
  };
  for (const auto& [name, problem] : refused) {
    INFO(name.substr(0, 80));
    CHECK(name_problem(name) == problem);
  }
}

TEST_CASE("a name refused says what it is, what is wrong and what is allowed, the name quoted printable and cut") {
  try {
    check_name("controller name", "../../escape");
    FAIL("accepted");
  } catch (const ConfigError& e) {
    CHECK(std::string(e.what()) ==
          "controller name '../../escape' is not allowed: it starts with '.'; allowed: 1 to 64 characters: ASCII "
          "letters, digits, '-' and '_', the first a letter or digit");
  }
  try {
    check_name("key", "a\x01" + std::string(100000, 'b'));
    FAIL("accepted");
  } catch (const ConfigError& e) {
    const std::string message = e.what();
    CHECK(message.size() < 400);
    CHECK_THAT(message, Catch::StartsWith("key 'a\\x01bbb"));
    CHECK_THAT(message, Catch::Contains("[100002 bytes, cut]"));
    CHECK_THAT(message, Catch::Contains("it has 100002 characters, more than 64"));
  }
}
