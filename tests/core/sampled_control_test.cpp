// Sampled-data control: the law is evaluated at t0 + k h only, its tau held in between (zero-order
// hold), applied after the delay; every sample is taken exactly, by CVODE and by ARKODE.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <utility>
#include <string>
#include <vector>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/sensor_noise.hpp"
#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/setup/plugin_loader.hpp"
#include "usvtrack/studies/setup/scenario.hpp"

using namespace usv;

namespace {
const std::string paper51 = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini";

// The instants of the loop's samples and actuations, and tau_commanded at every output sample.
class SampleRecorder final : public SimulationObserver {
 public:
  explicit SampleRecorder(const ClosedLoop& loop) : loop_(loop) {}
  void on_event(const EventRecord& e, const double*) override {
    if (e.name == loop_event::control_sample) samples.push_back(e.time);
    if (e.name == loop_event::control_actuate) actuations.push_back(e.time);
  }
  void on_sample(double t, const double* y) override {
    LoopSample s;
    loop_.control(t, y, s);
    times.push_back(t);
    tau.push_back(s.tau_commanded);
  }
  std::vector<double> samples, actuations, times;
  std::vector<Vec3> tau;

 private:
  const ClosedLoop& loop_;
};

struct SampledRun {
  RunRecord record;
  std::vector<double> samples, actuations, times;
  std::vector<Vec3> tau;
  std::size_t discrete = 0;
};

SampledRun run_sampled(std::vector<std::string> overrides) {
  overrides.push_back("output.timeseries=false");
  const Scenario scenario(load_scenario_values(paper51, overrides));
  SampleRecorder recorder(scenario.loop());
  RunOptions options;
  options.observers = {&recorder};
  SampledRun r{execute_run(scenario, "", options), recorder.samples, recorder.actuations, recorder.times, recorder.tau,
               scenario.loop().discrete_size()};
  return r;
}

// Every sample at k h (k = 1 .. the last before t_end) to rounding, none missing or extra.
void check_samples_exact(const std::vector<double>& samples, double h, double t_end) {
  const auto expected = static_cast<std::size_t>(std::ceil(t_end / h - 1e-9)) - 1;
  REQUIRE(samples.size() == expected);
  for (std::size_t k = 0; k < samples.size(); ++k)
    REQUIRE(std::abs(samples[k] - static_cast<double>(k + 1) * h) <= 1e-12 * static_cast<double>(k + 1));
}

bool same_bits(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0; }
}  // namespace

TEST_CASE("a sampled law on section 5.1 takes every sample exactly at k h, with CVODE and with ARKODE") {
  // PT-NTSMC at 100 Hz; at 20 Hz its loop is unstable (it diverges at t = 0.55 s: docs/SENSING.md), FTSMC's is not.
  const std::vector<std::pair<const char*, const char*>> laws{{"pt-ntsmc", "0.01"}, {"ftsmc", "0.05"}};
  for (const char* method : {"bdf", "rk4"}) {
    for (const auto& [law, h] : laws) {
      INFO(method << " " << law << " h = " << h);
      std::vector<std::string> o{"simulation.duration=2", std::string("controller.sample_period=") + h,
                                 std::string("solver.method=") + method, std::string("controller.name=") + law};
      if (std::string(method) == "rk4") o.push_back("solver.step=0.001");
      const SampledRun r = run_sampled(o);
      REQUIRE(r.record.status == RunStatus::completed);
      check_samples_exact(r.samples, std::stod(h), 2.0);
      CHECK(r.record.metrics.control_samples == r.samples.size() + 1);  // and the one at t0
      CHECK(r.record.metrics.iae.allFinite());
    }
  }
}

TEST_CASE("the held tau is constant between two samples and changes at them") {
  const double h = 0.05;
  const SampledRun r = run_sampled({"simulation.duration=1", "controller.sample_period=0.05",
                                    "simulation.output_interval=0.005", "controller.name=ftsmc"});
  REQUIRE(r.record.status == RunStatus::completed);
  // A row at a sample instant shows the value held up to it (the loop's events follow the output
  // sample at the same time); the rows of (t_k, t_k+1] show one value.
  std::size_t changes = 0;
  for (std::size_t j = 1; j < r.times.size(); ++j) {
    const long piece_now = std::lround(std::ceil(r.times[j] / h - 1e-9));
    const long piece_before = std::lround(std::ceil(r.times[j - 1] / h - 1e-9));
    if (piece_now == piece_before) REQUIRE(same_bits(r.tau[j], r.tau[j - 1]));
    else changes += !same_bits(r.tau[j], r.tau[j - 1]);
  }
  CHECK(changes >= 15);  // the law moves: 19 pieces after the first, most of them differ
}

