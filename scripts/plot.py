#!/usr/bin/python3
"""Figures of a usvtrack run or study folder (the figures of the paper's section 5).

usage: scripts/plot.py FOLDER [--out DIR] [--formats png,svg] [--zoom SECONDS]

FOLDER is a run folder (timeseries.csv, summary.json, as `usvtrack run` writes it) or a study
folder (study.json from compare, sweep, montecarlo). Every run of a study is drawn on the same
axes: trajectories in the plane with the reference, errors (with the predefined time T marked),
sliding variables, control inputs, disturbance loads, velocities and, when a controller has one,
its adaptive estimate. Figures go to FOLDER/figures/NAME.{png,svg} (or --out); the names are
trajectory, errors, sliding, inputs, wave_loads, velocity, adaptive. Needs python3-matplotlib and
python3-numpy (Debian packages).
"""
import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_timeseries(path):
    with open(path, newline="") as f:
        header = next(csv.reader(f))
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: data[:, i] for i, name in enumerate(header)}


def display_name(controller):
    if controller.startswith("adaptive-"):
        return "Adaptive " + controller[len("adaptive-"):].upper()
    return controller.upper()


def run_label(kind, run):
    params = run.get("parameters", {})
    if kind == "compare":
        return display_name(run.get("controller", run.get("label", "")))
    parts = []
    for key, value in params.items():
        if key.endswith(".predefined_time"):
            parts.append("T = %s s" % value)
        elif key == "initial.eta":
            parts.append("eta0 = [%s]" % value.replace(" ", ""))
        else:
            parts.append("%s = %s" % (key.split(".")[-1], value))
    return ", ".join(parts) if parts else run.get("label", "")


def load_runs(folder):
    """[(label, timeseries, predefined_time or None)], kind."""
    manifest = os.path.join(folder, "study.json")
    runs = []
    if os.path.exists(manifest):
        with open(manifest) as f:
            study = json.load(f)
        kind = study.get("kind", "sweep")
        for run in study["runs"]:
            ts = os.path.join(folder, run["dir"], "timeseries.csv")
            if run.get("status") != "completed" or not os.path.exists(ts):
                continue
            runs.append((run_label(kind, run), read_timeseries(ts), run.get("predefined_time")))
        return runs, kind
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
    return [(label, read_timeseries(ts), T)], "run"


def mark_predefined_times(ax, runs, labelled=True):
    """Dotted vertical lines at each predefined time T, labelled above the axes."""
    for T in sorted({r[2] for r in runs if r[2] is not None}):
        ax.axvline(T, color="0.4", linestyle=":", linewidth=1.0)
        if labelled:
            ax.annotate("T=%g" % T, xy=(T, 1.0), xycoords=("data", "axes fraction"), xytext=(0, 2),
                        textcoords="offset points", fontsize=6, color="0.3", ha="center", va="bottom")


def three_panels(runs, columns, ylabels, title, zoom=None, mark_T=False):
    fig, axes = plt.subplots(3, 1, figsize=(7.5, 7.0), sharex=True)
    for index, (ax, column, ylabel) in enumerate(zip(axes, columns, ylabels)):
        for label, ts, _ in runs:
            if column in ts:
                ax.plot(ts["t"], ts[column], label=label, linewidth=1.1)
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
        if mark_T:
            mark_predefined_times(ax, runs, labelled=index == 0)
    t_end = max(float(ts["t"][-1]) for _, ts, _ in runs)
    axes[-1].set_xlim(0.0, min(t_end, zoom) if zoom else t_end)
    axes[-1].set_xlabel("t (s)")
    axes[0].set_title(title, pad=14 if mark_T else 6)
    axes[0].legend(fontsize=7, loc="best")
    fig.tight_layout()
    return fig


def trajectory_figure(runs):
    fig, ax = plt.subplots(figsize=(7.0, 6.5))
    ts0 = runs[0][1]
    ax.plot(ts0["y_d"], ts0["x_d"], "k--", linewidth=1.0, zorder=5, label="reference eta_d")
    for label, ts, _ in runs:
        line, = ax.plot(ts["y"], ts["x"], linewidth=1.1, label=label)
        ax.plot(ts["y"][0], ts["x"][0], "o", color=line.get_color(), markersize=4)
    ax.set_xlabel("y (m, east)")
    ax.set_ylabel("x (m, north)")
    ax.set_title("Trajectories in the plane (start marked)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    return fig


def adaptive_columns(runs):
    names = []
    for _, ts, _ in runs:
        for name in ts:
            if name.startswith("state_") and "hat" in name and name not in names:
                names.append(name)
    return names


def adaptive_figure(runs, names):
    fig, ax = plt.subplots(figsize=(7.5, 4.0))
    for label, ts, _ in runs:
        for name in names:
            if name in ts:
                ax.plot(ts["t"], ts[name], linewidth=1.1, label="%s: %s" % (label, name[len("state_"):]))
    mark_predefined_times(ax, runs)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("estimate (N)")
    ax.set_title("Adaptive estimate of the disturbance bound")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    return fig


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("folder")
    parser.add_argument("--out", help="figure folder (default FOLDER/figures)")
    parser.add_argument("--formats", default="png,svg")
    parser.add_argument("--zoom", type=float, default=None,
                        help="time span of the error and sliding figures (default: 10 s or 2.5 T, whichever is larger)")
    args = parser.parse_args(argv)

    runs, kind = load_runs(args.folder)
    if not runs:
        raise SystemExit("plot.py: no completed run with a timeseries.csv in %s" % args.folder)
    out = args.out or os.path.join(args.folder, "figures")
    os.makedirs(out, exist_ok=True)
    formats = [f.strip() for f in args.formats.split(",") if f.strip()]

    Ts = [r[2] for r in runs if r[2] is not None]
    zoom = args.zoom if args.zoom else max(10.0, 2.5 * max(Ts)) if Ts else 10.0
    figures = {
        "trajectory": trajectory_figure(runs),
        "errors": three_panels(runs, ["e_x", "e_y", "e_psi"], ["e_x (m)", "e_y (m)", "e_psi (rad)"],
                               "Tracking errors eta - eta_d (first %g s)" % zoom, zoom=zoom, mark_T=True),
        "sliding": three_panels(runs, ["s_x", "s_y", "s_psi"], ["s_x (m/s)", "s_y (m/s)", "s_psi (rad/s)"],
                                "Sliding variables (first %g s)" % zoom, zoom=zoom, mark_T=True),
        "inputs": three_panels(runs, ["tau_X", "tau_Y", "tau_N"], ["tau_X (N)", "tau_Y (N)", "tau_N (N m)"],
                               "Control inputs (applied)", mark_T=True),
        "wave_loads": three_panels(runs, ["d_X", "d_Y", "d_N"], ["d_X (N)", "d_Y (N)", "d_N (N m)"],
                                   "Disturbance loads (body frame)"),
        "velocity": three_panels(runs, ["u", "v", "r"], ["u (m/s)", "v (m/s)", "r (rad/s)"], "Velocities"),
    }
    names = adaptive_columns(runs)
    if names:
        figures["adaptive"] = adaptive_figure(runs, names)

    for name, fig in figures.items():
        for fmt in formats:
            path = os.path.join(out, "%s.%s" % (name, fmt))
            fig.savefig(path, dpi=120)
            print(path)
        plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
