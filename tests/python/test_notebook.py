"""examples/notebooks/robustness.ipynb runs from top to bottom (Jupyter's nbclient, as `jupyter nbconvert
--execute` runs it) with the Python module, and its tables are those of the `usvtrack ensemble` command it
prints, byte for byte: the Python path of a robustness study stays working."""
import json
import os

import nbformat
import pytest
from nbclient import NotebookClient

import usvtrack
from conftest import SOURCE_DIR, cli

NOTEBOOK = os.path.join(SOURCE_DIR, "examples", "notebooks", "robustness.ipynb")
TABLES = ("runs.csv", "statistics.csv", "comparison.csv", "claims.csv", "sensitivity.csv")


def test_the_notebook_runs_and_its_tables_are_the_commands(tmp_path):
    out, command = tmp_path / "notebook-study", tmp_path / "command.json"
    environment = {"ROBUSTNESS_BASE_POINTS": "2", "ROBUSTNESS_DURATION": "1", "ROBUSTNESS_OUT": str(out),
                   "ROBUSTNESS_FIGURES": "0", "ROBUSTNESS_JOBS": "2", "ROBUSTNESS_COMMAND": str(command),
                   "USVTRACK_SOURCE_DIR": os.path.abspath(SOURCE_DIR), "PYDEVD_DISABLE_FILE_VALIDATION": "1",
                   "PYTHONPATH": os.path.dirname(os.path.dirname(usvtrack.__file__))}
    saved = {k: os.environ.get(k) for k in environment}
    os.environ.update(environment)  # the kernel inherits this process's environment
    try:
        notebook = nbformat.read(NOTEBOOK, as_version=4)
        NotebookClient(notebook, timeout=120, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}).execute()
    finally:
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v
    printed = "".join(o.get("text", "") for c in notebook.cells if c.cell_type == "code" for o in c.get("outputs", []))
    assert "32 runs (16 members of 6 drawn keys, 2 controllers), 0 failed" in printed  # 2 base points x (6 + 2)
    assert "usvtrack ensemble --config" in printed

    arguments = json.loads(command.read_text())
    done = cli(*arguments, "--jobs", "1", "--no-figures", "--quiet", "--out", str(tmp_path / "cli-study"))
    assert done.returncode == 0, done.stderr
    for name in TABLES:
        assert (out / name).read_bytes() == (tmp_path / "cli-study" / name).read_bytes(), name


def test_the_notebook_is_stored_without_outputs():
    """A committed notebook holds no results: what it shows is what this build computes when it runs."""
    notebook = nbformat.read(NOTEBOOK, as_version=4)
    nbformat.validate(notebook)
    for cell in notebook.cells:
        if cell.cell_type == "code":
            assert cell.outputs == [] and cell.execution_count is None
