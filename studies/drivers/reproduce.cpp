#include "usvtrack/studies/drivers/reproduce.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "usvtrack/core/controller_registry.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/reports/metrics_table.hpp"
#include "usvtrack/studies/reports/figures.hpp"
#include "usvtrack/studies/execution/interrupt.hpp"
#include "usvtrack/studies/execution/parallel_for.hpp"
#include "usvtrack/studies/storage/journal.hpp"
#include "usvtrack/studies/storage/manifest.hpp"
#include "usvtrack/studies/drivers/compare.hpp"
#include "usvtrack/studies/drivers/study_plans.hpp"
#include "usvtrack/studies/drivers/sweep.hpp"
#include "usvtrack/studies/claims/claims_report.hpp"
#include "usvtrack/build_info.hpp"

namespace usv {

namespace {

namespace fs = std::filesystem;

const char* const dof_labels[3] = {"x", "y", "psi"};

const std::map<std::string, std::string>& figure_captions() {
  static const std::map<std::string, std::string> captions{
      {"trajectory", "trajectories in the plane"},
      {"errors", "position and heading errors"},
      {"sliding", "sliding variables"},
      {"inputs", "control inputs"},
      {"wave_loads", "disturbance loads"},
      {"velocity", "velocities"},
      {"adaptive", "adaptive estimate"},
  };
  return captions;
}

// The comparison of a compare study repeated on `seeds` seas (seed_key = 1 .. seeds) in dir/seas,
// one realization per seed, each run labelled "seed K: LABEL" and written without its time series;
// dir/seas/runs.csv lists them.
std::vector<ComparisonRuns> run_seas(const PlannedStudy& plan, const std::shared_ptr<const ScenarioSource>& source,
                                     const std::vector<std::string>& variants, const std::string& dir,
                                     const StudyOptions& base, StudyReport& report) {
  std::string key = plan.claims.seed_key;
  if (key.empty()) {
    std::vector<std::string> overrides = plan.overrides;
    overrides.push_back("controller.name=" + variant_controller(variants.front()));
    key = source->resolve(overrides).text("disturbance.type") + ".seed";
  }
  std::vector<StudyRunSpec> specs;
  std::vector<ControllerVariant> parsed;
  for (const auto& v : variants) parsed.push_back(parse_controller_variant(v));
  for (long seed = 1; seed <= plan.claims.seeds; ++seed)
    for (const auto& v : parsed) {
      StudyRunSpec spec;
      spec.label = "seed " + std::to_string(seed) + ": " + v.label;
      spec.parameters = {{key, std::to_string(seed)}, {"controller.name", v.controller}};
      // The claims read each run's metrics, never its time series: without them an adaptive or
      // anti-windup run costs about a fifth less CPU (no loads re-evaluated and formatted at the
      // 5001 samples) and the 90 runs of the paper's plan write 330 MB less.
      spec.overrides = {"controller.name=" + v.controller, key + "=" + std::to_string(seed), "output.timeseries=false"};
      spec.overrides.insert(spec.overrides.end(), v.overrides.begin(), v.overrides.end());
      spec.subdir = std::to_string(seed) + "/" + v.folder;
      specs.push_back(spec);
    }
  const std::string seas_dir = (fs::path(dir) / "seas").string();
  fs::create_directories(seas_dir);
  StudyOptions options = base;
  options.label = base.label + " seas";
  options.kind = "compare-seas";
  const StudyOutcome outcome = collect_study(listed_study_plan(source, plan.overrides, std::move(specs), seas_dir, options));
  std::string csv;
  {
    std::vector<std::string> header{"seed", "run"};
    for (const auto& c : metric_columns()) header.push_back(c);
    csv = csv_line(header);
  }
  for (std::size_t i = 0; i < outcome.results.size(); ++i) {
    std::vector<std::string> row{std::to_string(i / variants.size() + 1), variants[i % variants.size()]};
    for (const auto& c : metric_cells(outcome.results[i])) row.push_back(c);
    csv += csv_line(row);
  }
  write_file_atomically(seas_dir + "/runs.csv", csv);
  std::vector<ComparisonRuns> seas(static_cast<std::size_t>(plan.claims.seeds));
  for (std::size_t i = 0; i < outcome.results.size(); ++i) {
    seas[i / variants.size()].emplace_back(variants[i % variants.size()], outcome.results[i]);
    ++report.seas_runs;
    report.seas_failed += outcome.results[i].status != RunStatus::completed;
  }
  return seas;
}

void run_study(const PlannedStudy& plan, const ReproduceRequest& request, StudyReport& report) {
  report.plan = &plan;
  if (!fs::exists(plan.config)) {
    report.not_run_reason = "its config " + plan.config + " does not exist";
    return;
  }
  std::vector<std::string> available;
  for (const auto& c : plan.controllers) {
    if (ControllerRegistry::instance().find(variant_controller(c))) available.push_back(c);
    else report.missing_controllers.push_back(c);
  }
  if (available.empty()) {
    std::string names;
    for (const auto& c : report.missing_controllers) names += (names.empty() ? "" : ", ") + c;
    report.not_run_reason = "controller" + std::string(report.missing_controllers.size() > 1 ? "s " : " ") + names +
                            (report.missing_controllers.size() > 1 ? " are" : " is") + " not registered";
    return;
  }
  const std::string dir = (fs::path(request.out_dir) / plan.name).string();
  try {
    // The config is read once for the study; resolving it up front turns a bad config into a
    // reason, not a crash.
    const auto source = std::make_shared<const ScenarioSource>(plan.config);
    std::vector<std::string> overrides = plan.overrides;
    overrides.push_back("controller.name=" + variant_controller(available.front()));
    source->resolve(overrides);
    fs::create_directories(dir);
    StudyOptions options = request.options;
    options.label = "reproduce " + plan.name;
    if (plan.kind == "compare") {
      CompareRequest compare;
      compare.source = source;
      compare.overrides = plan.overrides;
      compare.controllers = available;
      compare.out_dir = dir;
      compare.options = options;
      const StudyPlan study = plan_compare(compare);
      CompareTables tables(study);
      run_planned_study(study, tables);
      report.outcome = tables.outcome();
      if (!plan.claims.empty()) {
        ComparisonRuns sea;
        for (std::size_t i = 0; i < report.outcome.runs.size(); ++i)
          sea.emplace_back(report.outcome.runs[i].label, report.outcome.results[i]);
        const std::vector<ComparisonRuns> seas =
            plan.claims.seeds > 0 ? run_seas(plan, source, available, dir, options, report) : std::vector<ComparisonRuns>{};
        report.reduction_claims = evaluate_reduction_claims(plan.claims, sea, seas);
        ClaimsHeader header;
        header.facts = {{"study", plan.name}, {"proposed", plan.claims.proposed}, {"config", plan.config_name}};
        header.numbers = {{"seas", static_cast<double>(plan.claims.seeds)}};
        const auto records = reduction_claim_records(report.reduction_claims);
        std::ostringstream json, md;
        write_claims_json(json, header, records);
        write_claims_markdown(md, "Comparative claims: " + plan.title, header, records);
        write_file_atomically(dir + "/reduction_claims.json", json.str());
        write_file_atomically(dir + "/reduction_claims.md", md.str());
      }
    } else {
      SweepRequest sweep;
      sweep.source = source;
      sweep.overrides = plan.overrides;
      sweep.controller = available.front();
      sweep.grids = {plan.grid};
      sweep.out_dir = dir;
      sweep.options = options;
      PlanWords words;
      words.grid = plan.grid_origin;
      const StudyPlan study = plan_sweep(sweep, words);
      report.axes = study.runs.axes();
      SweepTables tables(study);
      run_planned_study(study, tables, collect_into(report.outcome));
    }
    report.ran = true;
  } catch (const JournalMismatch&) {
    throw;  // --resume into the folder of another plan: refused, not a study that could not run
  } catch (const ConfigError& e) {
    report.not_run_reason = e.what();
  }
}

std::string figure_link(const StudyReport& s, const std::string& out_dir, const std::string& number,
                        const std::string& name) {
  const auto captions = figure_captions();
  const auto it = captions.find(name);
  std::string text = "- Fig. " + number + " (" + (it != captions.end() ? it->second : name) + "): ";
  const std::string rel = s.plan->name + "/figures/" + name;
  const fs::path png = fs::path(out_dir) / (rel + ".png");
  std::error_code ec;
  if (s.ran && fs::exists(png, ec) && fs::file_size(png, ec) > 0)
    return text + "[" + rel + ".png](" + rel + ".png), [svg](" + rel + ".svg)\n";
  if (!s.ran) return text + "not drawn (the study did not run)\n";
  return text + "not drawn (" + (s.figures_note.empty() ? "no data for it" : s.figures_note) + ")\n";
}

std::string paper_comparison_table(const StudyReport& s, const std::map<std::string, Vec3>& paper, bool itae) {
  std::vector<std::vector<std::string>> rows;
  // One row per run of the study (a controller, or a variant of one beside the paper's row of
  // that controller), then one per planned controller that did not run.
  std::vector<std::pair<std::string, const StudyRunResult*>> entries;
  for (std::size_t i = 0; i < s.outcome.runs.size(); ++i) entries.emplace_back(s.outcome.runs[i].label, &s.outcome.results[i]);
  for (const auto& controller : s.plan->controllers) {
    bool ran = false;
    for (const auto& [label, result] : entries) ran = ran || label == controller;
    if (!ran) entries.emplace_back(controller, nullptr);
  }
  for (const auto& [label, ours] : entries) {
    std::vector<std::string> row{variant_display_name(label)};
    const auto published = paper.find(variant_controller(label));
    for (int k = 0; k < 3; ++k) {
      const std::optional<double> p = published != paper.end() ? std::optional<double>(published->second[k]) : std::nullopt;
      row.push_back(fixed(p));
      if (!ours) {
        row.push_back(s.ran ? "not registered" : "not run");
        row.push_back("");
      } else if (ours->status != RunStatus::completed) {
        row.push_back("failed");
        row.push_back("");
      } else {
        const double v = itae ? ours->metrics.itae[k] : ours->metrics.iae[k];
        row.push_back(fixed(v));
        row.push_back(p ? relative_difference(v, *p) : "");
      }
    }
    rows.push_back(row);
  }
  const std::string name = itae ? "ITAE" : "IAE";
  const std::string unit_xy = itae ? "m s^2" : "m s", unit_psi = itae ? "rad s^2" : "rad s";
  std::vector<std::string> header{"Controller"};
  for (int k = 0; k < 3; ++k) {
    const std::string unit = k < 2 ? unit_xy : unit_psi;
    header.push_back(name + "_" + dof_labels[k] + " paper (" + unit + ")");
    header.push_back("ours");
    header.push_back("diff");
  }
  return markdown_table(header, rows);
}

std::string compare_section(const StudyReport& s) {
  std::string md;
  const auto& plan = *s.plan;
  double duration = 0.0;
  for (const auto& r : s.outcome.results)
    if (r.status == RunStatus::completed) duration = r.metrics.duration;
  if (!plan.paper_iae.empty()) {
    md += "Table " + (plan.iae_table.empty() ? std::string("?") : plan.iae_table) +
          ": IAE of each DOF (ours over " + fixed(duration, 1) + " s)\n\n";
    md += paper_comparison_table(s, plan.paper_iae, false) + "\n";
  }
  if (!plan.paper_itae.empty()) {
    md += "Table " + (plan.itae_table.empty() ? std::string("?") : plan.itae_table) +
          ": ITAE of each DOF (ours over " + fixed(duration, 1) +
          " s; the paper does not state its simulation length, and ITAE depends on it)\n\n";
    md += paper_comparison_table(s, plan.paper_itae, true) + "\n";
  }
  if (!s.reduction_claims.empty()) {
    md += "The paper's comparative claims (the text under Tables 4 and 5): the reduction of each metric by the proposed "
          "law against each baseline, 100 (1 - proposed / baseline), on this sea and over " +
          std::to_string(plan.claims.seeds) + " seas (waves.seed = 1.." + std::to_string(plan.claims.seeds) +
          ", the same controllers; " + std::to_string(s.seas_failed) + " of " + std::to_string(s.seas_runs) +
          " runs failed). A claim holds when the reduction reaches the claimed one: on one sea, the value itself; "
          "over the seas, the lower end of the 95% Student-t interval of the mean; it is violated when the whole "
          "interval lies below, inconclusive otherwise (" + plan.name + "/reduction_claims.md).\n\n";
    md += reduction_claims_markdown(s.reduction_claims, plan.claims.seeds) + "\n";
  }
  md += "All metrics of this study (" + plan.name + "/metrics.csv, " + plan.name + "/table.md):\n\n";
  md += compare_tables_markdown(s.outcome) + "\n";
  return md;
}

std::string sweep_section(const StudyReport& s) {
  const auto& plan = *s.plan;
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < s.outcome.runs.size(); ++i) {
    const auto& r = s.outcome.results[i];
    const auto& m = r.metrics;
    std::vector<std::string> row{i < plan.cases.size() ? plan.cases[i] : std::to_string(i + 1)};
    for (const auto& [key, value] : s.outcome.runs[i].parameters) row.push_back("`" + value + "`");
    if (r.status != RunStatus::completed) {
      row.push_back(fixed(m.predefined_time, 1));
      row.insert(row.end(), {"failed: " + r.reason, "", "", "", "", "", "yes"});
      rows.push_back(row);
      continue;
    }
    row.insert(row.end(), {fixed(m.predefined_time, 1), settling_cell(m, 0), settling_cell(m, 1), settling_cell(m, 2),
                           overall_settling_cell(m), within_T_cell(m),
                           fixed(m.iae[0]) + ", " + fixed(m.iae[1]) + ", " + fixed(m.iae[2]), "yes"});
    rows.push_back(row);
  }
  std::vector<std::string> header{"Case"};
  for (const auto& a : s.axes) header.push_back(a.key);
  header.insert(header.end(), {"T (s)", "t_x (s)", "t_y (s)", "t_psi (s)", "overall (s)", "ours within T",
                               "IAE x, y, psi (m s, m s, rad s)", "paper: within T"});
  Vec3 tolerance = Vec3::Zero();
  double hold = 0.0;
  for (const auto& r : s.outcome.results)
    if (r.status == RunStatus::completed) {
      tolerance = r.metrics.tolerance;
      hold = r.metrics.settling_hold;
    }
  return "Settling time: the last entry of |eta_e,i| into the band " + band_text(tolerance) +
         " (m, m, rad), located by rootfinding on every crossing, when the error stays inside to the end and the run "
         "goes on for at least " + format_real(hold) +
         " s after it; the paper states that every case converges within its T.\n\n" +
         markdown_table(header, rows) + "\n";
}

std::string report_text(const ReproduceOutcome& o, const ReproduceRequest& request, double wall_s,
                        const PlottingTool& tool) {
  std::ostringstream md;
  md << "# Reproduction of the paper's section 5\n\n";
  md << "usvtrack " << build::version << " (" << build::git_revision << "), plan `" << o.plan.path << "`. "
     << "Each study's folder holds its runs (as `usvtrack run` writes them), its metrics and its figures. "
     << "diff = (ours - paper) / paper.\n\n";
  if (!request.figures) md << "Figures: not drawn (--no-figures).\n\n";
  else if (!tool.available) md << "Figures: not drawn: " << tool.reason << ".\n\n";

  std::vector<std::vector<std::string>> summary;
  for (const auto& s : o.studies) {
    std::string status, note;
    if (!s.ran) {
      status = "not run";
      note = s.not_run_reason;
    } else {
      const std::size_t failed = count_failed(s.outcome.results);
      status = failed ? std::to_string(failed) + " of " + std::to_string(s.outcome.runs.size()) + " runs failed"
                      : "ran (" + std::to_string(s.outcome.runs.size()) + " runs)";
      if (!s.missing_controllers.empty()) {
        note = "not registered: ";
        for (std::size_t i = 0; i < s.missing_controllers.size(); ++i)
          note += (i ? ", " : "") + s.missing_controllers[i];
      }
    }
    summary.push_back({"[" + s.plan->title + "](#" + s.plan->name + ")", "`" + s.plan->config_name + "`", status, note});
  }
  md << "## Summary\n\n" << markdown_table({"Study", "Config", "Status", "Note"}, summary) << "\n";

  for (const auto& s : o.studies) {
    md << "<a id=\"" << s.plan->name << "\"></a>\n\n## " << s.plan->title << "\n\n";
    md << "Folder `" << s.plan->name << "/`, config `" << s.plan->config_name << "`";
    for (const auto& ov : s.plan->overrides) md << ", `" << ov << "`";
    md << ".\n\n";
    if (!s.ran) {
      md << "This study could not run: " << s.not_run_reason << ".\n\n";
    } else {
      if (!s.missing_controllers.empty()) {
        md << "Not registered in this build, so not run: ";
        for (std::size_t i = 0; i < s.missing_controllers.size(); ++i)
          md << (i ? ", " : "") << s.missing_controllers[i];
        md << ".\n\n";
      }
      for (std::size_t i = 0; i < s.outcome.results.size(); ++i)
        if (s.outcome.results[i].status != RunStatus::completed)
          md << "Run " << s.outcome.runs[i].label << " failed: " << s.outcome.results[i].reason << "\n\n";
      md << (s.plan->kind == "compare" ? compare_section(s) : sweep_section(s));
    }
    if (!s.plan->figures.empty()) {
      md << "Figures:\n\n";
      for (const auto& [number, name] : s.plan->figures) md << figure_link(s, request.out_dir, number, name);
      md << "\n";
    }
  }
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.1f", wall_s);
  md << "---\nWall-clock time of the whole reproduction: " << buffer << " s.\n";
  return md.str();
}

}  // namespace

