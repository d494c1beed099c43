// The guard around the parts a user brings (core/user_parts.hpp, core/user_code.hpp), on the parts of
// tests/plugins/faulty_parts_plugin.cpp loaded into this process: each fault fails its run with a
// message naming the part, the plugin and the call, and the run's folder is whole or holds nothing.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/studies/cli_test_support.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/user_code.hpp"
#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/setup/plugin_loader.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/storage/json_reader.hpp"

using namespace usv;
using namespace usv::testing;
namespace fs = std::filesystem;

namespace {

const std::string paper_config = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini";

// How the plugin is named in every message.
std::string plugin_source() { return "(plugin '" + fs::canonical(USVTRACK_TEST_FAULTY_PLUGIN).string() + "')"; }

ParameterValues values_of(std::vector<std::string> overrides) {
  load_plugins({USVTRACK_TEST_FAULTY_PLUGIN});
  overrides.push_back("simulation.duration=1");
  return load_scenario_values(paper_config, overrides);
}

// The message building the scenario ends with, and its type.
struct Refusal {
  std::string message;
  bool user_fault = false, config_error = false;
};
Refusal building(const std::vector<std::string>& overrides) {
  Refusal r;
  const ParameterValues values = values_of(overrides);
  try {
    const Scenario scenario(values);
  } catch (const UserCodeError& e) {
    r.user_fault = true;
    r.message = e.what();
  } catch (const ConfigError& e) {
    r.config_error = true;
    r.message = e.what();
  }
  return r;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A run of the scenario into a fresh folder, with what the folder holds afterwards.
struct FolderRun {
  RunRecord record;
  std::vector<std::string> files;
  fs::path dir;
};
FolderRun run_into_folder(const std::string& name, const std::vector<std::string>& overrides) {
  FolderRun r;
  r.dir = scratch_path("user-parts-" + name);
  fs::create_directories(r.dir);
  const Scenario scenario(values_of(overrides));
  r.record = execute_run(scenario, r.dir.string());
  for (const auto& entry : fs::directory_iterator(r.dir)) r.files.push_back(entry.path().filename().string());
  std::sort(r.files.begin(), r.files.end());
  return r;
}

// A failed run's folder is whole: its summary says failed with the run's reason, beside its time series.
void check_failed_and_whole(const FolderRun& r, const std::string& part, const std::string& call) {
  INFO(r.record.failure_reason);
  CHECK(r.record.status == RunStatus::failed);
  CHECK(contains(r.record.failure_reason, part + " " + plugin_source() + " failed in " + call));
  CHECK(r.files == std::vector<std::string>{"summary.json", "timeseries.csv"});
  const JsonValue summary = read_json_file((r.dir / "summary.json").string());
  CHECK(summary.find("status")->string() == "failed");
  CHECK(summary.find("failure_reason")->string() == r.record.failure_reason);
}

}  // namespace

TEST_CASE("a user factory that returns no object fails the run being built, naming the part, its plugin and create()") {
  const Refusal law = building({"controller.name=fault-null-law"});
  CHECK(law.user_fault);
  CHECK(law.message == "controller 'fault-null-law' " + plugin_source() +
                           " failed in create(): it returned no controller (a null pointer)");
  const Refusal reference = building({"reference.type=fault-null-reference"});
  CHECK(reference.user_fault);
  CHECK(reference.message == "reference 'fault-null-reference' " + plugin_source() +
                                 " failed in create(): it returned no reference (a null pointer)");
}

TEST_CASE("a throwing constructor, parameters() or a bad signal name fails the run being built, naming the call") {
  const Refusal constructor = building({"controller.name=fault-throws-in-constructor"});
  CHECK(constructor.user_fault);
  CHECK(constructor.message == "controller 'fault-throws-in-constructor' " + plugin_source() +
                                   " failed in create(): the gains do not fit in this boat");
  const Refusal parameters = building({"controller.name=fault-throws-in-parameters"});
  CHECK(parameters.user_fault);
  CHECK(parameters.message ==
        "controller 'fault-throws-in-parameters' " + plugin_source() + " failed in parameters(): parameters are secret");
  const Refusal signals = building({"controller.name=fault-badly-named-signals"});
  CHECK(signals.user_fault);
  CHECK(contains(signals.message, "failed in signal_names(): it gave the name 'x,y', which is not allowed: it contains ','"));
  const Refusal claims = building({"controller.name=fault-badly-named-claims"});
  CHECK(claims.user_fault);
  CHECK(contains(claims.message, "failed in claims(): it gave the claim name 'it settles/stays'"));
}

TEST_CASE("a user factory refusing values that do not go together is bad input naming the part and its plugin") {
  const Refusal r = building({"controller.name=fault-refuses-values"});
  CHECK(r.config_error);
  CHECK(r.message == "controller 'fault-refuses-values' " + plugin_source() + ": onset and gains do not go together");
}

TEST_CASE("a non-standard exception or a NaN in a user law's compute fails the run at that time, its folder whole") {
  // From 0.55 s: inside the solver's right-hand side, which CVODE ends with CV_RHSFUNC_FAIL.
  for (const std::string law : {"fault-throws-int", "fault-returns-nan"}) {
    const FolderRun r = run_into_folder(law, {"controller.name=" + law, law + ".onset=0.55"});
    check_failed_and_whole(r, "controller '" + law + "'", "compute() at t = ");
    REQUIRE(r.record.simulation.failure);
    CHECK(r.record.simulation.failure->flag_name == "CV_RHSFUNC_FAIL");
    CHECK(r.record.simulation.t_final > 0.5);
    CHECK(r.record.simulation.t_final < 0.55);
  }
  const FolderRun thrown = run_into_folder("int-at-start", {"controller.name=fault-throws-int"});
  check_failed_and_whole(thrown, "controller 'fault-throws-int'", "compute() at t = 0");
  CHECK(contains(thrown.record.failure_reason, "it threw an exception of type 'int' (not a std::exception)"));
  const FolderRun nan = run_into_folder("nan-at-start", {"controller.name=fault-returns-nan"});
  CHECK(contains(nan.record.failure_reason, "it returned a non-finite tau (Y = nan)"));
}

TEST_CASE("a user law that fails only at output samples fails the run there, its rows before whole") {
  const FolderRun r = run_into_folder("signals", {"controller.name=fault-throws-in-signals", "fault-throws-in-signals.onset=0.55"});
  check_failed_and_whole(r, "controller 'fault-throws-in-signals'", "compute() at t = 0.55: no signal here");
  const CsvTable series = read_csv_table(r.dir / "timeseries.csv");
  REQUIRE_FALSE(series.rows.empty());
  CHECK(series.number(series.rows.size() - 1, "t") < 0.55);
  for (std::size_t i = 0; i < series.rows.size(); ++i) CHECK(series.rows[i].size() == series.header.size());
}

TEST_CASE("a user disturbance, reference or vessel model that fails while the run integrates fails it, naming the call") {
  const FolderRun load = run_into_folder("load", {"disturbance.type=fault-throwing-load", "fault-throwing-load.onset=0.3"});
  check_failed_and_whole(load, "disturbance 'fault-throwing-load'", "force() at t = ");
  CHECK(contains(load.record.failure_reason, ": the sea is closed"));
  const FolderRun vessel = run_into_folder("vessel", {"vessel.model=fault-nan-vessel", "vessel.fault_onset=0.3"});
  check_failed_and_whole(vessel, "vessel model 'fault-nan-vessel'", "evaluate() of the plant at t = ");
  CHECK(contains(vessel.record.failure_reason, "it returned a non-finite inertia M (entry (0, 0) = nan)"));
}
