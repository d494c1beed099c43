#pragma once
// The keys a falsifier (or a fit) searches and their ranges: `--range 'KEY=LOW,HIGH'` or, as an
// ensemble draws them, `--range 'KEY ~ uniform(LOW, HIGH)'` and `'KEY ~ integer(FIRST, LAST)'` for an
// integer key (the key names and their checks are the ensemble's: parse_drawn_key, a 3-vector key by
// component, initial.eta.x). The optimiser works on the unit box [0, 1]^d; a point of it maps to
// each key's value linearly, the bounds included (an integer key: rounded to the nearest integer).
#include <cstddef>
#include <string>
#include <vector>

#include "usvtrack/core/parameters.hpp"
#include "usvtrack/studies/drivers/ensemble_draws.hpp"

namespace usv {

struct SearchKey {
  DrawnKey drawn;  // name ("initial.eta.x"), config key, component, origin
  double low = 0.0, high = 0.0;
  bool integer = false;
};

// Parses one range. Throws ConfigError naming the range as given, what is wrong (an unknown key, a
// key that is not a number, an empty or inverted range, a distribution other than uniform or
// integer) and the allowed forms.
SearchKey parse_search_key(const std::string& text, const ParameterSchema& schema, const std::string& option);

// The forms a range takes, as the messages and --help list them.
const char* search_range_forms();

class SearchSpace {
 public:
  // keys: at least one, each key once; base: the values the keys start from (the other components of
  // a 3-vector key keep theirs). Throws ConfigError for none or a key given twice.
  SearchSpace(std::vector<SearchKey> keys, const ParameterValues& base, const std::string& option);

  std::size_t dimensions() const { return keys_.size(); }
  const std::vector<SearchKey>& keys() const { return keys_; }
  // The value of key k at unit coordinate u (0 <= u <= 1), and its text as an override sets it.
  double value(std::size_t k, double u) const;
  std::vector<std::string> texts(const std::vector<double>& unit) const;
  // The overrides "key=value" that set a point (a 3-vector key once, with all its components).
  std::vector<std::string> overrides(const std::vector<double>& unit) const;

 private:
  std::vector<SearchKey> keys_;
  std::vector<std::pair<std::string, Vec3>> vectors_;  // the 3-vector keys searched by component, at base
};

}  // namespace usv
