#pragma once
// INI files: "[section]" headers and "key = value" lines; '#' or ';' starts a comment
// (at the line start, or after whitespace). Keys become "section.key".
#include <cstddef>
#include <map>
#include <string>

namespace usv {

struct IniContents {
  std::map<std::string, std::string> values;
  std::map<std::string, std::string> origins;  // key -> "file:line"
};

// The most read from a config file or a reproduce plan: the schema's every key with a long value
// fills a few kB, so a file above this is no config (core/input_file.hpp).
inline constexpr std::size_t config_file_max_bytes = 4'000'000;

// Throws ConfigError naming the file and line for an unreadable file, a malformed line,
// an empty key or a key given twice; naming the file for one that is not a regular file or a pipe,
// or holds more than config_file_max_bytes.
IniContents read_ini_file(const std::string& path, const std::string& what = "config file");  // what: for messages
IniContents parse_ini(const std::string& text, const std::string& source_name);

}  // namespace usv
