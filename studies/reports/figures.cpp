#include "usvtrack/studies/reports/figures.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "usvtrack/studies/execution/child_process.hpp"
#include "usvtrack/studies/storage/output_record.hpp"

namespace usv {

namespace {

// Whether the script finished this folder: its log ends with the line plot.py writes last.
bool folder_done(const std::string& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last == "plot.py: done";
}

}  // namespace

PlottingTool find_plotting_tool(const std::string& script) {
  PlottingTool tool;
  tool.script = script;
  std::error_code ec;
  if (!std::filesystem::exists(script, ec)) {
    tool.reason = "the plotting script '" + script + "' does not exist";
    return tool;
  }
  tool.python = std::filesystem::exists("/usr/bin/python3", ec) ? "/usr/bin/python3" : "python3";
  const ChildResult check = run_child_process(tool.python, {"-c", "import matplotlib, numpy"}, "");
  if (!check.ok()) {
    tool.reason = check.ended == ChildResult::Ended::not_started
                      ? "no Python interpreter: " + check.error
                      : tool.python + " cannot import matplotlib and numpy (install python3-matplotlib python3-numpy)";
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
  start_record(figures);
  record_child_outputs(figures, "*");  // what the script writes there is the tool's
  const std::string log = figures + "/plot.log";
  const ChildResult ran = run_child_process(tool.python, {path_argument(tool.script), path_argument(folder)}, log);
  record_child_outputs_done(figures, "*");
  result.ok = ran.ok();
  if (!result.ok) result.message = tool.script + " " + ran.describe() + "; see " + log;
  return result;
}

std::vector<PlotResult> plot_folders(const PlottingTool& tool, const std::vector<std::string>& folders,
                                     const std::string& process_log, unsigned jobs) {
  std::vector<PlotResult> results(folders.size());
  if (folders.empty()) return results;
  if (!tool.available) {
    for (auto& r : results) r.message = tool.reason;
    return results;
  }
  std::vector<std::string> args{path_argument(tool.script), "--log", "plot.log", "--jobs", std::to_string(std::max(1u, jobs))};
  const std::filesystem::path log_path(process_log);
  const std::filesystem::path log_folder = log_path.has_parent_path() ? log_path.parent_path() : ".";
  record_child_outputs(log_folder, log_path.filename().string());
  for (const auto& folder : folders) {
    std::error_code ec;
    std::filesystem::create_directories(folder + "/figures", ec);
    start_record(folder + "/figures");
    record_child_outputs(folder + "/figures", "*");
    // A log left by an earlier run must not pass for this one's.
    std::filesystem::remove(folder + "/figures/plot.log", ec);
    args.push_back(path_argument(folder));
  }
  const ChildResult ran = run_child_process(tool.python, args, process_log);
  record_child_outputs_done(log_folder, log_path.filename().string());
  for (const auto& folder : folders) record_child_outputs_done(folder + "/figures", "*");
  for (std::size_t i = 0; i < folders.size(); ++i) {
    const std::string log = folders[i] + "/figures/plot.log";
    results[i].ok = folder_done(log);
    if (results[i].ok) continue;
    std::error_code ec;
    results[i].message = std::filesystem::exists(log, ec)
                             ? tool.script + " could not draw this folder; see " + log
                             : tool.script + " " + ran.describe() + " before this folder; see " + process_log;
  }
  return results;
}

}  // namespace usv
