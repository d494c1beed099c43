#pragma once
// Grids of a sweep: --grid KEY=VALUES, one per key; the study runs their Cartesian product.
//
// VALUES are separated by ';'. For a key whose values contain no comma (every kind but a
// 3-vector), ',' separates values too; a 3-vector key's components are separated by ','
// and its values by ';' only:
//     --grid pt-ntsmc.predefined_time=1,2,3,4,5
//     --grid 'initial.eta=-1,-2,-pi/6; -0.5,-6,pi/6'
// An integer key also takes an inclusive range FIRST..LAST (--grid waves.seed=1..100).
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "usvtrack/core/parameters.hpp"

namespace usv {

// One axis of a grid: a key and its values in order. Listed values are kept as given; an
// integer range is kept as its two ends, so that waves.seed=1..1000000 holds two numbers and
// not a million texts (a study's memory does not grow with its number of runs).
class GridAxis {
 public:
  std::string key;

  void add_value(std::string text);
  void add_range(long first, long last);  // first <= last, inclusive

  std::size_t size() const { return size_; }
  std::string value(std::size_t i) const;  // i < size()
  // Value i when it belongs to a range: the integer itself, first + offset computed as an integer,
  // so that a run sets it exactly (a seed near 2^53); nullopt for a listed value.
  std::optional<long> integer(std::size_t i) const;
  std::vector<std::string> values() const;  // every value, for small axes and tests

  // The pieces in order, for the study messages: a listed value (text), or a range.
  struct Piece {
    std::size_t start = 0;  // index of the piece's first value on the axis
    bool range = false;
    std::string text;       // a listed value
    long first = 0, last = 0;  // a range
  };
  const std::vector<Piece>& pieces() const { return pieces_; }

 private:
  std::vector<Piece> pieces_;
  std::size_t size_ = 0;
};

// Parses one --grid argument against the schema. Throws ConfigError naming the key or
// value and what is allowed (an unknown key, an empty list, a value the key refuses, a key
// given twice is checked by parse_grids). origin is what the user wrote it as, which the
// messages name: "--grid", or a plan's "reproduce.ini:12".
GridAxis parse_grid(const std::string& argument, const ParameterSchema& schema, const std::string& origin = "--grid");
std::vector<GridAxis> parse_grids(const std::vector<std::string>& arguments, const ParameterSchema& schema,
                                  const std::string& origin = "--grid");

// The number of points of the product; no axes: 1. Throws ConfigError when it does not fit
// in a std::size_t.
std::size_t grid_size(const std::vector<GridAxis>& axes);

// Point `index` of the product in row-major order: the first axis varies slowest, the last
// fastest. Lists (key, value) in axis order.
std::vector<std::pair<std::string, std::string>> grid_point(const std::vector<GridAxis>& axes, std::size_t index);

// The text the --help of sweep prints about the syntax.
const char* grid_syntax_help();

}  // namespace usv
