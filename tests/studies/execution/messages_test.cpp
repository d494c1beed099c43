#include <catch2/catch.hpp>

#include <bit>
#include <fstream>
#include <iterator>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/execution/grid.hpp"
#include "usvtrack/studies/execution/messages.hpp"
#include "usvtrack/studies/execution/study_plan.hpp"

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
  m.tolerance = Vec3(0.05, 1.0 / 3.0, 5e-3);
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
  require_same_bits(got.metrics.tolerance, sent.metrics.tolerance);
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

namespace {

StudyOverride override_of(std::string key, std::string value, std::string option, std::string origin, bool implied) {
  StudyOverride o;
  o.key = std::move(key);
  o.value = std::move(value);
  o.option = std::move(option);
  o.origin = std::move(origin);
  o.implied = implied;
  return o;
}

StudyDefinition study_of(const StudyRuns& runs) {
  StudyDefinition study;
  study.config_path = "c.ini";
  study.config_text = "[simulation]\nduration = 2\n";
  study.runs = runs;
  study.out_dir = "out";
  return study;
}

}  // namespace

TEST_CASE("a study crosses the message with its config's text, every run, its options and the plugins to load") {
  StudyDefinition sent;
  sent.config_path = "configs/paper-5.2.ini";
  sent.config_text = "[simulation]\nduration = 2\n# a comment, a tab\t and a zero byte:" + std::string(1, '\0');
  sent.out_dir = "/tmp/study out";
  sent.overrides = {override_of("controller.name", "pt-ntsmc", "--controller", "--controller", false),
                    override_of("simulation.t_end", "2", "--set", "", false),
                    override_of("output.errors", "true", "--set", "", true)};
  std::vector<StudyRunSpec> runs(3);
  runs[0] = {"0", {{"pt-ntsmc.k1", "0.5"}, {"waves.seed", "7"}}, {"pt-ntsmc.k1=0.5"}, {{"waves.seed", 7}}, "runs/0"};
  runs[1] = {"case 3", {}, {}, {}, ""};
  runs[2] = {"", {{"", ""}}, {"a=b=c"}, {{"x.seed", -9007199254740992L}, {"", 9007199254740992L}}, "runs/2"};
  sent.runs = StudyRuns::listed(runs);
  sent.options.jobs = 3;
  sent.options.label = "montecarlo";
  sent.options.axis_origin = "seeds (the seed key)";
  sent.plugins = {"/opt/lib/libpd.so"};

  const std::string bytes = encode_study(sent);
  const StudyDefinition got = decode_study(bytes);
  CHECK(got.config_path == sent.config_path);
  CHECK(got.config_text == sent.config_text);
  REQUIRE(got.overrides.size() == sent.overrides.size());
  for (std::size_t i = 0; i < sent.overrides.size(); ++i) {
    CHECK(got.overrides[i].item() == sent.overrides[i].item());
    CHECK(got.overrides[i].option == sent.overrides[i].option);
    CHECK(got.overrides[i].origin == sent.overrides[i].origin);
    CHECK(got.overrides[i].implied == sent.overrides[i].implied);
  }
  REQUIRE(got.runs.size() == runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    CHECK(got.runs.at(i).label == runs[i].label);
    CHECK(got.runs.at(i).parameters == runs[i].parameters);
    CHECK(got.runs.at(i).overrides == runs[i].overrides);
    CHECK(got.runs.at(i).integers == runs[i].integers);
    CHECK(got.runs.at(i).subdir == runs[i].subdir);
  }
  CHECK(got.out_dir == sent.out_dir);
  CHECK(got.options.jobs == 3);
  CHECK(got.options.label == "montecarlo");
  CHECK(got.options.axis_origin == "seeds (the seed key)");
  CHECK(got.options.progress.quiet);  // only rank 0 shows progress
  CHECK(got.plugins == sent.plugins);
  CHECK(encode_study(got) == bytes);
}

