"""What the tests of the Python module share: the executable they compare it with, the source
tree's configs, and runs of that executable (each made once per test file)."""
import json
import os
import subprocess

import pytest

SOURCE_DIR = os.environ.get("USVTRACK_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
CLI = os.environ.get("USVTRACK_CLI", os.path.join(SOURCE_DIR, "build", "usvtrack"))


def config(name):
    """The absolute path of configs/NAME in the source tree."""
    return os.path.abspath(os.path.join(SOURCE_DIR, "configs", name))


def cli(*args, cwd=None):
    """Runs the usvtrack executable; returns the CompletedProcess (text, not checked)."""
    return subprocess.run([CLI, *args], capture_output=True, text=True, cwd=cwd)


def cli_error(*args):
    """The message the executable prints for bad input, without its "usvtrack: " prefix."""
    done = cli(*args)
    assert done.returncode == 2, done.stderr
    line = done.stderr.strip().splitlines()[-1]
    assert line.startswith("usvtrack: ")
    return line[len("usvtrack: "):]


def without_wall_time(value):
    """A summary without its wall-clock times, the only numbers two equal runs do not share."""
    if isinstance(value, dict):
        return {k: without_wall_time(v) for k, v in value.items() if k != "wall_s"}
    if isinstance(value, list):
        return [without_wall_time(v) for v in value]
    return value


@pytest.fixture(scope="module")
def cli_run_5_1(tmp_path_factory):
    """`usvtrack run --config configs/paper-5.1.ini`: its folder and summary."""
    folder = tmp_path_factory.mktemp("cli-5.1") / "run"
    done = cli("run", "--config", config("paper-5.1.ini"), "--out", str(folder))
    assert done.returncode == 0, done.stderr
    with open(folder / "summary.json") as f:
        return folder, json.load(f)
