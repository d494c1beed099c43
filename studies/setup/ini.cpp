#include "usvtrack/studies/setup/ini.hpp"

#include <cctype>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/input_file.hpp"
#include "usvtrack/core/parameters.hpp"

namespace usv {

namespace {
std::string strip_comment(const std::string& line) {
  for (std::size_t i = 0; i < line.size(); ++i) {
    if ((line[i] == '#' || line[i] == ';') && (i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t'))
      return line.substr(0, i);
  }
  return line;
}
bool valid_name(const std::string& s) {
  if (s.empty()) return false;
  for (unsigned char c : s)
    if (!(std::isalnum(c) || c == '_' || c == '-' || c == '.')) return false;
  return true;
}
}  // namespace

IniContents parse_ini(const std::string& text, const std::string& source) {
  IniContents out;
  std::string section;
  int line_no = 0;
  // Lines end in LF, CR LF or a lone CR, whichever editor wrote the file; a byte-order mark is skipped.
  for (const std::string& raw : split_lines(text)) {
    ++line_no;
    const std::string where = source + ":" + std::to_string(line_no);
    if (raw.find('\0') != std::string::npos) throw ConfigError(where + ": the file contains a NUL byte (not a text file)");
    const std::string line = trim(strip_comment(raw));
    if (line.empty()) continue;
    if (line.front() == '[') {
      if (line.back() != ']')
        throw ConfigError(where + ": malformed section header '" + printable(line) + "'; expected [name]");
      section = trim(line.substr(1, line.size() - 2));
      if (!valid_name(section))
        throw ConfigError(where + ": invalid section name '" + printable(section) + "'; allowed: letters, digits, _ - .");
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string::npos) throw ConfigError(where + ": expected 'key = value', got '" + printable(line) + "'");
    const std::string name = trim(line.substr(0, eq));
    const std::string value = trim(line.substr(eq + 1));
    if (!valid_name(name))
      throw ConfigError(where + ": invalid key '" + printable(name) + "'; allowed: letters, digits, _ - .");
    const std::string key = section.empty() ? name : section + "." + name;
    if (out.values.count(key))
      throw ConfigError(where + ": key '" + printable(key) + "' is given twice (first at " + out.origins[key] + ")");
    out.values[key] = value;
    out.origins[key] = where;
  }
  return out;
}

IniContents read_ini_file(const std::string& path, const std::string& what) {
  return parse_ini(read_input_file(path, {what, "an INI file", config_file_max_bytes, ""}), path);
}

}  // namespace usv
