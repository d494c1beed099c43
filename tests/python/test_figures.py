"""Figures from Python are the command's figures: figures=True (or draw_figures on a folder) draws
with scripts/plot.py the files `usvtrack sweep` draws for the same study."""
import os

import pytest

import usvtrack
from conftest import cli, config

GRID = {"pt-ntsmc.predefined_time": [2, 3]}


def figure_names(folder):
    return sorted(f for f in os.listdir(folder / "figures") if f.endswith((".png", ".svg")))


def test_a_sweep_draws_the_figures_the_command_draws(tmp_path):
    done = cli("sweep", "--config", config("paper-5.1.ini"), "--set", "simulation.duration=4", "--grid",
               "pt-ntsmc.predefined_time=2,3", "--out", str(tmp_path / "cli"))
    assert done.returncode == 0, done.stderr
    scenario = usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides={"simulation.duration": 4})
    study = usvtrack.sweep(scenario, GRID, out=tmp_path / "py", figures=True)
    assert study.failed == 0
    names = figure_names(tmp_path / "py")
    assert names and names == figure_names(tmp_path / "cli")
    for name in names:
        data = (tmp_path / "py" / "figures" / name).read_bytes()
        assert data.startswith(b"\x89PNG") if name.endswith(".png") else b"<svg" in data[:2000]


def test_draw_figures_draws_a_finished_run_and_refuses_what_it_cannot(tmp_path):
    r = usvtrack.run(usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides={"simulation.duration": 4}),
                     out=tmp_path / "run")
    drawn = usvtrack.draw_figures(r.folder)
    assert drawn and all(os.path.getsize(f) > 0 for f in drawn)
    with pytest.raises(usvtrack.ConfigError, match="figures=True"):
        usvtrack.sweep(usvtrack.Scenario.from_config(config("paper-5.1.ini")), GRID, figures=True)
    (tmp_path / "bad.py").write_text("import sys\nsys.exit(3)\n")
    with pytest.raises(usvtrack.IoError, match="figures of"):
        usvtrack.draw_figures(r.folder, script=tmp_path / "bad.py")


def test_a_falsify_search_draws_its_convergence_and_its_map(tmp_path):
    out = tmp_path / "falsify"
    done = cli("falsify", "--config", config("paper-5.1.ini"), "--set", "simulation.duration=0.2",
               "--claim", "start=always[0, 0] x <= 2", "--range", "initial.eta.x=-3,4",
               "--range", "initial.eta.y=-3,1", "--budget-runs", "8", "--map", "initial.eta.x,initial.eta.y",
               "--map-points", "3", "--out", str(out))
    assert done.returncode == 0, done.stderr
    names = figure_names(out)
    assert names == ["falsify_convergence.png", "falsify_convergence.svg", "falsify_map.png", "falsify_map.svg"]
    assert (out / "figures" / "falsify_map.png").read_bytes().startswith(b"\x89PNG")
