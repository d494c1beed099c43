#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/studies/cli_test_support.hpp"

using namespace usv::testing;
namespace fs = std::filesystem;

namespace {
const std::string config = std::string("--config ") + USVTRACK_SOURCE_DIR + "/configs/paper-5.1.ini";

struct BadCase {
  std::string args;
  std::vector<std::string> expected;  // all must appear in the message
};
}  // namespace

TEST_CASE("every invalid value stops the run before it starts, with exit status 2 and no output") {
  const std::vector<BadCase> cases = {
      {"--set pt-ntsmc.alpha=2.5", {"pt-ntsmc.alpha", "2.5", "1 < value < 2"}},
      {"--set pt-ntsmc.alpha=1", {"pt-ntsmc.alpha", "1 < value < 2"}},
      {"--set pt-ntsmc.delta=4", {"pt-ntsmc.delta", "4 < value"}},
      {"--set pt-ntsmc.predefined_time=0", {"pt-ntsmc.predefined_time", "0 < value"}},
      {"--set pt-ntsmc.predefined_time=-1", {"pt-ntsmc.predefined_time", "-1"}},
      {"--set solver.rtol=0", {"solver.rtol", "0 < value < 1"}},
      {"--set solver.atol=-1e-9", {"solver.atol", "0 < value"}},
      {"--set pt-ntsmc.boundary_layer=0", {"pt-ntsmc.boundary_layer", "0 < value"}},
      {"--set pt-ntsmc.b=nan", {"pt-ntsmc.b", "nan", "finite"}},
      {"--set pt-ntsmc.kappa=inf", {"pt-ntsmc.kappa", "inf"}},
      {"--set initial.eta=1,2", {"initial.eta", "three"}},
      {"--set pt-ntsmc.alhpa=1.2", {"unknown key 'pt-ntsmc.alhpa'", "did you mean 'pt-ntsmc.alpha'"}},
      {"--set nosuch.key=1", {"unknown key 'nosuch.key'"}},
      {"--controller no-such-controller", {"controller.name", "no-such-controller", "pt-ntsmc"}},
      {"--set pt-ntsmc.predefined_time=0.05", {"eq. (41) has no solution"}},
      {"--set pt-ntsmc.settling_time=0.5", {"settling_time", "predefined_time"}},
      {"--set justtext", {"key=value"}},
  };
  for (const auto& c : cases) {
    const fs::path out = scratch_path("bad-run");
    const auto r = run_cli("run " + config + " " + c.args + " --out " + out.string());
    INFO(c.args << " -> " << r.output);
    CHECK(r.status == 2);
    for (const auto& e : c.expected) CHECK(r.output.find(e) != std::string::npos);
    CHECK_FALSE(fs::exists(out));
  }
}

TEST_CASE("an unreadable config file is refused by name") {
  const fs::path out = scratch_path("no-config");
  const auto r = run_cli("run --config /nonexistent/paper.ini --out " + out.string());
  CHECK(r.status == 2);
  CHECK(r.output.find("/nonexistent/paper.ini") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("an existing, non-empty output directory is refused unless --force") {
  const fs::path out = scratch_path("existing");
  fs::create_directories(out);
  { std::ofstream(out / "keep.txt") << "data"; }
  const auto refused = run_cli("run " + config + " --set simulation.duration=0.5 --out " + out.string());
  CHECK(refused.status == 2);
  CHECK(refused.output.find("--force") != std::string::npos);
  CHECK_FALSE(fs::exists(out / "summary.json"));
  const auto forced = run_cli("run " + config + " --set simulation.duration=0.5 --force --out " + out.string());
  CHECK(forced.status == 0);
  CHECK(fs::exists(out / "summary.json"));
  CHECK(read_text(out / "keep.txt") == "data");
}

TEST_CASE("a run writes the time series and a summary with the required fields") {
  const fs::path out = scratch_path("good-run");
  const auto r = run_cli("run " + config + " --controller pt-ntsmc --set simulation.duration=2 --out " + out.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  const std::string summary = read_text(out / "summary.json");
  for (const char* key : {"\"usvtrack_version\"", "\"scenario\"", "\"controller\": \"pt-ntsmc\"",
                          "\"status\": \"completed\"", "\"iae\"", "\"itae\"", "\"convergence_time\"", "\"events\"",
                          "\"name\": \"predefined_time\"", "\"controller_parameters\"", "\"chi\"", "\"solver\"",
                          "\"rtol\"", "\"steps\"", "\"rhs_evals\"", "\"wall_s\"", "\"sundials_version\"",
                          "\"integrator\": \"CVODE\"", "\"wave_kernel_instruction_set\""})
    CHECK(summary.find(key) != std::string::npos);
  const std::string csv = read_text(out / "timeseries.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  for (const char* col : {"t,x,y,psi,x_d", "e_x", "tau_cmd_X", "tau_X", "d_X", "s_x", "ctrl_X_x"})
    CHECK(header.find(col) != std::string::npos);
  // 2 s at 0.01 s: 201 rows plus the header
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 202);
  CHECK_FALSE(fs::exists(out / "summary.json.tmp"));
}

TEST_CASE("a fixed-step run names RK4 as its integrator, not CVODE") {
  const fs::path out = scratch_path("rk4-run");
  const auto r = run_cli("run " + config + " --set simulation.duration=0.1 --set solver.method=rk4 --set solver.step=1e-3 "
                         "--set output.timeseries=false --out " + out.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  const std::string summary = read_text(out / "summary.json");
  CHECK(summary.find("\"integrator\": \"RK4\"") != std::string::npos);
  CHECK(summary.find("\"method\": \"rk4\"") != std::string::npos);
  CHECK(summary.find("CVODE") == std::string::npos);
}

TEST_CASE("the CLI answers --help and --version") {
  CHECK(run_cli("--version").output.find("usvtrack 0.") != std::string::npos);
  const auto help = run_cli("run --help");
  CHECK(help.status == 0);
  CHECK(help.output.find("--config") != std::string::npos);
  CHECK(run_cli("no-such-command").status == 2);
}

TEST_CASE("a solver failure is reported with its CVODE code, time and state, and status failed") {
  const fs::path out = scratch_path("solver-failure");
  const auto r = run_cli("run " + config + " --set solver.max_steps=5 --set simulation.output_interval=10 --out " +
                         out.string());
  INFO(r.output);
  CHECK(r.status == 1);
  CHECK(r.output.find("CV_TOO_MUCH_WORK") != std::string::npos);
  const std::string summary = read_text(out / "summary.json");
  CHECK(summary.find("\"status\": \"failed\"") != std::string::npos);
  CHECK(summary.find("\"cvode_flag\": \"CV_TOO_MUCH_WORK\"") != std::string::npos);
  CHECK(summary.find("\"cvode_code\": -1") != std::string::npos);
  CHECK(summary.find("\"state\": [") != std::string::npos);
}
