"""A call that writes a folder is one command: the folder is locked against other writers while
the call runs, force=True replaces what a usvtrack call wrote there, and at the end of the call the
folder is free again (a notebook reruns into the same folder), with nothing of the old contents left."""
import os
import signal
import subprocess
import sys
import time

import pytest

import usvtrack
from conftest import config

SHORT = {"simulation.duration": 2}


def test_the_same_folder_is_written_again_with_force_and_keeps_only_the_new_run(tmp_path):
    folder = tmp_path / "run"
    first = usvtrack.run(usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides=SHORT), out=folder)
    with pytest.raises(usvtrack.ConfigError, match="exists and is not empty; use --force"):
        usvtrack.run(usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides=SHORT), out=folder)
    second = usvtrack.run(usvtrack.Scenario.from_config(config("paper-5.1.ini"),
                                                         overrides={"simulation.duration": 3}), out=folder, force=True)
    assert (first.t_final, second.t_final) == (2, 3)
    assert sorted(os.listdir(folder)) == [".usvtrack", ".usvtrack-files", "summary.json", "timeseries.csv"]
    assert second.timeseries["t"][-1] == 3


def test_bad_input_after_force_puts_the_previous_output_back(tmp_path):
    folder = tmp_path / "study"
    scenario = usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides=SHORT)
    usvtrack.sweep(scenario, {"pt-ntsmc.predefined_time": [2, 3]}, out=folder)
    before = (folder / "runs.csv").read_bytes()
    with pytest.raises(usvtrack.ConfigError):
        usvtrack.sweep(scenario, {"pt-ntsmc.predefined_time": [-1]}, out=folder, force=True)
    assert (folder / "runs.csv").read_bytes() == before
    assert not [name for name in os.listdir(folder) if name.startswith(".replaced-")]


def test_a_folder_is_locked_against_another_process_while_a_call_writes_it(tmp_path):
    folder = tmp_path / "long"
    writer = subprocess.Popen(
        [sys.executable, "-c",
         "import sys, usvtrack\n"
         "s = usvtrack.Scenario.from_config(sys.argv[1], overrides={'simulation.duration': 3000,"
         " 'output.timeseries': False})\n"
         "usvtrack.run(s, out=sys.argv[2])\n", config("paper-5.2.ini"), str(folder)],
        env=os.environ.copy(), stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 60
        while not (folder / ".usvtrack").exists() and time.monotonic() < deadline:
            time.sleep(0.01)
        with pytest.raises(usvtrack.ConfigError, match=f"is being written by another usvtrack \\(pid {writer.pid}\\)"):
            usvtrack.run(usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides=SHORT), out=folder,
                         force=True)
    finally:
        writer.send_signal(signal.SIGINT)
        _, err = writer.communicate(timeout=60)
    assert writer.returncode != 0 and "Interrupted" in err and "nothing was written" in err
    assert not folder.exists()  # the interrupted run made it and wrote nothing into it


def test_force_refuses_a_folder_with_a_file_usvtrack_did_not_write_and_leaves_it_as_it_was(tmp_path):
    folder = tmp_path / "run"
    usvtrack.run(usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides=SHORT), out=folder)
    (folder / "analysis").mkdir()
    (folder / "analysis" / "notebook.ipynb").write_text("{}")
    before = (folder / "summary.json").read_bytes()
    with pytest.raises(usvtrack.ConfigError, match=r"analysis/notebook.ipynb \(not written by usvtrack\)"):
        usvtrack.run(usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides=SHORT), out=folder, force=True)
    assert (folder / "summary.json").read_bytes() == before
    assert (folder / "analysis" / "notebook.ipynb").read_text() == "{}"
