"""scripts/plot.py's ensemble figures read at 30 members and at 1000: each axis spans where the values lie
(a settling ECDF of times near 3 s in 50 s runs is drawn over those seconds, not over the run), points fade
with their number, and a paired comparison and a Saltelli design get their own figures. Drawn from made-up
tables (no simulation), so the test takes a second or two."""
import csv
import importlib.util
import json
import os

import numpy as np
import pytest

from conftest import SOURCE_DIR

A, B = "adaptive-pt-ntsmc", "ai-ftsmc[anti_windup=conditional]"
KEYS = ["initial.eta.x", "waves.significant_height"]


@pytest.fixture(scope="module")
def plot():
    spec = importlib.util.spec_from_file_location("plot", os.path.join(SOURCE_DIR, "scripts", "plot.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def write_csv(path, header, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)


def made_up_ensemble(folder, members, censored_psi=0.2):
    """An ensemble folder of two paired controllers whose runs all settle near 3 s of 50 s runs."""
    rng = np.random.default_rng(members)
    os.makedirs(folder)
    header = ["index", "member", "variant"] + KEYS + ["controller", "status", "iae_x", "iae_y", "iae_psi",
                                                      "convergence_time_x", "convergence_time_y", "convergence_time_psi",
                                                      "convergence_time_overall", "t_final"]
    rows, runs = [], []
    for m in range(members):
        x, h = rng.uniform(-3, 1), rng.uniform(0.01, 0.04)
        for k, variant in enumerate((A, B)):
            iae = np.abs(x) * (0.8 if k == 0 else 1.0) + rng.uniform(0.0, 0.1, 3)
            t = 3.0 + rng.normal(0.0, 0.1, 3)
            psi = "" if rng.uniform() < censored_psi else "%.6g" % t[2]
            overall = "" if psi == "" else "%.6g" % max(t)
            rows.append([len(rows), m, variant, "%.6g" % x, "%.6g" % h, variant.split("[")[0], "completed",
                         *("%.6g" % v for v in iae), "%.6g" % t[0], "%.6g" % t[1], psi, overall, 50])
            runs.append({"index": len(runs), "status": "completed", "dir": "runs/%d" % m})
    write_csv(os.path.join(folder, "runs.csv"), header, rows)
    with open(os.path.join(folder, "study.json"), "w") as f:
        json.dump({"kind": "ensemble", "grid_keys": KEYS, "runs": runs}, f)
    comparison = [[A, B, metric, members, 1.0, 1.2, -0.2, -0.25, -0.15, 0.83, 0.8, 0.86, 17, 12, 22,
                   int(0.7 * members), 0.7, 0.65, 0.75] for metric in ("iae_x", "iae_y", "iae_psi")]
    write_csv(os.path.join(folder, "comparison.csv"),
              ["a", "b", "metric", "pairs", "mean_a", "mean_b", "difference_mean", "difference_low", "difference_high",
               "ratio_mean", "ratio_low", "ratio_high", "reduction_mean", "reduction_low", "reduction_high", "wins",
               "win_rate", "win_low", "win_high"], comparison)
    sensitivity = [[v, metric, key, members // 4, 0.5, 0.4, 0.6, 0.7, 0.6, 0.8]
                   for v in (A, B) for metric in ("iae_x", "iae_y", "iae_psi") for key in KEYS]
    write_csv(os.path.join(folder, "sensitivity.csv"),
              ["variant", "metric", "key", "base_points", "first", "first_low", "first_high", "total", "total_low",
               "total_high"], sensitivity)


@pytest.mark.parametrize("members", [30, 1000])
def test_the_ensemble_figures_span_the_data_and_fade_their_points_with_their_number(tmp_path, plot, members):
    folder = str(tmp_path / "ensemble")
    made_up_ensemble(folder, members)
    figures = plot.ensemble_figures(folder, plot.load_study(folder))
    assert set(figures) == {"ensemble_iae", "ensemble_settling_ecdf", "ensemble_iae_vs_draws",
                            "paired_adaptive_pt_ntsmc_vs_ai_ftsmc_anti_windup_conditional", "sensitivity"}
    # Every settling lies near 3 s of 50 s runs: the ECDF's axis spans those seconds.
    for ax in figures["ensemble_settling_ecdf"].axes:
        low, high = ax.get_xlim()
        assert 2.0 < low < 3.0 and 3.0 < high < 4.0, (low, high)
    # A censored heading keeps its curve below 1; x settles in every member.
    psi = figures["ensemble_settling_ecdf"].axes[2]
    assert max(max(line.get_ydata()) for line in psi.get_lines()) < 1.0
    assert max(figures["ensemble_settling_ecdf"].axes[0].get_lines()[0].get_ydata()) == 1.0
    # The histograms' axis is the range of the values, not from 0.
    low, high = figures["ensemble_iae"].axes[0].get_xlim()
    assert low > -0.5 and high < 3.5
    # The points of a thousand members are faint, those of thirty distinct.
    alphas = [c.get_alpha() for ax in figures["ensemble_iae_vs_draws"].axes for c in ax.collections]
    assert alphas and all(a == pytest.approx(plot.marker_alpha(members)) for a in alphas)
    assert (max(alphas) < 0.1) if members == 1000 else (max(alphas) > 0.8)
    # The paired figure holds each metric's mean interval and win rate; the sensitivity one a panel per metric.
    paired = figures["paired_adaptive_pt_ntsmc_vs_ai_ftsmc_anti_windup_conditional"]
    texts = [t.get_text() for t in paired.axes[0].texts]
    assert texts.count("wins 70% [65, 75]") == 3
    assert len(figures["sensitivity"].axes) == 6
    for fig in figures.values():
        plot.plt.close(fig)


def test_a_far_value_does_not_squeeze_the_rest_into_a_corner(plot):
    values = np.concatenate([np.linspace(1.0, 2.0, 999), [1000.0]])
    (low, high), outside = plot.shown_range(values)
    assert outside == 1 and high < 3.0
    (low, high), outside = plot.shown_range(values[:30])  # few values: all of them shown
    assert outside == 0 and low < 1.0 and high > 1.03
