"""Table 2 and Fig. 5 of the paper (section 5.1) from Python, notebook style.

Runs PT-NTSMC, AI-FTSMC and FTSMC on configs/paper-5.1.ini through the usvtrack module, prints
Table 2 (IAE per DOF, ours beside the paper's) and draws Fig. 5 (the tracking errors) with
matplotlib from the returned arrays. From the source tree:

    PYTHONPATH=build/python /usr/bin/python3 examples/python/table2_fig5.py [OUTPUT.png]
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")  # a file, not a window
import matplotlib.pyplot as plt  # noqa: E402

import usvtrack  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
CONFIG = os.path.join(HERE, "..", "..", "configs", "paper-5.1.ini")
# Table 2 as the paper prints it (configs/reproduce.ini, [section-5-1]).
PAPER_IAE = {"pt-ntsmc": (0.4090, 0.6701, 0.2006),
             "ai-ftsmc": (0.5402, 0.9785, 0.2748),
             "ftsmc": (0.6176, 1.1188, 0.3142)}

# %% One run per controller, as `usvtrack compare --controllers pt-ntsmc,ai-ftsmc,ftsmc` runs them.
base = usvtrack.Scenario.from_config(CONFIG)
results = {name: usvtrack.run(base.with_overrides({"controller.name": name})) for name in PAPER_IAE}

# %% Table 2: IAE per DOF.
print(f"{'controller':<10} {'':<6} {'IAE_x':>8} {'IAE_y':>8} {'IAE_psi':>8}")
for name, result in results.items():
    print(f"{name:<10} {'paper':<6} " + " ".join(f"{v:8.4f}" for v in PAPER_IAE[name]))
    print(f"{'':<10} {'ours':<6} " + " ".join(f"{v:8.4f}" for v in result.metrics["iae"]))

# %% Fig. 5: the tracking errors e_x, e_y, e_psi against time, the first 4 s.
figure, axes = plt.subplots(3, 1, sharex=True, figsize=(7, 7))
for name, result in results.items():
    series = result.timeseries
    shown = series["t"] <= 4
    for axis, column, label in zip(axes, ["e_x", "e_y", "e_psi"], ["e_x (m)", "e_y (m)", "e_psi (rad)"]):
        axis.plot(series["t"][shown], series[column][shown], label=name)
        axis.set_ylabel(label)
axes[0].legend()
axes[-1].set_xlabel("t (s)")
figure.suptitle("Fig. 5: tracking errors, section 5.1 (T = 1 s)")
output = sys.argv[1] if len(sys.argv) > 1 else "fig5.png"
figure.savefig(output, dpi=120)
print(f"wrote {output}")
