#pragma once
// The design of an ensemble: where in the unit hypercube (0, 1)^d each member's draws fall, one
// dimension per drawn key (studies/drivers/ensemble_draws.hpp maps a point to values):
//   random  independent uniform points;
//   lhs     a Latin hypercube: in every dimension each of the N strata (k/N, (k+1)/N) holds one member;
//   sobol   Sobol's quasi-random sequence (boost/random/sobol.hpp), with a random digital shift
//           (each dimension's bits XORed with a word of the seed), which keeps its equidistribution;
//   saltelli  Saltelli's design for Sobol indices (studies/reports/sobol_indices.hpp): N base points
//           of two independent quasi-random matrices A and B (the two halves of a 2d-dimensional
//           shifted Sobol sequence), each followed by its d mixes A_B^i (A's point with coordinate i
//           from B's): members j (d + 2) + 0, 1, 2 + i are A_j, B_j and A_B^i_j, N (d + 2) in all.
// All three follow from one study seed through std::mt19937_64, whose output the C++ standard fixes,
// and from no distribution object of the standard library (their algorithms are the library's
// own), so a design is the same on every machine, for any number of jobs or ranks.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace usv {

enum class EnsembleDesign { random, latin_hypercube, sobol, saltelli };

// "random", "lhs", "sobol", "saltelli"; throws ConfigError naming `origin` and the allowed words.
EnsembleDesign parse_ensemble_design(const std::string& text, const std::string& origin);
const char* design_name(EnsembleDesign design);

// The points, member-major: point i's coordinate j at [i * dimensions + j], each in (0, 1).
// Throws ConfigError when a Sobol design has more dimensions than its table (Saltelli's: twice
// the dimensions). A Saltelli design's members are a multiple of dimensions + 2 (saltelli_members).
std::vector<double> design_points(EnsembleDesign design, std::size_t members, std::size_t dimensions,
                                  std::uint64_t seed);

// The members of a Saltelli design of `base_points` over `dimensions`: base_points (dimensions + 2).
std::size_t saltelli_members(std::size_t base_points, std::size_t dimensions);

}  // namespace usv