TEST_CASE("a delayed sampled law applies each command from its sample plus the delay, and nothing before t0 plus it") {
  const SampledRun r = run_sampled({"simulation.duration=0.5", "controller.sample_period=0.05", "controller.delay=0.02",
                                    "simulation.output_interval=0.005", "controller.name=ftsmc"});
  REQUIRE(r.record.status == RunStatus::completed);
  REQUIRE(r.actuations.size() == 10);  // 0.02, 0.07, ..., 0.47
  for (std::size_t k = 0; k < r.actuations.size(); ++k)
    CHECK(std::abs(r.actuations[k] - (0.02 + 0.05 * static_cast<double>(k))) <= 1e-12);
  for (std::size_t j = 0; j < r.times.size(); ++j)
    if (r.times[j] <= 0.02) CHECK(r.tau[j] == Vec3::Zero());
  CHECK(r.tau.back().norm() > 0.0);

  // A delay of a whole period: the command of sample k is in force over (t_k+1, t_k+2].
  const SampledRun whole = run_sampled({"simulation.duration=0.5", "controller.sample_period=0.05",
                                        "controller.delay=0.05", "simulation.output_interval=0.005",
                                        "controller.name=ftsmc"});
  REQUIRE(whole.record.status == RunStatus::completed);
  CHECK(whole.actuations.empty());
  for (std::size_t j = 0; j < whole.times.size(); ++j)
    if (whole.times[j] <= 0.05) CHECK(whole.tau[j] == Vec3::Zero());
}

TEST_CASE("controller.sample_period = 0 is the continuous loop: no held entries and the same numbers to the bit") {
  const SampledRun base = run_sampled({"simulation.duration=2"});
  const SampledRun zero = run_sampled({"simulation.duration=2", "controller.sample_period=0", "controller.delay=0",
                                       "sensor.eta_noise=0,0,0", "sensor.seed=5"});
  CHECK(zero.discrete == 0);
  CHECK(zero.samples.empty());
  CHECK(same_bits(base.record.metrics.iae, zero.record.metrics.iae));
  CHECK(same_bits(base.record.metrics.itae, zero.record.metrics.itae));
  CHECK(same_bits(base.record.metrics.control_energy, zero.record.metrics.control_energy));
  CHECK(base.record.simulation.stats.steps == zero.record.simulation.stats.steps);
  CHECK(zero.record.metrics.control_samples == 0);
}

