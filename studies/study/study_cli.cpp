#include "studies/study/study_cli.hpp"

#include "core/errors.hpp"

namespace po = boost::program_options;

namespace usv {

void add_study_options(po::options_description& desc) {
  desc.add_options()("jobs,j", po::value<int>()->default_value(0),
                     "runs executed at once (0: every core); results do not depend on it")(
      "progress", "show the progress line even when stderr is not a terminal")(
      "quiet,q", "no progress line")("force", "write into an existing, non-empty output directory");
}

StudyOptions study_options_from(const po::variables_map& vm, const std::string& label) {
  StudyOptions options;
  const int jobs = vm["jobs"].as<int>();
  if (jobs < 0 || jobs > 4096) throw ConfigError("--jobs " + std::to_string(jobs) + ": allowed 0 (every core) to 4096");
  options.jobs = static_cast<unsigned>(jobs);
  options.progress.quiet = vm.count("quiet") > 0;
  options.progress.forced = vm.count("progress") > 0;
  options.label = label;
  return options;
}

}  // namespace usv
