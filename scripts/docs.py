#!/usr/bin/env python3
"""The numbers of docs/REPRODUCTION.md and docs/ROBUSTNESS.md and the field table of docs/OUTPUTS.md, from the tool.

usage: scripts/docs.py [--build DIR] [--check] [--keep DIR]

Runs the built usvtrack (DIR/usvtrack, default build/) on the scenarios the pages quote and
rewrites every block between a line '<!-- generated: NAME -->' and the next line
'<!-- end generated -->' with what the current build computes. With --check nothing is written:
the script exits with status 1 and names each block that differs from the committed page, and
each output column the tool writes that docs/OUTPUTS.md does not name. A test runs it with
--check, so a page that quotes numbers the tool no longer gives fails the suite.
--keep DIR keeps the runs it made (otherwise a temporary folder is removed). Without --check it also
draws the robustness study's figures into docs/figures/robustness/ (the check compares its tables only).
"""
import argparse
import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CONFIGS = os.path.join(ROOT, "configs")
DOFS = ["x", "y", "psi"]


class Tool:
    def __init__(self, build, work):
        self.exe = os.path.join(build, "usvtrack")
        self.work = work
        self.count = 0

    def __call__(self, *args, may_fail=False):
        result = subprocess.run([self.exe] + list(args), cwd=ROOT, capture_output=True, text=True)
        if result.returncode not in ((0, 1, 3) if may_fail else (0, 3)):
            raise SystemExit("docs.py: usvtrack %s failed (%d):\n%s%s" % (" ".join(args), result.returncode,
                                                                          result.stdout, result.stderr))
        return result.stdout

    def folder(self, name):
        self.count += 1
        return os.path.join(self.work, "%02d-%s" % (self.count, name))

    def run(self, name, config, *sets, controller=None):
        out = self.folder(name)
        args = ["run", "--config", os.path.join(CONFIGS, config), "--out", out]
        if controller:
            args += ["--controller", controller]
        for s in sets:
            args += ["--set", s]
        self(*args, may_fail=True)  # a failed run is a result: its summary says why
        with open(os.path.join(out, "summary.json")) as f:
            return json.load(f), out

    def verify(self, name, config, *sets, controller=None):
        out = self.folder(name)
        args = ["verify", "--config", os.path.join(CONFIGS, config), "--no-figures", "--out", out]
        if controller:
            args += ["--controller", controller]
        for s in sets:
            args += ["--set", s]
        self(*args)
        with open(os.path.join(out, "claims.json")) as f:
            return json.load(f)


def table(header, rows):
    def cell(c):
        return str(c).replace("|", "\\|")
    lines = ["| " + " | ".join(cell(h) for h in header) + " |", "|" + "|".join(["---"] * len(header)) + "|"]
    lines += ["| " + " | ".join(cell(c) for c in r) + " |" for r in rows]
    return "\n".join(lines) + "\n"


def f4(v):
    return "-" if v is None else "%.4f" % v


def g4(v):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    return "%.4g" % v


def pct(ours, paper):
    return "%+.1f%%" % (100.0 * (ours - paper) / paper)


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


def read_plan():
    """The paper's numbers from configs/reproduce.ini: {(section, key): value}."""
    values, section = {}, ""
    with open(os.path.join(CONFIGS, "reproduce.ini")) as f:
        for line in f:
            line = re.sub(r"(^|\s)[#;].*$", "", line).strip()
            if not line:
                continue
            if line.startswith("["):
                section = line.strip("[]")
            elif "=" in line:
                k, v = line.split("=", 1)
                values[(section, k.strip())] = v.strip()
    return values


def paper_row(plan, section, metric, controller):
    text = plan.get((section, "paper.%s.%s" % (metric, controller)))
    return [float(x) for x in text.split(",")] if text else None


def claim(claims, name):
    for c in claims["claims"]:
        if c["name"] == name:
            return c
    raise SystemExit("docs.py: no claim " + name)


# --- the blocks ---------------------------------------------------------------------------------

def block_eq41(tool):
    rows = []
    for T in ("3", "1"):
        s, _ = tool.run("eq41-T%s" % T, "paper-5.1.ini", "pt-ntsmc.predefined_time=" + T, "simulation.duration=0.01",
                        "output.timeseries=false", controller="pt-ntsmc")
        p = s["controller_parameters"]
        printed_a = "2.8718, 3.1099, 1.8146" if T == "3" else "(not printed)"
        printed_chi = "-0.0799, 0.0904, -0.0248" if T == "3" else "(not printed)"
        rows.append(["%s s" % T, ", ".join("%.5g" % v for v in p["a"]), printed_a,
                     ", ".join("%+.4f" % v for v in p["chi"]), printed_chi])
    return table(["T = T_c", "a (ours)", "a (paper, printed)", "chi (ours)", "chi (paper, printed)"], rows)


