#include "studies/study/grid.hpp"

#include <set>

#include "core/errors.hpp"

namespace usv {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

std::vector<std::string> split(const std::string& text, const std::string& separators) {
  std::vector<std::string> parts;
  std::string current;
  for (char c : text) {
    if (separators.find(c) != std::string::npos) {
      parts.push_back(trim(current));
      current.clear();
    } else {
      current += c;
    }
  }
  parts.push_back(trim(current));
  return parts;
}

// Checks one value as the key's spec would, so a bad grid is refused before any run.
void check_value(const ParameterSpec& spec, const std::string& value, const ParameterSchema& schema) {
  std::map<std::string, std::string> given{{spec.key, value}};
  std::map<std::string, std::string> origin{{spec.key, "--grid " + spec.key}};
  ParameterValues::resolve(schema, given, origin);
}

// "FIRST..LAST" of an integer key, inclusive.
bool expand_range(const std::string& value, std::vector<std::string>& out) {
  const auto dots = value.find("..");
  if (dots == std::string::npos) return false;
  const std::string a = trim(value.substr(0, dots)), b = trim(value.substr(dots + 2));
  std::size_t ia = 0, ib = 0;
  long first = 0, last = 0;
  try {
    first = std::stol(a, &ia);
    last = std::stol(b, &ib);
  } catch (const std::exception&) {
    return false;
  }
  if (ia != a.size() || ib != b.size() || last < first || last - first > 1000000) return false;
  for (long v = first; v <= last; ++v) out.push_back(std::to_string(v));
  return true;
}

}  // namespace

const char* grid_syntax_help() {
  return "--grid KEY=VALUES (repeatable; the study runs the Cartesian product, the first grid varying slowest).\n"
         "VALUES are separated by ';'. For a key that is not a 3-vector ',' separates values too; the\n"
         "components of a 3-vector are separated by ',' and its values by ';' only. An integer key\n"
         "also takes an inclusive range FIRST..LAST. Examples:\n"
         "  --grid pt-ntsmc.predefined_time=1,2,3,4,5\n"
         "  --grid 'initial.eta=-1,-2,-pi/6; -0.5,-6,pi/6; 1,-2.5,-2*pi/3'\n"
         "  --grid waves.seed=1..100\n";
}

GridAxis parse_grid(const std::string& argument, const ParameterSchema& schema) {
  const auto eq = argument.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("--grid '" + argument + "': expected KEY=VALUES, for example --grid pt-ntsmc.predefined_time=1,2,3");
  GridAxis axis;
  axis.key = trim(argument.substr(0, eq));
  const ParameterSpec* spec = schema.find(axis.key);
  if (!spec) {
    std::string message = "--grid: unknown key '" + axis.key + "'";
    if (auto near = schema.nearest(axis.key)) message += "; did you mean '" + *near + "'?";
    throw ConfigError(message + " (usvtrack keys lists every key)");
  }
  const bool vector_key = spec->kind == ValueKind::vec3;
  const auto raw = split(argument.substr(eq + 1), vector_key ? ";" : ";,");
  for (const auto& value : raw) {
    if (value.empty())
      throw ConfigError("--grid " + axis.key + ": an empty value in '" + argument.substr(eq + 1) +
                        "'; values are separated by ';'" + (vector_key ? "" : " or ','"));
    if (spec->kind == ValueKind::integer && expand_range(value, axis.values)) continue;
    axis.values.push_back(value);
  }
  for (const auto& value : axis.values) check_value(*spec, value, schema);
  return axis;
}

std::vector<GridAxis> parse_grids(const std::vector<std::string>& arguments, const ParameterSchema& schema) {
  std::vector<GridAxis> axes;
  std::set<std::string> seen;
  for (const auto& a : arguments) {
    GridAxis axis = parse_grid(a, schema);
    if (!seen.insert(axis.key).second)
      throw ConfigError("--grid: key '" + axis.key + "' is given twice; list all its values in one --grid");
    axes.push_back(std::move(axis));
  }
  return axes;
}

std::vector<std::vector<std::pair<std::string, std::string>>> cartesian_product(const std::vector<GridAxis>& axes) {
  std::size_t count = 1;
  for (const auto& a : axes) count *= a.values.size();
  std::vector<std::vector<std::pair<std::string, std::string>>> points;
  points.reserve(count);
  for (std::size_t index = 0; index < count; ++index) {
    std::vector<std::pair<std::string, std::string>> point(axes.size());
    std::size_t rest = index;
    // The last axis varies fastest: peel indices from the back.
    for (std::size_t k = axes.size(); k-- > 0;) {
      const auto& values = axes[k].values;
      point[k] = {axes[k].key, values[rest % values.size()]};
      rest /= values.size();
    }
    points.push_back(std::move(point));
  }
  return points;
}

}  // namespace usv