TEST_CASE("a delay longer than the sample period, or with a continuous law, is refused naming the keys") {
  auto refusal = [](std::vector<std::string> o) {
    try {
      load_scenario_values(paper51, o);
      Scenario scenario(load_scenario_values(paper51, o));
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string longer = refusal({"controller.sample_period=0.01", "controller.delay=0.02"});
  CHECK_THAT(longer, Catch::Contains("controller.delay") && Catch::Contains("controller.sample_period"));
  const std::string continuous = refusal({"controller.delay=0.01"});
  CHECK_THAT(continuous, Catch::Contains("controller.delay") && Catch::Contains("controller.sample_period = 0"));
}

TEST_CASE("measurement noise is reproduced by its seed, differs between seeds and leaves the true error in the metrics") {
  const std::vector<std::string> noisy{"simulation.duration=2", "controller.sample_period=0.01",
                                       "sensor.eta_noise=0.01,0.01,0.005", "sensor.nu_noise=0.01,0.01,0.005"};
  auto with_seed = [&](const char* seed) {
    auto o = noisy;
    o.push_back(std::string("sensor.seed=") + seed);
    return run_sampled(o).record.metrics.iae;
  };
  const Vec3 a = with_seed("3"), b = with_seed("3"), c = with_seed("4");
  CHECK(same_bits(a, b));
  CHECK_FALSE(same_bits(a, c));
  const Vec3 clean = run_sampled({"simulation.duration=2", "controller.sample_period=0.01"}).record.metrics.iae;
  CHECK_FALSE(same_bits(a, clean));
  // A continuous law measures through noise held over sensor.noise_period.
  const SampledRun continuous = run_sampled({"simulation.duration=1", "sensor.eta_noise=0.01,0.01,0.005"});
  REQUIRE(continuous.record.status == RunStatus::completed);
  CHECK(continuous.discrete == 7);
}

TEST_CASE("the noise's draws are standard normal: mean, variance and a tail fraction over 10^5 draws") {
  double sum = 0.0, squares = 0.0;
  int beyond_two = 0;
  const int n = 100000;
  for (int k = 0; k < n; ++k) {
    const double x = standard_normal_sample(11, static_cast<std::uint64_t>(k), static_cast<unsigned>(k % 6));
    sum += x;
    squares += x * x;
    beyond_two += std::abs(x) > 2.0;
  }
  CHECK(std::abs(sum / n) < 0.015);                 // 5 standard errors of the mean
  CHECK(std::abs(squares / n - 1.0) < 0.025);       // about 5 of the variance
  CHECK(std::abs(beyond_two / double(n) - 0.0455) < 0.004);
  CHECK(standard_normal_sample(11, 7, 2) == standard_normal_sample(11, 7, 2));
}

namespace {
// The largest |estimate - true| of eta and nu over the output samples at t >= from.
struct EstimateError {
  double eta = 0.0, nu = 0.0;
};
class EstimateErrorRecorder final : public SimulationObserver {
 public:
  EstimateErrorRecorder(const ClosedLoop& loop, double from) : loop_(loop), from_(from) {}
  void on_sample(double t, const double* y) override {
    LoopSample s;
    loop_.control(t, y, s);
    if (t < from_) return;
    error.eta = std::max(error.eta, (s.eta_sensed - s.eta).cwiseAbs().maxCoeff());
    error.nu = std::max(error.nu, (s.nu_sensed - s.nu).cwiseAbs().maxCoeff());
  }
  EstimateError error;

 private:
  const ClosedLoop& loop_;
  double from_;
};

EstimateError estimate_error(std::vector<std::string> overrides, double from, RunStatus& status) {
  overrides.push_back("output.timeseries=false");
  const Scenario scenario(load_scenario_values(paper51, overrides));
  EstimateErrorRecorder recorder(scenario.loop(), from);
  RunOptions options;
  options.observers = {&recorder};
  status = execute_run(scenario, "", options).status;
  return recorder.error;
}
}  // namespace

TEST_CASE("the passive observer on the exact model without noise converges to the true state from a wrong nu_hat(0)") {
  RunStatus status{};
  const std::vector<std::string> exact{"simulation.duration=20", "vessel.uncertainty=none", "disturbance.type=none",
                                       "estimator.type=passive", "estimator.nu_hat0=0.3,-0.2,0.1"};
  const EstimateError early = estimate_error(exact, 0.0, status);
  REQUIRE(status == RunStatus::completed);
  CHECK(early.nu >= 0.3);  // the error it starts from
  const EstimateError late = estimate_error(exact, 15.0, status);
  // Measured after 15 s: 2.6e-6 in eta and 1.4e-5 in nu, from 0.3 (a tenth about every 3.5 s).
  CHECK(late.eta < 1e-5);
  CHECK(late.nu < 5e-5);
}

TEST_CASE("a plugin's law is sampled by the loop as a built-in one is: every sample at k h, its tau held") {
  load_plugins({USVTRACK_TEST_PD_PLUGIN});
  const SampledRun r = run_sampled({"controller.name=pd", "simulation.duration=1", "controller.sample_period=0.02",
                                    "simulation.output_interval=0.005"});
  REQUIRE(r.record.status == RunStatus::completed);
  check_samples_exact(r.samples, 0.02, 1.0);
  for (std::size_t j = 1; j < r.times.size(); ++j)
    if (std::lround(std::ceil(r.times[j] / 0.02 - 1e-9)) == std::lround(std::ceil(r.times[j - 1] / 0.02 - 1e-9)))
      REQUIRE(same_bits(r.tau[j], r.tau[j - 1]));
}