def block_table_2_3(reproduce, plan):
    runs = {r["run"]: r for r in read_csv(os.path.join(reproduce, "section-5-1", "metrics.csv"))}
    rows = []
    names = {"pt-ntsmc": "PT-NTSMC", "ai-ftsmc": "AI-FTSMC", "ftsmc": "FTSMC"}
    for c in ("pt-ntsmc", "ai-ftsmc", "ftsmc"):
        iae_p, itae_p = paper_row(plan, "section-5-1", "iae", c), paper_row(plan, "section-5-1", "itae", c)
        ours = [number(runs[c]["iae_" + d]) for d in DOFS] + [number(runs[c]["itae_" + d]) for d in DOFS]
        paper = iae_p + itae_p
        rows.append([names[c] + ", paper"] + ["%.4f" % v for v in paper])
        rows.append([names[c] + ", ours"] + ["%.4f" % v for v in ours])
        rows.append(["difference"] + [pct(o, p) for o, p in zip(ours, paper)])
    return table(["controller", "IAE_x (m s)", "IAE_y (m s)", "IAE_psi (rad s)", "ITAE_x (m s^2)", "ITAE_y (m s^2)",
                  "ITAE_psi (rad s^2)"], rows)


def iae_of(summary):
    return summary["metrics"]["iae"]


def block_ftsmc_readings(tool, plan):
    paper = paper_row(plan, "section-5-1", "iae", "ftsmc")
    k = 1.1433  # the ratio of the paper's FTSMC row to its AI-FTSMC row
    alpha1 = 0.9
    alpha2 = 2 * alpha1 / (alpha1 + 1)
    readings = [
        ("the stated parameters", []),
        ("beta = 0 (no switching term)", ["ftsmc.beta=0"]),
        ("beta = 5", ["ftsmc.beta=5"]),
        ("sign switching, as printed in (58), CVODE BDF", ["ftsmc.switching=sign"]),
        ("sign switching, as printed in (58), RK4 at 1 ms", ["ftsmc.switching=sign", "solver.method=rk4",
                                                            "solver.step=0.001"]),
        ("mu = 0.5", ["ftsmc.mu=0.5"]),
        ("alpha1 = 0.999 (nearly linear manifold)", ["ftsmc.alpha1=0.999"]),
        ("xi2 = 12 * 8/7", ["ftsmc.xi2=12*8/7"]),
        ("xi1 = 20.8 / k", ["ftsmc.xi1=20.8/%g" % k]),
        ("manifold (57) slowed by k: xi1 / k^2, xi2 / k^(2 - alpha2)",
         ["ftsmc.xi1=%.8g" % (20.8 / k ** 2), "ftsmc.xi2=%.8g" % (12.0 / k ** (2 - alpha2))]),
        ("the same with beta = 0",
         ["ftsmc.xi1=%.8g" % (20.8 / k ** 2), "ftsmc.xi2=%.8g" % (12.0 / k ** (2 - alpha2)), "ftsmc.beta=0"]),
    ]
    rows = []
    for label, sets in readings:
        s, _ = tool.run("ftsmc", "paper-5.1.ini", "output.timeseries=false", *sets, controller="ftsmc")
        if s["status"] != "completed":
            reason = re.sub(r"\d+\.\d+", lambda m: "%.4g" % float(m.group(0)), s.get("failure_reason", "").split(":")[0])
            rows.append([label, "`" + " ".join(sets) + "`", "failed: " + reason, "", ""])
            continue
        iae = iae_of(s)
        rows.append([label, "`" + " ".join(sets) + "`" if sets else "-", ", ".join("%.4f" % v for v in iae),
                     ", ".join(pct(o, p) for o, p in zip(iae, paper)),
                     ", ".join("%.4f" % v for v in s["metrics"]["itae"])])
    return table(["reading", "overrides", "IAE x, y, psi", "against the paper's row", "ITAE x, y, psi (50 s)"], rows)


