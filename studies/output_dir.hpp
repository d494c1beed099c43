#pragma once
#include <string>

namespace usv {

// Creates the output directory of a run or study. An existing non-empty directory is
// refused unless force is set. Throws ConfigError naming the path and the reason.
void prepare_output_dir(const std::string& path, bool force);

}  // namespace usv
