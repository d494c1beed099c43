#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/types.hpp"
#include "usvtrack/models/thruster_actuator.hpp"
#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/setup/scenario.hpp"

using namespace usv;

namespace {

ThrusterLayout pod_and_tunnels() {
  Thruster pod;
  pod.name = "pod";
  pod.type = ThrusterType::azimuth;
  pod.x = -10;
  pod.angle = 0.0;
  pod.force_max = 1000;
  pod.force_rate = 200;
  pod.angle_rate = 0.1;
  Thruster bow;
  bow.name = "bow";
  bow.x = 12;
  bow.angle = pi / 2;
  bow.force_min = -300;
  bow.force_max = 300;
  bow.force_rate = 50;
  return {pod, bow};
}

// Columns of a CSV file by name.
std::map<std::string, std::vector<double>> read_columns(const std::filesystem::path& file) {
  std::ifstream csv(file);
  std::string line;
  std::getline(csv, line);
  std::vector<std::string> header;
  std::stringstream h(line);
  for (std::string cell; std::getline(h, cell, ',');) header.push_back(cell);
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(csv, line)) {
    std::stringstream row(line);
    std::size_t c = 0;
    for (std::string cell; std::getline(row, cell, ','); ++c) columns[header[c]].push_back(std::stod(cell));
  }
  return columns;
}

}  // namespace

TEST_CASE("thrusters with a lag turn and build up force at most at their rate limits and deliver B(alpha) f") {
  const ThrusterActuator thrusters(ThrustAllocation(pod_and_tunnels(), Vec3::Ones()), 0.5);
  REQUIRE(thrusters.state_size() == 3);  // pod force and angle, bow force
  CHECK(thrusters.state_names() == std::vector<std::string>{"thrust_pod", "angle_pod", "thrust_bow"});
  double state[3];
  thrusters.initial_state(state);
  CHECK(state[0] == 0.0);
  CHECK(state[1] == 0.0);  // the pod starts at its layout angle
  double rate[3];
  // Sideways to port and a turn: the pod must swing to about -90 deg, far beyond 0.1 rad/s * T.
  const Vec3 applied = thrusters.apply(Vec3(0, -600, 0), state, rate);
  CHECK(applied == Vec3::Zero());  // idle at first
  CHECK(rate[0] == 200.0);          // force rate limit
  CHECK(rate[1] == -0.1);           // angle rate limit, turning the short way
  CHECK(std::abs(rate[2]) == 50.0);
  // Delivered by hand: the pod at 800 N and 30 deg at (-10, 0), the bow at -100 N at (12, 0) pushing along y.
  const double held[3] = {800, pi / 6, -100};
  const Vec3 delivered = thrusters.apply(Vec3::Zero(), held, nullptr);
  const double c = std::cos(pi / 6), s = std::sin(pi / 6);
  CHECK(delivered[0] == Approx(800 * c));
  CHECK(delivered[1] == Approx(800 * s - 100));
  CHECK(delivered[2] == Approx(-10 * 800 * s + 12 * -100));
  double signals[3];
  thrusters.signals(Vec3::Zero(), held, signals);
  CHECK(signals[0] == 800);
  CHECK(signals[1] == pi / 6);
  CHECK(signals[2] == -100);
}

TEST_CASE("thrusters without a lag deliver the allocation at once and refuse a rate limit") {
  ThrusterLayout layout = pod_and_tunnels();
  CHECK_THROWS_AS(ThrusterActuator(ThrustAllocation(layout, Vec3::Ones()), 0.0), std::invalid_argument);
  for (auto& th : layout) th.force_rate = th.angle_rate = std::numeric_limits<double>::infinity();
  const ThrusterActuator thrusters(ThrustAllocation(layout, Vec3::Ones()), 0.0);
  CHECK(thrusters.state_size() == 0);
  const Vec3 tau(300, 200, -1000);
  const Vec3 applied = thrusters.apply(tau, nullptr, nullptr);
  CHECK((applied - tau).cwiseAbs().maxCoeff() < 1e-9);
  // The per-axis limits a law sees: the least of the most +axis and -axis force.
  CHECK(thrusters.limits()[0] == Approx(1000));
  CHECK(thrusters.limits()[1] == Approx(1300));
  double signals[3];
  thrusters.signals(Vec3(500, 0, 0), nullptr, signals);
  CHECK(signals[0] == Approx(500));  // all surge from the pod, pointing ahead
  CHECK(signals[1] == Approx(0.0).margin(1e-12));
}

