"""Ctrl-C (SIGINT) during a study or a run called from Python: the study stops handing out runs
and keeps the finished ones in its journal, resume=True completes it to the outputs an
uninterrupted study writes, a run writes nothing, and Python's own handler is back afterwards."""
import os
import signal
import threading
import time

import pytest

import usvtrack
from conftest import config

GRID = {"adaptive-pt-ntsmc.predefined_time": [1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5]}
BASE = {"simulation.duration": 8, "output.timeseries": False}


def interrupt_when(ready):
    """Sends SIGINT to this process once ready() holds (polled on a thread)."""
    def watch():
        deadline = time.monotonic() + 120
        while not ready() and time.monotonic() < deadline:
            time.sleep(0.002)
        os.kill(os.getpid(), signal.SIGINT)
    thread = threading.Thread(target=watch, daemon=True)
    thread.start()
    return thread


def journaled_runs(folder):
    try:
        with open(folder / "journal") as f:
            return sum(1 for line in f if line.startswith("run\t"))
    except FileNotFoundError:
        return 0


def test_an_interrupted_sweep_resumes_to_the_uninterrupted_runs_csv(tmp_path):
    scenario = usvtrack.Scenario.from_config(config("paper-5.2.ini"), overrides=BASE)
    whole = usvtrack.sweep(scenario, GRID, out=tmp_path / "whole", jobs=1)
    assert whole.count == 8

    folder = tmp_path / "stopped"
    watcher = interrupt_when(lambda: journaled_runs(folder) >= 2)
    with pytest.raises(usvtrack.Interrupted) as raised:
        usvtrack.sweep(scenario, GRID, out=folder, jobs=1)
    watcher.join()
    stopped = raised.value
    assert isinstance(stopped, KeyboardInterrupt)
    assert stopped.signal == signal.SIGINT and stopped.resumable and stopped.folder == str(folder)
    assert 2 <= stopped.done < stopped.total == 8
    assert stopped.done == journaled_runs(folder)
    assert "resume=True" in str(stopped)
    assert not (folder / "runs.csv").exists()  # an unfinished study writes no tables
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler

    with pytest.raises(usvtrack.ConfigError, match="holds a study"):
        usvtrack.sweep(scenario, GRID, out=folder, jobs=1)
    resumed = usvtrack.sweep(scenario, GRID, out=folder, resume=True, jobs=2)
    assert (resumed.count, resumed.failed) == (8, 0)
    assert (folder / "runs.csv").read_bytes() == (tmp_path / "whole" / "runs.csv").read_bytes()


def test_resume_needs_the_journal_of_a_study_and_excludes_force(tmp_path):
    scenario = usvtrack.Scenario.from_config(config("paper-5.2.ini"), overrides=BASE)
    with pytest.raises(usvtrack.ConfigError, match="holds no study journal"):
        usvtrack.sweep(scenario, GRID, out=tmp_path / "none", resume=True)
    with pytest.raises(usvtrack.ConfigError, match="exclude each other"):
        usvtrack.sweep(scenario, GRID, out=tmp_path / "none", resume=True, force=True)
    with pytest.raises(usvtrack.ConfigError, match="resumes from its folder"):
        usvtrack.sweep(scenario, GRID, resume=True)


def test_an_interrupted_run_writes_nothing_and_the_next_call_runs_to_the_end(tmp_path):
    long_run = usvtrack.Scenario.from_config(config("paper-5.2.ini"),
                                             overrides={"simulation.duration": 2000, "output.timeseries": False})
    start = time.monotonic()
    watcher = interrupt_when(lambda: time.monotonic() - start > 0.3)
    with pytest.raises(usvtrack.Interrupted) as raised:
        usvtrack.run(long_run, out=tmp_path / "run")
    watcher.join()
    assert raised.value.signal == signal.SIGINT and not raised.value.resumable
    assert "the run stopped at t = " in str(raised.value)
    assert not (tmp_path / "run").exists()
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
    # The signal of the call is forgotten: the next run is not stopped by it.
    short = usvtrack.run(usvtrack.Scenario.from_config(config("paper-5.2.ini"), overrides=BASE))
    assert short.completed and short.t_final == 8
