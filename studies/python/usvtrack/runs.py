"""usvtrack.run: one run of a scenario, as `usvtrack run` does it."""
import os
import tempfile

from . import _core
from .result import Result


def run(scenario, out=None, force=False):
    """Runs the scenario and returns its Result.

    out: the output folder, made ready as `usvtrack run --out DIR` does (new or empty, or with
        force=True replacing what a usvtrack command wrote there) and kept; None: a temporary
        folder, removed once its files are read.
    A run the solver stops is a Result with status "failed" (the command line's exit status 1);
    bad input raises ConfigError before anything is written.
    """
    if out is None:
        with tempfile.TemporaryDirectory(prefix="usvtrack-run-") as folder:
            record = _core.run_scenario(scenario, folder, "owned")
            return Result.read(record, folder, keep_folder=False)
    folder = os.fspath(out)
    record = _core.run_scenario(scenario, folder, "replace" if force else "fresh")
    return Result.read(record, folder, keep_folder=True)
