#include <catch2/catch.hpp>

#include <dlfcn.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/studies/cli_test_support.hpp"
#include "usvtrack/core/controller_registry.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/notation.hpp"
#include "usvtrack/core/plugin_abi.hpp"
#include "usvtrack/models/cybership2.hpp"
#include "usvtrack/models/references.hpp"
#include "usvtrack/studies/setup/plugin_loader.hpp"
#include "usvtrack/studies/setup/scenario.hpp"

using namespace usv;
using namespace usv::testing;
namespace fs = std::filesystem;

namespace {

// The ConfigError message of load_plugins({path}), or "" when it loaded.
std::string load_error(const std::string& path) {
  try {
    load_plugins({path});
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

bool registered(const std::string& name) { return ControllerRegistry::instance().find(name) != nullptr; }

}  // namespace

TEST_CASE("a loaded plugin registers its controller and its keys join the schema under the controller's name") {
  load_plugins({USVTRACK_TEST_PD_PLUGIN});
  REQUIRE(registered("pd"));
  const ParameterSchema schema = scenario_schema();
  CHECK(schema.find("pd.kp") != nullptr);
  CHECK(schema.find("pd.kd") != nullptr);
  const auto loaded = loaded_plugins();
  CHECK(std::find(loaded.begin(), loaded.end(), fs::canonical(USVTRACK_TEST_PD_PLUGIN).string()) != loaded.end());
  // The scenario accepts the new controller by name.
  const ParameterValues values = load_scenario_values("", {"controller.name=pd", "pd.kp=4,5,6"});
  CHECK(values.vec3("pd.kp").isApprox(Vec3(4, 5, 6)));
}

TEST_CASE("loading the same plugin twice registers its controllers once") {
  load_plugins({USVTRACK_TEST_PD_PLUGIN, USVTRACK_TEST_PD_PLUGIN});
  load_plugins({USVTRACK_TEST_PD_PLUGIN});
  const auto names = ControllerRegistry::instance().names();
  CHECK(std::count(names.begin(), names.end(), "pd") == 1);
}

TEST_CASE("the example PID law gives the nominal error dynamics eta_e'' + Kd omega_e + Kp eta_e + Ki z = 0") {
  load_plugins({USVTRACK_TEST_PD_PLUGIN});
  const CybershipII nominal;
  const EpicycleReference reference;
  const Vec3 kp(4, 9, 16), kd(3, 5, 7), ki(1, 2, 3), z(0.1, -0.2, 0.3);
  const ParameterValues values = load_scenario_values("", {"pd.kp=4,9,16", "pd.kd=3,5,7", "pd.ki=1,2,3"});
  const ControllerSetup setup{nominal, reference, 0.0, Vec3(-1, -2, -pi / 6), Vec3::Zero()};
  const auto controller = make_controller("pd", setup, values);

  for (const double t : {0.0, 3.7, 21.4}) {
    ControlInput in;
    in.t = t;
    in.eta = Vec3(0.3 * t - 1.0, 2.0 - 0.1 * t, 0.2 * t - 0.4);
    in.nu = Vec3(0.4, -0.1, 0.05 * t);
    in.eta_dot = rotation(in.eta[2]) * in.nu;
    in.ref = reference.at(t);
    in.state = z.data();
    ControlOutput out;
    std::vector<double> z_dot(3);
    out.state_derivative = z_dot.data();
    controller->compute(in, out);

    // Nominal plant, eq. (1) without disturbance: M nu_dot = tau - C nu - D nu; eta_ddot = R (nu_dot + S(r) nu).
    const RigidBodyTerms n = nominal.at(t, in.nu);
    const Vec3 nu_dot = n.inertia.lu().solve(out.tau - n.coriolis * in.nu - n.damping * in.nu);
    const Vec3 eta_ddot = rotation(in.eta[2]) * (nu_dot + skew_yaw(in.nu[2]) * in.nu);
    const Vec3 eta_e = in.eta - in.ref.position;
    const Vec3 omega_e = in.eta_dot - in.ref.velocity;
    const Vec3 residual = (eta_ddot - in.ref.acceleration) + kd.cwiseProduct(omega_e) + kp.cwiseProduct(eta_e) +
                          ki.cwiseProduct(z);
    CHECK(residual.norm() < 1e-9 * (1.0 + kp.cwiseProduct(eta_e).norm()));
    for (int i = 0; i < 3; ++i) CHECK(z_dot[i] == eta_e[i]);  // z_dot = eta_e without anti-windup
  }
}

TEST_CASE("a plugin path is used as written: a bare library name is not searched for") {
  // The dynamic loader would find libm by its name; the plugin loader must not.
  void* found_by_search = dlopen("libm.so.6", RTLD_NOW | RTLD_LOCAL);
  REQUIRE(found_by_search != nullptr);
  dlclose(found_by_search);
  REQUIRE_FALSE(fs::exists("libm.so.6"));
  const std::string message = load_error("libm.so.6");
  CHECK(contains(message, "plugin 'libm.so.6'"));
  CHECK(contains(message, "no such file"));
}

TEST_CASE("a missing plugin file is refused with a message naming the file") {
  const std::string message = load_error("/nonexistent/libmissing.so");
  CHECK(contains(message, "plugin '/nonexistent/libmissing.so': no such file"));
}

TEST_CASE("a file that is not a shared library is refused with the dynamic loader's reason") {
  const std::string path = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini";
  const std::string message = load_error(path);
  CHECK(contains(message, "plugin '" + path + "'"));
  CHECK(contains(message, "cannot be loaded"));
}

TEST_CASE("a plugin built for another ABI version is refused before any of its code beyond the version is called") {
  // Its controller entry point aborts the process: reaching the CHECKs proves it was not called.
  const std::string message = load_error(USVTRACK_TEST_WRONG_ABI_PLUGIN);
  CHECK(contains(message, std::string("plugin '") + USVTRACK_TEST_WRONG_ABI_PLUGIN + "'"));
  CHECK(contains(message, "ABI version " + std::to_string(USVTRACK_PLUGIN_ABI_VERSION + 1) + " (usvtrack 99.0.0)"));
  CHECK(contains(message, "loads ABI version " + std::to_string(USVTRACK_PLUGIN_ABI_VERSION)));
  CHECK(contains(message, "rebuild the plugin"));
}

TEST_CASE("a library without the entry point is refused and its load-time registration is dropped") {
  const std::string message = load_error(USVTRACK_TEST_NO_ENTRY_PLUGIN);
  CHECK(contains(message, std::string("plugin '") + USVTRACK_TEST_NO_ENTRY_PLUGIN + "'"));
  CHECK(contains(message, "no entry point usvtrack_plugin_abi_version"));
  CHECK(contains(message, "usvtrack::plugin"));
  CHECK_FALSE(registered("no-entry-test"));
}

TEST_CASE("a plugin reusing a registered controller name is refused as a whole") {
  REQUIRE(registered("pt-ntsmc"));
  // Loaded first, the PD plugin must not leak its recorded factories into the next plugin's
  // list: the refusal has to be about the duplicate plugin's own names.
  load_plugins({USVTRACK_TEST_PD_PLUGIN});
  const std::string message = load_error(USVTRACK_TEST_DUPLICATE_PLUGIN);
  CHECK(contains(message, std::string("plugin '") + USVTRACK_TEST_DUPLICATE_PLUGIN + "'"));
  CHECK(contains(message, "a controller named 'pt-ntsmc' is already registered"));
  CHECK_FALSE(contains(message, "'pd'"));
  // Its other controller, with a fresh name, did not get in either.
  CHECK_FALSE(registered("duplicate-test-first"));
  const auto loaded = loaded_plugins();
  CHECK(std::find(loaded.begin(), loaded.end(), fs::canonical(USVTRACK_TEST_DUPLICATE_PLUGIN).string()) ==
        loaded.end());
}

TEST_CASE("usvtrack list and keys show a plugin's controller and its parameters") {
  const std::string plugin = std::string(" --plugin ") + USVTRACK_TEST_PD_PLUGIN;
  const CliResult list = run_cli("list" + plugin);
  CHECK(list.status == 0);
  CHECK(contains(list.output, "\n  pd  PD tracking"));
  const CliResult keys = run_cli("keys" + plugin);
  CHECK(keys.status == 0);
  CHECK(contains(keys.output, "\npd.kp = 25, 25, 25"));
  CHECK(contains(keys.output, "\npd.kd = 10, 10, 10"));
  // Without --plugin the controller does not exist.
  CHECK_FALSE(contains(run_cli("list").output, "\n  pd  "));
}

TEST_CASE("the CLI refuses a bad plugin with exit status 2, names the file and writes nothing") {
  const std::string config = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini";
  const struct {
    std::string path;
    std::string reason;
  } cases[] = {
      {"/nonexistent/libmissing.so", "no such file"},
      {USVTRACK_TEST_WRONG_ABI_PLUGIN, "built for plugin ABI version"},
      {USVTRACK_TEST_NO_ENTRY_PLUGIN, "no entry point"},
      {USVTRACK_TEST_DUPLICATE_PLUGIN, "already registered"},
  };
  for (const auto& c : cases) {
    INFO(c.path);
    const fs::path out = scratch_path("bad-plugin-run");
    const CliResult r =
        run_cli("run --plugin " + c.path + " --controller pt-ntsmc --config " + config + " --out " + out.string());
    CHECK(r.status == 2);
    CHECK(contains(r.output, "usvtrack: plugin '" + c.path + "': "));
    CHECK(contains(r.output, c.reason));
    CHECK_FALSE(fs::exists(out));
  }
}

namespace {

// Runs the CLI from working directory `cwd` with LD_LIBRARY_PATH set, as a user's shell would.
CliResult run_cli_in(const fs::path& cwd, const std::string& library_path, const std::string& args) {
  const std::string cmd = "cd '" + cwd.string() + "' && LD_LIBRARY_PATH='" + library_path + "' " + USVTRACK_CLI +
                          " " + args + " 2>&1";
  CliResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) r.output.append(buf, n);
  const int raw = pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

}  // namespace

TEST_CASE("a bare plugin name is not looked up in LD_LIBRARY_PATH, only relative to the working directory") {
  const fs::path plugin = fs::canonical(USVTRACK_TEST_PD_PLUGIN);
  const std::string name = plugin.filename().string();
  const fs::path elsewhere = scratch_path("plugin-elsewhere");
  fs::create_directories(elsewhere);
  // The plugin's own folder is on the loader's search path, but the name is not a file here.
  const CliResult refused = run_cli_in(elsewhere, plugin.parent_path().string(), "list --plugin " + name);
  INFO(refused.output);
  CHECK(refused.status == 2);
  CHECK(contains(refused.output, "plugin '" + name + "': no such file"));
  CHECK_FALSE(contains(refused.output, "\n  pd  "));
  // From the plugin's folder the same name is a relative path to an existing file: loaded.
  const CliResult loaded = run_cli_in(plugin.parent_path(), "", "list --plugin " + name);
  INFO(loaded.output);
  CHECK(loaded.status == 0);
  CHECK(contains(loaded.output, "\n  pd  "));
}
