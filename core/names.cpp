#include "usvtrack/core/names.hpp"

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"

namespace usv {

namespace {

bool letter_or_digit(unsigned char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'); }

// A character as a message shows it: '/', or \x01 for a control or non-ASCII byte.
std::string shown(unsigned char c) { return "'" + printable(std::string(1, static_cast<char>(c))) + "'"; }

}  // namespace

std::string name_rule() {
  return "1 to " + std::to_string(max_name_length) +
         " characters: ASCII letters, digits, '-' and '_', the first a letter or digit";
}

std::string name_problem(const std::string& name) {
  if (name.empty()) return "it is empty";
  if (name.size() > max_name_length)
    return "it has " + std::to_string(name.size()) + " characters, more than " + std::to_string(max_name_length);
  const auto first = static_cast<unsigned char>(name.front());
  if (!letter_or_digit(first)) return "it starts with " + shown(first);
  for (const char ch : name) {
    const auto c = static_cast<unsigned char>(ch);
    if (!letter_or_digit(c) && c != '-' && c != '_') return "it contains " + shown(c);
  }
  return "";
}

void check_name(const std::string& what, const std::string& name) {
  const std::string problem = name_problem(name);
  if (!problem.empty())
    throw ConfigError(what + " '" + printable(name) + "' is not allowed: " + problem + "; allowed: " + name_rule());
}

}  // namespace usv
