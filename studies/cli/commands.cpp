#include "usvtrack/studies/cli/commands.hpp"

#include "usvtrack/studies/cli/command_registry.hpp"
#include "usvtrack/studies/cli/options.hpp"

#include <boost/program_options.hpp>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <cmath>
#include <csignal>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "usvtrack/core/controller_registry.hpp"
#include "usvtrack/core/disturbance_registry.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/reference_registry.hpp"
#include "usvtrack/core/text.hpp"
#include "usvtrack/core/user_code.hpp"
#include "usvtrack/core/vessel_registry.hpp"
#include "usvtrack/studies/storage/data_files.hpp"
#include "usvtrack/studies/storage/output_dir.hpp"
#include "usvtrack/studies/setup/plugin_loader.hpp"
#include "usvtrack/studies/records/result_fields.hpp"
#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/execution/summary_values.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/drivers/study_plans.hpp"
#include "usvtrack/studies/execution/interrupt.hpp"
#include "usvtrack/studies/execution/user_exit.hpp"
#include "usvtrack/build_info.hpp"

namespace po = boost::program_options;

namespace usv::cli {

namespace {

// "x at 2.93 s, y at 2.82 s, psi not settled"
std::string settled_dofs(const RunMetrics& m) {
  const char* names[3] = {"x", "y", "psi"};
  std::string text;
  for (int i = 0; i < 3; ++i) {
    text += std::string(i ? ", " : "") + names[i];
    text += m.convergence_time[i] ? " at " + format_real(std::round(*m.convergence_time[i] * 1e4) / 1e4) + " s"
                                  : std::string(" not settled");
  }
  return text;
}

// "[0.41 0.67 0.2]", a component that is not a number "undefined" (a run failed before any step).
std::string vector_text(const Vec3& v) {
  std::ostringstream out;
  out << "[";
  for (int i = 0; i < 3; ++i) {
    out << (i ? " " : "");
    if (std::isfinite(v[i])) out << v[i];
    else out << "undefined";
  }
  return out.str() + "]";
}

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
  desc.add_options()("help,h", "show this help")("config,c", po::value<std::string>(), "scenario INI file, or the name of a bundled one (paper-5.1)")(
      "from", po::value<std::string>(), "redo the run recorded in a summary.json (excludes --config, --set, --controller)")(
      "controller", po::value<std::string>(), "controller name (overrides controller.name)")(
      "set", po::value<std::vector<std::string>>()->composing(), "override a config key: --set key=value")(
      "out,o", po::value<std::string>()->required(), "output directory")(
      "force", "write into an existing, non-empty output directory");
  add_plugin_option(desc);
  po::variables_map vm;
  if (!parse(argc, argv, desc, vm,
             "usage: usvtrack run --config FILE [--plugin LIB ...] [--controller NAME] [--set key=value ...] --out DIR\n"
             "       usvtrack run --from DIR/summary.json [--plugin LIB ...] --out DIR"))
    return exit_ok;
  load_plugin_options(vm);

  if (vm.count("from"))
    for (const char* other : {"config", "set", "controller"})
      if (vm.count(other))
        throw ConfigError(std::string("--from and --") + other +
                          " exclude each other: a run from a summary takes every value from it; allowed: --from "
                          "SUMMARY --out DIR, or --config FILE [--set key=value ...] --out DIR");

  std::vector<std::string> overrides;
  if (vm.count("set")) overrides = vm["set"].as<std::vector<std::string>>();
  const std::string controller = vm.count("controller") ? vm["controller"].as<std::string>() : "";
  const std::string config = config_option(vm);

