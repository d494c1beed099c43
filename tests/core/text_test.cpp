// core/text: lines as every editor ends them, a byte-order mark skipped, and user text quoted cut
// to a readable length with the cut marked.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "usvtrack/core/text.hpp"

using namespace usv;

namespace {
using Lines = std::vector<std::string>;
}

TEST_CASE("a text splits into the same lines whether they end in LF, CR LF or a lone CR") {
  const Lines expected{"[a]", "x = 1", "", "y = 2"};
  CHECK(split_lines("[a]\nx = 1\n\ny = 2\n") == expected);
  CHECK(split_lines("[a]\r\nx = 1\r\n\r\ny = 2\r\n") == expected);
  CHECK(split_lines("[a]\rx = 1\r\ry = 2\r") == expected);
  CHECK(split_lines("[a]\rx = 1\n\r\ny = 2") == expected);  // mixed, and no end at the end
  // CR LF is one end of line, LF CR two.
  CHECK(split_lines("a\n\rb") == Lines{"a", "", "b"});
  CHECK(split_lines("").empty());
  CHECK(split_lines("\n") == Lines{""});
}

TEST_CASE("a UTF-8 byte-order mark is skipped at the start of a text and only there") {
  const std::string bom = "\xEF\xBB\xBF";
  CHECK(without_bom(bom + "x = 1") == "x = 1");
  CHECK(without_bom("x = 1") == "x = 1");
  CHECK(without_bom(bom) == "");
  CHECK(without_bom("\xEF\xBB") == "\xEF\xBB");  // not a whole mark
  CHECK(split_lines(bom + "x = 1\r\ny = 2") == Lines{"x = 1", "y = 2"});
  CHECK(split_lines("x = 1\n" + bom + "y = 2") == Lines{"x = 1", bom + "y = 2"});
}

TEST_CASE("trim removes blanks of every kind at both ends and nothing inside") {
  CHECK(trim(" \t\r\n\f\va b\t\r") == "a b");
  CHECK(trim("   ") == "");
  CHECK(trim("") == "");
  CHECK(trim("x") == "x");
}

TEST_CASE("printable quotes user text on one line, cut after its length with the cut and the size marked") {
  CHECK(printable("pt-ntsmc.alpha") == "pt-ntsmc.alpha");
  CHECK(printable("a\nb\tc\x7f\xc3\xa9") == "a\\x0ab\\x09c\\x7f\\xc3\\xa9");
  const std::string exact(120, 'k');
  CHECK(printable(exact) == exact);  // at the limit: whole, no mark
  const std::string long_text(102400, 'k');
  const std::string quoted = printable(long_text);
  CHECK(quoted == std::string(120, 'k') + "... [102400 bytes, cut]");
  CHECK(printable(long_text, 10) == "kkkkkkkkkk... [102400 bytes, cut]");
  // Escapes count toward the length: a text of control bytes is cut as soon.
  const std::string controls(1000, '\x01');
  CHECK(printable(controls).size() < 160);
  CHECK(printable(controls).find("[1000 bytes, cut]") != std::string::npos);
}

TEST_CASE("shell_word quotes a word so that a POSIX shell reads it back as it was") {
  CHECK(shell_word("--set") == "--set");
  CHECK(shell_word("pt-ntsmc.alpha=27/19") == "pt-ntsmc.alpha=27/19");
  CHECK(shell_word("") == "''");
  CHECK(shell_word("two words") == "'two words'");
  CHECK(shell_word("it's") == "'it'\\''s'");
  CHECK(shell_word("$HOME;rm") == "'$HOME;rm'");
  CHECK(shell_word("initial.eta=-1,-2,-pi/6") == "initial.eta=-1,-2,-pi/6");
}
