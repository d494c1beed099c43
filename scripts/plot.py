#!/usr/bin/python3
"""Figures of a usvtrack run or study folder.

usage: scripts/plot.py FOLDER [FOLDER ...] [--out DIR] [--formats png,svg] [--zoom SECONDS] [--log NAME]
                      [--jobs N]

Each FOLDER is a run folder (timeseries.csv, summary.json, as `usvtrack run` writes it) or a study
folder (study.json, from compare, sweep, montecarlo or ensemble). Figures go to FOLDER/figures/NAME.{png,svg}
(or --out, with one FOLDER). Several folders are drawn by one process, which imports matplotlib
once: that import costs 0.6-0.8 s of CPU, a third of a small study's figures. With --log NAME, each
folder's output (the files written, or why it could not be drawn) goes to FOLDER/figures/NAME and
ends with the line "plot.py: done" when every figure of it was written; a folder that fails does
not stop the others, and the exit status is 1 if any failed. --jobs N (with --log) draws up to N
folders at once, in processes forked after the import.

- a run, a comparison or a sweep, from each run's timeseries.csv, every run on the same axes:
  trajectory, errors, sliding, inputs, velocity; wave_loads when the runs are under waves;
  adaptive when a controller has an adaptive estimate. With more than 10 runs the lines are
  coloured by the first grid key (a colour bar) instead of a legend.
- a sweep, from runs.csv: metrics_vs_KEY for each grid key: the settling times (censored runs
  marked as not settled) and the IAE against the key's values.
- a falsify search (falsify.json): falsify_convergence (each run's robustness and the least so far
  against the evaluations) and, with map.csv, falsify_map (robustness over two keys, the counterexample marked).
- a Monte Carlo study, from runs.csv and envelope.csv: iae_histogram, settling_ecdf (the fraction
  of the runs settled by t, per DOF, on the span of the settling times) and error_envelope (the mean,
  one standard deviation and the extremes of each error over the realizations).
- an ensemble, from runs.csv, comparison.csv and sensitivity.csv: ensemble_iae (histograms per
  controller on the range of the values), ensemble_settling_ecdf (per DOF and controller, on the span
  of the settling times), ensemble_iae_vs_draws (IAE against each drawn value, with binned medians),
  paired_A_vs_B (a paired comparison: each member's reduction per metric, its box, the mean with its
  interval and the win rate) and sensitivity (a Saltelli design: first-order and total Sobol indices
  of IAE with their intervals). Points fade with their number, so 30 members and 1000 both read.

Needs python3-matplotlib and python3-numpy (Debian packages).
"""
import argparse
import csv
import json
import math
import os
import re
import sys
import traceback

import matplotlib

matplotlib.use("Agg")
matplotlib.rcParams["svg.fonttype"] = "none"  # text stays text in the SVG: smaller, searchable
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

DOFS = ["x", "y", "psi"]
MANY = 10  # above this many runs, lines are coloured by a grid key instead of labelled