TEST_CASE("the supply vessel tracks its circle through its thrusters within their rate limits and the time series adds up") {
  namespace fs = std::filesystem;
  const std::string source = USVTRACK_SOURCE_DIR;
  const fs::path out = fs::temp_directory_path() / ("usvtrack-supply-" + std::to_string(::getpid()));
  fs::remove_all(out);
  fs::create_directories(out);
  const std::string layout = source + "/configs/supply-thrusters.csv";
  const Scenario scenario(load_scenario_values(source + "/configs/supply-vessel.ini",
                                               {"simulation.duration=60", "actuator.thrusters=" + layout}));
  const RunRecord r = execute_run(scenario, out.string());
  REQUIRE(r.status == RunStatus::completed);
  auto cols = read_columns(out / "timeseries.csv");
  const ThrustAllocation allocation(read_thruster_layout(layout), Vec3::Ones());
  const auto& th = allocation.layout();
  REQUIRE(cols.count("act_thrust_bow_1") == 1);
  const std::size_t n = cols["t"].size();
  double worst_sum = 0.0;
  std::vector<double> worst_rate(th.size(), 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    // tau_X, tau_Y, tau_N are B f of the thrusters' forces (by hand: the columns of B).
    Vec3 sum = Vec3::Zero();
    for (std::size_t i = 0; i < th.size(); ++i)
      sum += cols["act_thrust_" + th[i].name][k] * fixed_thruster_column(th[i].x, th[i].y, th[i].angle);
    const Vec3 tau(cols["tau_X"][k], cols["tau_Y"][k], cols["tau_N"][k]);
    worst_sum = std::max(worst_sum, ((sum - tau).cwiseAbs().array() / (1.0 + tau.cwiseAbs().array())).maxCoeff());
    for (std::size_t i = 0; i < th.size() && k > 0; ++i) {
      const auto& f = cols["act_thrust_" + th[i].name];
      const double rate = std::abs(f[k] - f[k - 1]) / (cols["t"][k] - cols["t"][k - 1]);
      worst_rate[i] = std::max(worst_rate[i], rate / th[i].force_rate);
      CHECK(std::abs(f[k]) <= th[i].force_max * (1 + 1e-9));
    }
  }
  CHECK(worst_sum < 1e-9);
  for (std::size_t i = 0; i < th.size(); ++i) {
    INFO(th[i].name);
    // The samples are CVODE's interpolant, not the states: the rate between them can pass the limit by
    // the interpolation error (3e-6 here).
    CHECK(worst_rate[i] <= 1.0 + 1e-4);
  }
  // At least one thruster met its rate limit: the limit acts in this run.
  CHECK(*std::max_element(worst_rate.begin(), worst_rate.end()) > 0.9);
  std::ifstream summary(out / "summary.json");
  const std::string text((std::istreambuf_iterator<char>(summary)), std::istreambuf_iterator<char>());
  CHECK(text.find("\"model\": \"thrusters\"") != std::string::npos);
  fs::remove_all(out);
}

TEST_CASE("the supply vessel refuses the parameter variations of eq. (56) and thrusters with per-axis saturation") {
  const std::string source = USVTRACK_SOURCE_DIR;
  const std::string config = source + "/configs/supply-vessel.ini";
  const std::string layout = "actuator.thrusters=" + source + "/configs/supply-thrusters.csv";
  for (const std::string key : {"vessel.uncertainty=eq56", "vessel.uncertainty_scale=0.1"}) {
    INFO(key);
    try {
      const ParameterValues values = load_scenario_values(config, {layout, key});
      refuse_unused_overrides(scenario_schema(), values, {key}, "--set");  // as the CLI and Python do
      FAIL("accepted " + key);
    } catch (const ConfigError& e) {
      CHECK_THAT(e.what(), Catch::Contains(key.substr(0, key.find('='))) && Catch::Contains("cybership2"));
    }
  }
  try {
    Scenario(load_scenario_values(config, {layout, "saturation.enabled=true"}));
    FAIL("accepted saturation with thrusters");
  } catch (const ConfigError& e) {
    CHECK_THAT(e.what(), Catch::Contains("saturation.enabled") && Catch::Contains("actuator.model = axes"));
  }
  CHECK_THROWS_AS(Scenario(load_scenario_values(config, {"actuator.thrusters=/nonexistent.csv"})), ConfigError);
  // A rate limit needs the lag.
  try {
    Scenario(load_scenario_values(config, {layout, "actuator.time_constant=0"}));
    FAIL("accepted a rate limit without a lag");
  } catch (const ConfigError& e) {
    CHECK_THAT(e.what(), Catch::Contains("rate limit") && Catch::Contains("actuator.time_constant"));
  }
}
