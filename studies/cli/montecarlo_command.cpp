// usvtrack montecarlo: N realizations of a random disturbance for one controller.
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "usvtrack/studies/cli/command_registry.hpp"
#include "usvtrack/studies/cli/distributed_command.hpp"
#include "usvtrack/studies/drivers/montecarlo.hpp"
#include "usvtrack/studies/cli/study_command.hpp"

namespace po = boost::program_options;

namespace usv::cli {

namespace {

int command_montecarlo(int argc, char** argv) {
  po::options_description desc("options");
  desc.add_options()("help,h", "show this help");
  add_study_input_options(desc, false, true);
  desc.add_options()("seeds", po::value<long>()->required(), "number of realizations N")(
      "first-seed", po::value<long>()->default_value(1), "the first seed (seeds first .. first + N - 1)")(
      "seed-key", po::value<std::string>(), "the config key of the seed (default: <disturbance.type>.seed)");
  add_study_output_options(desc);
  po::variables_map vm;
  if (!parse_study_command(argc, argv, desc, vm,
                     "usage: usvtrack montecarlo --config FILE --controller NAME --seeds N --out DIR\n"
                     "Runs N realizations of the disturbance. Writes what a sweep over the seed writes (runs.csv,\n"
                     "timings.csv, study.json, runs/NNN/ with summary.json and errors.csv), DIR/statistics.csv and\n"
                     "DIR/statistics.md: per DOF the settled fraction with its 95% Wilson interval, the settling\n"
                     "times of the settled runs and the Kaplan-Meier median over all runs; for every other metric\n"
                     "n, mean with its 95% Student-t interval, standard deviation (n - 1), min, 5/25/50/75/95%\n"
                     "quantiles and max over the completed runs; and DIR/envelope.csv, the mean, standard deviation\n"
                     "and extremes of each tracking error over the realizations. The runs write no timeseries.csv\n"
                     "unless the config or --set output.timeseries=true asks for it. An interrupted study\n"
                     "(SIGINT/SIGTERM: exit status 130/143, or a kill) goes on with the same command and --resume.\n"
                     "Figures (DIR/figures/, PNG and SVG, with scripts/plot.py unless --no-figures): iae_histogram,\n"
                     "settling_ecdf (the fraction of the runs settled by t, per DOF) and error_envelope."))
    return exit_ok;
  MonteCarloRequest request;
  read_study_request(vm, "montecarlo", request);
  if (vm.count("seed-key")) request.seed_key = vm["seed-key"].as<std::string>();
  request.seeds = vm["seeds"].as<long>();
  request.first_seed = vm["first-seed"].as<long>();
  return run_planned_study_command(plan_montecarlo(request), vm, argc, argv);
}

}  // namespace

USVTRACK_REGISTER_COMMAND(montecarlo, "N disturbance realizations, statistics of every metric: --seeds N --out DIR",
                          distributed<command_montecarlo>)

}  // namespace usv::cli
