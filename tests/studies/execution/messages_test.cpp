#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/execution/grid.hpp"
#include "usvtrack/studies/execution/messages.hpp"

using namespace usv;

namespace {

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

void require_same_bits(const Vec3& a, const Vec3& b) {
  for (int i = 0; i < 3; ++i) REQUIRE(bits(a[i]) == bits(b[i]));
}

void require_same_bits(const std::optional<double>& a, const std::optional<double>& b) {
  REQUIRE(a.has_value() == b.has_value());
  if (a) REQUIRE(bits(*a) == bits(*b));
}

// A result whose every field differs from its default, with doubles that text would not keep.
StudyRunResult unusual_result() {
  StudyRunResult r;
  r.status = RunStatus::failed;
  r.reason = "CV_CONV_FAILURE at t = 3.2\nwith a newline, a \"quote\" and a zero byte:";
  r.reason += std::string(1, '\0') + "after it";
  r.controller = "adaptive-pt-ntsmc";
  RunMetrics& m = r.metrics;
  m.iae = Vec3(0.1, -0.0, std::numeric_limits<double>::denorm_min());
  m.itae = Vec3(std::nan("0x5ab"), std::numeric_limits<double>::infinity(), 1.0 / 3.0);
  m.control_energy = Vec3(1e300, -1e-300, std::nextafter(1.0, 2.0));
  m.convergence_time = {std::optional<double>(2.5), std::nullopt, std::optional<double>(-0.0)};
  m.convergence_time_overall = std::nullopt;
  m.tolerance_crossings = {3, -1, 2147483647};
  m.duration = 100.0;
  m.tolerance = 0.05;
  m.predefined_time = 7.0 / 9.0;
  m.peak_tau = Vec3(-std::numeric_limits<double>::infinity(), 2.0, 3.0);
  m.tau_total_variation = Vec3(4.0, 5.0, 6.0);
  m.chattering_index = Vec3(std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(), 0.7);
  m.samples = 1234567890123ULL;
  r.t_final = 99.999999999;
  r.steps = 9876543210L;
  r.rhs_evals = -5;
  r.wall_s = 0.1 + 0.2;
  return r;
}

}  // namespace

TEST_CASE("a run result crosses the message bit for bit, NaN payloads and negative zero included") {
  const StudyRunResult sent = unusual_result();
  std::string bytes;
  append_run_result(bytes, sent);
  append_run_result(bytes, StudyRunResult{});  // two in one message, as a chunk carries them
  std::size_t at = 0;
  const StudyRunResult got = read_run_result(bytes, at);
  const StudyRunResult second = read_run_result(bytes, at);
  REQUIRE(at == bytes.size());

  CHECK(got.status == sent.status);
  CHECK(got.reason == sent.reason);
  CHECK(got.controller == sent.controller);
  require_same_bits(got.metrics.iae, sent.metrics.iae);
  require_same_bits(got.metrics.itae, sent.metrics.itae);
  require_same_bits(got.metrics.control_energy, sent.metrics.control_energy);
  for (int i = 0; i < 3; ++i) require_same_bits(got.metrics.convergence_time[i], sent.metrics.convergence_time[i]);
  require_same_bits(got.metrics.convergence_time_overall, sent.metrics.convergence_time_overall);
  CHECK(got.metrics.tolerance_crossings == sent.metrics.tolerance_crossings);
  CHECK(bits(got.metrics.duration) == bits(sent.metrics.duration));
  CHECK(bits(got.metrics.tolerance) == bits(sent.metrics.tolerance));
  require_same_bits(got.metrics.predefined_time, sent.metrics.predefined_time);
  require_same_bits(got.metrics.peak_tau, sent.metrics.peak_tau);
  require_same_bits(got.metrics.tau_total_variation, sent.metrics.tau_total_variation);
  require_same_bits(got.metrics.chattering_index, sent.metrics.chattering_index);
  CHECK(got.metrics.samples == sent.metrics.samples);
  CHECK(bits(got.t_final) == bits(sent.t_final));
  CHECK(got.steps == sent.steps);
  CHECK(got.rhs_evals == sent.rhs_evals);
  CHECK(bits(got.wall_s) == bits(sent.wall_s));

  CHECK(second.status == RunStatus::not_run);
  CHECK_FALSE(second.metrics.predefined_time.has_value());
}

