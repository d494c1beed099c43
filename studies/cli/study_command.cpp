#include "usvtrack/studies/cli/study_command.hpp"

#include <iostream>
#include <vector>

#include "usvtrack/studies/cli/command_registry.hpp"
#include "usvtrack/studies/cli/options.hpp"
#include "usvtrack/studies/cli/study_options.hpp"
#include "usvtrack/studies/drivers/study_tables.hpp"
#include "usvtrack/studies/execution/interrupt.hpp"
#include "usvtrack/studies/setup/scenario.hpp"

namespace po = boost::program_options;

namespace usv::cli {

void add_study_input_options(po::options_description& desc, bool config_required, bool with_controller) {
  const char* config_help = "scenario INI file, or the name of a bundled one (paper-5.1)";
  if (config_required) desc.add_options()("config,c", po::value<std::string>()->required(), config_help);
  else desc.add_options()("config,c", po::value<std::string>(), config_help);
  if (with_controller)
    desc.add_options()("controller", po::value<std::string>(), "controller name (overrides controller.name)");
}

void add_study_output_options(po::options_description& desc) {
  desc.add_options()("set", po::value<std::vector<std::string>>()->composing(),
                     "override a config key for every run: --set key=value")(
      "out,o", po::value<std::string>()->required(), "output directory");
  add_study_options(desc);
  add_figure_options(desc);
  add_plugin_option(desc);
}

bool parse_study_command(int argc, char** argv, const po::options_description& desc, po::variables_map& vm,
                         const char* usage) {
  if (!parse_options(argc, argv, desc, vm, usage)) return false;
  load_plugin_options(vm);
  return true;
}

void read_study_request(const po::variables_map& vm, const std::string& kind, StudyRequest& request) {
  request.config = config_option(vm);
  if (vm.count("controller")) request.controller = vm["controller"].as<std::string>();
  if (vm.count("set")) request.overrides = vm["set"].as<std::vector<std::string>>();
  request.out_dir = vm["out"].as<std::string>();
  request.options = study_options_from(vm, kind);
}

int run_planned_study_command(const StudyPlan& plan, const po::variables_map& vm, int argc, char** argv) {
  const std::string note = config_source_note(plan.config->provenance(plan.overrides.size()));
  if (!note.empty()) std::cerr << "usvtrack " << plan.kind << ": note: " << note << "\n";
  // Before the folder is made: a signal then stops the study before its first run and discards it.
  install_interrupt_handlers();
  prepare_study_output(vm, plan.out_dir);
  std::unique_ptr<StudyTables> tables;
  StudyTally tally;
  try {
    tables = study_tables(plan);
    tally = run_planned_study(plan, *tables);
  } catch (const StudyInterrupted& e) {
    return report_interruption(e, plan.out_dir, false, argc, argv);
  }
  tables->report(std::cout, tally);
  const bool figures = draw_study_figures(vm, plan.out_dir, plan.kind);
  const int status = report_failed_runs(tally.failed, tally.runs, tables->listing());
  if (status != exit_ok) return status;
  if (!figures) return exit_run_failed;
  // --strict (a study that judges claims): a violated claim is the exit status, once the rest succeeded.
  const auto [violated, claims] = tables->violated_claims();
  if (vm.count("strict") && violated > 0) {
    std::cerr << "usvtrack: --strict: " << violated << " of " << claims << " claims are violated\n";
    return exit_claim_violated;
  }
  return exit_ok;
}

}  // namespace usv::cli
