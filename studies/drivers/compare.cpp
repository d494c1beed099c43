#include "usvtrack/studies/drivers/compare.hpp"

#include <cstdio>
#include <ostream>
#include <set>

#include "usvtrack/core/controller_registry.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"
#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/reports/metrics_table.hpp"
#include "usvtrack/studies/storage/manifest.hpp"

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

std::string percent(std::optional<double> fraction) {
  if (!fraction) return "-";
  return fixed(100.0 * *fraction, 1) + "%";
}

std::string scientific(std::optional<double> v) {
  if (!v) return "-";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", *v);
  return buffer;
}

}  // namespace

std::string settling_cell(const RunMetrics& m, int dof) {
  return m.convergence_time[dof] ? fixed(m.convergence_time[dof]) : std::string("not settled");
}

std::string overall_settling_cell(const RunMetrics& m) {
  return m.convergence_time_overall ? fixed(m.convergence_time_overall) : std::string("not settled");
}

std::string within_T_cell(const RunMetrics& m) {
  if (!m.predefined_time) return "-";
  if (!m.converged_within_T) return "cannot tell";
  return *m.converged_within_T ? "yes" : "no";
}

std::string compare_tables_markdown(const StudyOutcome& outcome) {
  std::vector<std::vector<std::string>> iae, itae, conv, after, effort;
  double duration = 0.0, hold = 0.0;
  Vec3 tolerance = Vec3::Zero();
  std::optional<double> window;
  for (std::size_t k = 0; k < outcome.results.size(); ++k) {
    const auto& r = outcome.results[k];
    const std::string name = variant_display_name(outcome.runs[k].label);
    const auto& m = r.metrics;
    if (r.status != RunStatus::completed) {
      const std::vector<std::string> failed{name, "failed: " + r.reason, "", ""};
      iae.push_back(failed);
      itae.push_back(failed);
      conv.push_back({name, "failed", "", "", "", "", ""});
      after.push_back({name, "failed", "", "", "", "", ""});
      effort.push_back({name, "failed", "", "", "", "", "", "", "", "", "", ""});
      continue;
    }
    duration = m.duration;
    hold = m.settling_hold;
    tolerance = m.tolerance;
    if (m.steady_state_start) window = m.steady_state_start;
    iae.push_back(row_of(name, m.iae));
    itae.push_back(row_of(name, m.itae));
    conv.push_back({name, settling_cell(m, 0), settling_cell(m, 1), settling_cell(m, 2), overall_settling_cell(m),
                    fixed(m.predefined_time, 1), within_T_cell(m)});
    after.push_back({name, fixed(m.steady_state_start, 1), scientific(m.sup_abs_error_after_T[0]),
                     scientific(m.sup_abs_error_after_T[1]), scientific(m.sup_abs_error_after_T[2]),
                     percent(m.fraction_in_band_after_T[0]) + " / " + percent(m.fraction_in_band_after_T[1]) + " / " +
                         percent(m.fraction_in_band_after_T[2]),
                     std::to_string(m.tolerance_crossings[0]) + " / " + std::to_string(m.tolerance_crossings[1]) +
                         " / " + std::to_string(m.tolerance_crossings[2])});
    auto sat = [&](int i) { return m.saturated_fraction[i] ? percent(m.saturated_fraction[i]) : std::string("-"); };
    effort.push_back({name, fixed(m.peak_tau[0], 2), fixed(m.peak_tau[1], 2), fixed(m.peak_tau[2], 2),
                      scientific(m.peak_tau_commanded.cwiseAbs().maxCoeff()), sat(0) + " / " + sat(1) + " / " + sat(2),
                      fixed(m.control_energy[0], 1), fixed(m.control_energy[1], 1), fixed(m.control_energy[2], 1),
                      fixed(m.chattering_index[0], 3), fixed(m.chattering_index[1], 3),
                      fixed(m.chattering_index[2], 3)});
  }
  const std::string length = " (over " + fixed(duration, 1) + " s)";
  std::string md;
  md += "IAE values of 3-DOF for each controller" + length + "\n\n";
  md += markdown_table({"Controller", "IAE_x (m s)", "IAE_y (m s)", "IAE_psi (rad s)"}, iae) + "\n";
  md += "ITAE values of 3-DOF for each controller" + length + "\n\n";
  md += markdown_table({"Controller", "ITAE_x (m s^2)", "ITAE_y (m s^2)", "ITAE_psi (rad s^2)"}, itae) + "\n";
  md += "Settling time t_s: the last entry of |eta_e,i| into the band " + band_text(tolerance) +
        " (m, m, rad), located by rootfinding, when the error stays inside to the end and the run goes on for at "
        "least " + format_real(hold) + " s after it; otherwise \"not settled\" (right-censored at t_end)\n\n";
  md += markdown_table({"Controller", "t_x (s)", "t_y (s)", "t_psi (s)", "overall (s)", "T (s)", "within T"}, conv) +
        "\n";
  md += "After T: the largest |eta_e,i| over the output samples from the window's start on, the fraction of that "
        "window inside the band (x / y / psi) and the band crossings over the whole run" +
        std::string(window ? "" : " (no window: the controllers have no T and simulation.steady_state_start is unset)") +
        "\n\n";
  md += markdown_table({"Controller", "from (s)", "sup e_x (m)", "sup e_y (m)", "sup e_psi (rad)", "in band",
                        "crossings"},
                       after) +
        "\n";
  md += "Control effort: peak |tau| applied and commanded, the fraction of the output samples with |tau_cmd| above "
        "the limit (X / Y / N), energy = int tau^2 dt, and the chattering index (total variation of tau per second)\n\n";
  md += markdown_table({"Controller", "peak X (N)", "peak Y (N)", "peak N (N m)", "peak commanded", "saturated",
                        "energy X (N^2 s)", "energy Y (N^2 s)", "energy N (N^2 m^2 s)", "TV/s X (N/s)", "TV/s Y (N/s)",
                        "TV/s N (N m/s)"},
                       effort);
  return md;
}

