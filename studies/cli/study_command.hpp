#pragma once
// The body the study commands (compare, sweep, montecarlo) share: the options all three declare,
// the request they make of them, and one function that takes the plan and does the rest: the
// config note, the folder made ready, the run into the kind's tables, the interruption report,
// the closing lines, the figures and the exit status. A command's own file keeps what differs:
// its own options, its usage text and the plan function it calls.
#include <string>

#include <boost/program_options.hpp>

#include "usvtrack/studies/drivers/study_plans.hpp"

namespace usv::cli {

// The options all three declare, in two groups around a command's own (so that --help lists them
// as before): --config (required or not) and --controller when with_controller; then --set, --out,
// the study options (--jobs, --progress, --quiet, --force, --resume), --no-figures, --plot-script
// and --plugin.
void add_study_input_options(boost::program_options::options_description& desc, bool config_required,
                             bool with_controller);
void add_study_output_options(boost::program_options::options_description& desc);

// Parses argv with desc and the shared options (the caller's own declared first), loads the
// plugins; false when --help was given (the usage was printed).
bool parse_study_command(int argc, char** argv, const boost::program_options::options_description& desc,
                         boost::program_options::variables_map& vm, const char* usage);

// The shared part of a request, from the shared options: config, overrides, controller, folder, options.
void read_study_request(const boost::program_options::variables_map& vm, const std::string& kind, StudyRequest& request);

// Runs a planned study as a command: returns its exit status (0; 1 a run failed or the figures
// could not be drawn; 130/143 interrupted). argv is the command's, for the resume line.
int run_planned_study_command(const StudyPlan& plan, const boost::program_options::variables_map& vm, int argc,
                              char** argv);

}  // namespace usv::cli
