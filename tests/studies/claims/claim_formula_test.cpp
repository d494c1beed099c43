#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/claims/claim_formula.hpp"

using namespace usv;

namespace {

// x crosses 0 between t = 1 and t = 2; hand-computed robustness below.
ClaimSignals small_run() {
  ClaimSignals s;
  s.t = {0, 1, 2, 3, 4};
  s.signals["x"] = {3, 1, -2, 0.5, 0.2};
  s.signals["psi"] = {0.1, 0.1, 0.1, 0.1, 0.1};
  s.units["x"] = "m";
  s.units["psi"] = "rad";
  s.parameters["T"] = 2;
  s.parameters["t_end"] = 4;
  return s;
}

double rho(const std::string& text) { return claim_robustness(parse_claim("c", text), small_run()).value; }

std::string parse_error(const std::string& text) {
  try {
    parse_claim("settles", text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST_CASE("A predicate's robustness is its distance from the bound at the first sample, in the signal's unit",
          "[claim_formula]") {
  const Robustness r = claim_robustness(parse_claim("c", "x <= 2"), small_run());
  CHECK(r.value == Approx(-1.0));  // 2 - 3
  REQUIRE(r.time);
  CHECK(*r.time == 0.0);
  CHECK(r.unit == "m");
  CHECK(rho("x >= 2") == Approx(1.0));
  CHECK(rho("x < 2") == Approx(-1.0));  // strict and non-strict agree on samples
  CHECK(rho("x - 1 * 2 <= 0") == Approx(-1.0));  // * before -
  CHECK(rho("-x + 4 >= min(x, 2) / 2") == Approx(0.0));
  CHECK(rho("sqrt(abs(x - 7)) >= max(1, 2)") == Approx(0.0));
}

TEST_CASE("Always and eventually take the minimum and maximum over the samples of their window", "[claim_formula]") {
  const Robustness a = claim_robustness(parse_claim("c", "always[1, 4] abs(x) <= 2.5"), small_run());
  CHECK(a.value == Approx(0.5));  // 2.5 - |x| = 1.5, 0.5, 2, 2.3
  REQUIRE(a.time);
  CHECK(*a.time == 2.0);
  CHECK(rho("always x <= 2") == Approx(-1.0));             // no window: all samples
  CHECK(rho("eventually[2, 3] x >= 0") == Approx(0.5));    // -2, 0.5
  CHECK(rho("always[T, t_end] abs(x) <= 1") == Approx(-1.0));  // parameters as bounds: 1 - |x| = -1, 0.5, 0.8
  CHECK(rho("always[T + 1, t_end] abs(x) <= 1") == Approx(0.5));
  CHECK(rho("eventually always x >= 0") == Approx(0.2));  // settles and stays: from t = 3 on
}

TEST_CASE("The robustness series of a nested window follows the sample-based semantics at every sample",
          "[claim_formula]") {
  const std::vector<double> r = claim_robustness_series(parse_claim("c", "eventually[0, 1] x <= 0"), small_run());
  // -x = -3, -1, 2, -0.5, -0.2; the window [t, t + 1] ends at the last sample
  const std::vector<double> expected{-1, 2, 2, -0.2, -0.2};
  REQUIRE(r.size() == expected.size());
  for (std::size_t k = 0; k < r.size(); ++k) CHECK(r[k] == Approx(expected[k]));
  const std::vector<double> g = claim_robustness_series(parse_claim("c", "always[0, 1] eventually[0, 1] x <= 0"), small_run());
  const std::vector<double> g_expected{-1, 2, -0.2, -0.2, -0.2};
  for (std::size_t k = 0; k < g.size(); ++k) CHECK(g[k] == Approx(g_expected[k]));
}

TEST_CASE("Negation, conjunction, disjunction and implication combine robustness by sign, min and max",
          "[claim_formula]") {
  CHECK(rho("not x <= 2") == Approx(1.0));
  CHECK(rho("x <= 2 or x >= 2.5") == Approx(0.5));
  CHECK(rho("x <= 2 and x >= 2.5") == Approx(-1.0));
  CHECK(rho("x >= 1 implies x >= 2") == Approx(1.0));  // max(-(3 - 1), 3 - 2)
  CHECK(rho("(x >= 5 or psi <= 0.3) and x >= 0") == Approx(0.2));
  // predicates of different units: the robustness has no single unit
  CHECK(claim_robustness(parse_claim("c", "x <= 5 and psi <= 1"), small_run()).unit.empty());
}

TEST_CASE("A window with no sample in it is decided without interpolating between the samples around it",
          "[claim_formula]") {
  // x goes from 1 to -2 between t = 1 and t = 2; an interpolating semantics would see x < 0 in [1.5, 1.8]
  CHECK(rho("always[1.5, 1.8] x >= 0") == std::numeric_limits<double>::infinity());
  CHECK(rho("eventually[1.5, 1.8] x <= 0") == -std::numeric_limits<double>::infinity());
  CHECK(rho("always[5, 6] x <= 0") == std::numeric_limits<double>::infinity());
  CHECK_THROWS_WITH(rho("always[3, 1] x <= 0"), Catch::Contains("[3, 1]") && Catch::Contains("a <= b"));
}

TEST_CASE("A parse error names the claim, the character and what was expected", "[claim_formula]") {
  CHECK_THAT(parse_error("abs(e_x) <="),
             Catch::Contains("claim 'settles'") && Catch::Contains("at character 12") &&
                 Catch::Contains("expected a signal, a number or '('") && Catch::Contains("the end of the claim"));
  CHECK_THAT(parse_error("abs(e_x) and e_y <= 1"),
             Catch::Contains("at character 10") && Catch::Contains("a comparison (<=, <, >=, >)"));
  CHECK_THAT(parse_error("always[0, T abs(e_x) <= 1"), Catch::Contains("at character 13") && Catch::Contains("']'"));
  CHECK_THAT(parse_error("e_x <= 1 e_y <= 1"), Catch::Contains("at character 10") && Catch::Contains("'and', 'or'"));
  CHECK_THAT(parse_error("e_x = 1"), Catch::Contains("at character 5") && Catch::Contains("'='"));
  CHECK_THAT(parse_error("log(e_x) <= 1"), Catch::Contains("a function abs, sqrt, min or max"));
  CHECK_THAT(parse_error("e_x <= 1e"), Catch::Contains("expected a number, found '1e'"));
  CHECK_THAT(parse_error("always[e_x <= 1, 2] e_y <= 0"), Catch::Contains("',' between the window's bounds"));
  CHECK_THAT(parse_error("always[(e_x <= 1), 2] e_y <= 0"), Catch::Contains("a bound of the window"));
  CHECK(parse_error("\"ctrl_a-b\" <= 1 and always[0, inf] (e_x + 1) <= 2") == "(accepted)");
}

TEST_CASE("An unknown signal is refused naming the nearest ones", "[claim_formula]") {
  const ClaimFormula f = parse_claim("settles", "always[T, t_end] abs(e_z) <= 1");
  CHECK_THROWS_WITH(check_claim_names(f, {"e_x", "e_y", "e_psi", "x"}, {"T", "t_end"}),
                    Catch::Contains("claim 'settles'") && Catch::Contains("unknown signal 'e_z'") &&
                        Catch::Contains("nearest: e_x, e_y") && !Catch::Contains("e_psi"));
  const ClaimFormula w = parse_claim("w", "always[0, e_x] e_y <= 1");
  CHECK_THROWS_WITH(check_claim_names(w, {"e_x", "e_y"}, {"T"}), Catch::Contains("unknown parameter"));
  CHECK_NOTHROW(check_claim_names(f, {"e_z"}, {"T", "t_end"}));
  CHECK(f.signal_names() == std::vector<std::string>{"e_z"});
  CHECK(f.window_names() == std::vector<std::string>{"T", "t_end"});
}