TEST_CASE("a rank's plan is the config text it was sent, whatever the named file holds or whether it exists") {
  const std::string missing = "/nonexistent/usvtrack/edited.ini";
  StudyDefinition study = study_of(StudyRuns::listed({StudyRunSpec{"a", {}, {}, {}, ""}}));
  study.config_path = missing;
  const StudyPlan plan = study.plan();
  CHECK(plan.config_path() == missing);
  CHECK(plan.config->text() == study.config_text);
  const ParameterValues values = plan.base_values();
  CHECK(values.real("simulation.duration") == 2.0);
  CHECK(values.provenance().config_file == missing);
  // A plan's definition carries what the plan holds: the text read when the plan was made.
  const StudyPlan sent = listed_study_plan(
      std::make_shared<const ScenarioSource>(ScenarioSource::from_text("first.ini", "[simulation]\nduration = 3\n")),
      {"output.timeseries=false"}, {}, "out", StudyOptions{});
  const StudyDefinition crossing = decode_study(encode_study(sent, {}));
  CHECK(crossing.config_text == "[simulation]\nduration = 3\n");
  CHECK(crossing.plan().base_values().real("simulation.duration") == 3.0);
  CHECK_FALSE(crossing.plan().base_values().boolean("output.timeseries"));
  // A text that is no config is refused as the file would be, naming the path.
  study.config_text = "[simulation\n";
  CHECK_THROWS_WITH(study.plan(), Catch::Contains(missing + ":1"));
}

TEST_CASE("a grid study of a million runs crosses the message as its axes and builds the same runs") {
  const std::string config = "configs/paper-5.2.ini", out = "out";
  const StudyRuns runs =
      StudyRuns::grid(parse_grids({"initial.eta=-1,-2,-pi/6; 1,2,pi/6", "waves.seed=1..500000"}, scenario_schema()));
  REQUIRE(runs.size() == 1000000);
  StudyDefinition study = study_of(runs);
  study.config_path = config;
  study.out_dir = out;
  const std::string bytes = encode_study(study);
  CHECK(bytes.size() < 250);  // a spec per run would be about 100 MB
  const StudyDefinition got = decode_study(bytes);
  REQUIRE(got.runs.size() == runs.size());
  for (const std::size_t i : {std::size_t{0}, std::size_t{1}, std::size_t{499999}, std::size_t{500000}, std::size_t{999999}}) {
    const StudyRunSpec a = runs.at(i), b = got.runs.at(i);
    CHECK(a.label == b.label);
    CHECK(a.parameters == b.parameters);
    CHECK(a.overrides == b.overrides);
    CHECK(a.integers == b.integers);
    CHECK(a.subdir == b.subdir);
  }
}

TEST_CASE("a study message that is cut short or has bytes after it is refused") {
  std::vector<StudyRunSpec> specs(2);
  specs[0].label = "a";
  for (const StudyRuns& runs : {StudyRuns::listed(specs),
                                StudyRuns::grid(parse_grids({"waves.seed=1..9, 12", "pt-ntsmc.alpha=1.2"},
                                                            scenario_schema()))}) {
    StudyDefinition study = study_of(runs);
    study.overrides = {override_of("simulation.duration", "1", "--set", "", false)};
    const std::string bytes = encode_study(study);
    for (std::size_t n = 0; n < bytes.size(); ++n)
      CHECK_THROWS_AS(decode_study(std::string_view(bytes).substr(0, n)), std::runtime_error);
    CHECK_THROWS_AS(decode_study(bytes + "x"), std::runtime_error);
  }
  // A count that claims more runs than the bytes hold is refused before anything is allocated.
  std::string huge;
  append_u64(huge, 0);  // empty config path
  append_u64(huge, 0);  // empty config text
  append_u64(huge, 0);  // no overrides
  huge.push_back('\0');  // listed runs
  append_u64(huge, ~0ULL);
  CHECK_THROWS_AS(decode_study(huge), std::runtime_error);
  std::string overrides;
  append_u64(overrides, 0);
  append_u64(overrides, 0);
  append_u64(overrides, ~0ULL);  // overrides
  CHECK_THROWS_AS(decode_study(overrides), std::runtime_error);
}

TEST_CASE("the fuzz corpus of study messages holds whole studies of the current encoding") {
  // tests/fuzz/study_message_fuzz.cpp starts from these: each must decode and encode to its bytes.
  for (const char* name : {"grid-study", "listed-study"}) {
    std::ifstream in(std::string(USVTRACK_SOURCE_DIR) + "/tests/fuzz/corpus/study_message/" + name, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    INFO(name);
    REQUIRE(bytes.size() > 1);
    CHECK(bytes[0] == 1);  // the fuzz target's selector: a study
    const std::string_view study(bytes.data() + 1, bytes.size() - 1);
    const StudyDefinition decoded = decode_study(study);
    CHECK(encode_study(decoded) == study);
    CHECK_FALSE(decoded.config_text.empty());
    CHECK_NOTHROW(decoded.plan().base_values());
  }
}
