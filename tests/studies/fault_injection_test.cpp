// Faults injected through the test-only "fault-injection" disturbance (tests/support/
// fault_injection.cpp): every run ends with status "failed", the CVODE flag, the time and the
// state in summary.json, whole files only, and a study records the faulty run and finishes the
// others.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "tests/studies/cli_test_support.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/execution/study_runner.hpp"
#include "usvtrack/studies/storage/json_reader.hpp"

using namespace usv;
using namespace usv::testing;
namespace fs = std::filesystem;

namespace {

const std::string paper_config = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini";

std::vector<std::string> fault_overrides(const std::string& kind, std::vector<std::string> extra = {}) {
  std::vector<std::string> o{"disturbance.type=fault-injection", "fault-injection.kind=" + kind,
                             "fault-injection.onset=1", "simulation.duration=2"};
  o.insert(o.end(), extra.begin(), extra.end());
  return o;
}

struct FaultRun {
  RunRecord record;
  JsonValue summary;
  fs::path dir;
  std::size_t state_size = 0;
};

FaultRun run_with_fault(const std::string& name, const std::vector<std::string>& overrides) {
  FaultRun r;
  r.dir = scratch_path("fault-" + name);
  fs::create_directories(r.dir);
  const Scenario scenario(load_scenario_values(paper_config, overrides));
  r.state_size = scenario.loop().size();
  r.record = execute_run(scenario, r.dir.string());
  r.summary = read_json_file((r.dir / "summary.json").string());
  return r;
}

std::size_t count(const std::string& text, char c) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), c)); }

// Every file of the run folder is complete: no temporary left, the CSV's rows are whole and
// end before the failure time.
void check_whole_files(const FaultRun& r, double failure_time) {
  for (const auto& entry : fs::directory_iterator(r.dir)) CHECK(entry.path().extension() != ".tmp");
  const std::string csv = read_text(r.dir / "timeseries.csv");
  REQUIRE(!csv.empty());
  CHECK(csv.back() == '\n');
  std::istringstream lines(csv);
  std::string header, line, last;
  std::getline(lines, header);
  const std::size_t columns = count(header, ',');
  std::size_t rows = 0;
  while (std::getline(lines, line)) {
    CHECK(count(line, ',') == columns);
    last = line;
    ++rows;
  }
  CHECK(rows >= 1);
  const double last_time = std::stod(last.substr(0, last.find(',')));
  CHECK(last_time <= failure_time);
}

// The failure as summary.json records it, against the run record.
void check_failure_summary(const FaultRun& r, const std::string& flag) {
  REQUIRE(r.record.simulation.failure.has_value());
  const auto& f = *r.record.simulation.failure;
  INFO("flag " << f.flag_name << " (" << f.code << ") at t = " << f.time << ": " << f.message);
  CHECK(r.record.status == RunStatus::failed);
  CHECK(f.flag_name == flag);
  CHECK(r.summary.find("status")->string() == "failed");
  const JsonValue* failure = r.summary.find("failure");
  REQUIRE(failure != nullptr);
  CHECK(f.integrator == "CVODE");  // these runs are CVODE BDF
  CHECK(failure->find("integrator")->string() == f.integrator);
  CHECK(failure->find("flag")->string() == flag);
  CHECK(failure->find("code")->number() == f.code);
  CHECK(failure->find("code")->number() < 0);
  CHECK(failure->find("time")->number() == f.time);
  CHECK(r.summary.find("final_state")->find("t")->number() == f.time);
  const auto& state = failure->find("state")->items();
  REQUIRE(state.size() == r.state_size);
  // JSON has no NaN: the writer records a non-finite entry as null.
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (state[i].is_null())
      CHECK_FALSE(std::isfinite(f.state[i]));
    else
      CHECK(state[i].number() == f.state[i]);
  }
  // eta and nu at least are those of a time the solver reached.
  for (std::size_t i = 0; i < 6; ++i) CHECK(std::isfinite(f.state[i]));
  CHECK(r.summary.find("failure_reason")->string().find(flag) != std::string::npos);
  check_whole_files(r, f.time);
}

// A NaN or infinite load from a time on: ClosedLoop reports a non-finite derivative as a
// recoverable error, so CVODE retries ever smaller steps towards the onset until it gives up.
// Any of these flags says so truthfully; which one depends on how the retries run out.
bool is_non_finite_load_flag(const std::string& flag) {
  return flag == "CV_TOO_MUCH_WORK" || flag == "CV_REPTD_RHSERR" || flag == "CV_RHSFUNC_FAIL";
}

}  // namespace

