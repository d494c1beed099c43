// usvtrack work-precision: error against a tight reference versus cost, for CVODE BDF, CVODE
// Adams and fixed-step RK4 on one scenario.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/execution/study_runner.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/core/text.hpp"  // printable
#include "usvtrack/studies/cli/command_registry.hpp"
#include "usvtrack/studies/cli/options.hpp"
#include "usvtrack/studies/storage/data_files.hpp"
#include "usvtrack/studies/storage/output_dir.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/drivers/work_precision.hpp"

namespace po = boost::program_options;

namespace usv::cli {

namespace {

// "bdf, adams" -> {"bdf", "adams"}: the comma-separated items without the spaces around them,
// blank items left out.
std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items;
  std::string item;
  for (char c : text + ",") {
    if (c != ',') {
      item += c;
      continue;
    }
    const auto b = item.find_first_not_of(' ');
    if (b != std::string::npos) items.push_back(item.substr(b, item.find_last_not_of(' ') - b + 1));
    item.clear();
  }
  return items;
}

// "1e-4, 1e-6" -> {1e-4, 1e-6}; each item is a real expression as in the config files.
std::vector<double> parse_real_list(const std::string& option, const std::string& text) {
  std::vector<double> values;
  for (const std::string& item : split_list(text)) {
    const auto v = parse_real(item);
    if (!v) throw ConfigError("--" + option + " '" + printable(text) + "': '" + printable(item) +
                              "' is not a number; allowed: comma-separated numbers, e.g. 1e-4,1e-6");
    values.push_back(*v);
  }
  return values;
}

int command_work_precision(int argc, char** argv) {
  WorkPrecisionRequest request;
  po::options_description desc("options");
  desc.add_options()("help,h", "show this help")("config,c", po::value<std::string>()->required(), "scenario INI file, or the name of a bundled one (paper-5.1)")(
      "set", po::value<std::vector<std::string>>()->composing(), "override a config key for every run: --set key=value")(
      "out,o", po::value<std::string>()->required(), "output directory")(
      "force", po::bool_switch(), "write into an existing, non-empty output directory")(
      "jobs,j", po::value<int>()->default_value(0), "runs executed at once (0: every core); wall times are cleaner with 1")(
      "tolerances", po::value<std::string>()->default_value("1e-4,1e-5,1e-6,1e-7,1e-8,1e-9,1e-10"),
      "rtol values of the adaptive methods, comma-separated")(
      "methods", po::value<std::string>()->default_value("bdf,adams,erk"),
      "the adaptive methods run at each tolerance: bdf, adams (CVODE), erk (ARKODE's explicit Runge-Kutta pairs)")(
      "erk-pairs", po::value<std::string>()->default_value("dormand_prince_5"),
      "the pairs erk runs: bogacki_shampine_3, dormand_prince_5, fehlberg_8, comma-separated")(
      "atol-ratio", po::value<double>()->default_value(request.atol_ratio), "atol = rtol * this")(
      "steps", po::value<std::string>()->default_value("1e-2,5e-3,2e-3,1e-3,5e-4,2e-4,1e-4"),
      "RK4 steps in seconds, comma-separated")(
      "plot-script", po::value<std::string>(), "the plotting script (default scripts/plot_work_precision.py)")(
      "no-figures", po::bool_switch(), "do not draw the figure");
  add_plugin_option(desc);
  po::variables_map vm;
  if (!parse_options(argc, argv, desc, vm,
                     "usage: usvtrack work-precision --config FILE --out DIR [--set key=value ...] [--jobs N]\n"
                     "Integrates the scenario with CVODE BDF at rtol 1e-12, atol 1e-14 as the reference, then with\n"
                     "each of --methods (CVODE BDF and Adams, ARKODE's adaptive explicit Runge-Kutta with each of\n"
                     "--erk-pairs) at each --tolerances value (atol = rtol * --atol-ratio) and with fixed-step\n"
                     "RK4 at each --steps value. Writes DIR/work_precision.csv: per setting the error against the\n"
                     "reference (max over the output grid and over x, y, psi of |eta - eta_ref|; the largest\n"
                     "relative error of the three IAE), the steps, RHS evaluations, CPU and wall time; and, with python3\n"
                     "and matplotlib, DIR/figures/work_precision.{png,svg} (error against RHS evaluations). A setting\n"
                     "that fails (an RK4 step beyond its stability limit, say) is a result: its row says why. Exit\n"
                     "status 1 when the reference fails, or when the figure was asked for and could not be drawn."))
    return exit_ok;
  load_plugin_options(vm);

  request.config = config_option(vm);
  if (vm.count("set")) request.overrides = vm["set"].as<std::vector<std::string>>();
  request.out_dir = vm["out"].as<std::string>();
  request.jobs = study_jobs(vm["jobs"].as<int>(), "--jobs");
  request.tolerances = parse_real_list("tolerances", vm["tolerances"].as<std::string>());
  request.methods = split_list(vm["methods"].as<std::string>());  // the names are checked by check_work_precision_request
  request.erk_pairs = split_list(vm["erk-pairs"].as<std::string>());
  request.rk4_steps = parse_real_list("steps", vm["steps"].as<std::string>());
  request.atol_ratio = vm["atol-ratio"].as<double>();
  request.figures = !vm["no-figures"].as<bool>();
  request.plot_script =
      vm.count("plot-script") ? vm["plot-script"].as<std::string>() : data_file("scripts/plot_work_precision.py");
  // Bad values are refused before the output directory is touched.
  load_scenario_values(request.config, request.overrides);
  check_work_precision_request(request);
  prepare_output_dir(request.out_dir, vm["force"].as<bool>());

  const WorkPrecisionOutcome outcome = run_work_precision(request);
  std::size_t failed = 0;
  std::cout << "work-precision: reference " << outcome.reference.steps << " steps, " << outcome.reference.rhs_evals
            << " RHS evaluations, " << outcome.samples << " output samples\n";
  std::cout << std::left << std::setw(23) << "method" << std::setw(10) << "setting" << std::setw(14) << "max|eta-ref|"
            << std::setw(14) << "IAE rel.err" << std::setw(10) << "steps" << std::setw(12) << "RHS evals"
            << std::setw(10) << "CPU s" << "wall s\n";
  for (const auto& p : outcome.points) {
    std::cout << std::setw(23) << (p.erk_pair.empty() ? p.method : p.method + " " + p.erk_pair) << std::setw(10) << format_real(p.method == "rk4" ? p.step : p.rtol);
    if (p.status == RunStatus::completed) {
      std::cout << std::setw(14) << std::setprecision(3) << p.max_eta_error << std::setw(14) << p.iae_relative_error
                << std::setw(10) << p.steps << std::setw(12) << p.rhs_evals << std::setw(10) << p.cpu_s << p.wall_s
                << "\n";
    } else {
      ++failed;
      std::cout << "failed: " << p.reason << "\n";
    }
  }
  std::cout << "wrote " << request.out_dir << "/work_precision.csv";
  if (outcome.figures_drawn) std::cout << " and " << request.out_dir << "/figures/work_precision.{png,svg}";
  std::cout << "\n";
  if (request.figures && !outcome.figures_drawn) std::cerr << "usvtrack: no figure: " << outcome.figures_note << "\n";
  if (failed) std::cout << failed << " of " << outcome.points.size() << " settings failed; see work_precision.csv\n";
  return request.figures && !outcome.figures_drawn ? exit_run_failed : exit_ok;
}

}  // namespace

USVTRACK_REGISTER_COMMAND(work-precision,
                          "error against a tight reference versus cost for BDF, Adams, explicit RK pairs and RK4: --config FILE --out DIR",
                          command_work_precision)

}  // namespace usv::cli