def read_table(path):
    """A usvtrack CSV table (no quoting) as {column: list of texts}."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    return {name: [r[i] if i < len(r) else "" for r in rows[1:]] for i, name in enumerate(header)}


def numbers(texts):
    out = []
    for t in texts:
        try:
            out.append(float(t))
        except ValueError:
            out.append(math.nan)
    return np.array(out)


def read_timeseries(path):
    with open(path, newline="") as f:
        header = next(csv.reader(f))
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: data[:, i] for i, name in enumerate(header)}


def display_name(label):
    """'adaptive-pt-ntsmc' -> 'Adaptive PT-NTSMC'; 'ftsmc[anti_windup=clamp]' -> 'FTSMC [anti_windup=clamp]'."""
    variant = ""
    if "[" in label:
        label, variant = label.split("[", 1)
        variant = " [" + variant
    if label.startswith("adaptive-"):
        return "Adaptive " + label[len("adaptive-"):].upper() + variant
    return label.upper() + variant


def short_key(key):
    return key.split(".")[-1]


def run_label(kind, run):
    if kind == "compare":
        return display_name(run.get("label", run.get("controller", "")))
    parts = []
    for key, value in run.get("parameters", {}).items():
        if key.endswith(".predefined_time"):
            parts.append("T = %s s" % value)
        elif key == "initial.eta":
            parts.append("eta0 = [%s]" % value.replace(" ", ""))
        else:
            parts.append("%s = %s" % (short_key(key), value))
    return ", ".join(parts) if parts else run.get("label", "")


class Run:
    def __init__(self, label, ts, T, parameters):
        self.label, self.ts, self.T, self.parameters = label, ts, T, parameters


def load_study(folder):
    with open(os.path.join(folder, "study.json")) as f:
        return json.load(f)


def load_runs(folder):
    """The runs with a time series, and the kind of folder."""
    if os.path.exists(os.path.join(folder, "falsify.json")):
        with open(os.path.join(folder, "falsify.json")) as f:
            return [], "falsify", json.load(f)
    manifest = os.path.join(folder, "study.json")
    if os.path.exists(manifest):
        study = load_study(folder)
        kind = study.get("kind", "sweep")
        runs = []
        for run in study["runs"]:
            ts = os.path.join(folder, run["dir"], "timeseries.csv")
            if run.get("status") != "completed" or not os.path.exists(ts):
                continue
            runs.append(Run(run_label(kind, run), read_timeseries(ts), run.get("predefined_time"),
                            run.get("parameters", {})))
        return runs, kind, study
    ts = os.path.join(folder, "timeseries.csv")
    if not os.path.exists(ts):
        raise SystemExit("plot.py: %s holds neither study.json nor timeseries.csv" % folder)
    label, T = "run", None
    summary = os.path.join(folder, "summary.json")
    if os.path.exists(summary):
        with open(summary) as f:
            s = json.load(f)
        label = display_name(s.get("controller", "run"))
        T = s.get("metrics", {}).get("predefined_time")
    return [Run(label, read_timeseries(ts), T, {})], "run", None


def colouring(runs, study):
    """(colours, colour bar or None): labelled lines for few runs, a colour map over the first grid key else."""
    if len(runs) <= MANY:
        return [None] * len(runs), None
    keys = (study or {}).get("grid_keys", [])
    values = None
    if keys:
        try:
            values = np.array([float(r.parameters.get(keys[0], "nan")) for r in runs])
        except ValueError:
            values = None
    name = short_key(keys[0]) if keys and values is not None else "run"
    if values is None or not np.all(np.isfinite(values)):
        values = np.arange(len(runs), dtype=float)
    lo, hi = float(np.min(values)), float(np.max(values))
    norm = matplotlib.colors.Normalize(vmin=lo, vmax=hi if hi > lo else lo + 1.0)
    cmap = plt.get_cmap("viridis")
    return [cmap(norm(v)) for v in values], (matplotlib.cm.ScalarMappable(norm=norm, cmap=cmap), name)


def finish_legend(fig, axes, runs, bar):
    if bar is not None:
        mappable, name = bar
        fig.colorbar(mappable, ax=axes, label=name, fraction=0.04, pad=0.02)
        axes_list = axes if isinstance(axes, (list, np.ndarray)) else [axes]
        axes_list[0].text(0.01, 0.97, "%d runs" % len(runs), transform=axes_list[0].transAxes, fontsize=7,
                          va="top")
    else:
        first = axes[0] if isinstance(axes, (list, np.ndarray)) else axes
        first.legend(fontsize=7, loc="best")


def mark_predefined_times(ax, runs, labelled=True):
    """Dotted vertical lines at each predefined time T, labelled above the axes."""
    Ts = sorted({r.T for r in runs if r.T is not None})
    if len(Ts) > 6:
        labelled = False  # many T: the lines say enough
    for T in Ts:
        ax.axvline(T, color="0.4", linestyle=":", linewidth=1.0)
        if labelled:
            ax.annotate("T=%g" % T, xy=(T, 1.0), xycoords=("data", "axes fraction"), xytext=(0, 2),
                        textcoords="offset points", fontsize=6, color="0.3", ha="center", va="bottom")


def span_text(shown, t_end):
    return "first %g s of %g s" % (shown, t_end) if shown < t_end else "whole run, %g s" % t_end


def three_panels(runs, colours, bar, columns, ylabels, title, zoom=None, mark_T=False):
    fig, axes = plt.subplots(3, 1, figsize=(7.5, 7.0), sharex=True)
    for index, (ax, column, ylabel) in enumerate(zip(axes, columns, ylabels)):
        for run, colour in zip(runs, colours):
            if column in run.ts:
                ax.plot(run.ts["t"], run.ts[column], label=run.label, linewidth=1.1 if bar is None else 0.7,
                        color=colour)
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
        if mark_T:
            mark_predefined_times(ax, runs, labelled=index == 0)
    t_end = max(float(r.ts["t"][-1]) for r in runs)
    shown = min(t_end, zoom) if zoom else t_end
    axes[-1].set_xlim(0.0, shown)
    axes[-1].set_xlabel("t (s)")
    axes[0].set_title("%s (%s)" % (title, span_text(shown, t_end)), pad=14 if mark_T else 6)
    finish_legend(fig, axes, runs, bar)
    if bar is None:
        fig.tight_layout()
    return fig


def trajectory_figure(runs, colours, bar):
    fig, ax = plt.subplots(figsize=(7.0, 6.5))
    ts0 = runs[0].ts
    ax.plot(ts0["y_d"], ts0["x_d"], "k--", linewidth=1.0, zorder=5, label="reference eta_d")
    for run, colour in zip(runs, colours):
        line, = ax.plot(run.ts["y"], run.ts["x"], linewidth=1.1 if bar is None else 0.7, label=run.label,
                        color=colour)
        ax.plot(run.ts["y"][0], run.ts["x"][0], "o", color=line.get_color(), markersize=4)
    ax.set_xlabel("y (m, east)")
    ax.set_ylabel("x (m, north)")
    t_end = max(float(r.ts["t"][-1]) for r in runs)
    ax.set_title("Trajectories in the plane over %g s (start marked)" % t_end)
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    finish_legend(fig, ax, runs, bar)
    if bar is None:
        fig.tight_layout()
    return fig


def adaptive_columns(runs):
    names = []
    for run in runs:
        for name in run.ts:
            if name.startswith("state_") and "hat" in name and name not in names:
                names.append(name)
    return names


def adaptive_figure(runs, colours, bar, names):
    fig, ax = plt.subplots(figsize=(7.5, 4.0))
    for run, colour in zip(runs, colours):
        for name in names:
            if name in run.ts:
                ax.plot(run.ts["t"], run.ts[name], linewidth=1.1, color=colour,
                        label="%s: %s" % (run.label, name[len("state_"):]))
    mark_predefined_times(ax, runs)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("estimate")
    ax.set_title("Adaptive estimates of the controllers")
    ax.grid(True, alpha=0.3)
    finish_legend(fig, ax, runs, bar)
    if bar is None:
        fig.tight_layout()
    return fig


def time_series_figures(runs, study, zoom):
    colours, bar = colouring(runs, study)
    Ts = [r.T for r in runs if r.T is not None]
    zoom = zoom if zoom else max(10.0, 2.5 * max(Ts)) if Ts else 10.0
    figures = {
        "trajectory": trajectory_figure(runs, colours, bar),
        "errors": three_panels(runs, colours, bar, ["e_x", "e_y", "e_psi"], ["e_x (m)", "e_y (m)", "e_psi (rad)"],
                               "Tracking errors eta - eta_d", zoom=zoom, mark_T=True),
        "sliding": three_panels(runs, colours, bar, ["s_x", "s_y", "s_psi"],
                                ["s_x (m/s)", "s_y (m/s)", "s_psi (rad/s)"], "Sliding variables", zoom=zoom,
                                mark_T=True),
        "inputs": three_panels(runs, colours, bar, ["tau_X", "tau_Y", "tau_N"],
                               ["tau_X (N)", "tau_Y (N)", "tau_N (N m)"], "Control inputs (applied)", mark_T=True),
        "velocity": three_panels(runs, colours, bar, ["u", "v", "r"], ["u (m/s)", "v (m/s)", "r (rad/s)"],
                                 "Velocities"),
    }
    # Wave loads only for runs under waves (their time series carry the first-order and drift parts).
    if any("dist_first_order_X" in r.ts for r in runs):
        figures["wave_loads"] = three_panels(runs, colours, bar, ["d_X", "d_Y", "d_N"],
                                             ["d_X (N)", "d_Y (N)", "d_N (N m)"],
                                             "Wave loads, first-order and drift (body frame)")
    names = adaptive_columns(runs)
    if names:
        figures["adaptive"] = adaptive_figure(runs, colours, bar, names)
    return figures


def axis_values(texts):
    """Numbers for a numeric key, else positions with the texts as tick labels."""
    values = numbers(texts)
    if np.all(np.isfinite(values)):
        return values, None
    return np.arange(len(texts), dtype=float), texts


def sweep_figures(folder, study):
    """metrics_vs_KEY: settling times and IAE of the sweep's runs against each grid key."""
    path = os.path.join(folder, "runs.csv")
    if not os.path.exists(path):
        return {}
    table = read_table(path)
    figures = {}
    for key in study.get("grid_keys", []):
        texts = [r.get("parameters", {}).get(key, "") for r in study["runs"]]
        x, ticks = axis_values(texts)
        fig, (top, bottom) = plt.subplots(2, 1, figsize=(7.5, 6.5), sharex=True)
        marker_of = {"x": "o", "y": "s", "psi": "^", "overall": "D"}
        for dof in DOFS + ["overall"]:
            column = "convergence_time_" + dof if dof != "overall" else "convergence_time_overall"
            t = numbers(table.get(column, []))
            settled = np.isfinite(t)
            top.plot(x[settled], t[settled], marker_of[dof], linestyle="-" if dof == "overall" else "none",
                     label="t_s " + dof, markersize=5, fillstyle="none" if dof != "overall" else "full")
            if np.any(~settled):
                top.plot(x[~settled], np.full(np.sum(~settled), 1.0), marker_of[dof], color="tab:red",
                         transform=top.get_xaxis_transform(), clip_on=False, markersize=6, linestyle="none",
                         label="not settled (%s)" % dof)
        T = numbers(table.get("predefined_time", []))
        if np.any(np.isfinite(T)):
            top.plot(x, T, "k:", linewidth=1.0, label="T")
        top.set_ylabel("settling time (s)")
        top.set_title("Settling time and IAE against %s (%d runs)" % (key, len(texts)))
        top.grid(True, alpha=0.3)
        top.legend(fontsize=7, loc="best", ncol=2)
        for dof, unit in zip(DOFS, ["m s", "m s", "rad s"]):
            bottom.plot(x, numbers(table.get("iae_" + dof, [])), marker_of[dof], linestyle="-",
                        label="IAE_%s (%s)" % (dof, unit), markersize=4)
        bottom.set_ylabel("IAE")
        bottom.set_xlabel(key)
        bottom.grid(True, alpha=0.3)
        bottom.legend(fontsize=7, loc="best")
        if ticks is not None:
            bottom.set_xticks(x)
            bottom.set_xticklabels([t if len(t) < 18 else t[:16] + "..." for t in ticks], rotation=30, ha="right",
                                   fontsize=7)
        fig.tight_layout()
        figures["metrics_vs_" + short_key(key)] = fig
    figures.update(two_key_figures(table, study))
    return figures


