"""examples/python/table2_fig5.py prints Table 2 with the CLI's numbers and draws Fig. 5."""
import os
import subprocess
import sys

import usvtrack
from conftest import SOURCE_DIR, cli_run_5_1  # noqa: F401 (fixture)


def test_the_example_prints_the_pt_ntsmc_row_of_the_cli_and_draws_the_figure(tmp_path, cli_run_5_1):
    _, summary = cli_run_5_1
    figure = tmp_path / "fig5.png"
    done = subprocess.run([sys.executable, os.path.join(SOURCE_DIR, "examples", "python", "table2_fig5.py"),
                           str(figure)], capture_output=True, text=True, cwd=tmp_path,
                          env=dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(usvtrack.__file__))))
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    ours = lines[lines.index(next(line for line in lines if line.startswith("pt-ntsmc"))) + 1]
    assert ours.split()[1:] == [f"{v:.4f}" for v in summary["metrics"]["iae"]]
    assert figure.stat().st_size > 10000
    assert figure.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