def block_literal(tool):
    rows = []
    for c, name in (("ftsmc", "FTSMC"), ("ai-ftsmc", "AI-FTSMC")):
        for config, where in (("paper-5.1.ini", "5.1"), ("paper-5.2.ini", "5.2, with saturation")):
            s, _ = tool.run("literal", config, "output.timeseries=false", "%s.form=literal" % c, controller=c)
            rows.append([name, where, ", ".join("%.4g" % v for v in iae_of(s)),
                         "yes" if s["metrics"]["converged"] else "no"])
    return table(["controller (form = literal)", "section", "IAE x, y, psi", "settled"], rows)


def block_h_sensitivity(tool):
    rows = []
    for h in ("0.001", "0.01", "0.1"):
        s, _ = tool.run("h", "paper-5.1.ini", "output.timeseries=false", "pt-ntsmc.boundary_layer=" + h,
                        controller="pt-ntsmc")
        rows.append(["h = " + h, ", ".join("%.4f" % v for v in iae_of(s))])
    return table(["boundary layer", "PT-NTSMC IAE x, y, psi"], rows)


def block_itae_length(tool):
    rows = []
    for d in ("10", "20", "50"):
        s, _ = tool.run("itae", "paper-5.1.ini", "output.timeseries=false", "simulation.duration=" + d,
                        controller="pt-ntsmc")
        rows.append(["%s s" % d] + ["%.4f" % v for v in s["metrics"]["itae"]])
    return table(["length", "ITAE_x", "ITAE_y", "ITAE_psi"], rows)


def block_accuracy(tool):
    rows = []
    for rtol, atol in (("1e-6", "1e-8"), ("1e-7", "1e-9"), ("1e-10", "1e-12")):
        s, _ = tool.run("accuracy", "paper-5.1.ini", "output.timeseries=false", "solver.rtol=" + rtol,
                        "solver.atol=" + atol, controller="pt-ntsmc")
        rows.append([rtol + " / " + atol, ", ".join("%.7g" % v for v in iae_of(s)), str(s["solver"]["steps"])])
    return table(["rtol / atol", "IAE x, y, psi", "steps"], rows)


def block_case1(reproduce):
    r = read_csv(os.path.join(reproduce, "section-5-1", "metrics.csv"))[0]
    rows = [[d, f4(number(r["convergence_time_" + d])), r["tolerance_crossings_" + d],
             f4(number(r["first_entry_time_" + d])), g4(number(r["sup_abs_error_after_T_" + d]))] for d in DOFS]
    return ("Settling hold %s s over a %s s run; T = %s s.\n\n" % (g4(number(r["settling_hold"])), g4(number(r["duration"])),
                                                                 g4(number(r["predefined_time"]))) +
            table(["DOF", "t_s (s)", "crossings", "first entry (s)", "sup |eta_e| after T"], rows))


def block_cases(reproduce):
    out = ""
    for study, label in (("cases-1-5", "Cases 1-5 (T = 1 s)"), ("cases-1-6-9", "Cases 1, 6-9 (eta0 = [-1, -2, -pi/6])")):
        runs = read_csv(os.path.join(reproduce, study, "runs.csv"))
        cases = ["1", "2", "3", "4", "5"] if study == "cases-1-5" else ["1", "6", "7", "8", "9"]
        rows = []
        for case, r in zip(cases, runs):
            eta = ", ".join("%.4g" % number(r["initial.eta." + d]) for d in DOFS) if "initial.eta.x" in r else \
                "-1, -2, -0.5236"
            within = {"1": "yes", "0": "no", "": "cannot tell"}[r["converged_within_T"]]
            rows.append([case, eta, g4(number(r["predefined_time"])),
                         " / ".join(f4(number(r["convergence_time_" + d])) for d in DOFS),
                         f4(number(r["convergence_time_overall"])), within])
        out += label + ":\n\n" + table(["case", "eta0", "T (s)", "t_s x / y / psi (s)", "overall (s)", "within T"], rows)
        out += "\n"
        if study == "cases-1-6-9":
            ratio = max(number(r["convergence_time_overall"]) / number(r["predefined_time"]) for r in runs)
            out += "Largest settling time over T: %.3f.\n" % ratio
    return out


def block_waves(tool):
    def variance(seed):
        text = tool("waves", "--config", os.path.join(CONFIGS, "paper-5.2.ini"), "--seed", str(seed), "--export",
                    os.path.join(tool.work, "sea.csv"))
        return float(re.search(r"\(([0-9.eE+-]+) of Hs\^2/16\)", text).group(1))
    seeds = [variance(s) for s in range(1, 201)]
    mean = sum(seeds) / len(seeds)
    return ("Realized variance over Hs^2/16: seed 1 %.3f, seed 7 %.3f; over seeds 1-200 from %.3f to %.3f, mean %.4f.\n"
            % (seeds[0], seeds[6], min(seeds), max(seeds), mean))