def two_key_figures(table, study):
    """chattering_iae_vs_KEY1_by_KEY2: for a sweep of two numeric grid keys (the sample period against the
    boundary layer h), the chattering index per axis and the IAE per DOF against the first key, a line for each
    value of the second."""
    keys = study.get("grid_keys", [])
    if len(keys) != 2:
        return {}
    first, second = keys
    x = numbers([r.get("parameters", {}).get(first, "") for r in study["runs"]])
    group = numbers([r.get("parameters", {}).get(second, "") for r in study["runs"]])
    if not (np.all(np.isfinite(x)) and np.all(np.isfinite(group))):
        return {}
    fig, axes = plt.subplots(2, 3, figsize=(11.5, 6.5), sharex=True)
    for value in sorted(set(group)):
        rows = np.where(group == value)[0]
        rows = rows[np.argsort(x[rows])]
        label = "%s = %g" % (short_key(second), value)
        for i, (axis, unit) in enumerate(zip(["X", "Y", "N"], ["N/s", "N/s", "N m/s"])):
            values = numbers(table.get("chattering_index_" + axis, []))
            axes[0][i].plot(x[rows], values[rows], "o-", markersize=4, label=label)
            axes[0][i].set_title("chattering index %s (%s)" % (axis, unit), fontsize=9)
        for i, (dof, unit) in enumerate(zip(DOFS, ["m s", "m s", "rad s"])):
            values = numbers(table.get("iae_" + dof, []))
            axes[1][i].plot(x[rows], values[rows], "o-", markersize=4, label=label)
            axes[1][i].set_title("IAE %s (%s)" % (dof, unit), fontsize=9)
            axes[1][i].set_xlabel(first)
    for ax in axes.flat:
        ax.grid(True, alpha=0.3)
    axes[0][0].legend(fontsize=7, loc="best")
    fig.suptitle("Chattering and IAE against %s, by %s (%d runs)" % (first, second, len(x)))
    fig.tight_layout()
    return {"chattering_iae_vs_%s_by_%s" % (short_key(first), short_key(second)): fig}


