#include "usvtrack/studies/execution/grid.hpp"

#include <algorithm>
#include <iterator>
#include <limits>
#include <set>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"

namespace usv {

namespace {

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
void check_value(const ParameterSpec& spec, const std::string& value, const ParameterSchema& schema,
                 const std::string& where) {
  std::map<std::string, std::string> given{{spec.key, value}};
  std::map<std::string, std::string> origin{{spec.key, where + " " + spec.key}};
  ParameterValues::resolve(schema, given, origin);
}

// "FIRST..LAST" of an integer key, inclusive.
bool parse_range(const std::string& value, long& first, long& last) {
  const auto dots = value.find("..");
  if (dots == std::string::npos) return false;
  const std::string a = trim(value.substr(0, dots)), b = trim(value.substr(dots + 2));
  std::size_t ia = 0, ib = 0;
  try {
    first = std::stol(a, &ia);
    last = std::stol(b, &ib);
  } catch (const std::exception&) {
    return false;
  }
  // Kept as its two ends, so any length will do; one short of every long, so that its size counts.
  return ia == a.size() && ib == b.size() && last >= first &&
         static_cast<unsigned long>(last) - static_cast<unsigned long>(first) < std::numeric_limits<unsigned long>::max();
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

GridAxis parse_grid(const std::string& argument, const ParameterSchema& schema, const std::string& origin) {
  const auto eq = argument.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError(origin + " '" + printable(argument) +
                      "': expected KEY=VALUES, for example --grid pt-ntsmc.predefined_time=1,2,3");
  GridAxis axis;
  axis.key = trim(argument.substr(0, eq));
  const ParameterSpec* spec = schema.find(axis.key);
  if (!spec) {
    std::string message = origin + ": unknown key '" + printable(axis.key) + "'";
    if (auto near = schema.nearest(axis.key)) message += "; did you mean '" + *near + "'?";
    throw ConfigError(message + " (usvtrack keys lists every key)");
  }
  const bool vector_key = spec->kind == ValueKind::vec3;
  const auto raw = split(argument.substr(eq + 1), vector_key ? ";" : ";,");
  for (const auto& value : raw) {
    if (value.empty())
      throw ConfigError(origin + " " + axis.key + ": an empty value in '" + printable(argument.substr(eq + 1)) +
                        "'; values are separated by ';'" + (vector_key ? "" : " or ','"));
    long first = 0, last = 0;
    if (spec->kind == ValueKind::integer && parse_range(value, first, last)) {
      // An integer key's bounds are an interval: its two ends check every value between.
      check_value(*spec, std::to_string(first), schema, origin);
      check_value(*spec, std::to_string(last), schema, origin);
      axis.add_range(first, last);
      continue;
    }
    check_value(*spec, value, schema, origin);
    axis.add_value(value);
  }
  return axis;
}

std::vector<GridAxis> parse_grids(const std::vector<std::string>& arguments, const ParameterSchema& schema,
                                  const std::string& origin) {
  std::vector<GridAxis> axes;
  std::set<std::string> seen;
  for (const auto& a : arguments) {
    GridAxis axis = parse_grid(a, schema, origin);
    if (!seen.insert(axis.key).second)
      throw ConfigError(origin + ": key '" + axis.key + "' is given twice; list all its values in one --grid");
    axes.push_back(std::move(axis));
  }
  return axes;
}

void GridAxis::add_value(std::string text) {
  Piece piece;
  piece.start = size_;
  piece.text = std::move(text);
  pieces_.push_back(std::move(piece));
  ++size_;
}

void GridAxis::add_range(long first, long last) {
  Piece piece;
  piece.start = size_;
  piece.range = true;
  piece.first = first;
  piece.last = last;
  pieces_.push_back(piece);
  size_ += static_cast<std::size_t>(static_cast<unsigned long>(last) - static_cast<unsigned long>(first)) + 1;
}

namespace {

// The last piece that starts at or before i.
const GridAxis::Piece& piece_of(const std::vector<GridAxis::Piece>& pieces, std::size_t i) {
  const auto it = std::upper_bound(pieces.begin(), pieces.end(), i,
                                   [](std::size_t at, const GridAxis::Piece& p) { return at < p.start; });
  return *std::prev(it);
}

}  // namespace

std::optional<long> GridAxis::integer(std::size_t i) const {
  const Piece& piece = piece_of(pieces_, i);
  if (!piece.range) return std::nullopt;
  return static_cast<long>(static_cast<unsigned long>(piece.first) + (i - piece.start));
}

std::string GridAxis::value(std::size_t i) const {
  if (const auto v = integer(i)) return std::to_string(*v);
  return piece_of(pieces_, i).text;
}

std::vector<std::string> GridAxis::values() const {
  std::vector<std::string> out;
  out.reserve(size_);
  for (std::size_t i = 0; i < size_; ++i) out.push_back(value(i));
  return out;
}

std::size_t grid_size(const std::vector<GridAxis>& axes) {
  std::size_t count = 1;
  for (const auto& a : axes) {
    if (a.size() == 0) return 0;
    if (count > std::numeric_limits<std::size_t>::max() / a.size())
      throw ConfigError("--grid: the grids have more points than can be counted; split the study");
    count *= a.size();
  }
  return count;
}

std::vector<std::pair<std::string, std::string>> grid_point(const std::vector<GridAxis>& axes, std::size_t index) {
  std::vector<std::pair<std::string, std::string>> point(axes.size());
  std::size_t rest = index;
  // The last axis varies fastest: peel indices from the back.
  for (std::size_t k = axes.size(); k-- > 0;) {
    point[k] = {axes[k].key, axes[k].value(rest % axes[k].size())};
    rest /= axes[k].size();
  }
  return point;
}

}  // namespace usv
