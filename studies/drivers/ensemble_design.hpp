#pragma once
// The design of an ensemble: where in the unit hypercube (0, 1)^d each member's draws fall, one
// dimension per drawn key (studies/drivers/ensemble_draws.hpp maps a point to values):
//   random  independent uniform points;
//   lhs     a Latin hypercube: in every dimension each of the N strata (k/N, (k+1)/N) holds one member;
//   sobol   Sobol's quasi-random sequence (boost/random/sobol.hpp), with a random digital shift
//           (each dimension's bits XORed with a word of the seed), which keeps its equidistribution.
// All three follow from one study seed through std::mt19937_64, whose output the C++ standard fixes,
// and from no distribution object of the standard library (their algorithms are the library's
// own), so a design is the same on every machine, for any number of jobs or ranks.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace usv {

enum class EnsembleDesign { random, latin_hypercube, sobol };

// "random", "lhs", "sobol"; throws ConfigError naming `origin` and the allowed words.
EnsembleDesign parse_ensemble_design(const std::string& text, const std::string& origin);
const char* design_name(EnsembleDesign design);

// The points, member-major: point i's coordinate j at [i * dimensions + j], each in (0, 1).
// Throws ConfigError when a Sobol design has more dimensions than its table.
std::vector<double> design_points(EnsembleDesign design, std::size_t members, std::size_t dimensions,
                                  std::uint64_t seed);

}  // namespace usv
