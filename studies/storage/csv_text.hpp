#pragma once
// The cells of every CSV table usvtrack writes, as RFC 4180 has them: a cell that holds a ',', a
// '"', a carriage return or a line feed is enclosed in double quotes and its quotes are doubled
// ("a, ""b""" for a, "b"); any other cell is written as it is. A text goes through csv_text
// exactly once (csv_line does it), so that it reads back as it was with Python's csv module,
// pandas.read_csv or any RFC 4180 reader. Numbers need no quoting and are written as they are.
#include <string>
#include <vector>

namespace usv {

std::string csv_text(const std::string& text);                // one cell, quoted when it must be
std::string csv_line(const std::vector<std::string>& cells);  // csv_text of each cell, joined, with '\n'
// The cells of one line as csv_line writes it (without its '\n'): quotes undone, a '\r' outside quotes dropped.
std::vector<std::string> csv_cells(const std::string& line);

}  // namespace usv
