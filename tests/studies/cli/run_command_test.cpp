#include <catch2/catch.hpp>

#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/storage/json_reader.hpp"
#include "tests/studies/child_process.hpp"
#include "tests/studies/cli_test_support.hpp"

using namespace usv::testing;
using usv::JsonValue;
using usv::read_json_file;
namespace fs = std::filesystem;

namespace {
const std::string config = std::string("--config ") + USVTRACK_SOURCE_DIR + "/configs/paper-5.1.ini";
const std::string paper_51 = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini";
const std::string paper_52 = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.2.ini";

// The value of "key": "..." (a string) or "key": x (a number) in a summary's text; empty if absent.
std::string json_field(const std::string& text, const std::string& key) {
  const std::string quoted = "\"" + key + "\": ";
  const std::size_t at = text.find(quoted);
  if (at == std::string::npos) return "";
  const std::size_t start = at + quoted.size();
  if (text[start] == '"') return text.substr(start + 1, text.find('"', start + 1) - start - 1);
  return text.substr(start, text.find_first_of(",\n}", start) - start);
}

// Every file under dir whose name ends in .tmp, or that --force set aside (.replaced-PID).
std::vector<std::string> leftovers(const fs::path& dir) {
  std::vector<std::string> found;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() > 4 && name.compare(name.size() - 4, 4, ".tmp") == 0) found.push_back(it->path().string());
    if (name.rfind(".replaced", 0) == 0) found.push_back(it->path().string());
  }
  return found;
}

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

TEST_CASE("an existing, non-empty output directory is refused, and --force replaces only what usvtrack wrote") {
  const fs::path out = scratch_path("existing");
  fs::create_directories(out);
  { std::ofstream(out / "keep.txt") << "data"; }
  const auto refused = run_cli("run " + config + " --set simulation.duration=0.5 --out " + out.string());
  CHECK(refused.status == 2);
  CHECK(refused.output.find("--force") != std::string::npos);
  CHECK_FALSE(fs::exists(out / "summary.json"));
  // A folder of someone else's files is never replaced, with or without --force.
  const auto not_ours = run_cli("run " + config + " --set simulation.duration=0.5 --force --out " + out.string());
  CHECK(not_ours.status == 2);
  CHECK(not_ours.output.find("holds what usvtrack did not write: keep.txt (not written by usvtrack)") != std::string::npos);
  CHECK_FALSE(fs::exists(out / "summary.json"));
  CHECK(read_text(out / "keep.txt") == "data");
  // Over a run's output, a file a user added beside it stops --force, named, and nothing is touched.
  const fs::path ours = scratch_path("existing-run");
  REQUIRE(run_cli("run " + config + " --set simulation.duration=0.5 --out " + ours.string()).status == 0);
  const std::string summary = read_text(ours / "summary.json");
  { std::ofstream(ours / "notes.txt") << "from before"; }
  const auto refused_notes = run_cli("run " + config + " --set simulation.duration=0.3 --force --out " + ours.string());
  CHECK(refused_notes.status == 2);
  CHECK(refused_notes.output.find("notes.txt (not written by usvtrack)") != std::string::npos);
  CHECK(read_text(ours / "summary.json") == summary);
  CHECK(read_text(ours / "notes.txt") == "from before");
  // Without it, --force replaces exactly what the run wrote.
  fs::remove(ours / "notes.txt");
  const auto forced = run_cli("run " + config + " --set simulation.duration=0.3 --force --out " + ours.string());
  CHECK(forced.status == 0);
  CHECK(read_text(ours / "summary.json") != summary);
  for (const auto& e : fs::directory_iterator(ours)) CHECK(e.path().filename().string().rfind(".replaced", 0) != 0);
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
                          "\"integrator\": \"CVODE\"", "\"host\"", "\"disturbance_diagnostics\""})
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
  const JsonValue failure = *read_json_file((out / "summary.json").string()).find("failure");
  CHECK(failure.find("integrator")->string() == "CVODE");
  CHECK(failure.find("flag")->string() == "CV_TOO_MUCH_WORK");
  CHECK(failure.find("code")->number() == -1);
  CHECK(failure.find("state")->items().size() > 6);
  CHECK(failure.find("cvode_flag") == nullptr);
}