def block_wave_loads(tool):
    s, out = tool.run("wave-loads", "paper-5.2.ini", controller="pt-ntsmc")
    rows = read_csv(os.path.join(out, "timeseries.csv"))
    peak = lambda col: max(abs(float(r[col])) for r in rows)  # noqa: E731
    return table(["load", "X (N)", "Y (N)", "N (N m)"],
                 [["total, peak"] + ["%.3g" % peak("d_" + a) for a in "XYN"],
                  ["drift part, peak"] + ["%.3g" % peak("dist_drift_" + a) for a in "XYN"]])


def block_tables_4_5(reproduce, plan):
    runs = read_csv(os.path.join(reproduce, "section-5-2", "metrics.csv"))
    rows = []
    for r in runs:
        label = r["run"]
        base = label.split("[")[0]
        name = {"adaptive-pt-ntsmc": "Adaptive PT-NTSMC", "ai-ftsmc": "AI-FTSMC", "ftsmc": "FTSMC"}[base]
        variant = label[len(base):].replace(",", ", ")
        iae_p, itae_p = paper_row(plan, "section-5-2", "iae", base), paper_row(plan, "section-5-2", "itae", base)
        if label == base:
            rows.append([name + ", paper"] + ["%.4f" % v for v in iae_p + itae_p])
        ours = [number(r["iae_" + d]) for d in DOFS] + [number(r["itae_" + d]) for d in DOFS]
        rows.append([name + " " + variant + ", ours" if variant else name + ", ours"] +
                    ["%.4g" % v if v >= 10 else "%.4f" % v for v in ours])
    return table(["controller", "IAE_x (m s)", "IAE_y (m s)", "IAE_psi (rad s)", "ITAE_x (m s^2)", "ITAE_y (m s^2)",
                  "ITAE_psi (rad s^2)"], rows)


def block_windup(reproduce):
    runs = {r["run"]: r for r in read_csv(os.path.join(reproduce, "section-5-2", "metrics.csv"))}
    rows = []
    for label, r in runs.items():
        rows.append([label.replace(",", ", "), "%.4g" % number(r["peak_tau_commanded_X"]),
                     " / ".join("%.0f%%" % (100 * number(r["saturated_fraction_" + a])) for a in "XYN"),
                     " / ".join(g4(number(r["sup_abs_error_after_T_" + d])) for d in DOFS)])
    return table(["run", "peak commanded surge (N)", "time saturated X / Y / N", "sup |eta_e| after T x / y / psi"], rows)


def block_no_saturation(tool):
    rows = []
    for c, name in (("ftsmc", "FTSMC"), ("ai-ftsmc", "AI-FTSMC")):
        s, _ = tool.run("nosat", "paper-5.2.ini", "output.timeseries=false", "saturation.enabled=false", controller=c)
        rows.append([name, ", ".join("%.3f" % v for v in iae_of(s))])
    return table(["baseline, paper-5.2 without saturation", "IAE x, y, psi"], rows)


def block_comparative_claims(reproduce):
    with open(os.path.join(reproduce, "REPORT.md")) as f:
        report = f.read()
    start = report.index("| against AI-FTSMC")
    end = report.index("All metrics of this study (section-5-2")
    return report[start:end].rstrip() + "\n"


def block_mc20(tool):
    out = tool.folder("mc20")
    tool("montecarlo", "--config", os.path.join(CONFIGS, "paper-5.2.ini"), "--seeds", "20", "--no-figures", "--quiet",
         "--out", out)
    rows = []
    stats = {r["metric"]: r for r in read_csv(os.path.join(out, "statistics.csv"))}
    for d in DOFS + ["overall"]:
        r = stats["settling_time_" + d]
        settled = "%s of %s [%.0f%%, %.0f%%]" % (r["n"], r["runs"], 100 * float(r["fraction_low"]),
                                                 100 * float(r["fraction_high"]))
        rows.append([d, settled, f4(number(r["mean"])), f4(number(r["km_median"]))])
    for m in ("iae_x", "iae_y", "iae_psi", "sup_abs_error_after_T_psi"):
        r = stats[m]
        rows.append([m, "mean %s [%s, %s]" % (g4(number(r["mean"])), g4(number(r["mean_low"])), g4(number(r["mean_high"]))),
                     "median " + g4(number(r["median"])), "max " + g4(number(r["max"]))])
    return table(["DOF or metric", "settled [95% Wilson] / mean [95% BCa bootstrap]", "t_s mean of the settled runs (s)",
                  "Kaplan-Meier median (s)"], rows)


