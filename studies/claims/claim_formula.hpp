#pragma once
// A claim over a run's signals, in a small signal temporal logic with quantitative (robustness)
// semantics in the manner of Donzé and Maler: a formula's robustness is a number whose sign says
// whether the run satisfies it and whose size says how far it is from the other verdict, in the
// units of the signal it compares.
//
//   formula   := implies
//   implies   := or ( "implies" implies )?              right-associative
//   or        := and ( "or" and )*
//   and       := unary ( "and" unary )*
//   unary     := "not" unary | ("always" | "eventually") window? unary | "(" formula ")" | predicate
//   window    := "[" expr "," expr "]"                  offsets from the time evaluated at; expr of
//                                                       numbers and parameters (T, t_end, ...); no
//                                                       window: [0, inf)
//   predicate := expr ("<=" | "<" | ">=" | ">") expr
//   expr      := term (("+" | "-") term)*,  term := factor (("*" | "/") factor)*
//   factor    := number | name | "-" factor | "(" expr ")" | abs(e) | sqrt(e) | min(e, e) | max(e, e)
//   name      := a letter or '_', then letters, digits, '_' or '.'; a name with any other character
//                (a signal "ctrl_a-b") is written in double quotes
//
// Robustness: of "a <= b" (and "a < b") b - a, of "a >= b" a - b, at one sample; of "not f" -rho(f);
// of "f and g" min, of "f or g" max, of "f implies g" max(-rho(f), rho(g)); of "always[a, b] f" at
// time t the minimum of rho(f) over the samples t_j with t + a <= t_j <= t + b, of "eventually[a, b] f"
// the maximum. The semantics is sample-based: signals are known at their samples only and nothing is
// interpolated between them, so a window holds the samples that fall in it (a window without a sample:
// always gives +inf, eventually -inf). The claim is the formula evaluated at the first sample, t0;
// a bound of a window is an offset from the time the formula is evaluated at, so at the top level,
// with t0 = 0 (every bundled config), `always[T, t_end]` covers the times T to t_end of the run.
// Strict and non-strict comparisons have the same robustness (a sampled signal cannot tell them).
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace usv {

// The signals of one run as named vectors over one time vector, and the named numbers a formula
// may use besides (T, t0, t_end, a controller's reported numbers). units: a signal's unit when known.
struct ClaimSignals {
  std::vector<double> t;
  std::map<std::string, std::vector<double>> signals;  // each t.size() samples
  std::map<std::string, double> parameters;
  std::map<std::string, std::string> units;
};

namespace claim_ast {
struct Node;
}

// A parsed claim: its name, its text and its syntax tree (shared, immutable).
class ClaimFormula {
 public:
  const std::string& name() const { return name_; }
  const std::string& text() const { return text_; }
  // The names the formula reads, as signals (in predicates) and as parameters (in windows).
  const std::vector<std::string>& signal_names() const { return signal_names_; }
  const std::vector<std::string>& window_names() const { return window_names_; }
  const claim_ast::Node& root() const { return *root_; }

 private:
  friend ClaimFormula parse_claim(const std::string& name, const std::string& text);
  std::string name_, text_;
  std::shared_ptr<const claim_ast::Node> root_;
  std::vector<std::string> signal_names_, window_names_;
};

// Throws ConfigError "claim 'NAME': at character N of 'TEXT': expected WHAT, found 'X'".
ClaimFormula parse_claim(const std::string& name, const std::string& text);

// Throws ConfigError when the formula names a signal or parameter that is not there: "claim 'NAME':
// unknown signal 'e_z'; nearest: e_x, e_y, e_psi", the nearest by edit distance. A name in a
// predicate may be a signal or a parameter; a name in a window must be a parameter.
void check_claim_names(const ClaimFormula& formula, const std::vector<std::string>& signals,
                       const std::vector<std::string>& parameters);

struct Robustness {
  double value = 0.0;           // > 0 satisfied, < 0 violated; +-inf when decided by an empty window
  std::optional<double> time;   // the sample that decides it (the worst case of an always)
  std::string unit;             // the unit of its predicates' signals when they agree and are known
};

// The formula's robustness at the first sample (check_claim_names first: an unknown name throws
// ConfigError here too). No sample: ConfigError.
Robustness claim_robustness(const ClaimFormula& formula, const ClaimSignals& signals);

// The robustness at every sample, for tests and figures.
std::vector<double> claim_robustness_series(const ClaimFormula& formula, const ClaimSignals& signals);

// The names nearest to name by edit distance (at most three, those at the least distance).
std::vector<std::string> nearest_names(const std::string& name, const std::vector<std::string>& known);

}  // namespace usv