TEST_CASE("an ARKODE failure names ARKODE as the integrator whose flag and code the summary gives") {
  // RK4 at 0.5 s is far beyond its stability limit on this loop: the state leaves the range of doubles.
  const fs::path out = scratch_path("arkode-failure");
  const auto r = run_cli("run " + config + " --controller ai-ftsmc --set solver.method=rk4 --set solver.step=0.5 "
                         "--set output.timeseries=false --out " + out.string());
  INFO(r.output);
  CHECK(r.status == 1);
  const JsonValue summary = read_json_file((out / "summary.json").string());
  CHECK(summary.find("status")->string() == "failed");
  const JsonValue* failure = summary.find("failure");
  REQUIRE(failure != nullptr);
  CHECK(failure->find("integrator")->string() == "ARKODE");
  CHECK(failure->find("flag")->string().rfind("ARK_", 0) == 0);
  CHECK(failure->find("code")->number() < 0);
  CHECK(summary.find("failure_reason")->string().find(failure->find("flag")->string()) == 0);
}

TEST_CASE("the summary writes what the disturbance reports: the wave kernel's on this host and of its sea") {
  const fs::path waves = scratch_path("diagnostics-waves");
  auto r = run_cli("run --config " + paper_52 + " --set simulation.duration=0.05 --set output.timeseries=false "
                   "--set waves.kernel_precision=single --out " + waves.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  const JsonValue sea = read_json_file((waves / "summary.json").string());
  const std::string variant = sea.find("host")->find("wave_kernel_instruction_set")->string();
  CHECK((variant == "avx512f" || variant == "avx2" || variant == "x86-64"));
  CHECK(sea.find("host")->members().size() == 1);
  const JsonValue* realised = sea.find("disturbance_diagnostics");
  REQUIRE(realised != nullptr);
  CHECK(realised->find("wave_kernel_precision")->string() == "single");
  CHECK(realised->find("wave_components")->number() == 2500);  // 50 frequency bands x 50 directions
  const double active = realised->find("wave_active_components")->number();
  CHECK((active > 0 && active <= 2500));

  // The sinusoid runs the same on every machine and realises nothing: both objects are empty.
  const fs::path sinusoid = scratch_path("diagnostics-sinusoid");
  r = run_cli("run " + config + " --set simulation.duration=0.05 --set output.timeseries=false --out " +
              sinusoid.string());
  REQUIRE(r.status == 0);
  const JsonValue plain = read_json_file((sinusoid / "summary.json").string());
  CHECK(plain.find("host")->members().empty());
  CHECK(plain.find("disturbance_diagnostics")->members().empty());
}

TEST_CASE("a config with CR LF or lone CR line ends or a byte-order mark runs as written, not as defaults") {
  // Section 5.2 read right is adaptive PT-NTSMC in short-crested waves with smooth saturation; read
  // as one comment line it would be PT-NTSMC under the sinusoid without saturation.
  const std::string lf = read_text(paper_52);
  const fs::path dir = scratch_path("line-ends");
  fs::create_directories(dir);
  auto with_ends = [&](const std::string& end) {
    std::string text;
    for (char c : lf) text += c == '\n' ? end : std::string(1, c);
    return text;
  };
  const std::vector<std::pair<std::string, std::string>> variants{
      {"crlf", with_ends("\r\n")}, {"cr", with_ends("\r")}, {"bom", "\xEF\xBB\xBF" + lf}, {"bom-cr", "\xEF\xBB\xBF" + with_ends("\r")}};
  const auto lf_run = run_cli("run --config " + paper_52 + " --set simulation.duration=0.2 --out " + (dir / "lf").string());
  REQUIRE(lf_run.status == 0);
  const std::string reference = read_text(dir / "lf" / "summary.json");
  auto scenario_of = [](const std::string& summary) {
    const std::size_t at = summary.find("\"scenario\": {");
    return at == std::string::npos ? std::string() : summary.substr(at, summary.find('}', at) - at);
  };
  REQUIRE(scenario_of(reference).size() > 1000);
  for (const auto& [name, text] : variants) {
    INFO(name);
    const fs::path ini = dir / (name + ".ini"), out = dir / name;
    { std::ofstream(ini, std::ios::binary) << text; }
    const auto r = run_cli("run --config " + ini.string() + " --set simulation.duration=0.2 --out " + out.string());
    INFO(r.output);
    REQUIRE(r.status == 0);
    const std::string summary = read_text(out / "summary.json");
    CHECK(json_field(summary, "controller") == "adaptive-pt-ntsmc");
    CHECK(json_field(summary, "disturbance.type") == "waves");
    CHECK(json_field(summary, "saturation.model") == "smooth");
    CHECK(scenario_of(summary) == scenario_of(reference));  // every key as the LF file gives it
    CHECK(r.output.find("note:") == std::string::npos);
  }
}

TEST_CASE("a run from no config file, or from one that sets no key, says so on stderr and in summary.json") {
  const fs::path dir = scratch_path("no-config");
  fs::create_directories(dir);
  const fs::path empty = dir / "empty.ini", comments = dir / "comments.ini";
  { std::ofstream(empty) << ""; }
  { std::ofstream(comments) << "# nothing but a comment\r\n\r\n; and another\r\n"; }
  struct Case {
    std::string args, note;
  };
  const std::vector<Case> cases{{"", "no config file"}, {"--config " + empty.string(), "sets no key"},
                                {"--config " + comments.string(), "sets no key"}};
  int n = 0;
  for (const auto& c : cases) {
    INFO(c.args);
    const fs::path out = dir / ("out" + std::to_string(n++));
    const auto r = run_cli("run " + c.args + " --set simulation.duration=0.2 --out " + out.string());
    INFO(r.output);
    REQUIRE(r.status == 0);
    CHECK(r.output.find("note: " + std::string(c.args.empty() ? "no config file" : "the config file")) != std::string::npos);
    CHECK(r.output.find(c.note) != std::string::npos);
    const std::string summary = read_text(out / "summary.json");
    CHECK(json_field(summary, "keys_from_file") == "0");
    CHECK(json_field(summary, "keys_from_command_line") == "1");
    CHECK(json_field(summary, "note").find(c.note) != std::string::npos);
    if (c.args.empty()) CHECK(json_field(summary, "file") == "null");
  }
  // A config that sets keys: no note, and the summary says which file and how many keys.
  const fs::path out = dir / "paper";
  const auto r = run_cli("run " + config + " --set simulation.duration=0.2 --out " + out.string());
  REQUIRE(r.status == 0);
  CHECK(r.output.find("note:") == std::string::npos);
  const std::string summary = read_text(out / "summary.json");
  CHECK(json_field(summary, "file") == paper_51);
  CHECK(std::stoi(json_field(summary, "keys_from_file")) > 10);
  CHECK(json_field(summary, "note").empty());
}

TEST_CASE("the estimate of a run's output bounds what it writes, and above output.max_bytes the run is refused") {
  const fs::path out = scratch_path("size-estimate");
  const auto r = run_cli("run " + config + " --set simulation.duration=5 --set output.errors=true --out " + out.string());
  REQUIRE(r.status == 0);
  std::uintmax_t written = 0;
  for (const auto& e : fs::directory_iterator(out))
    if (e.is_regular_file() && e.path().filename() != ".usvtrack") written += e.file_size();
  const usv::OutputEstimate estimate =
      usv::estimated_run_output(usv::load_scenario_values(paper_51, {"simulation.duration=5", "output.errors=true"}));
  INFO("written " << written << " bytes, estimated " << estimate.total());
  CHECK(static_cast<double>(written) <= estimate.total());
  CHECK(static_cast<double>(written) >= estimate.total() / 2);  // an estimate, not a bound far off
  // Refused before the folder is made, naming the size by file and the ways out.
  const fs::path refused = scratch_path("size-refused");
  const auto big = run_cli("run " + config + " --set simulation.duration=5 --set output.max_bytes=1e5 --out " + refused.string());
  INFO(big.output);
  CHECK(big.status == 2);
  CHECK(big.output.find("timeseries.csv") != std::string::npos);
  CHECK(big.output.find("output.max_bytes = 0.0001 GB") != std::string::npos);
  CHECK(big.output.find("output.timeseries = false") != std::string::npos);
  CHECK_FALSE(fs::exists(refused));
  // Without the time series the same run fits.
  const auto small = run_cli("run " + config + " --set simulation.duration=5 --set output.max_bytes=1e5 "
                             "--set output.timeseries=false --out " + refused.string());
  CHECK(small.status == 0);
}

namespace {

// Starts a long paper-5.1 run into out, sends it the signal once the path `when` exists, and
// returns how it ended.
Ended run_signalled(const std::string& name, const fs::path& out, const fs::path& when, int signal) {
  const fs::path log = scratch_path(name + ".log");
  const pid_t pid = spawn_cli({"run", "--config", paper_51, "--set", "simulation.duration=100000", "--set",
                               "output.max_bytes=1e12", "--out", out.string()}, log);
  REQUIRE(pid > 0);
  REQUIRE(wait_for_path(pid, when));
  ::kill(pid, signal);
  return wait_for(pid, log);
}

}  // namespace

TEST_CASE("SIGINT, SIGTERM or SIGHUP stops a run at its next step: it writes nothing and leaves no temporary file") {
  for (const int signal : {SIGINT, SIGTERM, SIGHUP}) {
    INFO("signal " << signal);
    const std::string name = "interrupted-run-" + std::to_string(signal);
    const fs::path out = scratch_path(name);
    const Ended e = run_signalled(name, out, out / "timeseries.csv.tmp", signal);
    INFO(e.output);
    CHECK(e.exited);
    CHECK(e.status == 128 + signal);
    CHECK(e.output.find("nothing was written") != std::string::npos);
    CHECK_FALSE(fs::exists(out));
  }
}

TEST_CASE("a signal the moment a run's folder appears stops the run at its first step and takes the folder away") {
  // The handlers are installed before the folder is made: a signal while it is being made must
  // not end the process by its default action and leave the folder behind, locked.
  for (int round = 0; round < 3; ++round) {
    const std::string name = "signal-at-folder-" + std::to_string(round);
    const fs::path out = scratch_path(name);
    const Ended e = run_signalled(name, out, out, SIGTERM);
    INFO(e.output);
    REQUIRE(e.exited);
    CHECK(e.status == 143);
    CHECK(e.output.find("nothing was written") != std::string::npos);
    CHECK_FALSE(fs::exists(out));
  }
}

TEST_CASE("a run stopped over an output it was to replace with --force leaves that output as it was") {
  const fs::path out = scratch_path("interrupted-force");
  REQUIRE(run_cli("run " + config + " --set simulation.duration=0.5 --out " + out.string()).status == 0);
  const std::string before = read_text(out / "summary.json"), series = read_text(out / "timeseries.csv");
  const fs::path log = scratch_path("interrupted-force.log");
  const pid_t pid = spawn_cli(
      {"run", "--config", paper_51, "--set", "simulation.duration=100000", "--set", "output.max_bytes=1e12", "--force", "--out", out.string()}, log);
  REQUIRE(pid > 0);
  REQUIRE(wait_for_path(pid, out / "timeseries.csv.tmp"));
  ::kill(pid, SIGINT);
  const Ended e = wait_for(pid, log);
  INFO(e.output);
  CHECK(e.status == 130);
  CHECK(read_text(out / "summary.json") == before);
  CHECK(read_text(out / "timeseries.csv") == series);
  CHECK(leftovers(out).empty());
}

TEST_CASE("a second signal ends a study at once and removes the temporary files it had open") {
  const fs::path out = scratch_path("second-signal");
  const fs::path log = scratch_path("second-signal.log");
  const pid_t pid = spawn_cli({"sweep", "--config", paper_51, "--controller", "pt-ntsmc", "--grid",
                               "pt-ntsmc.predefined_time=1,2,3", "--set", "simulation.duration=100000", "--set",
                               "output.max_bytes=1e12", "--jobs", "2",
                               "--no-figures", "--out", out.string()},
                              log);
  REQUIRE(pid > 0);
  REQUIRE(wait_for_path(pid, out / "runs" / "0" / "timeseries.csv.tmp"));
  REQUIRE(wait_for_path(pid, out / "runs.csv.tmp"));
  ::kill(pid, SIGTERM);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ::kill(pid, SIGTERM);
  const Ended e = wait_for(pid, log);
  INFO(e.output);
  CHECK(e.exited);
  CHECK(e.status == 143);
  CHECK(e.output.find("stopped at once") != std::string::npos);
  CHECK(leftovers(out).empty());
  CHECK(fs::exists(out / "journal"));  // what --resume goes on from
}

TEST_CASE("an output the system will not take is an I/O error: exit status 4, said so, and nothing half written") {
  // A file size limit of 10 kB (with SIGXFSZ ignored, a write beyond it fails with EFBIG) stands in
  // for a full disk: the input is fine, the system fails the request.
  const fs::path out = scratch_path("file-size-limit");
  const std::string command = "ulimit -f 10; trap '' XFSZ; exec " + std::string(USVTRACK_CLI) + " run " + config +
                              " --set simulation.duration=5 --out " + out.string() + " 2>&1";
  FILE* pipe = popen(("sh -c \"" + command + "\"").c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::string output;
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) output.append(buffer, n);
  const int raw = pclose(pipe);
  INFO(output);
  REQUIRE(WIFEXITED(raw));
  CHECK(WEXITSTATUS(raw) == 4);
  CHECK(output.find("usvtrack: I/O error: ") != std::string::npos);
  CHECK(output.find("timeseries.csv") != std::string::npos);
  CHECK_FALSE(fs::exists(out / "timeseries.csv"));
  CHECK(leftovers(out).empty());
}
