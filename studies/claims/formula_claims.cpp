#include "usvtrack/studies/claims/formula_claims.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/core/text.hpp"
#include "usvtrack/studies/setup/ini.hpp"
#include "usvtrack/studies/setup/scenario.hpp"

namespace usv {

namespace {

// The families of section 4's claim names (claims.hpp): a formula claim may not take them.
const char* const section4_families[] = {"theorem1", "theorem2", "theorem3", "lemma2",
                                         "lyapunov", "assumption2", "eq35"};

std::string family_of(const std::string& name) { return name.substr(0, name.find('.')); }

}  // namespace

std::vector<FormulaClaimSpec> controller_claims(const Scenario& scenario) {
  std::vector<FormulaClaimSpec> out;
  for (const auto& [name, formula] : scenario.controller().claims())
    out.push_back({name, formula, "controller '" + scenario.controller_name() + "'"});
  return out;
}

std::vector<FormulaClaimSpec> read_claims_file(const std::string& path) {
  const IniContents ini = read_ini_file(path, "claims file");
  std::vector<FormulaClaimSpec> out;
  for (const auto& [name, formula] : ini.values) out.push_back({name, formula, ini.origins.at(name)});
  auto line_of = [](const std::string& origin) { return std::strtol(origin.c_str() + origin.rfind(':') + 1, nullptr, 10); };
  std::stable_sort(out.begin(), out.end(),
                   [&](const FormulaClaimSpec& a, const FormulaClaimSpec& b) { return line_of(a.origin) < line_of(b.origin); });
  return out;
}

std::map<std::string, double> claim_parameters(const Scenario& scenario) {
  std::map<std::string, double> p;
  const ParameterReport report = scenario.controller().parameters();
  const char* axes[3] = {"x", "y", "psi"};
  for (const auto& r : report) {
    if (r.numbers.size() == 1) p[r.name] = r.numbers[0];
    if (r.numbers.size() == 3)
      for (int i = 0; i < 3; ++i) p[r.name + "_" + axes[i]] = r.numbers[i];
  }
  for (const auto& e : scenario.controller().time_events()) p[e.name] = e.time;
  if (const auto bound = scenario.settling_options().predefined_time) p["T"] = *bound;
  else if (auto it = p.find("predefined_time"); it != p.end()) p["T"] = it->second;
  const Vec3 tol = scenario.loop().options().convergence_tolerance;
  for (int i = 0; i < 3; ++i) p[std::string("tol_") + axes[i]] = tol[i];
  p["t0"] = scenario.span().t0;
  p["t_end"] = scenario.span().t_final;
  return p;
}

std::vector<CheckedFormulaClaim> check_formula_claims(const std::vector<FormulaClaimSpec>& specs,
                                                      const std::vector<std::string>& signals,
                                                      const std::map<std::string, double>& parameters) {
  std::vector<std::string> parameter_names;
  for (const auto& [name, _] : parameters) parameter_names.push_back(name);
  std::vector<CheckedFormulaClaim> out;
  std::map<std::string, std::string> seen;  // name -> origin
  for (const auto& spec : specs) {
    const std::string where = spec.origin + ": ";
    if (const auto [it, inserted] = seen.emplace(spec.name, spec.origin); !inserted)
      throw ConfigError(where + "claim '" + printable(spec.name) + "' is given twice (first by " + it->second +
                        "); allowed: one formula per name");
    for (const char* family : section4_families)
      if (family_of(spec.name) == family)
        throw ConfigError(where + "claim '" + printable(spec.name) + "': the names " + family +
                          ".* are the claims of section 4; allowed: a name of another family");
    if (trim(spec.formula).empty())
      throw ConfigError(where + "claim '" + printable(spec.name) + "' has no formula; allowed: NAME = FORMULA, "
                        "for example settled = always[T, t_end] abs(e_x) <= tol_x");
    try {
      CheckedFormulaClaim c{spec, parse_claim(spec.name, spec.formula)};
      check_claim_names(c.formula, signals, parameter_names);
      out.push_back(std::move(c));
    } catch (const ConfigError& e) {
      throw ConfigError(where + e.what());
    }
  }
  return out;
}

ClaimSignals claim_signals(const std::vector<SignalColumn>& columns, const std::vector<std::vector<double>>& values,
                           std::map<std::string, double> parameters) {
  ClaimSignals s;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (columns[c].name == "t") {
      s.t = values[c];
      continue;
    }
    if (s.signals.count(columns[c].name)) continue;  // the first column of a name
    s.signals[columns[c].name] = values[c];
    if (!columns[c].unit.empty()) s.units[columns[c].name] = columns[c].unit;
  }
  s.parameters = std::move(parameters);
  return s;
}

ClaimResult judge_formula_claim(const CheckedFormulaClaim& claim, const ClaimSignals& signals, bool completed) {
  ClaimResult c;
  c.name = claim.spec.name;
  c.statement = "a claim of " + claim.spec.origin + " in the claim language (docs/OUTPUTS.md, \"Claims as formulas\")";
  c.inequality = claim.formula.text();
  if (signals.t.empty()) {
    c.verdict = Verdict::not_reached;
    c.note = "the run has no sample";
    return c;
  }
  const Robustness r = claim_robustness(claim.formula, signals);
  // An infinite robustness (a window without a sample) has no margin: claims.json never carries one.
  const double finite = std::isfinite(r.value) ? r.value : std::numeric_limits<double>::quiet_NaN();
  c.measured = {{"robustness", finite}};
  c.bound = {{"robustness", 0.0}};
  c.margin = finite;
  c.margin_unit = r.unit;
  c.time = r.time;
  c.tolerance = "none: sample-based robustness on the output grid";
  if (r.value == std::numeric_limits<double>::infinity()) {
    c.verdict = Verdict::holds_vacuously;
    c.note = "no sample fell in a window the claim depends on";
  } else if (r.value >= 0.0) {
    c.verdict = completed ? Verdict::holds : Verdict::not_reached;
    c.note = completed ? "robustness: how far the run is from violating the claim"
                       : "held up to where the run ended, which is before the end it speaks of";
  } else {
    c.verdict = Verdict::violated;
    c.note = "robustness: how far the run is from satisfying the claim" +
             std::string(r.time ? " (the worst sample at t = " + format_real(*r.time) + " s)" : "");
  }
  return c;
}

}  // namespace usv