TEST_CASE("a run result cut short anywhere is refused, never read past its end") {
  std::string bytes;
  append_run_result(bytes, unusual_result());
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    std::size_t at = 0;
    CHECK_THROWS_AS(read_run_result(std::string_view(bytes).substr(0, n), at), std::runtime_error);
  }
}

TEST_CASE("a study crosses the message with every run, its options and the plugins to load") {
  const std::string config = "configs/paper-5.2.ini", out = "/tmp/study out";
  const std::vector<std::string> overrides{"controller.name=pt-ntsmc", "simulation.t_end=2"};
  std::vector<StudyRunSpec> runs(3);
  runs[0] = {"0", {{"pt-ntsmc.k1", "0.5"}, {"waves.seed", "7"}}, {"pt-ntsmc.k1=0.5", "waves.seed=7"}, "runs/0"};
  runs[1] = {"case 3", {}, {}, ""};
  runs[2] = {"", {{"", ""}}, {"a=b=c"}, "runs/2"};
  StudyOptions options;
  options.jobs = 3;
  options.label = "montecarlo";
  const std::vector<std::string> plugins{"/opt/lib/libpd.so"};

  const StudyRuns listed = StudyRuns::listed(runs);
  const StudyDefinition got = decode_study(encode_study({config, overrides, listed, out, options}, plugins));
  CHECK(got.config_path == config);
  CHECK(got.base_overrides == overrides);
  REQUIRE(got.runs.size() == runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    CHECK(got.runs.at(i).label == runs[i].label);
    CHECK(got.runs.at(i).parameters == runs[i].parameters);
    CHECK(got.runs.at(i).overrides == runs[i].overrides);
    CHECK(got.runs.at(i).subdir == runs[i].subdir);
  }
  CHECK(got.out_dir == out);
  CHECK(got.options.jobs == 3);
  CHECK(got.options.label == "montecarlo");
  CHECK(got.options.progress.quiet);  // only rank 0 shows progress
  CHECK(got.plugins == plugins);
}

TEST_CASE("a grid study of a million runs crosses the message as its axes and builds the same runs") {
  const std::string config = "configs/paper-5.2.ini", out = "out";
  const std::vector<std::string> none;
  const StudyRuns runs =
      StudyRuns::grid(parse_grids({"initial.eta=-1,-2,-pi/6; 1,2,pi/6", "waves.seed=1..500000"}, scenario_schema()));
  REQUIRE(runs.size() == 1000000);
  const std::string bytes = encode_study({config, none, runs, out, StudyOptions{}}, none);
  CHECK(bytes.size() < 200);  // a spec per run would be about 100 MB
  const StudyDefinition got = decode_study(bytes);
  REQUIRE(got.runs.size() == runs.size());
  for (const std::size_t i : {std::size_t{0}, std::size_t{1}, std::size_t{499999}, std::size_t{500000}, std::size_t{999999}}) {
    const StudyRunSpec a = runs.at(i), b = got.runs.at(i);
    CHECK(a.label == b.label);
    CHECK(a.parameters == b.parameters);
    CHECK(a.overrides == b.overrides);
    CHECK(a.subdir == b.subdir);
  }
}

TEST_CASE("a study message that is cut short or has bytes after it is refused") {
  const std::vector<std::string> none;
  std::vector<StudyRunSpec> specs(2);
  specs[0].label = "a";
  const std::string c = "c.ini", o = "out";
  for (const StudyRuns& runs : {StudyRuns::listed(specs),
                                StudyRuns::grid(parse_grids({"waves.seed=1..9, 12", "pt-ntsmc.alpha=1.2"},
                                                            scenario_schema()))}) {
    const std::string bytes = encode_study({c, none, runs, o, StudyOptions{}}, none);
    for (std::size_t n = 0; n < bytes.size(); ++n)
      CHECK_THROWS_AS(decode_study(std::string_view(bytes).substr(0, n)), std::runtime_error);
    CHECK_THROWS_AS(decode_study(bytes + "x"), std::runtime_error);
  }
  // A count that claims more runs than the bytes hold is refused before anything is allocated.
  std::string huge;
  append_u64(huge, 0);  // empty config path
  append_u64(huge, 0);  // no overrides
  huge.push_back('\0');  // listed runs
  append_u64(huge, ~0ULL);
  CHECK_THROWS_AS(decode_study(huge), std::runtime_error);
}
