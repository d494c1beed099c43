#!/usr/bin/env python3
"""Figures of a verified run (usvtrack verify): V1, dV1/dt, ||s|| against the boundary layer h,
and, for the adaptive law, V3 with dV3/dt against -Upsilon V3^(1/2).

usage: plot_claims.py [--] RUN_DIR    (reads RUN_DIR/timeseries.csv, writes RUN_DIR/claims_*.png)
Exit status 3 when matplotlib cannot be imported, 2 on bad input."""
import csv
import os
import sys


def read_columns(path):
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        cols = {name: [] for name in header}
        for row in reader:
            for name, cell in zip(header, row):
                cols[name].append(float(cell) if cell not in ("", "nan") else float("nan"))
    return cols


def main(argv):
    if len(argv) == 3 and argv[1] == "--":  # plot_claims.py -- -dash: a folder whose name begins with '-'
        argv = [argv[0], argv[2]]
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    run_dir = argv[1]
    path = os.path.join(run_dir, "timeseries.csv")
    if not os.path.isfile(path):
        print(f"plot_claims.py: no {path}", file=sys.stderr)
        return 2
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        print(f"plot_claims.py: matplotlib is not available: {e}", file=sys.stderr)
        return 3
    c = read_columns(path)
    t = c["t"]

    def save(fig, name):
        fig.tight_layout()
        fig.savefig(os.path.join(run_dir, name), dpi=120)
        plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.plot(t, c["V1"], lw=1)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("V1 = s^T s / 2  (eq. 33)")
    ax.set_yscale("symlog", linthresh=1e-12)
    ax.grid(True, alpha=0.3)
    save(fig, "claims_V1.png")

    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.plot(t, c["dV1_dt"], lw=0.8)
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("dV1/dt = s^T s_dot  (eqs. 34-36)")
    ax.set_yscale("symlog", linthresh=1e-10)
    ax.grid(True, alpha=0.3)
    save(fig, "claims_dV1.png")

    fig, ax = plt.subplots(figsize=(7, 3.5))
    for name in ("s_x", "s_y", "s_psi"):
        ax.plot(t, [abs(v) for v in c[name]], lw=0.8, label="|" + name + "|")
    ax.plot(t, c["layer_h"], "k--", lw=1, label="layer h (eq. 53)")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("|s_i|")
    ax.set_yscale("log")
    ax.legend(loc="best", fontsize=8)
    ax.grid(True, alpha=0.3)
    save(fig, "claims_s.png")

    if "V3" in c:
        fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
        a1.plot(t, c["V3"], lw=1)
        a1.set_ylabel("V3  (eq. 45)")
        a1.set_yscale("log")
        a1.grid(True, alpha=0.3)
        a2.plot(t, c["dV3_dt"], lw=0.8, label="dV3/dt")
        a2.plot(t, c["minus_Upsilon_sqrt_V3"], lw=0.8, label="-Upsilon V3^(1/2)  (eq. 52)")
        a2.set_yscale("symlog", linthresh=1e-8)
        a2.set_xlabel("t [s]")
        a2.legend(loc="best", fontsize=8)
        a2.grid(True, alpha=0.3)
        save(fig, "claims_V3.png")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
