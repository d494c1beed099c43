#include "studies/cli/commands.hpp"

#include "studies/cli/command_registry.hpp"
#include "studies/cli/options.hpp"

#include <boost/program_options.hpp>

#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "core/controller_registry.hpp"
#include "core/disturbance_registry.hpp"
#include "core/errors.hpp"
#include "studies/output_dir.hpp"
#include "studies/plugin_loader.hpp"
#include "studies/run.hpp"
#include "studies/scenario.hpp"
#include "usvtrack/build_info.hpp"

namespace po = boost::program_options;

namespace usv::cli {

namespace {

std::string usage_text() {
  std::string text = "usage: usvtrack <command> [options]\n\ncommands:\n";
  for (const auto& [name, command] : command_registry()) {
    text += "  " + name + std::string(name.size() < 12 ? 12 - name.size() : 1, ' ') + command.summary + "\n";
  }
  return text + "\nusvtrack <command> --help shows the options of a command; usvtrack --version the version.\n";
}

bool parse(int argc, char** argv, const po::options_description& desc, po::variables_map& vm, const char* usage) {
  return parse_options(argc, argv, desc, vm, usage);
}

int command_run(int argc, char** argv) {
  po::options_description desc("options");
  desc.add_options()("help,h", "show this help")("config,c", po::value<std::string>(), "scenario INI file")(
      "controller", po::value<std::string>(), "controller name (overrides controller.name)")(
      "set", po::value<std::vector<std::string>>()->composing(), "override a config key: --set key=value")(
      "out,o", po::value<std::string>()->required(), "output directory")(
      "force", "write into an existing, non-empty output directory");
  add_plugin_option(desc);
  po::variables_map vm;
  if (!parse(argc, argv, desc, vm,
             "usage: usvtrack run --config FILE [--plugin LIB ...] [--controller NAME] [--set key=value ...] --out DIR"))
    return exit_ok;
  load_plugin_options(vm);

  std::vector<std::string> overrides;
  if (vm.count("set")) overrides = vm["set"].as<std::vector<std::string>>();
  if (vm.count("controller")) overrides.push_back("controller.name=" + vm["controller"].as<std::string>());
  const std::string config = vm.count("config") ? vm["config"].as<std::string>() : "";

  // Everything is checked and built before the output directory is touched.
  const ParameterValues values = load_scenario_values(config, overrides);
  const Scenario scenario(values);
  const std::string out = vm["out"].as<std::string>();
  prepare_output_dir(out, vm.count("force") > 0);

  const RunRecord record = execute_run(scenario, out);
  const auto& m = record.metrics;
  std::cout << scenario.controller_name() << ": " << record.status << " at t = " << record.simulation.t_final
            << " s; IAE = [" << m.iae.transpose() << "]; ITAE = [" << m.itae.transpose() << "]; convergence "
            << (m.convergence_time_overall ? "at t = " + std::to_string(*m.convergence_time_overall) + " s"
                                           : std::string("not reached"))
            << "; " << record.simulation.stats.steps << " steps, " << record.simulation.stats.rhs_evals
            << " RHS evaluations, " << record.simulation.stats.wall_s * 1e3 << " ms\n";
  if (record.simulation.failure) {
    const auto& f = *record.simulation.failure;
    std::cerr << "usvtrack: the solver failed at t = " << f.time << " with " << f.flag_name << " (" << f.code
              << "): " << f.message << "\n";
    return exit_run_failed;
  }
  return exit_ok;
}

int command_keys(int argc, char** argv) {
  po::options_description desc("options");
  desc.add_options()("help,h", "show this help");
  po::variables_map vm;
  add_plugin_option(desc);
  if (!parse(argc, argv, desc, vm, "usage: usvtrack keys [--plugin LIB ...]")) return exit_ok;
  load_plugin_options(vm);
  const ParameterSchema schema = scenario_schema();
  for (const auto& spec : schema.specs()) {
    std::cout << spec.key << " = " << spec.default_value << "\n    " << spec.description;
    if (!spec.unit.empty()) std::cout << " [" << spec.unit << "]";
    std::cout << "\n    allowed: " << spec.allowed() << "\n";
  }
  return exit_ok;
}

int command_list(int argc, char** argv) {
  po::options_description desc("options");
  desc.add_options()("help,h", "show this help");
  po::variables_map vm;
  add_plugin_option(desc);
  if (!parse(argc, argv, desc, vm, "usage: usvtrack list [--plugin LIB ...]")) return exit_ok;
  load_plugin_options(vm);
  std::cout << "controllers:\n";
  for (const auto& name : ControllerRegistry::instance().names())
    std::cout << "  " << name << "  " << ControllerRegistry::instance().find(name)->summary << "\n";
  std::cout << "disturbances:\n";
  for (const auto& name : DisturbanceRegistry::instance().names())
    std::cout << "  " << name << "  " << DisturbanceRegistry::instance().find(name)->summary << "\n";
  return exit_ok;
}

}  // namespace

// --plugin PATH, repeatable: controller plugins to load before the schema is built.
void add_plugin_option(po::options_description& desc) {
  desc.add_options()("plugin", po::value<std::vector<std::string>>()->composing(),
                     "load a controller plugin (shared library; repeatable; see docs/PLUGINS.md)");
}

void load_plugin_options(const po::variables_map& vm) {
  if (vm.count("plugin")) load_plugins(vm["plugin"].as<std::vector<std::string>>());
}

bool parse_options(int argc, char** argv, const po::options_description& desc, po::variables_map& vm,
                   const char* usage) {
  try {
    po::store(po::command_line_parser(argc, argv).options(desc).run(), vm);
    if (vm.count("help")) {
      std::cout << usage << "\n" << desc << "\n";
      return false;
    }
    po::notify(vm);
  } catch (const po::error& e) {
    throw ConfigError(std::string("command line: ") + e.what());
  }
  return true;
}

USVTRACK_REGISTER_COMMAND(run, "one closed-loop simulation: --config FILE [--plugin LIB] [--controller NAME] [--set k=v ...] --out DIR",
                          command_run)
USVTRACK_REGISTER_COMMAND(keys, "every config key with its default and allowed values", command_keys)
USVTRACK_REGISTER_COMMAND(list, "the registered controllers and disturbances", command_list)

int main(int argc, char** argv) {
  const auto& commands = command_registry();
  if (argc < 2) {
    std::cerr << usage_text();
    return exit_bad_input;
  }
  const std::string first = argv[1];
  if (first == "--help" || first == "-h" || first == "help") {
    std::cout << usage_text();
    return exit_ok;
  }
  if (first == "--version") {
    std::cout << "usvtrack " << build::version << " (" << build::git_revision << ", " << build::compiler << ")\n";
    return exit_ok;
  }
  auto it = commands.find(first);
  if (it == commands.end()) {
    std::cerr << "usvtrack: unknown command '" << first << "'\n" << usage_text();
    return exit_bad_input;
  }
  try {
    return it->second.run(argc - 1, argv + 1);
  } catch (const ConfigError& e) {
    std::cerr << "usvtrack: " << e.what() << "\n";
    return exit_bad_input;
  } catch (const SolverError& e) {
    std::cerr << "usvtrack: solver error: " << e.what() << "\n";
    return exit_run_failed;
  } catch (const std::exception& e) {
    std::cerr << "usvtrack: internal error: " << e.what() << "\n";
    return exit_run_failed;
  }
}

}  // namespace usv::cli