def montecarlo_figures(folder):
    figures = {}
    path = os.path.join(folder, "runs.csv")
    if os.path.exists(path):
        table = read_table(path)
        completed = np.array([s == "completed" for s in table.get("status", [])])
        n = int(np.sum(completed))
        fig, axes = plt.subplots(1, 3, figsize=(10.0, 3.6))
        for ax, dof, unit in zip(axes, DOFS, ["m s", "m s", "rad s"]):
            v = numbers(table.get("iae_" + dof, []))[completed]
            v = v[np.isfinite(v)]
            if len(v):
                ax.hist(v, bins=max(5, min(40, int(math.sqrt(len(v))) + 1)), color="tab:blue", alpha=0.8)
                ax.axvline(np.mean(v), color="k", linestyle="--", linewidth=1.0, label="mean %.4g" % np.mean(v))
                ax.legend(fontsize=7)
            ax.set_xlabel("IAE_%s (%s)" % (dof, unit))
            ax.grid(True, alpha=0.3)
        axes[0].set_ylabel("runs")
        fig.suptitle("IAE over %d realizations" % n)
        fig.tight_layout()
        figures["iae_histogram"] = fig

        fig, ax = plt.subplots(figsize=(7.5, 4.2))
        t_end = np.nanmax(numbers(table.get("t_final", [])))
        T = numbers(table.get("predefined_time", []))
        T = np.nanmax(T) if np.any(np.isfinite(T)) else math.nan
        # The axis spans the settling times (and T), not the whole run: they may all lie near 3 s of 50.
        every = np.concatenate([numbers(table.get("convergence_time_" + d, []))[completed] for d in DOFS + ["overall"]])
        shown, _ = shown_range(every, include=[T])
        for dof in DOFS + ["overall"]:
            column = "convergence_time_" + dof if dof != "overall" else "convergence_time_overall"
            t = numbers(table.get(column, []))[completed]
            settled = np.sort(t[np.isfinite(t)])
            if n == 0:
                continue
            xs = np.concatenate([[0.0], np.repeat(settled, 2), [t_end]])
            ys = np.concatenate([[0.0, 0.0], np.repeat(np.arange(1, len(settled) + 1) / n, 2)])
            ax.plot(xs, ys, linewidth=1.4 if dof == "overall" else 1.0,
                    label="%s: %d of %d settled" % (dof, len(settled), n))
        if np.isfinite(T):
            ax.axvline(T, color="0.4", linestyle=":", label="T")
        ax.set_ylim(-0.02, 1.02)
        ax.set_xlim(shown if shown is not None else (0.0, t_end))
        ax.set_xlabel("t (s); the runs end at %g s" % t_end)
        ax.set_ylabel("fraction of the runs settled by t")
        ax.set_title("Settling times over %d realizations (a censored run never counts as settled)" % n)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, loc="best")
        fig.tight_layout()
        figures["settling_ecdf"] = fig

    path = os.path.join(folder, "envelope.csv")
    if os.path.exists(path):
        e = read_table(path)
        t = numbers(e["t"])
        runs = int(np.nanmax(numbers(e["runs"]))) if len(t) else 0
        bands, T = {dof: math.nan for dof in DOFS}, math.nan
        if os.path.exists(os.path.join(folder, "runs.csv")):
            table = read_table(os.path.join(folder, "runs.csv"))
            for dof in DOFS:  # the band of each DOF (the widest over the runs, when relative)
                values = numbers(table.get("convergence_tolerance_%s" % dof, ["nan"]))
                bands[dof] = np.nanmax(values) if np.isfinite(values).any() else math.nan
            T = np.nanmax(numbers(table.get("steady_state_start", ["nan"])))
        after = t >= (T if np.isfinite(T) else 0.0)
        fig, axes = plt.subplots(3, 2, figsize=(11.0, 7.0), sharex="col")
        for row, dof, unit in zip(range(3), DOFS, ["m", "m", "rad"]):
            ax = axes[row][0]
            mean, std = numbers(e["e_%s_mean" % dof]), numbers(e["e_%s_std" % dof])
            lo, hi = numbers(e["e_%s_min" % dof]), numbers(e["e_%s_max" % dof])
            ax.fill_between(t, lo, hi, color="tab:blue", alpha=0.2, linewidth=0, label="min to max")
            ax.fill_between(t, mean - std, mean + std, color="tab:blue", alpha=0.4, linewidth=0, label="mean -+ 1 std")
            ax.plot(t, mean, color="tab:blue", linewidth=1.0, label="mean")
            ax.set_ylabel("e_%s (%s)" % (dof, unit))
            ax.grid(True, alpha=0.3)
            right = axes[row][1]
            worst = numbers(e["abs_e_%s_max" % dof])
            right.semilogy(t[after], np.maximum(worst[after], 1e-12), color="tab:red", linewidth=0.8,
                           label="largest |e_%s| over the runs" % dof)
            band = bands[dof]
            if np.isfinite(band):
                right.axhline(band, color="k", linestyle="--", linewidth=0.8, label="band %g" % band)
            right.set_ylabel("|e_%s| (%s)" % (dof, unit))
            right.grid(True, alpha=0.3, which="both")
        axes[0][0].legend(fontsize=7, loc="best")
        axes[0][1].legend(fontsize=7, loc="best")
        axes[-1][0].set_xlabel("t (s)")
        axes[-1][1].set_xlabel("t (s)")
        axes[0][0].set_title("Tracking errors over %d realizations (whole run, %g s)" % (runs, t[-1] if len(t) else 0))
        axes[0][1].set_title("The largest error from %s on (log scale)" %
                             ("T = %g s" % T if np.isfinite(T) else "the start"))
        fig.tight_layout()
        figures["error_envelope"] = fig
    return figures


def marker_alpha(n):
    """Opacity of one point: 30 points each distinct, 1000 a density whose outliers still show."""
    return float(min(0.85, max(0.08, 25.0 / max(n, 1))))


