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
#include <string>
#include <utility>
#include <vector>

#include "core/parameters.hpp"

namespace usv {

struct GridAxis {
  std::string key;
  std::vector<std::string> values;  // text forms, trimmed, as given
};

// Parses one --grid argument against the schema. Throws ConfigError naming the key or
// value and what is allowed (an unknown key, an empty list, a value the key refuses, a key
// given twice is checked by cartesian_product's caller through parse_grids).
GridAxis parse_grid(const std::string& argument, const ParameterSchema& schema);
std::vector<GridAxis> parse_grids(const std::vector<std::string>& arguments, const ParameterSchema& schema);

// The product in row-major order: the first axis varies slowest, the last fastest.
// Each point lists (key, value) in axis order. No axes: one point with no values.
std::vector<std::vector<std::pair<std::string, std::string>>> cartesian_product(const std::vector<GridAxis>& axes);

// The text the --help of sweep prints about the syntax.
const char* grid_syntax_help();

}  // namespace usv
