// usvtrack ensemble: members drawing config keys from distributions, for one controller or as a
// paired comparison of several on the same members.
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "usvtrack/studies/cli/command_registry.hpp"
#include "usvtrack/studies/cli/distributed_command.hpp"
#include "usvtrack/studies/cli/study_command.hpp"
#include "usvtrack/studies/setup/controller_variant.hpp"
#include "usvtrack/studies/drivers/ensemble.hpp"

namespace po = boost::program_options;

namespace usv::cli {

namespace {

int command_ensemble(int argc, char** argv) {
  po::options_description desc("options");
  desc.add_options()("help,h", "show this help");
  add_study_input_options(desc, false, true);
  desc.add_options()("members", po::value<long>()->required(), "number of members N")(
      "vary", po::value<std::vector<std::string>>()->composing(),
      "a drawn key: --vary 'KEY ~ DISTRIBUTION' (repeatable; also the config's [ensemble] section)")(
      "design", po::value<std::string>()->default_value("random"),
      "where the members' draws fall: random, lhs (Latin hypercube), sobol or saltelli (Sobol indices: N base "
      "points, N (k + 2) members for k drawn keys)")(
      "seed", po::value<long>()->default_value(1), "the study seed the design follows from (0 or more)")(
      "controllers", po::value<std::string>(),
      "a paired comparison: each controller (NAME or NAME[key=value,...]) on every member's same draws")(
      "claim", po::value<std::vector<std::string>>()->composing(),
      "a claim to judge: --claim 'A reduces iae_x by at least 10% against B' (repeatable)")(
      "strict", "exit with status 3 when any claim is violated (the tables are written all the same)");
  add_study_output_options(desc);
  po::variables_map vm;
  if (!parse_study_command(
          argc, argv, desc, vm,
          "usage: usvtrack ensemble --config FILE --members N --vary 'KEY ~ DISTRIBUTION' ... [--design lhs]\n"
          "                         [--controllers A,B,...] [--claim '...'] --out DIR\n"
          "Runs N members, each drawing every KEY from its DISTRIBUTION: uniform(LOW, HIGH), normal(MEAN, SD),\n"
          "normal(MEAN, SD, LOW, HIGH) (truncated), lognormal(MU, SIGMA) (of log X), choice(A, B, ...),\n"
          "integer(FIRST, LAST), sequence(FIRST) (member i takes FIRST + i); a 3-vector key by component\n"
          "(initial.eta.x ~ uniform(-3, 3)). The draws are also read from the lines KEY ~ DISTRIBUTION of the\n"
          "config's [ensemble] section. --design: random (independent), lhs (a Latin hypercube) or sobol (Sobol's\n"
          "sequence with a random digital shift), all following from --seed; saltelli: Saltelli's design for\n"
          "global sensitivity, N base points of two quasi-random matrices A and B, each with its k mixes A_B^i\n"
          "(N (k + 2) members for k drawn keys, no sequence draw), and DIR/sensitivity.csv and sensitivity.md\n"
          "with the first-order and total Sobol indices of every metric for every drawn key (their 95% bootstrap\n"
          "intervals): which key moves a metric most. A random sea differs between\n"
          "members only when its seed is drawn (waves.seed ~ integer(1, 1000000), or sequence(1)).\n"
          "With --controllers A,B,... every controller runs on each member's same draws and sea (common random\n"
          "numbers), and DIR/comparison.csv and comparison.md give, per metric and DOF, each controller against\n"
          "the first: the paired difference, ratio and reduction with their 95% Student-t intervals and the win\n"
          "rate (lower is better) with its 95% Wilson interval; each --claim 'A reduces METRIC by at least P%\n"
          "against B' is judged in DIR/claims.csv as section 5.2's claims are (holds: the interval of the mean\n"
          "reduction at or above P; violated: below; else inconclusive); with --strict a violated claim makes the\n"
          "exit status 3.\n"
          "Writes DIR/runs.csv (index, member, variant, the drawn values by name, the result columns; the same for\n"
          "any --jobs or MPI ranks), timings.csv, study.json, runs/NNN/ (runs/NNN/<controller>/ when paired) and\n"
          "DIR/statistics.csv and statistics.md (the statistics of montecarlo, per controller). The runs write no\n"
          "timeseries.csv unless the config or --set output.timeseries=true asks for it. An interrupted study\n"
          "(SIGINT/SIGTERM: exit status 130/143, or a kill) goes on with the same command and --resume.\n"
          "Figures (DIR/figures/, unless --no-figures), each on the range of its data: ensemble_iae (the IAE of\n"
          "each DOF per controller), ensemble_settling_ecdf (the members settled by t), ensemble_iae_vs_draws\n"
          "(IAE against each drawn value), paired_A_vs_B (each member's reduction per metric, the mean's interval\n"
          "and the win rate) with --controllers, sensitivity (the Sobol indices) with --design saltelli."))
    return exit_ok;
  EnsembleRequest request;
  read_study_request(vm, "ensemble", request);
  request.members = vm["members"].as<long>();
  if (vm.count("vary")) request.vary = vm["vary"].as<std::vector<std::string>>();
  request.design = vm["design"].as<std::string>();
  request.seed = vm["seed"].as<long>();
  if (vm.count("controllers")) request.controllers = split_controller_list(vm["controllers"].as<std::string>());
  if (vm.count("claim")) request.claims = vm["claim"].as<std::vector<std::string>>();
  return run_planned_study_command(plan_ensemble(request), vm, argc, argv);
}

}  // namespace

USVTRACK_REGISTER_COMMAND(ensemble,
                          "members drawing config keys from distributions; paired comparisons: --members N --vary "
                          "'KEY ~ DIST' --out DIR",
                          distributed<command_ensemble>)

}  // namespace usv::cli