def shown_range(values, include=()):
    """(low, high) of the axis on which values lie, padded, and how many lie outside it: with at least 50
    values, those far beyond the central 98% (more than half its width past it) are left off the axis, so
    that a few of them do not squeeze the rest into a corner."""
    v = values[np.isfinite(values)]
    extra = [x for x in include if np.isfinite(x)]
    if not len(v) and not extra:
        return None, 0
    lo, hi = (float(np.min(v)), float(np.max(v))) if len(v) else (min(extra), max(extra))
    outside = 0
    if len(v) >= 50:
        q_lo, q_hi = np.percentile(v, [1.0, 99.0])
        near = v[(v >= q_lo - 0.5 * (q_hi - q_lo)) & (v <= q_hi + 0.5 * (q_hi - q_lo))]
        lo, hi = float(np.min(near)), float(np.max(near))
        outside = len(v) - len(near)
    lo, hi = min([lo] + extra), max([hi] + extra)
    span = hi - lo if hi > lo else (abs(hi) * 0.1 if hi != 0 else 1.0)
    return (lo - 0.05 * span, hi + 0.05 * span), outside


def safe_name(text):
    return re.sub(r"[^A-Za-z0-9]+", "_", text).strip("_") or "run"


def ensemble_variants(table):
    variants = list(table["variant"]) if "variant" in table else list(table.get("controller", []))
    return variants, list(dict.fromkeys(variants))


def ensemble_histograms(table, completed, variants, labels, members):
    """ensemble_iae: the IAE of each DOF over the members, one histogram per controller on shared bins
    over the range where the values lie."""
    fig, axes = plt.subplots(1, 3, figsize=(10.5, 3.6))
    for ax, dof, unit in zip(axes, DOFS, ["m s", "m s", "rad s"]):
        values = numbers(table.get("iae_" + dof, []))
        finite = values[completed & np.isfinite(values)] if len(values) else values
        shown, outside = shown_range(finite)
        if shown is not None:
            bins = np.linspace(shown[0], shown[1], max(6, min(50, int(math.sqrt(max(1, members))) + 1)))
            for label in labels:
                pick = np.array([v == label for v in variants]) & completed
                v = values[pick]
                v = v[np.isfinite(v)]
                if len(v):
                    ax.hist(np.clip(v, shown[0], shown[1]), bins=bins, alpha=0.5, histtype="stepfilled",
                            edgecolor="k", linewidth=0.4, label="%s (mean %.4g)" % (display_name(label), np.mean(v)))
            ax.set_xlim(shown)
            if outside:
                ax.set_title("%d values beyond the axis, in its end bins" % outside, fontsize=7)
        ax.set_xlabel("IAE_%s (%s)" % (dof, unit))
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    axes[0].set_ylabel("members")
    fig.suptitle("IAE over %d members" % members)
    fig.tight_layout()
    return fig


def ecdf_steps(settled, n, start):
    xs = np.concatenate([[start], np.repeat(settled, 2)])
    ys = np.concatenate([[0.0], [0.0], np.repeat(np.arange(1, len(settled) + 1) / n, 2)])[:len(xs)]
    return xs, ys


def ensemble_settling(table, completed, variants, labels):
    """ensemble_settling_ecdf: per DOF, the fraction of each controller's members settled by t, on the
    span where the settling times lie (a censored member never counts: the curve ends below 1)."""
    fig, axes = plt.subplots(1, 4, figsize=(13.0, 3.6), sharey=True)
    t_end = np.nanmax(numbers(table.get("t_final", ["nan"])))
    for ax, dof in zip(axes, DOFS + ["overall"]):
        column = "convergence_time_" + dof
        times = numbers(table.get(column, []))
        shown, _ = shown_range(times[completed] if len(times) else times)
        for label in labels:
            pick = np.array([v == label for v in variants]) & completed
            n = int(np.sum(pick))
            if n == 0:
                continue
            t = times[pick]
            settled = np.sort(t[np.isfinite(t)])
            lo = shown[0] if shown is not None else 0.0
            xs, ys = ecdf_steps(settled, n, min(lo, settled[0]) if len(settled) else lo)
            hi = shown[1] if shown is not None else t_end
            xs, ys = np.append(xs, max(hi, xs[-1])), np.append(ys, ys[-1])
            ax.plot(xs, ys, linewidth=1.2, label="%s: %d of %d" % (display_name(label), len(settled), n))
        ax.set_xlim(shown if shown is not None else (0.0, t_end if np.isfinite(t_end) else 1.0))
        ax.set_ylim(-0.02, 1.02)
        ax.set_xlabel("t_s,%s (s)" % dof if dof != "overall" else "t_s, all three (s)")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, loc="lower right", title="settled", title_fontsize=7)
    axes[0].set_ylabel("fraction of the members settled by t")
    fig.suptitle("Settling times (the runs end at %g s; a member not settled by then never counts)" % t_end)
    fig.tight_layout()
    return fig


PAIRED_METRICS = ["iae_x", "iae_y", "iae_psi", "itae_x", "itae_y", "itae_psi", "control_energy_X",
                  "control_energy_Y", "control_energy_N", "convergence_time_x", "convergence_time_y",
                  "convergence_time_psi"]


