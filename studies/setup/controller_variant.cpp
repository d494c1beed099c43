#include "usvtrack/studies/setup/controller_variant.hpp"

#include <cctype>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/names.hpp"
#include "usvtrack/core/parameters.hpp"

namespace usv {

namespace {

// Splits on commas outside brackets and parentheses.
std::vector<std::string> split_outside_brackets(const std::string& text) {
  std::vector<std::string> parts;
  std::string current;
  int depth = 0;
  for (char c : text) {
    if (c == '[' || c == '(') ++depth;
    if (c == ']' || c == ')') --depth;
    if (c == ',' && depth == 0) {
      parts.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  parts.push_back(current);
  return parts;
}

// The longest file name Linux file systems take (NAME_MAX).
constexpr std::size_t max_folder_name = 255;

// The folder of a run: the controller's name and each key's, which passed the name rule
// (core/names.hpp), and each value with every character but letters, digits, '.' and '-' as '_'.
// It begins with the controller's name, a letter or digit, so it is one plain path component.
std::string folder_of(const std::string& label, const std::string& controller,
                      const std::vector<std::pair<std::string, std::string>>& keys) {
  std::string folder = controller;
  for (const auto& [key, value] : keys) {
    folder += "_" + key + "-";
    for (char c : value) folder += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-') ? c : '_';
  }
  if (folder.size() > max_folder_name)
    throw ConfigError("--controllers: '" + printable(label) + "' would make a run folder name of " +
                      std::to_string(folder.size()) + " characters; allowed: at most " +
                      std::to_string(max_folder_name) + " (fewer keys, or shorter values)");
  return folder;
}

// The controller of an entry is a name (the rule of every front end), checked before its folder is made.
void check_controller_name(const std::string& label, const std::string& controller) {
  check_name("--controllers: '" + printable(label) + "': controller name", controller);
}

}  // namespace

std::vector<std::string> split_controller_list(const std::string& text) {
  std::vector<std::string> names;
  for (const auto& part : split_outside_brackets(text)) {
    const std::string name = trim(part);
    if (!name.empty()) names.push_back(name);
  }
  return names;
}

ControllerVariant parse_controller_variant(const std::string& text) {
  ControllerVariant v;
  v.label = trim(text);
  const auto open = v.label.find('[');
  const std::string syntax = "; allowed: NAME or NAME[key=value,...] with keys of the controller's own section, "
                             "for example ai-ftsmc[anti_windup=conditional]";
  if (open == std::string::npos) {
    if (v.label.find(']') != std::string::npos) throw ConfigError("--controllers: '" + printable(v.label) + "' has a ']' without '['" + syntax);
    v.controller = v.label;
    check_controller_name(v.label, v.controller);
    v.folder = v.controller;
    return v;
  }
  if (v.label.back() != ']' || v.label.find('[', open + 1) != std::string::npos ||
      v.label.find(']') != v.label.size() - 1)
    throw ConfigError("--controllers: '" + printable(v.label) + "' is not NAME[key=value,...]" + syntax);
  v.controller = trim(v.label.substr(0, open));
  if (v.controller.empty()) throw ConfigError("--controllers: '" + printable(v.label) + "' names no controller" + syntax);
  check_controller_name(v.label, v.controller);
  std::vector<std::pair<std::string, std::string>> keys;
  for (const auto& item : split_outside_brackets(v.label.substr(open + 1, v.label.size() - open - 2))) {
    const std::string kv = trim(item);
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw ConfigError("--controllers: '" + printable(kv) + "' in '" + printable(v.label) + "' is not key=value" + syntax);
    const std::string key = trim(kv.substr(0, eq));
    std::string value = trim(kv.substr(eq + 1));
    // A vector is written in parentheses, its commas being the list's: integral_limit=(3,3,1).
    if (value.size() >= 2 && value.front() == '(' && value.back() == ')') value = trim(value.substr(1, value.size() - 2));
    if (key.find('.') != std::string::npos)
      throw ConfigError("--controllers: key '" + printable(key) + "' in '" + printable(v.label) +
                        "' is not one of " + v.controller + "'s own keys (write it without a section: the variant "
                        "sets " + v.controller + ".KEY)" + syntax);
    check_name("--controllers: '" + printable(v.label) + "': key", key);  // a part of the run's folder
    keys.emplace_back(key, value);
    v.overrides.push_back(v.controller + "." + key + "=" + value);
  }
  if (keys.empty()) throw ConfigError("--controllers: '" + printable(v.label) + "' sets no key" + syntax);
  v.folder = folder_of(v.label, v.controller, keys);
  return v;
}

std::string variant_controller(const std::string& label) {
  const auto open = label.find('[');
  return trim(open == std::string::npos ? label : label.substr(0, open));
}

namespace {
// The name the tables give a controller: "PT-NTSMC", "Adaptive PT-NTSMC".
std::string display_name(const std::string& controller) {
  std::string rest = controller, prefix;
  const std::string adaptive = "adaptive-";
  if (rest.rfind(adaptive, 0) == 0) {
    prefix = "Adaptive ";
    rest = rest.substr(adaptive.size());
  }
  for (auto& c : rest) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return prefix + rest;
}
}  // namespace

std::string variant_display_name(const std::string& label) {
  const auto open = label.find('[');
  if (open == std::string::npos) return display_name(label);
  std::string inside = label.substr(open + 1, label.size() - open - 2);
  std::string spaced;
  for (char c : inside) spaced += c == ',' ? std::string(", ") : std::string(1, c);
  return display_name(variant_controller(label)) + " [" + spaced + "]";
}

}  // namespace usv