def claims_table(claims, names):
    rows = []
    for name in names:
        c = claim(claims, name)
        measured = ", ".join("%s = %s" % (k, g4(v)) for k, v in c["measured"].items() if v is not None)
        rows.append(["`%s`" % name, c["verdict"], g4(c["margin"]) if c["margin"] is not None else "-",
                     g4(c["time"]) if c["time"] is not None else "-", measured])
    return table(["claim", "verdict", "margin", "at t (s)", "measured"], rows)


def block_claims_51(tool):
    claims = tool.verify("claims-5-1", "paper-5.1.ini", controller="pt-ntsmc")
    names = [c["name"] for c in claims["claims"]]
    return claims_table(claims, names)


def block_claims_cases(tool, reproduce):
    cases = [("1", "-1,-2,-pi/6", "1"), ("2", "-0.5,-6,pi/6", "1"), ("3", "1,-2.5,-2*pi/3", "1"),
             ("4", "-1.5,-5,pi/3", "1"), ("5", "1.5,-5.5,pi/4", "1"), ("6", "-1,-2,-pi/6", "2"),
             ("7", "-1,-2,-pi/6", "3"), ("8", "-1,-2,-pi/6", "4"), ("9", "-1,-2,-pi/6", "5")]
    watched = ["theorem1.sliding_mode", "lyapunov.V1_nonincreasing", "assumption2.disturbance_bound",
               "eq35.switching_dominates", "theorem2.eta_e_settling.x", "lemma2.V2.psi"]
    rows = []
    for case, eta, T in cases:
        claims = tool.verify("claims-case", "paper-5.1.ini", "initial.eta=" + eta, "pt-ntsmc.predefined_time=" + T,
                             controller="pt-ntsmc")
        l_req = claim(claims, "assumption2.disturbance_bound")["measured"]["l_required"]
        rows.append([case] + [claim(claims, n)["verdict"] for n in watched] + [g4(l_req)])
    out = table(["case"] + ["`%s`" % n for n in watched] + ["l needed"], rows)
    for study in ("cases-1-5", "cases-1-6-9"):
        folder = tool.folder("sweep-claims")
        tool("verify", "--sweep", os.path.join(reproduce, study), "--out", folder)
        with open(os.path.join(folder, "claims.json")) as f:
            c = json.load(f)["claims"][0]
        out += "\n`usvtrack verify --sweep` on %s: `%s` %s (latest settling %s s, largest settling time over T %s).\n" % (
            study, c["name"], c["verdict"], g4(c["measured"]["latest_convergence_time"]),
            g4(c["measured"]["largest_convergence_time_over_T"]))
    return out


def block_claims_52(tool):
    claims = tool.verify("claims-5-2", "paper-5.2.ini", controller="adaptive-pt-ntsmc")
    names = [c["name"] for c in claims["claims"]]
    return ("l estimated from the run: %s.\n\n" % g4(claims["l_estimated_from_run"]) + claims_table(claims, names))


# --- the robustness study (docs/ROBUSTNESS.md) ---------------------------------------------------

# The study of docs/ROBUSTNESS.md, scaled to run in seconds: a Saltelli design of ROBUSTNESS_BASE_POINTS
# base points over the six drawn keys (N (k + 2) members), both controllers on every member, a short span.
ROBUSTNESS_BASE_POINTS = 4
ROBUSTNESS_DURATION = 10
ROBUSTNESS_VARY = ["initial.eta.x ~ uniform(-3, 1)", "initial.eta.psi ~ uniform(-1, 0.5)",
                   "waves.significant_height ~ uniform(0.01, 0.04)", "waves.main_direction ~ uniform(0, 360)",
                   "waves.seed ~ integer(1, 1000000)", "vessel.uncertainty_scale ~ uniform(0, 0.3)"]
ROBUSTNESS_CONTROLLERS = "adaptive-pt-ntsmc,ai-ftsmc[anti_windup=conditional]"
ROBUSTNESS_CLAIM = "adaptive-pt-ntsmc reduces iae_x by at least 10% against ai-ftsmc[anti_windup=conditional]"
ROBUSTNESS_FIGURES = ["ensemble_iae", "ensemble_settling_ecdf", "ensemble_iae_vs_draws",
                      "paired_adaptive_pt_ntsmc_vs_ai_ftsmc_anti_windup_conditional", "sensitivity"]


