#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/models/thruster_dynamics.hpp"
#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/setup/scenario.hpp"

using namespace usv;

TEST_CASE("the thruster lag relaxes toward the saturated command at rate (target - tau_a) / T_a") {
  ThrusterDynamicsParameters p;
  p.saturation = SaturationShape::clip;
  p.limits = Vec3(50, 50, 30);
  p.time_constant = 0.2;
  const ThrusterDynamics thrusters(p);
  double state[3];
  thrusters.initial_state(state);
  CHECK(state[0] == 0.0);
  double rate[3];
  const Vec3 applied = thrusters.apply(Vec3(10, -500, 3), state, rate);
  CHECK(applied == Vec3::Zero());  // the thrusters start idle
  CHECK(rate[0] == Approx(10 / 0.2));
  CHECK(rate[1] == Approx(-50 / 0.2));  // toward the clipped command, not the commanded -500
  CHECK(rate[2] == Approx(3 / 0.2));
  const double held[3] = {10, -50, 3};
  thrusters.apply(Vec3(10, -500, 3), held, rate);
  CHECK(rate[0] == 0.0);
  CHECK(rate[1] == 0.0);
  CHECK(thrusters.limits() == Vec3(50, 50, 30));
}

TEST_CASE("a rate limit caps |d tau_a / dt| per axis and an exact first-order response reaches 63% in T_a") {
  ThrusterDynamicsParameters p;
  p.time_constant = 0.1;
  p.rate_limit = Vec3(100, 1e9, 20);
  const ThrusterDynamics thrusters(p);
  const double idle[3] = {0, 0, 0};
  double rate[3];
  thrusters.apply(Vec3(1000, 1, -1000), idle, rate);
  CHECK(rate[0] == 100.0);
  CHECK(rate[1] == Approx(10.0));
  CHECK(rate[2] == -20.0);
  CHECK_FALSE(std::isfinite(thrusters.limits()[0]));  // no saturation

  // Explicit Euler on the lag with a tiny step: tau_a(T_a) = 1 - 1/e of a unit step.
  double tau[3] = {0, 0, 0};
  ThrusterDynamicsParameters q;
  q.time_constant = 0.5;
  const ThrusterDynamics lag(q);
  const double dt = 1e-5;
  for (int k = 0; k < 50000; ++k) {
    lag.apply(Vec3(1, 1, 1), tau, rate);
    for (int i = 0; i < 3; ++i) tau[i] += dt * rate[i];
  }
  CHECK(tau[0] == Approx(1.0 - std::exp(-1.0)).epsilon(1e-4));
}

TEST_CASE("thruster dynamics refuse a time constant or a rate limit that is not positive") {
  ThrusterDynamicsParameters p;
  p.time_constant = 0.0;
  CHECK_THROWS_AS(ThrusterDynamics(p), std::invalid_argument);
  p.time_constant = 0.1;
  p.rate_limit = Vec3(1, 0, 1);
  CHECK_THROWS_AS(ThrusterDynamics(p), std::invalid_argument);
}

TEST_CASE("in a closed loop the thrusters' force follows the command within its rate limit and is reported") {
  namespace fs = std::filesystem;
  const std::string config = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.2.ini";
  const fs::path out = fs::temp_directory_path() / ("usvtrack-thrusters-" + std::to_string(::getpid()));
  fs::remove_all(out);
  fs::create_directories(out);
  const Scenario scenario(load_scenario_values(
      config, {"simulation.duration=3", "actuator.time_constant=0.2", "actuator.rate_limit=100,100,60",
               "saturation.model=clip"}));
  const RunRecord r = execute_run(scenario, out.string());
  REQUIRE(r.status == RunStatus::completed);
  // The applied force is a state starting at 0; between samples it moves by at most r dt.
  std::ifstream csv(out / "timeseries.csv");
  std::string line;
  std::getline(csv, line);
  std::vector<std::string> header;
  {
    std::stringstream h(line);
    for (std::string cell; std::getline(h, cell, ',');) header.push_back(cell);
  }
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t t_col = column("t"), x_col = column("tau_X"), n_col = column("tau_N"), cmd_col = column("tau_cmd_X");
  double t_prev = 0.0, x_prev = 0.0, n_prev = 0.0, worst_x = 0.0, worst_n = 0.0, peak_cmd = 0.0, peak_x = 0.0;
  bool first = true;
  while (std::getline(csv, line)) {
    std::vector<double> v;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) v.push_back(std::stod(cell));
    if (first) {
      CHECK(v[x_col] == 0.0);  // idle at t = 0
      first = false;
    } else {
      const double dt = v[t_col] - t_prev;
      worst_x = std::max(worst_x, std::abs(v[x_col] - x_prev) / dt);
      worst_n = std::max(worst_n, std::abs(v[n_col] - n_prev) / dt);
    }
    peak_cmd = std::max(peak_cmd, std::abs(v[cmd_col]));
    peak_x = std::max(peak_x, std::abs(v[x_col]));
    t_prev = v[t_col];
    x_prev = v[x_col];
    n_prev = v[n_col];
  }
  // The samples are CVODE's interpolant, not the states themselves: the rate between them can pass
  // the limit by the interpolation error, well under 1% here.
  CHECK(worst_x <= 100.0 * 1.01);
  CHECK(worst_n <= 60.0 * 1.01);
  CHECK(peak_cmd > 50.0);        // the command saturates
  CHECK(peak_x <= 50.0 + 1e-9);  // the clip holds the delivered force at the limit
  std::ifstream summary(out / "summary.json");
  const std::string text((std::istreambuf_iterator<char>(summary)), std::istreambuf_iterator<char>());
  CHECK(text.find("\"model\": \"thruster_dynamics\"") != std::string::npos);
  CHECK(text.find("\"actuator_state\"") != std::string::npos);
  fs::remove_all(out);
  // A rate limit acts on the lag: without one it is refused.
  CHECK_THROWS_AS(Scenario(load_scenario_values(config, {"actuator.rate_limit=100,100,60"})), ConfigError);
}
