#pragma once
// INI files: "[section]" headers and "key = value" lines; '#' or ';' starts a comment
// (at the line start, or after whitespace). Keys become "section.key".
#include <map>
#include <string>

namespace usv {

struct IniContents {
  std::map<std::string, std::string> values;
  std::map<std::string, std::string> origins;  // key -> "file:line"
};

// Throws ConfigError naming the file and line for an unreadable file, a malformed line,
// an empty key or a key given twice.
IniContents read_ini_file(const std::string& path);
IniContents parse_ini(const std::string& text, const std::string& source_name);

}  // namespace usv