def robustness_arguments():
    args = ["ensemble", "--config", "configs/paper-5.2.ini", "--members", str(ROBUSTNESS_BASE_POINTS), "--design",
            "saltelli", "--seed", "1", "--set", "simulation.duration=%d" % ROBUSTNESS_DURATION, "--set",
            "output.timeseries=false"]
    for v in ROBUSTNESS_VARY:
        args += ["--vary", v]
    return args + ["--controllers", ROBUSTNESS_CONTROLLERS, "--claim", ROBUSTNESS_CLAIM]


class Robustness:
    """The study, run once for all the page's blocks; with figures (docs.py without --check) its figures
    are copied to docs/figures/robustness/ (the check compares the tables, not the pictures)."""

    def __init__(self, tool, figures):
        self.tool, self.figures, self.folder = tool, figures, None

    def __call__(self):
        if self.folder is None:
            self.folder = self.tool.folder("robustness")
            self.tool(*robustness_arguments(), *([] if self.figures else ["--no-figures"]), "--quiet", "--out",
                      self.folder)
            if self.figures:
                target = os.path.join(ROOT, "docs", "figures", "robustness")
                os.makedirs(target, exist_ok=True)
                for name in ROBUSTNESS_FIGURES:
                    shutil.copyfile(os.path.join(self.folder, "figures", name + ".png"),
                                    os.path.join(target, name + ".png"))
        return self.folder


def block_robustness_command(study):
    quoted = []
    for a in robustness_arguments():
        quoted.append("'%s'" % a if re.search(r"[\s\[\]~()%,]", a) else a)
    lines, line = [], "build/usvtrack"
    for a in quoted + ["--out", "results/robustness"]:
        if len(line) + len(a) + 1 > 110 or a.startswith("--") and len(line) > 60:
            lines.append(line + " \\")
            line = "    " + a
        else:
            line += " " + a
    lines.append(line)
    folder = study()
    with open(os.path.join(folder, "study.json")) as f:
        runs = len(json.load(f)["runs"])
    members = ROBUSTNESS_BASE_POINTS * (len(ROBUSTNESS_VARY) + 2)
    return ("```sh\n" + "\n".join(lines) + "\n```\n\n%d base points of %d drawn keys: %d members, %d runs of %d s "
            "simulated each (both controllers on every member).\n" % (ROBUSTNESS_BASE_POINTS, len(ROBUSTNESS_VARY),
                                                                      members, runs, ROBUSTNESS_DURATION))


def block_robustness_comparison(study):
    rows = []
    for r in read_csv(os.path.join(study(), "comparison.csv")):
        if r["metric"] not in ("iae_x", "iae_y", "iae_psi", "itae_x", "itae_y", "itae_psi", "control_energy_X",
                               "control_energy_Y", "control_energy_N", "convergence_time_x", "convergence_time_y"):
            continue
        rows.append([r["metric"], r["pairs"], g4(number(r["mean_a"])), g4(number(r["mean_b"])),
                     "%s [%s, %s]" % (g4(number(r["reduction_mean"])), g4(number(r["reduction_low"])),
                                      g4(number(r["reduction_high"]))),
                     "%s of %s: %.0f%% [%.0f%%, %.0f%%]" % (r["wins"], r["pairs"], 100 * number(r["win_rate"]),
                                                           100 * number(r["win_low"]), 100 * number(r["win_high"]))])
    return table(["metric", "pairs", "mean, adaptive PT-NTSMC", "mean, AI-FTSMC (conditional)",
                  "reduction 100 (1 - A/B), % [95%]", "A lower [95% Wilson]"], rows)


def block_robustness_claims(study):
    rows = [[r["claim"], r["pairs"], "%s [%s, %s]" % (g4(number(r["reduction_mean"])), g4(number(r["reduction_low"])),
                                                        g4(number(r["reduction_high"]))), r["verdict"]]
            for r in read_csv(os.path.join(study(), "claims.csv"))]
    return table(["claim", "pairs", "mean reduction, % [95%]", "verdict"], rows)


def block_robustness_sensitivity(study):
    rows = []
    for r in read_csv(os.path.join(study(), "sensitivity.csv")):
        if r["metric"] not in ("iae_x", "iae_y", "iae_psi"):
            continue
        rows.append([r["variant"], r["metric"], r["key"],
                     "%s [%s, %s]" % (f2(r["first"]), f2(r["first_low"]), f2(r["first_high"])),
                     "%s [%s, %s]" % (f2(r["total"]), f2(r["total_low"]), f2(r["total_high"]))])
    return table(["controller", "metric", "drawn key", "first-order S_i [95%]", "total ST_i [95%]"], rows)