TEST_CASE("a disturbance that turns NaN at t = 1.5 s stops the run just before 1.5 s with a finite state") {
  const FaultRun r = run_with_fault("nan", fault_overrides("nan", {"fault-injection.onset=1.5", "solver.max_steps=2000"}));
  REQUIRE(r.record.simulation.failure.has_value());
  const auto& f = *r.record.simulation.failure;
  INFO(f.flag_name << " at t = " << f.time << ": " << f.message);
  CHECK(is_non_finite_load_flag(f.flag_name));
  check_failure_summary(r, f.flag_name);
  CHECK(f.time <= 1.5);
  CHECK(f.time > 1.5 - 1e-3);
  // The NaN never entered the state.
  for (double v : f.state) CHECK(std::isfinite(v));
}

TEST_CASE("a disturbance that turns infinite at t = 1.5 s stops the run just before 1.5 s with a finite state") {
  const FaultRun r = run_with_fault("inf", fault_overrides("inf", {"fault-injection.onset=1.5", "solver.max_steps=2000"}));
  REQUIRE(r.record.simulation.failure.has_value());
  const auto& f = *r.record.simulation.failure;
  INFO(f.flag_name << " at t = " << f.time << ": " << f.message);
  CHECK(is_non_finite_load_flag(f.flag_name));
  check_failure_summary(r, f.flag_name);
  CHECK(f.time <= 1.5);
  CHECK(f.time > 1.5 - 1e-3);
  for (double v : f.state) CHECK(std::isfinite(v));
}

TEST_CASE("a NaN that stays once it appeared ends the run with repeated recoverable RHS errors") {
  const FaultRun r = run_with_fault("latched-nan", fault_overrides("latched-nan", {"fault-injection.onset=1.5"}));
  check_failure_summary(r, "CV_REPTD_RHSFUNC_ERR");
  CHECK(r.record.simulation.failure->time <= 1.5);
  CHECK(r.record.simulation.failure->time > 1.49);
  CHECK(r.record.simulation.stats.nonlinear_failures >= 10);
}

TEST_CASE("a NaN load from the start, or from the restart at the predefined time, fails the first RHS evaluation") {
  // Section 5.1 has T = 1 s: the solver restarts there (CVodeReInit) and evaluates the RHS first.
  for (const double onset : {0.0, 1.0}) {
    INFO("onset " << onset);
    const FaultRun r = run_with_fault("nan-at-" + std::to_string(onset),
                                      fault_overrides("nan", {"fault-injection.onset=" + format_real(onset)}));
    check_failure_summary(r, "CV_FIRST_RHSFUNC_ERR");
    CHECK(r.record.simulation.failure->time == onset);
  }
}

TEST_CASE("a disturbance that throws fails the run with an unrecoverable RHS error") {
  const FaultRun r = run_with_fault("throw", fault_overrides("throw", {"fault-injection.onset=1.5"}));
  check_failure_summary(r, "CV_RHSFUNC_FAIL");
  const auto& f = *r.record.simulation.failure;
  CHECK(r.summary.find("failure")->find("message")->string() == f.message);
  CHECK(f.time <= 1.5);
  CHECK(f.time > 1.49);
}

TEST_CASE("a disturbance that throws at the first sample leaves a failed summary and no temporary file") {
  const fs::path dir = scratch_path("fault-throw-at-start");
  fs::create_directories(dir);
  const Scenario scenario(load_scenario_values(paper_config, fault_overrides("throw", {"fault-injection.onset=0"})));
  const RunRecord record = execute_run(scenario, dir.string());
  CHECK(record.status == RunStatus::failed);
  CHECK(record.failure_reason.find("injected fault") != std::string::npos);
  const JsonValue summary = read_json_file((dir / "summary.json").string());
  CHECK(summary.find("status")->string() == "failed");
  CHECK(summary.find("failure_reason")->string() == record.failure_reason);
  CHECK(summary.find("final_state")->find("t")->number() == 0.0);
  for (const auto& entry : fs::directory_iterator(dir)) CHECK(entry.path().extension() != ".tmp");
}

TEST_CASE("a load switching sign every few picoseconds exhausts a small step budget") {
  const FaultRun r = run_with_fault("chatter", fault_overrides("chatter", {"solver.max_steps=500"}));
  check_failure_summary(r, "CV_TOO_MUCH_WORK");
  // The load switches from 1 s on; 500 steps of picoseconds end within the first output interval.
  CHECK(r.record.simulation.failure->time >= 1.0);
  CHECK(r.record.simulation.failure->time < 1.01);
}

