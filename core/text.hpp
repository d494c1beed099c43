#pragma once
// Reading and quoting user text: the one set of helpers every reader of config files, wave files,
// plans, summaries and command lines uses, so that they agree on what a line and a blank are.
#include <cstddef>
#include <string>
#include <vector>

#include "usvtrack/core/api.hpp"

USVTRACK_API_BEGIN
namespace usv {

// The text without a UTF-8 byte-order mark (EF BB BF) at its start.
std::string without_bom(const std::string& text);

// The lines of a text as text editors write them: each ends with LF, CR LF or a lone CR (old Mac
// OS), or at the end of the text; the ends are not kept. A byte-order mark at the start is skipped.
std::vector<std::string> split_lines(const std::string& text);

// The text without leading and trailing blanks (space, tab, carriage return, line feed, form feed,
// vertical tab).
std::string trim(const std::string& text);

// User text as a message may quote it: control and non-ASCII bytes as \xNN, cut after max_length
// characters with the cut marked ("... [102400 bytes, cut]"), so that a message stays one readable
// line whatever the input holds.
std::string printable(const std::string& text, std::size_t max_length = 120);

// A word as a POSIX shell reads it back: as it is when it holds only characters the shell takes
// literally, else in single quotes (a ' inside as '\'').
std::string shell_word(const std::string& word);

}  // namespace usv
USVTRACK_API_END