  // Everything is checked and built before the output directory is touched.
  const ParameterValues values = vm.count("from") ? values_from_summary(vm["from"].as<std::string>())
                                                  : command_line_values(config, overrides, controller);
  if (!controller.empty()) overrides.push_back("controller.name=" + controller);
  if (!vm.count("from")) refuse_unused_overrides(scenario_schema(), values, overrides, "--set");
  note_config_source(values, "run");
  const Scenario scenario(values);
  check_output_size(values, estimated_run_output(values), "the run");
  const std::string out = vm["out"].as<std::string>();
  // SIGINT or SIGTERM stops the run at its next step; it writes nothing and its temporary files go.
  // The handlers come before the folder: a signal while it is made must not end the process and
  // leave it behind, locked (the run then stops at its first step and the folder is discarded).
  install_interrupt_handlers(InterruptScope::run);
  prepare_output_dir(out, vm.count("force") > 0);
  RunOptions run_options;
  run_options.stop_on_interrupt = true;
  const RunRecord record = execute_run(scenario, out, run_options);
  if (record.status == RunStatus::interrupted) {
    const std::vector<std::string> restored = roll_back_output_dirs();
    const int signal = interrupt_signal();
    std::cerr << "usvtrack: " << signal_name(signal == 0 ? SIGINT : signal) << ": the run stopped at t = "
              << record.simulation.t_final << " s; nothing was written (no summary.json, no timeseries.csv)"
              << (restored.empty() ? std::string() : "; the previous output of '" + printable(out, 400) + "' is back")
              << "\n";
    return interrupt_exit_status(signal == 0 ? SIGINT : signal);
  }
  const auto& m = record.metrics;
  std::cout << scenario.controller_name() << ": " << to_string(record.status) << " at t = " << record.simulation.t_final
            << " s; IAE = " << vector_text(m.iae) << "; ITAE = " << vector_text(m.itae) << "; "
            << (m.convergence_time_overall ? "settled at t = " + std::to_string(*m.convergence_time_overall) + " s"
                                           : std::string("not settled by t_end (") + settled_dofs(m) + ")")
            << "; " << record.simulation.stats.steps << " steps, " << record.simulation.stats.rhs_evals
            << " RHS evaluations, " << record.simulation.stats.wall_s * 1e3 << " ms\n";
  if (record.simulation.failure) {
    const auto& f = *record.simulation.failure;
    std::cerr << "usvtrack: the solver failed at t = " << f.time << " with " << f.flag_name << " (" << f.code
              << "): " << f.message << "\n";
    return exit_run_failed;
  }
  if (record.status != RunStatus::completed) {
    std::cerr << "usvtrack: the run failed: " << record.failure_reason << "\n";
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
    // An explicit value acts only under these conditions (else it is refused, why_unused).
    if (const std::string when = use_conditions_text(spec); !when.empty()) std::cout << "    acts only with " << when << "\n";
  }
  return exit_ok;
}

int command_fields(int argc, char** argv) {
  po::options_description desc("options");
  desc.add_options()("help,h", "show this help");
  po::variables_map vm;
  if (!parse(argc, argv, desc, vm,
             "usage: usvtrack fields\nThe fields of a run's result: their columns in runs.csv and metrics.csv, units,\n"
             "where summary.json holds them and what they are (a Markdown table, as in docs/OUTPUTS.md)."))
    return exit_ok;
  std::cout << result_fields_markdown();
  return exit_ok;
}

// One kind of `usvtrack list`: its heading, then each name and summary, sorted by name.
template <class Factory>
void list_kind(const std::string& heading, const Registry<Factory>& registry) {
  std::cout << heading << ":\n";
  for (const auto& name : registry.names()) std::cout << "  " << name << "  " << registry.find(name)->summary << "\n";
}

int command_list(int argc, char** argv) {
  po::options_description desc("options");
  desc.add_options()("help,h", "show this help");
  po::variables_map vm;
  add_plugin_option(desc);
  if (!parse(argc, argv, desc, vm, "usage: usvtrack list [--plugin LIB ...]")) return exit_ok;
  load_plugin_options(vm);
  list_kind("controllers", ControllerRegistry::instance());
  list_kind("disturbances", DisturbanceRegistry::instance());
  list_kind("references", ReferenceRegistry::instance());
  list_kind("vessel models", VesselRegistry::instance());
  return exit_ok;
}

}  // namespace

// --plugin PATH, repeatable: plugins to load before the schema is built.
void add_plugin_option(po::options_description& desc) {
  desc.add_options()("plugin", po::value<std::vector<std::string>>()->composing(),
                     "load a plugin of controllers, disturbances, references or vessel models (shared library; repeatable; see docs/PLUGINS.md)");
}

void load_plugin_options(const po::variables_map& vm) {
  if (!vm.count("plugin")) return;
  load_plugins(vm["plugin"].as<std::vector<std::string>>());
  watch_user_code_exits();  // a plugin that ends the process is reported, never taken for success
}

std::string config_option(const po::variables_map& vm) {
  return vm.count("config") ? config_path_argument(vm["config"].as<std::string>()) : std::string();
}

ParameterValues command_line_values(const std::string& config, const std::vector<std::string>& overrides,
                                    const std::string& controller) {
  if (controller.empty()) return load_scenario_values(config, overrides);
  std::vector<std::string> items = overrides;
  items.push_back("controller.name=" + controller);
  return load_scenario_values(config, items, {{"controller.name", "--controller"}});
}

void note_config_source(const ParameterValues& values, const std::string& command) {
  const std::string note = config_source_note(values);
  if (!note.empty()) std::cerr << "usvtrack " << command << ": note: " << note << "\n";
}


namespace {

// A key given twice (--set k=1 --set k=2, or --controller with --set controller.name) is
// refused: which value was meant cannot be told from the command line. The rule is the study
// plans' (studies/drivers/study_plans.hpp), for every command.
void check_repeated_keys(const po::variables_map& vm) {
  if (!vm.count("set")) return;
  const std::string controller = vm.count("controller") ? vm["controller"].as<std::string>() : "";
  std::vector<StudyOverride> overrides;
  for (const auto& item : vm["set"].as<std::vector<std::string>>()) {
    StudyOverride o;  // as given: an item without '=' is refused, naming it, where it is read
    o.key = override_key(item);
    o.value = item.find('=') == std::string::npos ? std::string() : item.substr(item.find('=') + 1);
    overrides.push_back(std::move(o));
  }
  for (auto& o : request_overrides({}, controller)) overrides.push_back(std::move(o));
  refuse_repeated_keys(overrides);
}

// A Boost.Program_options message quotes the user's words ('--jobs', the value given): each quoted
// span is cut to a readable length, so that the option's name survives a long value.
std::string with_quotes_cut(const std::string& message) {
  std::string out;
  std::size_t at = 0;
  while (at < message.size()) {
    const std::size_t open = message.find('\'', at);
    if (open == std::string::npos) break;
    const std::size_t close = message.find('\'', open + 1);
    if (close == std::string::npos) break;
    out += message.substr(at, open + 1 - at) + printable(message.substr(open + 1, close - open - 1)) + "'";
    at = close + 1;
  }
  return printable(out + message.substr(std::min(at, message.size())), 600);
}

}  // namespace

