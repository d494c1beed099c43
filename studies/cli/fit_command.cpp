// usvtrack fit: unstated keys found by minimising the distance of a run's metrics to a published table.
#include <boost/program_options.hpp>

#include <iostream>
#include <string>
#include <vector>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"
#include "usvtrack/studies/cli/command_registry.hpp"
#include "usvtrack/studies/cli/distributed_command.hpp"
#include "usvtrack/studies/cli/options.hpp"
#include "usvtrack/studies/cli/study_options.hpp"
#include "usvtrack/studies/drivers/fit.hpp"
#include "usvtrack/studies/execution/interrupt.hpp"
#include "usvtrack/studies/setup/key_use.hpp"
#include "usvtrack/studies/storage/output_dir.hpp"

namespace po = boost::program_options;

namespace usv::cli {

namespace {

int command_fit(int argc, char** argv) {
  po::options_description desc("options");
  desc.add_options()("help,h", "show this help")("config,c", po::value<std::string>(),
                                                 "scenario INI file, or the name of a bundled one (paper-5.2)")(
      "controller", po::value<std::string>(), "controller name (overrides controller.name)")(
      "set", po::value<std::vector<std::string>>()->composing(), "override a config key: --set key=value")(
      "table", po::value<std::string>(), "the published numbers: a CSV of metric,dof,value rows (iae,x,1.8384)")(
      "range", po::value<std::vector<std::string>>()->composing(),
      "a fitted key (repeatable): --range 'KEY=LOW,HIGH' or 'KEY ~ uniform(LOW, HIGH)'")(
      "budget-runs", po::value<long>()->default_value(0), "at most this many runs of the search (0: no limit by runs)")(
      "budget-seconds", po::value<double>()->default_value(0.0), "at most this many seconds (0: no limit by time)")(
      "initial", po::value<long>()->default_value(-1), "runs of the initial design (default: a quarter of the budget)")(
      "design", po::value<std::string>()->default_value("sobol"), "the initial design: sobol, lhs or random")(
      "seed", po::value<long>()->default_value(1), "the seed the initial design follows from")(
      "profile-points", po::value<long>()->default_value(7), "each key's profile: points along its range")(
      "out,o", po::value<std::string>(), "output directory");
  add_study_options(desc);
  add_plugin_option(desc);
  po::variables_map vm;
  if (!parse_options(argc, argv, desc, vm,
                     "usage: usvtrack fit --config FILE --table TABLE.csv --range 'KEY=LOW,HIGH' ... --budget-runs N --out DIR\n"
                     "Finds the values of the keys a paper leaves unstated by minimising the root mean square relative\n"
                     "residual of the run's metrics to the table's cells, on falsify's search (a Sobol design, NLopt's\n"
                     "GN_DIRECT_L, then LN_NELDERMEAD; --resume goes on after an interruption). Writes DIR/fit.ini (the\n"
                     "best fit as a config), fit.json and fit.md (the residual of each cell; each key's profile and its\n"
                     "near-optimal values), profile.csv, evaluations.csv and search.json."))
    return exit_ok;
  load_plugin_options(vm);
  if (!vm.count("out")) throw ConfigError("--out: an output directory is required");
  if (!vm.count("table")) throw ConfigError("--table: the published numbers are required (metric,dof,value rows)");
  FitRequest request;
  FalsifyRequest& s = request.search;
  s.config = config_option(vm);
  if (vm.count("set")) s.overrides = vm["set"].as<std::vector<std::string>>();
  const std::vector<std::string> given = s.overrides;
  if (vm.count("controller")) {
    s.overrides.push_back("controller.name=" + vm["controller"].as<std::string>());
    s.origins["controller.name"] = "--controller";
  }
  if (vm.count("range")) s.ranges = vm["range"].as<std::vector<std::string>>();
  s.budget_runs = vm["budget-runs"].as<long>();
  s.budget_seconds = vm["budget-seconds"].as<double>();
  s.initial = vm["initial"].as<long>();
  s.design = vm["design"].as<std::string>();
  s.seed = vm["seed"].as<long>();
  const StudyOptions study = study_options_from(vm, "fit");
  s.jobs = study.jobs;
  s.resume = study.resume;
  request.table = vm["table"].as<std::string>();
  request.profile_points = vm["profile-points"].as<long>();
  std::vector<FitCell> cells;
  const FalsifyPlan plan = plan_fit(request, cells);
  {
    const ParameterValues values = plan.source->resolve(s.overrides, s.origins);
    refuse_unused_overrides(plan.source->schema(), values, given, "--set");
    note_config_source(values, "fit");
  }
  const std::string out = vm["out"].as<std::string>();
  install_interrupt_handlers();
  if (study.resume && vm["force"].as<bool>())
    throw ConfigError("--resume and --force exclude each other: --resume continues the fit in --out, --force starts it afresh");
  prepare_output_dir(out, study.resume ? OutputMode::resume : vm["force"].as<bool>() ? OutputMode::replace : OutputMode::fresh);
  try {
    const FitReport report = run_fit(request, plan, cells, out);
    std::cout << "fit: " << report.brief;
  } catch (const FalsifyInterrupted& stop) {
    const int signal = stop.signal == 0 ? SIGINT : stop.signal;
    std::cerr << "usvtrack: " << signal_name(signal) << ": the fit stopped; its runs are kept in " << out
              << "/evaluations.csv; the same command with --resume goes on with it\n";
    return interrupt_exit_status(signal);
  }
  return exit_ok;
}

}  // namespace

USVTRACK_REGISTER_COMMAND(fit,
                          "fit unstated keys to a published table: --table T.csv --range 'KEY=LOW,HIGH' --budget-runs N "
                          "--out DIR",
                          distributed<command_fit>)

}  // namespace usv::cli