std::string relative_difference(double ours, double paper) {
  if (paper == 0.0) return "";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%+.1f%%", 100.0 * (ours - paper) / paper);
  return buffer;
}

ReproduceOutcome run_reproduce(const ReproduceRequest& request) {
  const auto start = std::chrono::steady_clock::now();
  ReproduceOutcome o;
  o.plan = read_reproduce_plan(request.plan_path);
  o.studies.resize(o.plan.studies.size());
  const PlottingTool tool = request.figures ? find_plotting_tool(request.plot_script) : PlottingTool{};
  std::vector<StudyReport*> to_draw;
  for (std::size_t i = 0; i < o.plan.studies.size(); ++i) {
    auto& s = o.studies[i];
    run_study(o.plan.studies[i], request, s);
    if (!s.ran) {
      ++o.not_run;
      std::cerr << "usvtrack reproduce: study " << s.plan->name << " not run: " << s.not_run_reason << "\n";
      continue;
    }
    o.failed_runs += count_failed(s.outcome.results);
    if (!request.figures) s.figures_note = "--no-figures";
    else if (!tool.available) {
      s.figures_note = tool.reason;
      o.figure_failure = true;
      std::cerr << "usvtrack reproduce: figures of " << s.plan->name << " not drawn: " << tool.reason << "\n";
    } else {
      to_draw.push_back(&s);
    }
  }
  // Every study's figures in one run of the script (starting Python and importing matplotlib cost
  // about a third of drawing a study's figures), the studies drawn at once on --jobs cores.
  std::vector<std::string> folders;
  for (const StudyReport* s : to_draw) folders.push_back((fs::path(request.out_dir) / s->plan->name).string());
  const std::vector<PlotResult> plotted = plot_folders(tool, folders, (fs::path(request.out_dir) / "plot.log").string(),
                                                       resolve_jobs(request.options.jobs));
  for (std::size_t i = 0; i < to_draw.size(); ++i) {
    StudyReport& s = *to_draw[i];
    s.figures_drawn = plotted[i].ok;
    if (plotted[i].ok) continue;
    s.figures_note = plotted[i].message;
    o.figure_failure = true;
    std::cerr << "usvtrack reproduce: figures of " << s.plan->name << ": " << plotted[i].message << "\n";
  }
  // A signal while the last figures were drawn: REPORT.md waits for --resume.
  if (interrupt_requested() && !o.studies.empty()) {
    const auto& last = o.studies.back();
    const std::size_t n = last.outcome.runs.size();
    throw StudyInterrupted(interrupt_signal(), (fs::path(request.out_dir) / last.plan->name).string(), n, n);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  o.report = report_text(o, request, wall, tool);
  write_file_atomically(request.out_dir + "/REPORT.md", o.report);
  return o;
}

}  // namespace usv
