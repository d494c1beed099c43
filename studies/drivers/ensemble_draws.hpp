#pragma once
// What the members of an ensemble draw: a config key (or one component of a 3-vector key) and the
// distribution its value comes from, written `KEY ~ DISTRIBUTION` on the command line (--vary) and
// in a config's [ensemble] section:
//     initial.eta.x ~ uniform(-3, 3)
//     waves.significant_height ~ normal(0.025, 0.005, 0.01, 0.04)   (truncated to [0.01, 0.04])
//     vessel.uncertainty_scale ~ lognormal(-2, 0.5)
//     waves.spectrum ~ choice(jonswap, ittc)
//     waves.seed ~ integer(1, 1000000)
//     waves.seed ~ sequence(1)                                       (member i: 1 + i, a Monte Carlo)
// Every draw is the inverse of its distribution's CDF at a point u of (0, 1) that the design gives
// (studies/drivers/ensemble_design.hpp), so the same u gives the same value on any machine, and a
// Latin hypercube or a Sobol sequence stratifies any distribution.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "usvtrack/core/parameters.hpp"

namespace usv {

enum class DistributionKind { uniform, normal, lognormal, choice, integer, sequence };

struct Distribution {
  DistributionKind kind = DistributionKind::uniform;
  double a = 0.0, b = 0.0;           // uniform: low, high; normal: mean, sd; lognormal: mu, sigma of log X
  std::optional<double> low, high;   // normal: the truncation
  long first = 0, last = 0;          // integer: first..last; sequence: first
  std::vector<std::string> choices;  // choice
  std::string text;                  // as given, trimmed: "uniform(-3, 3)"

  // Whether it takes a dimension of the design (a sequence does not: it counts the members).
  bool draws() const { return kind != DistributionKind::sequence; }
};

// One drawn value: its text as the run's override sets it, and the integer of an integer draw
// (applied as that integer, StudyRunSpec::integers).
struct DrawnValue {
  std::string text;
  std::optional<long> integer;
};

// The value at u (0 < u < 1) for member `member` (a sequence's count).
DrawnValue draw_value(const Distribution& distribution, double u, std::size_t member);

struct DrawnKey {
  std::string name;    // as given: "initial.eta.x"
  std::string key;     // the config key: "initial.eta"
  int component = -1;  // the component of a 3-vector key; -1: the whole key
  Distribution distribution;
  std::string origin;  // names it in messages: "--vary 'initial.eta.x ~ uniform(-3, 3)'", "file.ini:14"
};

// Parses `KEY ~ DISTRIBUTION` against the schema. Throws ConfigError naming the origin and the key,
// what is wrong (an unknown key, a 3-vector key without its component, a distribution the key's
// kind cannot take, a malformed or empty form, parameters out of order) and the allowed forms.
DrawnKey parse_drawn_key(const std::string& text, const ParameterSchema& schema, const std::string& origin);

// The forms, as the messages and --help list them.
const char* distribution_forms();

}  // namespace usv
