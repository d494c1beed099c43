#include <catch2/catch.hpp>

#include <cmath>
#include <set>
#include <string>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/drivers/ensemble_draws.hpp"
#include "usvtrack/studies/setup/scenario.hpp"

using namespace usv;

namespace {

const ParameterSchema& schema() {
  static const ParameterSchema s = scenario_schema();
  return s;
}

DrawnKey parse(const std::string& text) { return parse_drawn_key(text, schema(), "--vary '" + text + "'"); }

double real_at(const std::string& text, double u) {
  return *parse_real(draw_value(parse(text).distribution, u, 0).text);
}

}  // namespace

TEST_CASE("a drawn key names its config key, and a 3-vector key's component by its name") {
  const DrawnKey x = parse("initial.eta.x ~ uniform(-3, 3)");
  CHECK(x.key == "initial.eta");
  CHECK(x.component == 0);
  CHECK(parse("initial.eta.psi ~ uniform(-1, 1)").component == 2);
  const DrawnKey h = parse("  waves.significant_height ~ uniform(0.01, 0.04)  ");
  CHECK(h.name == "waves.significant_height");
  CHECK(h.component == -1);
  CHECK(h.distribution.kind == DistributionKind::uniform);
}

TEST_CASE("each distribution maps a point of the unit interval through its inverse CDF") {
  CHECK(real_at("initial.eta.x ~ uniform(-3, 3)", 0.25) == Approx(-1.5));
  CHECK(real_at("waves.main_direction ~ uniform(0, 360)", 0.5) == Approx(180.0));
  // The median of a normal is its mean; the 97.5% point is 1.96 SD above.
  CHECK(real_at("initial.eta.y ~ normal(2, 0.5)", 0.5) == Approx(2.0));
  CHECK(real_at("initial.eta.y ~ normal(2, 0.5)", 0.975) == Approx(2.0 + 1.959964 * 0.5).epsilon(1e-6));
  // A truncated normal stays in its bounds even at the ends of the interval.
  for (const double u : {1e-12, 0.3, 0.999999999})
    CHECK(real_at("vessel.uncertainty_scale ~ normal(0.1, 0.2, 0, 0.3)", u) >= 0.0);
  CHECK(real_at("vessel.uncertainty_scale ~ normal(0.1, 0.2, 0, 0.3)", 0.999999999) <= 0.3);
  // A log-normal's median is exp(mu).
  CHECK(real_at("waves.significant_height ~ lognormal(-3.5, 0.2)", 0.5) == Approx(std::exp(-3.5)));
  // A choice and an integer range split the interval into equal parts.
  const Distribution choice = parse("waves.spectrum ~ choice(jonswap, ittc)").distribution;
  CHECK(draw_value(choice, 0.49, 0).text == "jonswap");
  CHECK(draw_value(choice, 0.51, 0).text == "ittc");
  const Distribution seeds = parse("waves.seed ~ integer(1, 4)").distribution;
  std::set<long> seen;
  for (double u = 0.05; u < 1.0; u += 0.1) seen.insert(*draw_value(seeds, u, 0).integer);
  CHECK(seen == std::set<long>{1, 2, 3, 4});
  // A sequence counts the members and ignores the point.
  const Distribution sequence = parse("waves.seed ~ sequence(100)").distribution;
  CHECK_FALSE(sequence.draws());
  CHECK(*draw_value(sequence, 0.9, 7).integer == 107);
}

TEST_CASE("bad distribution text is refused naming the key, what is wrong and the allowed forms") {
  const auto refused = [](const std::string& text, const std::string& what) {
    try {
      parse(text);
      FAIL("accepted: " << text);
    } catch (const ConfigError& e) {
      const std::string message = e.what();
      CHECK_THAT(message, Catch::Contains(what));
      CHECK_THAT(message, Catch::Contains("allowed"));
      CHECK_THAT(message, Catch::Contains("--vary"));
    }
  };
  refused("initial.eta.x = uniform(-3, 3)", "KEY ~ DISTRIBUTION");
  refused("initial.eta ~ uniform(-3, 3)", "initial.eta.x, initial.eta.y, initial.eta.psi");
  refused("initial.eta.z ~ uniform(-3, 3)", "no component 'z'");
  refused("waves.significant_heigth ~ uniform(0.01, 0.04)", "did you mean 'waves.significant_height'");
  refused("waves.significant_height ~ uniform(0.04, 0.01)", "LOW < HIGH");
  refused("waves.significant_height ~ uniform(0.01)", "uniform takes (LOW, HIGH), given 1 argument");
  refused("waves.significant_height ~ gauss(1, 2)", "unknown distribution 'gauss'");
  refused("waves.significant_height ~ uniform(0.01, 0.04", "NAME(ARGUMENTS)");
  refused("waves.significant_height ~ uniform(a, 0.04)", "LOW 'a' is not a number");
  refused("waves.significant_height ~ ", "no distribution");
  refused("initial.eta.x ~ normal(0, -1)", "SD > 0");
  refused("waves.seed ~ uniform(1, 10)", "integer key");
  refused("waves.seed ~ integer(1.5, 10)", "FIRST '1.5' is not a whole number");
  refused("waves.spectrum ~ uniform(0, 1)", "choice(A, B, ...)");
  refused("initial.eta.x ~ sequence(1)", "integer key");
  // A distribution reaching past the key's range is refused before any member draws it.
  refused("waves.significant_height ~ normal(0.02, 0.01)", "no lower bound");
  refused("waves.significant_height ~ uniform(-0.01, 0.04)", "reaches -0.01");
  refused("waves.seed ~ integer(-5, 5)", "reaches -5");
  refused("saturation.limits.X ~ normal(50, 10)", "no lower bound");  // a 3-vector's bounds hold per component
}
