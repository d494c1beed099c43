#pragma once
#include <string>

namespace usv {

// Creates the output directory of a run or study. An existing non-empty directory is
// refused unless force is set. Throws ConfigError naming the path and the reason.
void prepare_output_dir(const std::string& path, bool force);

// Removes the directories prepare_output_dir created in this process while they hold no file:
// bad input found after the output directory was made leaves nothing behind.
void discard_created_output_dirs();

}  // namespace usv
