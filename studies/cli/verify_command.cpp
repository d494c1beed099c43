// usvtrack verify: the numerical check of the paper's stability claims (section 4).
#include <boost/program_options.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"
#include "usvtrack/studies/cli/claim_option.hpp"
#include "usvtrack/studies/cli/command_registry.hpp"
#include "usvtrack/studies/cli/options.hpp"
#include "usvtrack/studies/storage/finished_folder.hpp"
#include "usvtrack/studies/storage/output_dir.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/setup/scenario_source.hpp"
#include "usvtrack/studies/claims/claims_report.hpp"
#include "usvtrack/studies/claims/verify.hpp"

namespace po = boost::program_options;

namespace usv::cli {

namespace {

// verify --strict: exit status 3 when a claim is violated (and the run did not fail). A violation
// shown numerical by its confirmation does not count; one that could not be repeated does.
int strict_status(bool strict, const std::vector<ClaimResult>& claims) {
  if (!strict) return exit_ok;
  std::size_t violated = 0;
  for (const auto& c : claims) violated += c.verdict == Verdict::violated;
  if (violated == 0) return exit_ok;
  std::cerr << "usvtrack: --strict: " << violated << " of " << claims.size() << " claims are violated\n";
  return exit_claim_violated;
}

void print_claims(const std::vector<ClaimResult>& claims) {
  for (const auto& c : claims) {
    std::cout << "  " << c.name << ": " << verdict_name(c.verdict);
    if (std::isfinite(c.margin))
      std::cout << " (margin " << claim_number(c.margin) << (c.margin_unit.empty() ? "" : " " + c.margin_unit) << ")";
    if (c.confirmation) std::cout << "; " << c.confirmation->summary;
    std::cout << "\n";
  }
}

int command_verify(int argc, char** argv) {
  po::options_description desc("options");
  desc.add_options()("help,h", "show this help")("config,c", po::value<std::string>(), "scenario INI file, or the name of a bundled one (paper-5.1)")(
      "controller", po::value<std::string>(), "controller name (overrides controller.name)")(
      "set", po::value<std::vector<std::string>>()->composing(), "override a config key: --set key=value")(
      "out,o", po::value<std::string>(), "output directory (with --sweep: default the sweep folder)")(
      "sweep", po::value<std::string>(), "a folder of run sub-folders (each with summary.json): cross-run claims")(
      "force", "write into an existing, non-empty output directory")(
      "no-figures", "do not draw the figures (scripts/plot_claims.py)")(
      "strict", "exit with status 3 when any claim is violated (the report is written all the same); a violation "
      "its confirmation shows numerical does not count")(
      "confirm", po::value<int>()->default_value(2),
      "repeat a run with a violated claim at this many levels of tighter solver settings (rtol, atol / 10, output "
      "interval / 2 each) to tell a numerical excess from a violation (0: report violations unconfirmed)")(
      "claim", po::value<std::vector<std::string>>()->composing(),
      "a claim to check on the run: --claim 'NAME=FORMULA' (docs/OUTPUTS.md, \"Claims as formulas\"), for example "
      "--claim 'settled=always[T, t_end] abs(e_x) <= tol_x'; for any controller")(
      "claims", po::value<std::string>(), "a file of claims, NAME = FORMULA lines (as the config's [claims] section)")(
      "s-tolerance", po::value<double>()->default_value(1e-6),
      "|s_i| that reads as 0 when the law switches with sign (sat uses its boundary layer h)")(
      "plot-script", po::value<std::string>(), "plotting script (default: scripts/plot_claims.py of the source tree)");
  add_plugin_option(desc);
  po::variables_map vm;
  if (!parse_options(argc, argv, desc, vm,
                     "usage: usvtrack verify --config FILE [--controller NAME] [--set key=value ...] --out DIR\n"
                     "       usvtrack verify --sweep DIR [--out DIR]\n"
                     "Checks the claims of section 4 on a run of a law on the predefined-time manifold, and the\n"
                     "claims given as formulas (--claim, --claims, the config's [claims], the law's own) on a run of\n"
                     "any law (or the predefined-time claim across the runs of a sweep) and writes DIR/claims.json\n"
                     "and DIR/claims.md; each claim holds, holds within\n"
                     "tolerance, holds vacuously, is not exercised, violated, not reached or not applicable.\n"
                     "Exit status: 0 (also with violated claims, unless --strict), 1 when the run failed or its\n"
                     "figures could not be drawn, 2 on bad input (also a --sweep folder that is still being written\n"
                     "or did not finish), 3 with --strict when any claim is violated."))
    return exit_ok;
  load_plugin_options(vm);

  if (vm.count("sweep")) {
    if (vm.count("config") || vm.count("controller") || vm.count("set") || vm.count("claim") || vm.count("claims"))
      throw ConfigError("--sweep checks existing runs: it takes no --config, --controller, --set, --claim or --claims");
    const std::string sweep = vm["sweep"].as<std::string>();
    // A sweep still running, or stopped, is refused before --out is touched.
    open_finished_folder(sweep, {"--force", "--resume", "--sweep"}, false);
    std::string out = sweep;
    std::error_code ec;
    if (vm.count("out") && !std::filesystem::equivalent(vm["out"].as<std::string>(), sweep, ec)) {
      out = vm["out"].as<std::string>();
      prepare_output_dir(out, vm.count("force") > 0);  // --out the sweep itself: written into, never replaced
    }
    const ClaimResult claim = verify_sweep(sweep, out);
    std::cout << "cross-run claims of " << sweep << " (written to " << out << "/claims.md):\n";
    print_claims({claim});
    return strict_status(vm.count("strict") > 0, {claim});
  }

  if (!vm.count("out")) throw ConfigError("--out: an output directory is required");
  const double s_tol = vm["s-tolerance"].as<double>();
  if (!(s_tol > 0.0)) throw ConfigError("--s-tolerance = " + std::to_string(s_tol) + "; allowed: a value > 0");
  std::vector<std::string> overrides;
  if (vm.count("set")) overrides = vm["set"].as<std::vector<std::string>>();
  const std::string controller = vm.count("controller") ? vm["controller"].as<std::string>() : "";
  VerifyOptions options;
  options.config_path = config_option(vm);
  options.figures = vm.count("no-figures") == 0;
  options.sign_s_tolerance = s_tol;
  const int confirm = vm["confirm"].as<int>();
  if (confirm < 0 || confirm > 4)
    throw ConfigError("--confirm = " + std::to_string(confirm) + "; allowed: 0 (no confirmation) to 4 levels");
  options.confirmation_levels = confirm;
  if (vm.count("plot-script")) options.plot_script = vm["plot-script"].as<std::string>();

  // Everything is checked and built before the output directory is touched. The claims: the
  // config's [claims] section, then --claims FILE, then each --claim.
  const ScenarioSource source(options.config_path);
  OverrideOrigins origins;
  if (!controller.empty()) {
    overrides.push_back("controller.name=" + controller);
    origins["controller.name"] = "--controller";
  }
  const ParameterValues values = source.resolve(overrides, origins);
  for (const auto& c : source.claims()) options.claims.push_back({c.name, c.formula, c.origin});
  if (vm.count("claims"))
    for (auto& c : read_claims_file(vm["claims"].as<std::string>())) options.claims.push_back(std::move(c));
  if (vm.count("claim"))
    for (const auto& item : vm["claim"].as<std::vector<std::string>>()) options.claims.push_back(parse_claim_option(item));
  refuse_unused_overrides(scenario_schema(), values, overrides, "--set");
  note_config_source(values, "verify");
  const Scenario scenario(values);
  (void)plan_verify(scenario, options);  // refuses a bad claim, or a law with none to check
  const std::string out = vm["out"].as<std::string>();
  prepare_output_dir(out, vm.count("force") > 0);

  const VerifyRunResult result = verify_run(scenario, out, options);
  const SimulationResult& simulation = result.run.simulation;
  std::cout << scenario.controller_name() << ": " << to_string(result.run.status) << " at t = " << simulation.t_final
            << " s; claims (" << out << "/claims.md): " << result.plan.applies << "\n";
  print_claims(result.claims);
  if (simulation.failure) {
    const auto& f = *simulation.failure;
    std::cerr << "usvtrack: the solver failed at t = " << f.time << " with " << f.flag_name << ": " << f.message
              << " (claims cover the run up to there)\n";
    return exit_run_failed;
  }
  if (result.run.status != RunStatus::completed) {
    std::cerr << "usvtrack: the run failed: " << result.run.failure_reason << " (claims cover the run up to there)\n";
    return exit_run_failed;
  }
  if (result.figures_failed) {
    std::cerr << "usvtrack verify: figures " << result.figures_status << "\n";
    return exit_run_failed;
  }
  return strict_status(vm.count("strict") > 0, result.claims);
}

}  // namespace

USVTRACK_REGISTER_COMMAND(verify,
                          "check the stability claims of section 4 on a run (--config ... --out DIR) or a sweep folder "
                          "(--sweep DIR)",
                          command_verify)

}  // namespace usv::cli