TEST_CASE("a load jump that Newton cannot follow within its iteration limit fails with CV_CONV_FAILURE") {
  // Section 5.1 restarts CVODE at T = 1 s; the load jumps 1e-7 s later, inside every one of the
  // first step's attempts (each a quarter of the one before). With one Newton iteration per
  // attempt, the first correction (about h amplitude / m) is far above the tolerances, so all
  // three attempts the step is allowed fail. CVODE's defaults (3 iterations, 10 failures) pass
  // the same jump: the second iteration absorbs it, the load being smooth in the state.
  for (const char* amplitude : {"100", "1000", "1e5"}) {
    INFO("amplitude " << amplitude);
    const std::vector<std::string> jump{"fault-injection.onset=1.0000001",
                                        std::string("fault-injection.amplitude=") + amplitude};
    std::vector<std::string> tight = jump;
    tight.insert(tight.end(), {"solver.max_nonlinear_iterations=1", "solver.max_convergence_failures=3"});
    const FaultRun r = run_with_fault(std::string("step-") + amplitude, fault_overrides("step", tight));
    check_failure_summary(r, "CV_CONV_FAILURE");
    CHECK(r.record.simulation.failure->time >= 1.0);
    CHECK(r.record.simulation.failure->time <= 1.0000001);
    CHECK(r.record.simulation.stats.nonlinear_failures >= 3);
    CHECK(r.summary.find("failure")->find("message")->string().find("convergence") != std::string::npos);

    const FaultRun passed = run_with_fault(std::string("step-defaults-") + amplitude, fault_overrides("step", jump));
    CHECK(passed.record.status == RunStatus::completed);
  }
}

TEST_CASE("a load continuous nowhere in time fails the local error test repeatedly") {
  for (const char* amplitude : {"1", "1000"}) {
    INFO("amplitude " << amplitude);
    const FaultRun r = run_with_fault("rough", fault_overrides("rough", {std::string("fault-injection.amplitude=") + amplitude,
                                                                       "fault-injection.onset=1.5"}));
    check_failure_summary(r, "CV_ERR_FAILURE");
    // The step that reached past the onset is the one that cannot be completed.
    CHECK(r.record.simulation.failure->time <= 1.5);
    CHECK(r.record.simulation.failure->time > 1.49);
    CHECK(r.record.simulation.stats.error_test_failures >= 7);
  }
}

TEST_CASE("a study with one faulty run records its failure and completes the other runs") {
  const fs::path dir = scratch_path("fault-study");
  fs::create_directories(dir);
  const std::vector<std::string> base{"disturbance.type=fault-injection", "fault-injection.onset=1",
                                      "simulation.duration=2", "output.timeseries=false"};
  std::vector<StudyRunSpec> runs;
  for (const char* kind : {"none", "nan", "none", "throw", "none"}) {
    StudyRunSpec spec;
    spec.label = std::string(kind) + "-" + std::to_string(runs.size());
    spec.overrides = {std::string("fault-injection.kind=") + kind};
    spec.subdir = "runs/" + std::to_string(runs.size());
    runs.push_back(spec);
  }
  StudyOptions options;
  options.jobs = 2;
  const auto results = collect_study(paper_config, base, runs, dir.string(), options).results;
  REQUIRE(results.size() == runs.size());
  CHECK(count_failed(results) == 2);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const JsonValue summary = read_json_file((dir / runs[i].subdir / "summary.json").string());
    const bool faulty = runs[i].label.rfind("none", 0) != 0;
    INFO(runs[i].label << ": " << results[i].reason);
    CHECK(results[i].status == (faulty ? RunStatus::failed : RunStatus::completed));
    CHECK(summary.find("status")->string() == to_string(results[i].status));
    if (!faulty) CHECK(results[i].t_final == 2.0);
  }
  CHECK(results[1].reason.find("CV_FIRST_RHSFUNC_ERR") != std::string::npos);  // NaN from the restart at T = 1 s
  CHECK(results[3].reason.find("CV_RHSFUNC_FAIL") != std::string::npos);
  // The healthy runs agree with each other to the last bit (same scenario).
  CHECK(results[0].metrics.iae == results[2].metrics.iae);
  CHECK(results[0].metrics.iae == results[4].metrics.iae);
}
