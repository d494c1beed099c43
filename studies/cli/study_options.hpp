#pragma once
// Command-line options shared by the study commands (compare, sweep, montecarlo, reproduce):
// --jobs, --progress, --quiet, --force, --resume; the output folder of a study, and what a
// command does when a signal interrupts its study.
#include <cstddef>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "usvtrack/studies/execution/interrupt.hpp"
#include "usvtrack/studies/execution/study_runner.hpp"

namespace usv {

void add_study_options(boost::program_options::options_description& desc);
// Reads --jobs, --progress, --quiet and --resume. Throws ConfigError on a bad --jobs.
StudyOptions study_options_from(const boost::program_options::variables_map& vm, const std::string& label);

// Makes out_dir ready for the study: without --resume as prepare_output_dir does (a folder
// that holds a study's journal is named as such); with --resume it must hold the journal
// (out_dir/journal, or with nested_studies one in a sub-folder, as reproduce writes), and
// --force is refused. Throws ConfigError.
void prepare_study_output(const boost::program_options::variables_map& vm, const std::string& out_dir,
                          bool nested_studies = false);

// Tells the user that the study stopped, what is kept and the command that resumes it (argv
// of the command, argv[0] being its name); returns the exit status (130 SIGINT, 143 SIGTERM).
// out_dir is the command's --out (nested_studies as for prepare_study_output). Stopped before any
// journal was written, there is nothing to resume: the folders it made are removed, what --force
// had moved aside is put back, and no resume command is offered.
int report_interruption(const StudyInterrupted& interruption, const std::string& out_dir, bool nested_studies, int argc,
                        char** argv);

// --no-figures and --plot-script of compare, sweep and montecarlo.
void add_figure_options(boost::program_options::options_description& desc);
// Draws the figures of the study in out_dir with scripts/plot.py unless --no-figures. Says on
// stderr where they are or why they were not drawn; returns false when they were not drawn (the
// script missing or failing, no Python with matplotlib): the command then exits with status 1.
bool draw_study_figures(const boost::program_options::variables_map& vm, const std::string& out_dir,
                        const std::string& command);

// Tells the user how many runs failed, pointing to the file that lists them (runs.csv,
// metrics.csv); returns the exit status: 0 when every run completed, 1 otherwise.
int report_failed_runs(std::size_t failed, std::size_t runs, const std::string& listing);

}  // namespace usv
