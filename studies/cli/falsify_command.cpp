// usvtrack falsify: a search for the setting of some keys that minimises a claim's robustness.
#include <boost/program_options.hpp>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"
#include "usvtrack/studies/cli/claim_option.hpp"
#include "usvtrack/studies/cli/command_registry.hpp"
#include "usvtrack/studies/cli/distributed_command.hpp"
#include "usvtrack/studies/cli/options.hpp"
#include "usvtrack/studies/cli/study_options.hpp"
#include "usvtrack/studies/drivers/falsify.hpp"
#include "usvtrack/studies/execution/interrupt.hpp"
#include "usvtrack/studies/setup/key_use.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/storage/output_dir.hpp"

namespace po = boost::program_options;

namespace usv::cli {

namespace {

int report_stop(const FalsifyInterrupted& stop, const std::string& out, int argc, char** argv) {
  const int signal = stop.signal == 0 ? SIGINT : stop.signal;
  std::string command = "usvtrack";
  bool has_resume = false;
  for (int i = 0; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "--force") continue;
    has_resume = has_resume || word == "--resume";
    command += ' ' + shell_word(word);
  }
  if (!has_resume) command += " --resume";
  std::cerr << "usvtrack: " << signal_name(signal) << ": the search stopped; its evaluations are kept in " << out
            << "/evaluations.csv. To go on with it:\n  " << command << "\n";
  return interrupt_exit_status(signal);
}

int command_falsify(int argc, char** argv) {
  po::options_description desc("options");
  desc.add_options()("help,h", "show this help")("config,c", po::value<std::string>(),
                                                 "scenario INI file, or the name of a bundled one (paper-5.2)")(
      "controller", po::value<std::string>(), "controller name (overrides controller.name)")(
      "set", po::value<std::vector<std::string>>()->composing(), "override a config key: --set key=value")(
      "claim", po::value<std::string>(),
      "the claim: --claim 'NAME=FORMULA' (docs/OUTPUTS.md, \"Claims as formulas\"); default: the one claim of the "
      "config's [claims] section")(
      "range", po::value<std::vector<std::string>>()->composing(),
      "a searched key (repeatable): --range 'KEY=LOW,HIGH' or 'KEY ~ uniform(LOW, HIGH)' ('KEY ~ integer(A, B)' "
      "for an integer key; a 3-vector key by component: initial.eta.x=-10,10)")(
      "budget-runs", po::value<long>()->default_value(0), "at most this many runs (0: no limit by runs)")(
      "budget-seconds", po::value<double>()->default_value(0.0),
      "at most this many seconds (0: no limit by time; a budget of seconds is not reproducible across machines)")(
      "initial", po::value<long>()->default_value(-1),
      "runs of the initial space-filling design (default: a quarter of --budget-runs, 16 without)")(
      "design", po::value<std::string>()->default_value("sobol"), "the initial design: sobol, lhs or random")(
      "seed", po::value<long>()->default_value(1), "the seed the initial design follows from")(
      "stop-at-violation", po::bool_switch(), "end the search at the first run whose robustness is below 0")(
      "map", po::value<std::string>(), "a map of robustness over two searched keys: --map KEY1,KEY2 (DIR/map.csv)")(
      "map-points", po::value<long>()->default_value(11), "the map's points per key")(
      "out,o", po::value<std::string>(), "output directory");
  add_study_options(desc);
  add_figure_options(desc);
  add_plugin_option(desc);
  po::variables_map vm;
  if (!parse_options(
          argc, argv, desc, vm,
          "usage: usvtrack falsify --config FILE --claim 'NAME=FORMULA' --range 'KEY=LOW,HIGH' ... --budget-runs N\n"
          "                        [--budget-seconds S] [--stop-at-violation] [--map KEY1,KEY2] --out DIR\n"
          "Searches the box of the keys' ranges for the setting that minimises the claim's robustness (a\n"
          "counterexample when below 0): a space-filling initial design (Sobol, --jobs runs at once), NLopt's\n"
          "GN_DIRECT_L over the box, then LN_NELDERMEAD from the best point (one run at a time), on a budget of runs\n"
          "and/or seconds. Writes DIR/counterexample.ini (the best setting as a config: usvtrack run --config it\n"
          "makes the same run), evaluations.csv (every run and the best robustness so far), falsify.json,\n"
          "falsify.md, search.json, map.csv (--map) and the figures falsify_convergence and falsify_map.\n"
          "A search that finds no violation proves nothing: the report says so, with the budget spent.\n"
          "Exit status: 0 (also when a violation is found), 1 when the figures could not be drawn, 2 on bad\n"
          "input, 130/143 when a signal stopped it (the same command with --resume goes on)."))
    return exit_ok;
  load_plugin_options(vm);
  if (!vm.count("out")) throw ConfigError("--out: an output directory is required");

  FalsifyRequest request;
  request.config = config_option(vm);
  if (vm.count("set")) request.overrides = vm["set"].as<std::vector<std::string>>();
  const std::vector<std::string> given = request.overrides;
  if (vm.count("controller")) {
    request.overrides.push_back("controller.name=" + vm["controller"].as<std::string>());
    request.origins["controller.name"] = "--controller";
  }
  if (vm.count("range")) request.ranges = vm["range"].as<std::vector<std::string>>();
  request.budget_runs = vm["budget-runs"].as<long>();
  request.budget_seconds = vm["budget-seconds"].as<double>();
  request.initial = vm["initial"].as<long>();
  request.design = vm["design"].as<std::string>();
  request.seed = vm["seed"].as<long>();
  request.stop_at_violation = vm["stop-at-violation"].as<bool>();
  if (vm.count("map")) {
    const std::string m = vm["map"].as<std::string>();
    const auto comma = m.find(',');
    if (comma == std::string::npos)
      throw ConfigError("--map '" + printable(m) + "': expected two keys; allowed: KEY1,KEY2, two of the --range keys");
    request.map_keys = {trim(m.substr(0, comma)), trim(m.substr(comma + 1))};
  }
  request.map_points = vm["map-points"].as<long>();
  const StudyOptions study = study_options_from(vm, "falsify");
  request.jobs = study.jobs;
  request.resume = study.resume;
  if (vm.count("claim")) {
    request.claim = parse_claim_option(vm["claim"].as<std::string>());
  } else if (!request.config.empty()) {
    const ScenarioSource source(request.config);
    if (source.claims().size() == 1)
      request.claim = {source.claims()[0].name, source.claims()[0].formula, source.claims()[0].origin};
    else if (source.claims().size() > 1)
      throw ConfigError("the config's [claims] section has " + std::to_string(source.claims().size()) +
                        " claims; allowed: --claim 'NAME=FORMULA' to say which to falsify, or a section of one");
  }
  const FalsifyPlan plan = plan_falsify(request);
  {
    const ParameterValues values = plan.source->resolve(request.overrides, request.origins);
    refuse_unused_overrides(plan.source->schema(), values, given, "--set");
    note_config_source(values, "falsify");
  }

  const std::string out = vm["out"].as<std::string>();
  install_interrupt_handlers();
  if (study.resume && vm["force"].as<bool>())
    throw ConfigError("--resume and --force exclude each other: --resume continues the search in --out, --force "
                      "starts it afresh");
  prepare_output_dir(out, study.resume ? OutputMode::resume : vm["force"].as<bool>() ? OutputMode::replace : OutputMode::fresh);
  FalsifyResult result;
  try {
    result = run_falsify(plan, out);
  } catch (const FalsifyInterrupted& stop) {
    return report_stop(stop, out, argc, argv);
  }
  std::cout << plan.request.claim.name << ": " << result.evaluations.size() << " runs, stopped by "
            << result.stopped_by << " (" << out << "/falsify.md)\n  " << result.brief;
  if (!draw_study_figures(vm, out, "falsify")) return exit_run_failed;
  return exit_ok;
}

}  // namespace

USVTRACK_REGISTER_COMMAND(falsify,
                          "search the ranges of some keys for a setting that violates a claim: --claim 'NAME=FORMULA' "
                          "--range 'KEY=LOW,HIGH' --budget-runs N --out DIR",
                          distributed<command_falsify>)

}  // namespace usv::cli
