// The convergence band of each DOF (simulation.convergence_tolerance, one value or three) and the band
// relative to the initial error (simulation.convergence_relative): what the witnesses, the settling
// metrics and the claims use.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/claims/verify.hpp"
#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/records/result_fields.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/setup/scenario_settings.hpp"

using namespace usv;

namespace {

const std::string paper51 = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini";

RunRecord run_51(std::vector<std::string> overrides) {
  overrides.push_back("simulation.duration=6");
  overrides.push_back("output.timeseries=false");
  return execute_run(Scenario(load_scenario_values(paper51, overrides)));
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Every number of the two runs' metrics, bit for bit.
bool same_metrics(const RunRecord& a, const RunRecord& b) {
  std::vector<std::string> x, y;
  auto texts = [](std::vector<std::string>& out) {
    return [&out](const FieldInfo& field, auto& value) {
      for_each_column(field, value, [&](const Column& c, const auto& v) {
        using V = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<V, double>) {
          out.push_back(c.name() + "=" + std::to_string(std::bit_cast<std::uint64_t>(v)));
        } else if constexpr (std::is_same_v<V, std::optional<double>>) {
          out.push_back(c.name() + "=" + (v ? std::to_string(std::bit_cast<std::uint64_t>(*v)) : "-"));
        } else if constexpr (std::is_arithmetic_v<V>) {
          out.push_back(c.name() + "=" + std::to_string(v));
        }
      });
    };
  };
  RunMetrics ma = a.metrics, mb = b.metrics;
  visit_run_metrics(ma, texts(x));
  visit_run_metrics(mb, texts(y));
  return x == y && same_bits(a.simulation.t_final, b.simulation.t_final);
}

}  // namespace

TEST_CASE("a band of one value and the same value three times give the same run bit for bit, the default's") {
  const RunRecord by_default = run_51({});
  const RunRecord one = run_51({"simulation.convergence_tolerance=1e-3"});
  const RunRecord three = run_51({"simulation.convergence_tolerance=1e-3, 1e-3, 1e-3"});
  REQUIRE(by_default.status == RunStatus::completed);
  CHECK(by_default.metrics.tolerance == Vec3::Constant(1e-3));
  CHECK(same_metrics(by_default, one));
  CHECK(same_metrics(by_default, three));
  CHECK(band_text(one.metrics.tolerance) == "0.001");
}

TEST_CASE("a wider heading band settles the heading earlier and leaves x and y as they were") {
  const RunRecord narrow = run_51({"simulation.convergence_tolerance=1e-3"});
  const RunRecord wide = run_51({"simulation.convergence_tolerance=1e-3,1e-3,5e-2"});
  REQUIRE(narrow.status == RunStatus::completed);
  REQUIRE(wide.status == RunStatus::completed);
  CHECK(wide.metrics.tolerance == Vec3(1e-3, 1e-3, 5e-2));
  CHECK(band_text(wide.metrics.tolerance) == "0.001, 0.001, 0.05");
  for (int i = 0; i < 2; ++i) {
    INFO("DOF " << i);
    REQUIRE(narrow.metrics.convergence_time[i].has_value());
    CHECK(same_bits(*narrow.metrics.convergence_time[i], *wide.metrics.convergence_time[i]));
    CHECK(narrow.metrics.tolerance_crossings[i] == wide.metrics.tolerance_crossings[i]);
  }
  // The heading enters the wider band first: its first entry and its settling come earlier.
  REQUIRE(narrow.metrics.first_entry[2].has_value());
  REQUIRE(wide.metrics.first_entry[2].has_value());
  CHECK(*wide.metrics.first_entry[2] < *narrow.metrics.first_entry[2]);
  REQUIRE(wide.metrics.convergence_time[2].has_value());
  if (narrow.metrics.convergence_time[2]) CHECK(*wide.metrics.convergence_time[2] < *narrow.metrics.convergence_time[2]);
  // The integrals do not depend on the band.
  CHECK(narrow.metrics.iae == wide.metrics.iae);
}

TEST_CASE("a relative band is the larger of the absolute band and the fraction of each DOF's initial error") {
  const ParameterValues values = load_scenario_values(paper51, {"simulation.convergence_relative=0.02"});
  const Scenario scenario(values);
  const Vec3 e0 = scenario.eta0() - scenario.reference().at(0.0).position;
  const Vec3 band = scenario.loop().options().convergence_tolerance;
  for (int i = 0; i < 3; ++i) {
    INFO("DOF " << i << ": e0 = " << e0[i]);
    CHECK(band[i] == std::max(1e-3, 0.02 * std::abs(e0[i])));
  }
  CHECK(band.maxCoeff() > 1e-3);  // paper-5.1 starts metres away: the relative band is the wider one
  // A DOF that starts on its reference keeps the absolute band as its floor.
  SimulationSettings s;
  s.convergence_tolerance = Vec3(1e-3, 2e-3, 5e-3);
  s.convergence_relative = 0.5;
  CHECK(s.band(Vec3(0.0, -1.0, 0.001)) == Vec3(1e-3, 0.5, 5e-3));
  s.convergence_relative.reset();
  CHECK(s.band(Vec3(10.0, 10.0, 10.0)) == s.convergence_tolerance);

  const RunRecord absolute = run_51({});
  const RunRecord relative = run_51({"simulation.convergence_relative=0.02"});
  CHECK(relative.metrics.tolerance == band);
  for (int i = 0; i < 3; ++i)
    if (band[i] > 1e-3) {
      REQUIRE(relative.metrics.first_entry[i].has_value());
      CHECK(*relative.metrics.first_entry[i] < *absolute.metrics.first_entry[i]);
    }
}

TEST_CASE("a band that is not one positive number or three, and a relative band outside (0, 1), are refused naming the key") {
  const std::vector<std::pair<std::string, std::string>> bad{
      {"simulation.convergence_tolerance=1e-3,5e-3", "simulation.convergence_tolerance"},
      {"simulation.convergence_tolerance=1e-3,1e-3,0", "simulation.convergence_tolerance"},
      {"simulation.convergence_tolerance=-1", "simulation.convergence_tolerance"},
      {"simulation.convergence_tolerance=tight", "simulation.convergence_tolerance"},
      {"simulation.convergence_relative=0", "simulation.convergence_relative"},
      {"simulation.convergence_relative=1", "simulation.convergence_relative"},
      {"simulation.convergence_relative=-0.02", "simulation.convergence_relative"},
      {"simulation.convergence_relative=2%", "simulation.convergence_relative"},
  };
  for (const auto& [item, key] : bad) {
    INFO(item);
    try {
      load_scenario_values(paper51, {item});
      FAIL("accepted");
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      CHECK(what.find(key) != std::string::npos);
      CHECK(what.find("allowed") != std::string::npos);
    }
  }
}

TEST_CASE("verify judges each DOF's settling against that DOF's band") {
  const Scenario scenario(load_scenario_values(
      paper51, {"simulation.duration=6", "output.timeseries=false", "simulation.convergence_tolerance=1e-3,1e-3,5e-2"}));
  VerifyOptions options;
  options.figures = false;
  options.confirmation_levels = 0;
  const VerifyRunResult result = verify_run(scenario, "", options);
  CHECK(result.context.convergence_tolerance == Vec3(1e-3, 1e-3, 5e-2));
  int seen = 0;
  for (const auto& c : result.claims)
    for (const auto& [name, value] : c.bound)
      if (name == "abs_eta_e") {
        ++seen;
        CHECK(value == (c.name == "theorem2.eta_e_settling.psi" ? 5e-2 : 1e-3));
      }
  CHECK(seen == 3);
}