def f2(text):
    v = number(text)
    return "-" if v is None else "%.2f" % v


def block_robustness_figures(study):
    study()
    return "".join("![%s](figures/robustness/%s.png)\n\n" % (name, name) for name in ROBUSTNESS_FIGURES)


def block_result_fields(tool):
    return tool("fields")


# --- the pages ----------------------------------------------------------------------------------

BLOCK = re.compile(r"(<!-- generated: ([a-z0-9-]+) -->\n)(.*?)(<!-- end generated -->)", re.S)


def fill(path, blocks):
    with open(path) as f:
        text = f.read()
    names = [m.group(2) for m in BLOCK.finditer(text)]
    unknown = [n for n in names if n not in blocks]
    if unknown:
        raise SystemExit("docs.py: %s names blocks this script does not make: %s" % (path, ", ".join(unknown)))
    missing = [n for n in blocks if n not in names]
    if missing:
        raise SystemExit("docs.py: %s lacks the blocks %s" % (path, ", ".join(missing)))
    new = BLOCK.sub(lambda m: m.group(1) + blocks[m.group(2)]() + m.group(4), text)
    return text, new


def documented_columns(outputs_md, tool, reproduce):
    """Every column and field the tool writes, not named in docs/OUTPUTS.md."""
    with open(outputs_md) as f:
        page = f.read()
    named = set(re.findall(r"`([^`]+)`", page))
    missing = []

    def need(what, names):
        for n in names:
            if what == "runs.csv" and "." in n:
                continue  # a grid key: a config key, documented by `usvtrack keys`
            if n not in named:
                missing.append("%s: %s" % (what, n))

    folder = tool.folder("outputs")
    tool("compare", "--config", os.path.join(CONFIGS, "paper-5.2.ini"), "--controllers",
         "adaptive-pt-ntsmc,pt-ntsmc,ftsmc,ai-ftsmc", "--set", "simulation.duration=1", "--set", "output.errors=true",
         "--no-figures", "--quiet", "--out", folder)
    for c in ("adaptive-pt-ntsmc", "pt-ntsmc", "ftsmc", "ai-ftsmc"):
        with open(os.path.join(folder, c, "timeseries.csv")) as f:
            need("timeseries.csv", next(csv.reader(f)))
        with open(os.path.join(folder, c, "errors.csv")) as f:
            need("errors.csv", next(csv.reader(f)))
        with open(os.path.join(folder, c, "summary.json")) as f:
            s = json.load(f)
        need("summary.json", s.keys())
        for part in ("final_state", "solver", "timing", "host", "disturbance_diagnostics", "actuator"):
            need("summary.json " + part, s[part].keys())
    with open(os.path.join(folder, "metrics.csv")) as f:
        need("metrics.csv", next(csv.reader(f)))
    mc = tool.folder("outputs-mc")
    tool("montecarlo", "--config", os.path.join(CONFIGS, "paper-5.2.ini"), "--seeds", "2", "--set",
         "simulation.duration=0.5", "--no-figures", "--quiet", "--out", mc)
    for name in ("runs.csv", "statistics.csv", "envelope.csv", "timings.csv"):
        with open(os.path.join(mc, name)) as f:
            need(name, next(csv.reader(f)))
    with open(os.path.join(mc, "study.json")) as f:
        study = json.load(f)
    need("study.json", study.keys())
    need("study.json runs", study["runs"][0].keys())
    ensemble = tool.folder("outputs-ensemble")
    tool("ensemble", "--config", os.path.join(CONFIGS, "paper-5.2.ini"), "--members", "2", "--vary",
         "waves.seed ~ sequence(1)", "--controllers", "pt-ntsmc,ftsmc", "--claim", "pt-ntsmc reduces iae_x by at least 1%",
         "--set", "simulation.duration=0.5", "--no-figures", "--quiet", "--out", ensemble)
    for name in ("runs.csv", "statistics.csv", "comparison.csv", "claims.csv"):
        with open(os.path.join(ensemble, name)) as f:
            need("ensemble " + name if name != "runs.csv" else name, next(csv.reader(f)))
    saltelli = tool.folder("outputs-saltelli")
    tool("ensemble", "--config", os.path.join(CONFIGS, "paper-5.2.ini"), "--members", "2", "--design", "saltelli",
         "--vary", "initial.eta.x ~ uniform(-3, 3)", "--set", "simulation.duration=0.2", "--no-figures", "--quiet",
         "--out", saltelli)
    with open(os.path.join(saltelli, "sensitivity.csv")) as f:
        need("ensemble sensitivity.csv", next(csv.reader(f)))
    claims = tool.verify("outputs-claims", "paper-5.2.ini", "simulation.duration=1", controller="adaptive-pt-ntsmc")
    need("claims.json", [k for k in claims.keys() if not k.startswith("controller.")])
    need("claims.json claims", claims["claims"][0].keys())
    need("claims.json verdict_counts", claims["verdict_counts"].keys())
    return missing


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument("--check", action="store_true")
    parser.add_argument("--keep")
    args = parser.parse_args(argv)
    work = args.keep or tempfile.mkdtemp(prefix="usvtrack-docs-")
    os.makedirs(work, exist_ok=True)
    try:
        tool = Tool(os.path.abspath(args.build), work)
        plan = read_plan()
        robustness = Robustness(tool, figures=not args.check)
        reproduce = os.path.join(work, "reproduce")
        tool("reproduce", "--no-figures", "--quiet", "--force", "--out", reproduce)
        pages = {
            os.path.join(ROOT, "docs", "REPRODUCTION.md"): {
                "eq41": lambda: block_eq41(tool),
                "table-2-3": lambda: block_table_2_3(reproduce, plan),
                "ftsmc-readings": lambda: block_ftsmc_readings(tool, plan),
                "literal": lambda: block_literal(tool),
                "h-sensitivity": lambda: block_h_sensitivity(tool),
                "itae-length": lambda: block_itae_length(tool),
                "accuracy": lambda: block_accuracy(tool),
                "case1": lambda: block_case1(reproduce),
                "cases": lambda: block_cases(reproduce),
                "waves": lambda: block_waves(tool),
                "wave-loads": lambda: block_wave_loads(tool),
                "tables-4-5": lambda: block_tables_4_5(reproduce, plan),
                "windup": lambda: block_windup(reproduce),
                "no-saturation": lambda: block_no_saturation(tool),
                "comparative-claims": lambda: block_comparative_claims(reproduce),
                "mc20": lambda: block_mc20(tool),
                "claims-5-1": lambda: block_claims_51(tool),
                "claims-cases": lambda: block_claims_cases(tool, reproduce),
                "claims-5-2": lambda: block_claims_52(tool),
            },
            os.path.join(ROOT, "docs", "OUTPUTS.md"): {
                "result-fields": lambda: block_result_fields(tool),
            },
            os.path.join(ROOT, "docs", "ROBUSTNESS.md"): {
                "robustness-command": lambda: block_robustness_command(robustness),
                "robustness-comparison": lambda: block_robustness_comparison(robustness),
                "robustness-claims": lambda: block_robustness_claims(robustness),
                "robustness-sensitivity": lambda: block_robustness_sensitivity(robustness),
                "robustness-figures": lambda: block_robustness_figures(robustness),
            },
        }
        differ = []
        for path, blocks in pages.items():
            old, new = fill(path, blocks)
            if old == new:
                continue
            if args.check:
                for (name, a), (_, b) in zip([(m.group(2), m.group(3)) for m in BLOCK.finditer(old)],
                                             [(m.group(2), m.group(3)) for m in BLOCK.finditer(new)]):
                    if a != b:
                        differ.append("%s, block '%s':\n--- committed\n%s--- this build\n%s" %
                                      (os.path.relpath(path, ROOT), name, a, b))
            else:
                with open(path + ".tmp", "w") as f:
                    f.write(new)
                os.replace(path + ".tmp", path)
                print("docs.py: rewrote " + os.path.relpath(path, ROOT))
        missing = documented_columns(os.path.join(ROOT, "docs", "OUTPUTS.md"), tool, reproduce)
        for m in missing:
            print("docs.py: docs/OUTPUTS.md does not name " + m)
        for d in differ:
            print("docs.py: the page differs from what this build computes: " + d)
        if differ or missing:
            if differ:
                print("docs.py: run scripts/docs.py (without --check) to write what this build computes, and say in "
                      "the commit why the numbers moved")
            return 1
        print("docs.py: %s the generated blocks; every output column is documented" %
              ("checked" if args.check else "wrote"))
        return 0
    finally:
        if not args.keep:
            shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