def paired_figures(folder, table, completed, variants, labels):
    """paired_A_vs_B for each controller B after the first (A): per metric the members' reductions
    100 (1 - A / B), their box (5% to 95%), the mean with its 95% interval and the win rate of
    comparison.csv."""
    path = os.path.join(folder, "comparison.csv")
    if len(labels) < 2 or not os.path.exists(path):
        return {}
    comparison = read_table(path)
    rows = list(zip(comparison.get("a", []), comparison.get("b", []), comparison.get("metric", [])))
    members = numbers(table.get("member", []))
    figures = {}
    a = labels[0]
    for b in labels[1:]:
        metrics = [m for m in PAIRED_METRICS if (a, b, m) in rows]
        if not metrics:
            continue
        pick_a = np.array([v == a for v in variants]) & completed
        pick_b = np.array([v == b for v in variants]) & completed
        data, summaries = [], []
        for metric in metrics:
            values = numbers(table[metric])
            of_a = dict(zip(members[pick_a], values[pick_a]))
            of_b = dict(zip(members[pick_b], values[pick_b]))
            r = np.array([100.0 * (1.0 - of_a[m] / of_b[m]) for m in of_a
                          if m in of_b and np.isfinite(of_a[m]) and np.isfinite(of_b[m]) and of_b[m] > 0])
            data.append(r)
            k = rows.index((a, b, metric))
            cell = lambda name: numbers([comparison.get(name, [""] * len(rows))[k]])[0]  # noqa: E731
            summaries.append((cell("reduction_mean"), cell("reduction_low"), cell("reduction_high"),
                              cell("win_rate"), cell("win_low"), cell("win_high"), cell("pairs")))
        every = np.concatenate([d for d in data if len(d)] or [np.array([0.0])])
        intervals = [x for s in summaries for x in s[:3]]
        shown, outside = shown_range(every, include=[0.0] + intervals)
        fig, ax = plt.subplots(figsize=(9.5, 0.55 * len(metrics) + 1.7))
        rng = np.random.default_rng(1)  # the jitter only, so the figure is the same at every drawing
        for row, (r, s) in enumerate(zip(data, summaries)):
            y = len(metrics) - 1 - row
            if len(r):
                ax.scatter(np.clip(r, *shown), y + rng.uniform(-0.28, 0.28, len(r)), s=6, color="tab:blue",
                           alpha=marker_alpha(len(r)), linewidths=0)
                ax.boxplot([r], positions=[y], vert=False, widths=0.6, whis=(5, 95), showfliers=False,
                           manage_ticks=False, medianprops={"color": "tab:orange"})
            mean, low, high = s[0], s[1], s[2]
            if np.isfinite(mean):
                ax.errorbar([mean], [y], xerr=[[max(0.0, mean - low) if np.isfinite(low) else 0.0],
                                               [max(0.0, high - mean) if np.isfinite(high) else 0.0]],
                            fmt="D", color="k", markersize=4, capsize=3, linewidth=1.2)
            if np.isfinite(s[3]):
                ax.annotate("wins %.0f%% [%.0f, %.0f]" % (100 * s[3], 100 * s[4], 100 * s[5]), (1.01, y),
                            xycoords=("axes fraction", "data"), va="center", fontsize=7)
        ax.axvline(0.0, color="0.3", linewidth=0.8)
        ax.set_xlim(shown)
        ax.set_yticks(range(len(metrics)))
        ax.set_yticklabels(list(reversed(metrics)), fontsize=8)
        ax.set_xlabel("reduction 100 (1 - A / B) per member (%%); right of 0: A is lower\nA = %s, B = %s"
                      % (display_name(a), display_name(b)), fontsize=8)
        ax.grid(True, axis="x", alpha=0.3)
        title = "A against B, %d paired members: points and box (5-95%%) per member; black: the mean, " \
                "95%% interval" % int(np.nanmax([s[6] for s in summaries]))
        if outside:
            title += " (%d beyond the axis, at its ends)" % outside
        ax.set_title(title, fontsize=8)
        fig.tight_layout()
        fig.subplots_adjust(right=0.84)  # room for the win rates
        figures["paired_%s_vs_%s" % (safe_name(a), safe_name(b))] = fig
    return figures


def sensitivity_figure(folder):
    """sensitivity: the first-order and total Sobol indices of IAE per DOF for each drawn key, with their
    95% intervals, one row of panels per controller."""
    path = os.path.join(folder, "sensitivity.csv")
    if not os.path.exists(path):
        return {}
    s = read_table(path)
    if not s.get("metric"):
        return {}
    variants = list(dict.fromkeys(s.get("variant", [""])))
    keys = list(dict.fromkeys(s["key"]))
    metrics = [m for m in ["iae_x", "iae_y", "iae_psi"] if m in s["metric"]]
    if not metrics:
        return {}
    fig, axes = plt.subplots(len(variants), len(metrics), figsize=(4.0 * len(metrics) + 0.5, 3.2 * len(variants) + 0.6),
                             squeeze=False, sharey=True)
    index = {(v, m, k): i for i, (v, m, k) in enumerate(zip(s.get("variant", [""] * len(s["key"])), s["metric"], s["key"]))}
    x = np.arange(len(keys))
    for r, variant in enumerate(variants):
        for c, metric in enumerate(metrics):
            ax = axes[r][c]
            for offset, name, colour in [(-0.18, "first", "tab:blue"), (0.18, "total", "tab:red")]:
                mean, low, high = [], [], []
                for key in keys:
                    i = index.get((variant, metric, key))
                    get = lambda col: numbers([s[col][i]])[0] if i is not None else math.nan  # noqa: E731
                    mean.append(get(name))
                    low.append(get(name + "_low"))
                    high.append(get(name + "_high"))
                mean, low, high = np.array(mean), np.array(low), np.array(high)
                err = np.vstack([np.nan_to_num(np.maximum(mean - low, 0.0)), np.nan_to_num(np.maximum(high - mean, 0.0))])
                ax.bar(x + offset, np.nan_to_num(mean), width=0.36, color=colour, alpha=0.8,
                       label="first-order S_i" if name == "first" else "total ST_i")
                ax.errorbar(x + offset, np.nan_to_num(mean), yerr=err, fmt="none", ecolor="k", capsize=2, linewidth=0.8)
            ax.axhline(0.0, color="0.3", linewidth=0.6)
            ax.set_xticks(x)
            ax.set_xticklabels([short_key(k) if len(k) > 18 else k for k in keys], rotation=30, ha="right", fontsize=7)
            ax.set_title("%s: %s" % (display_name(variant), metric) if variant else metric, fontsize=9)
            ax.grid(True, axis="y", alpha=0.3)
        axes[r][0].set_ylabel("Sobol index")
    axes[0][0].legend(fontsize=7, loc="best")
    base = numbers(s.get("base_points", ["nan"]))
    fig.suptitle("Sensitivity of IAE to the drawn keys (%d base points; bars: 95%% bootstrap intervals)"
                 % (int(np.nanmax(base)) if len(base) and np.isfinite(base).any() else 0))
    fig.tight_layout()
    return {"sensitivity": fig}