bool parse_options(int argc, char** argv, const po::options_description& desc, po::variables_map& vm,
                   const char* usage) {
  try {
    // A stray word is an error, not ignored: it is collected under a hidden name and refused.
    po::options_description all;
    all.add(desc).add_options()("stray-argument", po::value<std::vector<std::string>>());
    po::positional_options_description stray;
    stray.add("stray-argument", -1);
    po::store(po::command_line_parser(argc, argv).options(all).positional(stray).run(), vm);
    if (vm.count("stray-argument"))
      throw ConfigError("command line: unexpected argument '" +
                        printable(vm["stray-argument"].as<std::vector<std::string>>()[0]) +
                        "'; allowed: options only (see --help)");
    if (vm.count("help")) {
      std::cout << usage << "\n" << desc << "\n";
      return false;
    }
    po::notify(vm);
  } catch (const po::error& e) {
    throw ConfigError("command line: " + with_quotes_cut(e.what()));
  }
  // An empty path or name would read as "not given" (--config "" as no config file).
  for (const auto& [name, value] : vm) {
    const auto* option = desc.find_nothrow(name, false);
    if (!option || option->semantic()->max_tokens() == 0) continue;  // a flag such as --force
    const auto* text = boost::any_cast<std::string>(&value.value());
    const auto* texts = boost::any_cast<std::vector<std::string>>(&value.value());
    if ((text && text->empty()) || (texts && std::find(texts->begin(), texts->end(), "") != texts->end()))
      throw ConfigError("command line: option '--" + name + "' is empty; allowed: a non-empty value");
  }
  check_repeated_keys(vm);
  return true;
}

USVTRACK_REGISTER_COMMAND(run, "one closed-loop simulation: --config FILE [--plugin LIB] [--controller NAME] [--set k=v ...] --out DIR, or --from SUMMARY --out DIR",
                          command_run)
USVTRACK_REGISTER_COMMAND(keys, "every config key with its default and allowed values", command_keys)
USVTRACK_REGISTER_COMMAND(list, "the registered controllers and disturbances", command_list)
USVTRACK_REGISTER_COMMAND(fields, "every field of a run's result: columns, units, summary.json paths", command_fields)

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
    const std::string data = data_directory();
    std::cout << "usvtrack " << build::version << " (" << build::git_revision << ", " << build::compiler << ")\n"
              << "data: " << (data.empty() ? "not found (looked in " + data_directories().front() + ")" : data) << "\n";
    return exit_ok;
  }
  auto it = commands.find(first);
  if (it == commands.end()) {
    std::string names;
    for (const auto& [name, command] : commands) names += (names.empty() ? "" : ", ") + name;
    std::cerr << "usvtrack: unknown command '" << printable(first) << "'; allowed: " << names
              << " (usvtrack --help says what each does)\n";
    return exit_bad_input;
  }
  // A command that finished (its runs may have failed, with their summaries written) commits what it
  // wrote; any other end puts back what --force had moved aside (roll_back_output_dirs).
  try {
    const int status = it->second.run(argc - 1, argv + 1);
    wait_here_if_ending();
    if (status == exit_ok || status == exit_run_failed)
      commit_output_dirs();
    else
      roll_back_output_dirs();
    return status;
  } catch (const ConfigError& e) {
    wait_here_if_ending();
    roll_back_output_dirs();
    std::cerr << "usvtrack: " << e.what() << "\n";
    return exit_bad_input;
  } catch (const SolverError& e) {
    wait_here_if_ending();
    roll_back_output_dirs();
    std::cerr << "usvtrack: solver error: " << e.what() << "\n";
    return exit_run_failed;
  } catch (const IoError& e) {
    wait_here_if_ending();
    roll_back_output_dirs();
    std::cerr << "usvtrack: I/O error: " << e.what() << "\n";
    return exit_io_error;
  } catch (const UserCodeError& e) {
    // A plugin failed while a run was being built (its create(), parameters(), ...): the run
    // failed, and the message names the part, its plugin and the call. Nothing was written.
    discard_created_output_dirs();
    std::cerr << "usvtrack: the run failed: " << e.what() << "\n";
    return exit_run_failed;
  } catch (const std::exception& e) {
    wait_here_if_ending();
    roll_back_output_dirs();
    std::cerr << "usvtrack: internal error: " << e.what() << "\n";
    return exit_run_failed;
  }
}

}  // namespace usv::cli
