#pragma once
// Command-line options shared by the study commands (compare, sweep, montecarlo, reproduce):
// --jobs, --progress, --quiet, --force.
#include <boost/program_options.hpp>

#include "studies/study/study_runner.hpp"

namespace usv {

void add_study_options(boost::program_options::options_description& desc);
// Reads --jobs, --progress and --quiet. Throws ConfigError on a bad --jobs.
StudyOptions study_options_from(const boost::program_options::variables_map& vm, const std::string& label);

}  // namespace usv