def drawn_value_figure(table, completed, variants, labels, keys):
    """ensemble_iae_vs_draws: each DOF's IAE against each drawn key's value, a point per run and a
    line through the medians of ten equal-count bins of the key (the trend at 1000 members)."""
    columns = []
    for key in keys:
        values = numbers(table.get(key, []))
        if len(values) and np.isfinite(values).all() and len(np.unique(values)) > 1:
            columns.append((key, values))
    if not columns:
        return {}
    fig, axes = plt.subplots(len(columns), 3, figsize=(11.0, 2.5 * len(columns) + 0.8), squeeze=False)
    for r, (key, drawn) in enumerate(columns):
        for c, (dof, unit) in enumerate(zip(DOFS, ["m s", "m s", "rad s"])):
            ax = axes[r][c]
            metric = numbers(table.get("iae_" + dof, []))
            for k, label in enumerate(labels):
                pick = np.array([v == label for v in variants]) & completed & np.isfinite(metric)
                xs, ys = drawn[pick], metric[pick]
                colour = "C%d" % k
                ax.scatter(xs, ys, s=7, color=colour, alpha=marker_alpha(len(xs)), linewidths=0,
                           label=display_name(label) if r == 0 and c == 0 else None)
                if len(xs) >= 20:
                    edges = np.unique(np.percentile(xs, np.linspace(0, 100, 11)))
                    which = np.clip(np.searchsorted(edges, xs, side="right") - 1, 0, len(edges) - 2)
                    centres = [np.median(xs[which == b]) for b in range(len(edges) - 1) if np.any(which == b)]
                    medians = [np.median(ys[which == b]) for b in range(len(edges) - 1) if np.any(which == b)]
                    ax.plot(centres, medians, color=colour, linewidth=1.4)
            positive = metric[completed & np.isfinite(metric)]
            if len(positive) and np.min(positive) > 0 and np.max(positive) > 30 * np.min(positive):
                ax.set_yscale("log")
            ax.grid(True, alpha=0.3)
            ax.set_ylabel("IAE_%s (%s)" % (dof, unit))
            ax.set_xlabel(key, fontsize=8)
    axes[0][0].legend(fontsize=7, loc="best", markerscale=2)
    fig.suptitle("IAE against each drawn value (lines: medians over ten equal-count bins of the value)")
    fig.tight_layout()
    return {"ensemble_iae_vs_draws": fig}


def ensemble_figures(folder, study):
    """An ensemble's figures: ensemble_iae, ensemble_settling_ecdf, ensemble_iae_vs_draws, and
    paired_A_vs_B for a paired comparison, sensitivity for a Saltelli design."""
    path = os.path.join(folder, "runs.csv")
    if not os.path.exists(path):
        return {}
    table = read_table(path)
    completed = np.array([s == "completed" for s in table.get("status", [])])
    variants, labels = ensemble_variants(table)
    members = len(set(table.get("member", [])))
    figures = {"ensemble_iae": ensemble_histograms(table, completed, variants, labels, members),
               "ensemble_settling_ecdf": ensemble_settling(table, completed, variants, labels)}
    figures.update(drawn_value_figure(table, completed, variants, labels, (study or {}).get("grid_keys", [])))
    figures.update(paired_figures(folder, table, completed, variants, labels))
    figures.update(sensitivity_figure(folder))
    return figures


def falsify_figures(folder, report):
    """falsify_convergence: each run's robustness and the least so far against the evaluations, the phases
    shaded; falsify_map (with map.csv): robustness over the two mapped keys, where the claim holds and fails,
    and the counterexample marked."""
    figures = {}
    table = read_table(os.path.join(folder, "evaluations.csv"))
    if table.get("evaluation"):
        n = numbers(table["evaluation"])
        rob = numbers(table["robustness"])
        best = numbers(table["best_robustness"])
        fig, ax = plt.subplots(figsize=(7.0, 4.0))
        phases = table["phase"]
        for name, colour in (("initial", "#dddddd"), ("global", "#e8f0ff"), ("local", "#e8ffe8")):
            pick = [i for i, p in enumerate(phases) if p == name]
            if pick:
                ax.axvspan(n[pick[0]] - 0.5, n[pick[-1]] + 0.5, color=colour, zorder=0, label=name)
        finite = np.isfinite(rob)
        ax.plot(n[finite], rob[finite], ".", color="0.4", markersize=4, label="run")
        ax.step(n, best, where="post", color="C0", label="least so far")
        ax.axhline(0.0, color="C3", linewidth=0.8, label="violation below")
        nz = np.abs(rob[finite])
        nz = nz[nz > 0]
        if len(nz) and nz.max() / nz.min() > 1e3:  # a wide range of robustness: symmetric log scale
            ax.set_yscale("symlog", linthresh=float(nz.min()))
        ax.set_xlabel("evaluation")
        ax.set_ylabel("robustness of %s" % report["claim"]["name"])
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
        ax.set_title("%s: %s" % (report["claim"]["name"], "violated" if report.get("violated") else "no violation found"))
        fig.tight_layout()
        figures["falsify_convergence"] = fig
    path = os.path.join(folder, "map.csv")
    if os.path.exists(path):
        m = read_table(path)
        keys = list(m.keys())[:2]
        xs, ys, r = numbers(m[keys[0]]), numbers(m[keys[1]]), numbers(m["robustness"])
        ux, uy = np.unique(xs), np.unique(ys)
        grid = np.full((len(uy), len(ux)), np.nan)
        for x, y, v in zip(xs, ys, r):
            grid[np.searchsorted(uy, y), np.searchsorted(ux, x)] = v if np.isfinite(v) else np.nan
        fig, ax = plt.subplots(figsize=(6.0, 5.0))
        lim = np.nanmax(np.abs(grid)) if np.any(np.isfinite(grid)) else 1.0
        mesh = ax.pcolormesh(ux, uy, grid, shading="nearest", cmap="RdBu", vmin=-lim, vmax=lim)
        fig.colorbar(mesh, ax=ax, label="robustness (below 0: the claim fails)")
        if np.nanmin(grid) < 0 < np.nanmax(grid):
            ax.contour(ux, uy, grid, levels=[0.0], colors="k", linewidths=1.0)
        best = report.get("best") or {}
        values = best.get("values", {})
        if keys[0] in values and keys[1] in values:
            ax.plot([float(values[keys[0]])], [float(values[keys[1]])], "*", color="gold", markersize=16,
                    markeredgecolor="k", label="counterexample" if report.get("violated") else "least robustness")
            ax.legend(fontsize=7)
        ax.set_xlabel(keys[0])
        ax.set_ylabel(keys[1])
        ax.set_title("%s: holds (blue), fails (red)" % report["claim"]["name"])
        fig.tight_layout()
        figures["falsify_map"] = fig
    return figures