std::vector<ControllerVariant> check_controller_list(const std::vector<std::string>& controllers,
                                                     const std::string& what) {
  if (controllers.empty()) throw ConfigError(what + ": name at least one controller");
  std::vector<ControllerVariant> variants;
  std::set<std::string> seen, folders;
  for (const auto& text : controllers) {
    ControllerVariant v = parse_controller_variant(text);
    if (!ControllerRegistry::instance().find(v.controller))
      throw ConfigError(what + ": unknown controller '" + printable(v.controller) + "'; registered: " +
                        registered_list());
    if (!seen.insert(v.label).second) throw ConfigError(what + ": '" + printable(v.label) + "' is named twice");
    if (!folders.insert(v.folder).second)
      throw ConfigError(what + ": '" + printable(v.label) + "' would share its folder " + v.folder +
                        " with another entry; allowed: entries that differ in more than punctuation");
    variants.push_back(std::move(v));
  }
  return variants;
}

void CompareTables::add(std::size_t, const StudyRunSpec& spec, const StudyRunResult& result) {
  outcome_.runs.push_back(spec);
  outcome_.results.push_back(result);
}

void CompareTables::finish() {
  const StudyOutcome& outcome = outcome_;
  std::string csv;
  {
    std::vector<std::string> header{"run"};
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
  const std::string dir = plan_.out_dir + "/";
  const std::vector<std::string> overrides = plan_.override_items();
  write_file_atomically(dir + "metrics.csv", csv);
  write_file_atomically(dir + "timings.csv", timings);
  std::string md = "# Controller comparison\n\nScenario: `" + plan_.config_path() + "`";
  for (const auto& o : overrides) md += ", `" + o + "`";
  md += "\n\n" + compare_tables_markdown(outcome);
  write_file_atomically(dir + "table.md", md);
  StudyManifestWriter manifest(dir + "study.json", {"compare", plan_.config_path(), overrides, {}});
  for (std::size_t i = 0; i < outcome.runs.size(); ++i) manifest.add_run(i, outcome.runs[i], outcome.results[i]);
  manifest.commit();
}

void CompareTables::report(std::ostream& out, const StudyTally&) const {
  for (std::size_t i = 0; i < outcome_.runs.size(); ++i) {
    const auto& r = outcome_.results[i];
    out << outcome_.runs[i].label << ": " << to_string(r.status);
    if (r.status == RunStatus::completed)
      out << "; IAE = [" << r.metrics.iae.transpose() << "]; ITAE = [" << r.metrics.itae.transpose() << "]";
    else
      out << ": " << r.reason;
    out << "\n";
  }
  out << "wrote " << plan_.out_dir << "/metrics.csv and table.md\n";
}

}  // namespace usv
