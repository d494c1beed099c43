#include "usvtrack/studies/drivers/ensemble_design.hpp"

#include <random>
#include <utility>

#include <boost/random/sobol.hpp>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"

namespace usv {

namespace {

// A 64-bit word as a point of (0, 1): its top 53 bits, centred in their cell (never 0, never 1).
double unit(std::uint64_t word) { return (static_cast<double>(word >> 11) + 0.5) * 0x1.0p-53; }

// An integer uniform in 0..n-1, by rejection (no modulo bias), from the engine's words alone.
std::uint64_t below(std::mt19937_64& engine, std::uint64_t n) {
  const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % n);  // a multiple of n
  std::uint64_t x = engine();
  while (x >= limit) x = engine();
  return x % n;
}

}  // namespace

EnsembleDesign parse_ensemble_design(const std::string& text, const std::string& origin) {
  const std::string word = trim(text);
  if (word == "random") return EnsembleDesign::random;
  if (word == "lhs" || word == "latin-hypercube") return EnsembleDesign::latin_hypercube;
  if (word == "sobol") return EnsembleDesign::sobol;
  if (word == "saltelli") return EnsembleDesign::saltelli;
  throw ConfigError(origin + " '" + printable(word) +
                    "': unknown design; allowed: random (independent draws), lhs (a Latin hypercube), sobol (Sobol's "
                    "quasi-random sequence), saltelli (Saltelli's design for Sobol indices)");
}

const char* design_name(EnsembleDesign design) {
  switch (design) {
    case EnsembleDesign::random: return "random";
    case EnsembleDesign::latin_hypercube: return "lhs";
    case EnsembleDesign::sobol: return "sobol";
    case EnsembleDesign::saltelli: return "saltelli";
  }
  return "random";
}

std::size_t saltelli_members(std::size_t base_points, std::size_t dimensions) {
  return base_points * (dimensions + 2);
}

std::vector<double> design_points(EnsembleDesign design, std::size_t members, std::size_t dimensions,
                                  std::uint64_t seed) {
  std::vector<double> points(members * dimensions);
  if (points.empty()) return points;
  if (design == EnsembleDesign::saltelli) {
    const std::size_t d = dimensions, n = members / (d + 2);
    constexpr std::size_t max_dimension = boost::random::detail::qrng_tables::sobol::max_dimension;
    if (2 * d > max_dimension)
      throw ConfigError("--design saltelli: " + std::to_string(d) + " drawn keys need " + std::to_string(2 * d) +
                        " dimensions of the Sobol table, which has " + std::to_string(max_dimension) +
                        "; allowed: at most " + std::to_string(max_dimension / 2) + " drawn keys");
    const std::vector<double> ab = design_points(EnsembleDesign::sobol, n, 2 * d, seed);
    for (std::size_t j = 0; j < n; ++j) {
      const double* a = &ab[j * 2 * d];
      const double* b = a + d;
      for (std::size_t r = 0; r < d + 2; ++r) {
        double* p = &points[(j * (d + 2) + r) * d];
        for (std::size_t i = 0; i < d; ++i) p[i] = r == 1 || (r >= 2 && i == r - 2) ? b[i] : a[i];
      }
    }
    return points;
  }
  std::mt19937_64 engine(seed);
  switch (design) {
    case EnsembleDesign::random:
      for (auto& u : points) u = unit(engine());
      break;
    case EnsembleDesign::latin_hypercube: {
      std::vector<std::size_t> strata(members);
      for (std::size_t j = 0; j < dimensions; ++j) {
        for (std::size_t i = 0; i < members; ++i) strata[i] = i;
        for (std::size_t i = members; i-- > 1;) std::swap(strata[i], strata[below(engine, i + 1)]);  // Fisher-Yates
        for (std::size_t i = 0; i < members; ++i)
          points[i * dimensions + j] =
              (static_cast<double>(strata[i]) + unit(engine())) / static_cast<double>(members);
      }
      break;
    }
    case EnsembleDesign::sobol: {
      using Sobol = boost::random::sobol;
      constexpr std::size_t max_dimension = boost::random::detail::qrng_tables::sobol::max_dimension;
      if (dimensions > max_dimension)
        throw ConfigError("--design sobol: " + std::to_string(dimensions) + " drawn keys, and the Sobol table has " +
                          std::to_string(max_dimension) + " dimensions; allowed: at most " +
                          std::to_string(max_dimension) + " drawn keys, or --design lhs");
      std::vector<std::uint64_t> shift(dimensions);
      for (auto& s : shift) s = engine();
      // Boost's engine starts at the sequence's second point; member 0 takes the first, the origin, so
      // that the first 2^m members are a whole (0, m, d)-net where the table makes one.
      Sobol sequence(dimensions);
      for (std::size_t i = 0; i < members; ++i)
        for (std::size_t j = 0; j < dimensions; ++j) {
          const std::uint64_t word = i == 0 ? 0 : static_cast<std::uint64_t>(sequence());
          points[i * dimensions + j] = unit(word ^ shift[j]);
        }
      break;
    }
    case EnsembleDesign::saltelli: break;  // made above from the Sobol design
  }
  return points;
}

}  // namespace usv