def draw_folder(folder, out, formats, zoom, log):
    """Writes the figures of one folder; prints each path to log."""
    runs, kind, study = load_runs(folder)
    figures = {}
    if kind == "falsify":
        figures.update(falsify_figures(folder, study))
    elif kind == "montecarlo":
        figures.update(montecarlo_figures(folder))
    elif kind == "ensemble":
        figures.update(ensemble_figures(folder, study))
    elif runs:
        figures.update(time_series_figures(runs, study, zoom))
    if kind == "sweep":
        figures.update(sweep_figures(folder, study))
    if not figures:
        raise SystemExit("plot.py: nothing to draw in %s (no completed run with a timeseries.csv)" % folder)
    os.makedirs(out, exist_ok=True)
    for name, fig in figures.items():
        for fmt in formats:
            path = os.path.join(out, "%s.%s" % (name, fmt))
            fig.savefig(path, dpi=120)
            print(path, file=log)
        plt.close(fig)


def draw_logged(folder, formats, zoom, name):
    """draw_folder with its output in FOLDER/figures/NAME; True when every figure was written."""
    out = os.path.join(folder, "figures")
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, name), "w") as log:
        try:
            draw_folder(folder, out, formats, zoom, log)
        except SystemExit as e:
            print(e, file=log)
            return False
        except Exception:  # one folder's failure goes to its log; the others are still drawn
            traceback.print_exc(file=log)
            return False
        finally:
            plt.close("all")
        print("plot.py: done", file=log)
    return True


def folder_size(folder):
    """Bytes of the time series a folder's figures read: the order in which the workers take them."""
    total = 0
    for root, _, files in os.walk(folder):
        total += sum(os.path.getsize(os.path.join(root, f)) for f in files if f == "timeseries.csv")
    return total


def end_with_parent():
    """A worker dies with the process that forked it (Linux's PR_SET_PDEATHSIG), so that no worker
    draws on into a folder after this script was killed (as usvtrack kills it when it ends at once)."""
    try:
        import ctypes
        import signal
        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG = 1
    except (OSError, AttributeError):
        pass  # not Linux: usvtrack kills the script's whole process group all the same


def draw_all(folders, formats, zoom, log, jobs):
    """draw_logged for each folder, by up to `jobs` processes forked from this one (matplotlib is
    imported once); the largest folders go first. A figure is drawn by the same code either way."""
    jobs = max(1, min(jobs, len(folders)))
    if jobs == 1:
        return [draw_logged(f, formats, zoom, log) for f in folders]
    import multiprocessing
    order = sorted(range(len(folders)), key=lambda i: -folder_size(folders[i]))
    with multiprocessing.get_context("fork").Pool(jobs, initializer=end_with_parent) as pool:
        drawn = pool.starmap(draw_logged, [(folders[i], formats, zoom, log) for i in order], chunksize=1)
    result = [False] * len(folders)
    for i, ok in zip(order, drawn):
        result[i] = ok
    return result


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("folders", nargs="+", metavar="FOLDER")
    parser.add_argument("--out", help="figure folder (default FOLDER/figures; only with one FOLDER)")
    parser.add_argument("--formats", default="png,svg")
    parser.add_argument("--zoom", type=float, default=None,
                        help="time span of the error and sliding figures (default: 10 s or 2.5 T, whichever is larger)")
    parser.add_argument("--log", metavar="NAME",
                        help="write each folder's output to FOLDER/figures/NAME and go on past a folder that fails")
    parser.add_argument("--jobs", type=int, default=1,
                        help="folders drawn at once, by worker processes forked after the import (with --log)")
    args = parser.parse_args(argv)
    if args.out and len(args.folders) > 1:
        parser.error("--out takes one FOLDER (%d given); without it each folder's figures go to FOLDER/figures"
                     % len(args.folders))
    if args.log and (os.sep in args.log or args.log in ("", ".", "..")):
        parser.error("--log takes a file name (no folder), e.g. plot.log; got %r" % args.log)
    formats = [f.strip() for f in args.formats.split(",") if f.strip()]

    if args.jobs < 1:
        parser.error("--jobs takes a whole number of 1 or more; got %d" % args.jobs)
    if args.jobs > 1 and not args.log:
        parser.error("--jobs needs --log (the folders are drawn at once, each with its own log)")
    if args.log:
        drawn = draw_all(args.folders, formats, args.zoom, args.log, args.jobs)
        failed = [f for f, ok in zip(args.folders, drawn) if not ok]
        for folder in failed:
            print("plot.py: %s not drawn; see %s" % (folder, os.path.join(folder, "figures", args.log)),
                  file=sys.stderr)
        return 1 if failed else 0
    for folder in args.folders:
        draw_folder(folder, args.out or os.path.join(folder, "figures"), formats, args.zoom, sys.stdout)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
