#pragma once
// Runs scripts/plot.py (Python 3 with matplotlib and numpy, Debian's python3-matplotlib) on a
// run or study folder; it writes the folder's figures/ (PNG and SVG).
#include <string>
#include <vector>

namespace usv {

struct PlottingTool {
  bool available = false;
  std::string python;  // the interpreter
  std::string script;  // scripts/plot.py
  std::string reason;  // why it is not available
};

// Finds the interpreter (/usr/bin/python3, else python3 on PATH) and checks that it imports
// matplotlib and numpy and that the script exists.
PlottingTool find_plotting_tool(const std::string& script);

struct PlotResult {
  bool ok = false;
  std::string message;  // on failure: the exit status and where the log is
};

// Draws the figures of folder; the script's output goes to folder/figures/plot.log.
PlotResult plot_folder(const PlottingTool& tool, const std::string& folder);

// Draws the figures of every folder with one run of the script (one interpreter, one import of
// matplotlib for all), up to `jobs` folders at once in processes it forks after the import, each
// folder's output in its figures/plot.log as with plot_folder; what the interpreter prints beyond
// that goes to process_log. One result per folder, in order: a folder that fails does not stop the
// others.
std::vector<PlotResult> plot_folders(const PlottingTool& tool, const std::vector<std::string>& folders,
                                     const std::string& process_log, unsigned jobs = 1);

}  // namespace usv
