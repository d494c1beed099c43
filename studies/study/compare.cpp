#include "studies/study/compare.hpp"

#include <set>

#include "core/controller_registry.hpp"
#include "core/errors.hpp"
#include "studies/run.hpp"
#include "studies/study/metrics_table.hpp"
#include "studies/study/study_manifest.hpp"

namespace usv {

namespace {

std::string registered_list() {
  std::string s;
  for (const auto& n : ControllerRegistry::instance().names()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::vector<std::string> row_of(const std::string& name, const Vec3& v, int digits = 4) {
  return {name, fixed(v[0], digits), fixed(v[1], digits), fixed(v[2], digits)};
}

}  // namespace

std::string compare_tables_markdown(const std::vector<StudyRunResult>& results) {
  std::vector<std::vector<std::string>> iae, itae, conv, effort;
  double duration = 0.0;
  for (const auto& r : results) {
    const std::string name = display_name(r.controller);
    const auto& m = r.metrics;
    if (r.status != "completed") {
      const std::vector<std::string> failed{name, "failed: " + r.reason, "", ""};
      iae.push_back(failed);
      itae.push_back(failed);
      conv.push_back({name, "failed", "", "", "", "", ""});
      effort.push_back({name, "failed", "", "", "", "", "", "", "", ""});
      continue;
    }
    duration = m.duration;
    iae.push_back(row_of(name, m.iae));
    itae.push_back(row_of(name, m.itae));
    std::string within = "-";
    if (m.predefined_time)
      within = m.convergence_time_overall && *m.convergence_time_overall <= *m.predefined_time ? "yes" : "no";
    conv.push_back({name, fixed(m.convergence_time[0]), fixed(m.convergence_time[1]), fixed(m.convergence_time[2]),
                    m.convergence_time_overall ? fixed(m.convergence_time_overall) : "not converged",
                    fixed(m.predefined_time, 1), within});
    effort.push_back({name, fixed(m.peak_tau[0], 2), fixed(m.peak_tau[1], 2), fixed(m.peak_tau[2], 2),
                      fixed(m.control_energy[0], 1), fixed(m.control_energy[1], 1), fixed(m.control_energy[2], 1),
                      fixed(m.chattering_index[0], 3), fixed(m.chattering_index[1], 3),
                      fixed(m.chattering_index[2], 3)});
  }
  const std::string length = " (over " + fixed(duration, 1) + " s)";
  std::string md;
  md += "IAE values of 3-DOF for each controller" + length + "\n\n";
  md += markdown_table({"Controller", "IAE_x (m)", "IAE_y (m)", "IAE_psi (rad)"}, iae) + "\n";
  md += "ITAE values of 3-DOF for each controller" + length + "\n\n";
  md += markdown_table({"Controller", "ITAE_x (m s)", "ITAE_y (m s)", "ITAE_psi (rad s)"}, itae) + "\n";
  md += "Convergence time: the last entry of |eta_e,i| into its tolerance band, located by rootfinding\n\n";
  md += markdown_table({"Controller", "t_x (s)", "t_y (s)", "t_psi (s)", "overall (s)", "T (s)", "within T"}, conv) +
        "\n";
  md += "Control effort: peak |tau| and chattering index (total variation of tau per second) on the output grid;"
        " energy = int tau^2 dt\n\n";
  md += markdown_table({"Controller", "peak X (N)", "peak Y (N)", "peak N (N m)", "energy X (N^2 s)",
                        "energy Y (N^2 s)", "energy N (N^2 m^2 s)", "TV/s X (N/s)", "TV/s Y (N/s)",
                        "TV/s N (N m/s)"},
                       effort);
  return md;
}

void check_controller_list(const std::vector<std::string>& controllers) {
  if (controllers.empty()) throw ConfigError("--controllers: name at least one controller");
  std::set<std::string> seen;
  for (const auto& name : controllers) {
    if (!ControllerRegistry::instance().find(name))
      throw ConfigError("--controllers: unknown controller '" + name + "'; registered: " + registered_list());
    if (!seen.insert(name).second) throw ConfigError("--controllers: '" + name + "' is named twice");
  }
}

StudyOutcome run_compare(const CompareRequest& request) {
  check_controller_list(request.controllers);
  std::vector<StudyRunSpec> runs;
  for (const auto& name : request.controllers) {
    StudyRunSpec spec;
    spec.label = name;
    spec.parameters = {{"controller.name", name}};
    spec.overrides = {"controller.name=" + name};
    spec.subdir = name;
    runs.push_back(spec);
  }
  StudyOptions options = request.options;
  options.kind = "compare";
  const StudyOutcome outcome = collect_study(request.config, request.overrides, std::move(runs), request.out_dir, options);

  std::string csv;
  {
    std::vector<std::string> header{"controller"};
    for (const auto& c : metric_columns()) header.push_back(c);
    csv = csv_line(header);
  }
  std::string timings = timings_header();
  for (std::size_t i = 0; i < outcome.runs.size(); ++i) {
    std::vector<std::string> row{outcome.runs[i].label};
    for (const auto& c : metric_cells(outcome.results[i])) row.push_back(c);
    csv += csv_line(row);
    timings += timings_row(i, outcome.runs[i], outcome.results[i]);
  }
  const std::string dir = request.out_dir + "/";
  write_file_atomically(dir + "metrics.csv", csv);
  write_file_atomically(dir + "timings.csv", timings);
  std::string md = "# Controller comparison\n\nScenario: `" + request.config + "`";
  for (const auto& o : request.overrides) md += ", `" + o + "`";
  md += "\n\n" + compare_tables_markdown(outcome.results);
  write_file_atomically(dir + "table.md", md);
  StudyManifestWriter manifest(dir + "study.json", {"compare", request.config, request.overrides, {}});
  for (std::size_t i = 0; i < outcome.runs.size(); ++i) manifest.add_run(i, outcome.runs[i], outcome.results[i]);
  manifest.commit();
  return outcome;
}

}  // namespace usv
