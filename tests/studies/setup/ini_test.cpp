#include <catch2/catch.hpp>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/setup/ini.hpp"

using namespace usv;

TEST_CASE("INI sections prefix their keys and comments are ignored") {
  const auto ini = parse_ini("# top\n[pt-ntsmc]\nalpha = 27/19   # inline\n\n[initial]\neta = -1, -2, -pi/6\n", "t.ini");
  CHECK(ini.values.at("pt-ntsmc.alpha") == "27/19");
  CHECK(ini.values.at("initial.eta") == "-1, -2, -pi/6");
  CHECK(ini.origins.at("initial.eta") == "t.ini:6");
}

TEST_CASE("malformed INI is refused naming the file and line") {
  auto message = [](const std::string& text) {
    try {
      parse_ini(text, "bad.ini");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK(message("[sim\nx=1\n").find("bad.ini:1") != std::string::npos);
  CHECK(message("[s]\njust words\n").find("bad.ini:2") != std::string::npos);
  CHECK(message("[s]\nx = 1\nx = 2\n").find("given twice") != std::string::npos);
  CHECK(message("[s]\n = 2\n").find("invalid key") != std::string::npos);
  CHECK(message(std::string("[s]\nx = 1\0\n", 10)).find("NUL") != std::string::npos);
}

TEST_CASE("a missing config file is reported by name") {
  CHECK_THROWS_WITH(read_ini_file("/nonexistent/x.ini"), Catch::Contains("/nonexistent/x.ini"));
}

TEST_CASE("a config reads the same with LF, CR LF or lone CR line ends and with a byte-order mark") {
  const std::string lf = "# paper\n[controller]\nname = adaptive-pt-ntsmc\n\n[disturbance]\ntype = waves  # short-crested\n";
  auto with_ends = [&](const std::string& end) {
    std::string text;
    for (char c : lf) text += c == '\n' ? end : std::string(1, c);
    return text;
  };
  const auto reference = parse_ini(lf, "t.ini");
  REQUIRE(reference.values.size() == 2);
  for (const std::string& text : {with_ends("\r\n"), with_ends("\r"), "\xEF\xBB\xBF" + lf, "\xEF\xBB\xBF" + with_ends("\r")}) {
    INFO(Catch::Detail::stringify(text));
    const auto ini = parse_ini(text, "t.ini");
    CHECK(ini.values == reference.values);
    CHECK(ini.origins == reference.origins);  // the same line numbers
  }
}

TEST_CASE("a config error quotes a long line cut to a readable length, marked as cut") {
  const std::string line(100000, 'k');
  try {
    parse_ini("[s]\n" + line + "\n", "long.ini");
    FAIL("a line without '=' was accepted");
  } catch (const ConfigError& e) {
    const std::string message = e.what();
    CHECK(message.find("long.ini:2") != std::string::npos);
    CHECK(message.find("[100000 bytes, cut]") != std::string::npos);
    CHECK(message.size() < 400);
  }
}
