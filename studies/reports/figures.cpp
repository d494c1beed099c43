#include "usvtrack/studies/reports/figures.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>

#include "usvtrack/core/text.hpp"

namespace usv {

namespace {

int run_shell(const std::string& command) {
  const int status = std::system(command.c_str());
  if (status == -1) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

}  // namespace

PlottingTool find_plotting_tool(const std::string& script) {
  PlottingTool tool;
  tool.script = script;
  if (!std::filesystem::exists(script)) {
    tool.reason = "the plotting script '" + script + "' does not exist";
    return tool;
  }
  tool.python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  if (run_shell(shell_word(tool.python) + " -c 'import matplotlib, numpy' >/dev/null 2>&1") != 0) {
    tool.reason = tool.python + " cannot import matplotlib and numpy (install python3-matplotlib python3-numpy)";
    return tool;
  }
  tool.available = true;
  return tool;
}

PlotResult plot_folder(const PlottingTool& tool, const std::string& folder) {
  PlotResult result;
  if (!tool.available) {
    result.message = tool.reason;
    return result;
  }
  const std::string figures = folder + "/figures";
  std::error_code ec;
  std::filesystem::create_directories(figures, ec);
  const std::string log = figures + "/plot.log";
  const int code = run_shell(shell_word(tool.python) + " " + shell_word(tool.script) + " " + shell_word(folder) +
                             " >" + shell_word(log) + " 2>&1");
  result.ok = code == 0;
  if (!result.ok) result.message = "scripts/plot.py exited with status " + std::to_string(code) + "; see " + log;
  return result;
}

}  // namespace usv
