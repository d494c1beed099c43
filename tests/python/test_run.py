"""usvtrack.run gives the numbers and the files of `usvtrack run`, the same doubles and bytes."""
import json
import math
import os
import subprocess
import sys

import numpy
import pytest

import usvtrack
from conftest import SOURCE_DIR, cli, cli_run_5_1, config, without_wall_time  # noqa: F401 (fixture)


@pytest.fixture(scope="module")
def python_run_5_1(tmp_path_factory):
    folder = tmp_path_factory.mktemp("python-5.1") / "run"
    return usvtrack.run(usvtrack.Scenario.from_config(config("paper-5.1.ini")), out=folder)


def test_the_metrics_are_the_doubles_of_the_cli_summary(cli_run_5_1, python_run_5_1):
    _, summary = cli_run_5_1
    assert python_run_5_1.status == "completed"
    assert python_run_5_1.metrics["iae"] == summary["metrics"]["iae"]
    assert python_run_5_1.metrics["itae"] == summary["metrics"]["itae"]
    assert python_run_5_1.metrics == summary["metrics"]


def test_the_summary_is_the_cli_summary_but_for_wall_time(cli_run_5_1, python_run_5_1):
    _, summary = cli_run_5_1
    assert without_wall_time(python_run_5_1.summary) == without_wall_time(summary)
    assert python_run_5_1.events == summary["events"]


def test_the_files_are_those_of_the_cli_byte_for_byte(cli_run_5_1, python_run_5_1):
    folder, _ = cli_run_5_1
    for name in ["timeseries.csv"]:
        with open(folder / name, "rb") as a, open(os.path.join(python_run_5_1.folder, name), "rb") as b:
            assert a.read() == b.read(), name


def test_the_timeseries_holds_every_column_of_timeseries_csv(cli_run_5_1, python_run_5_1):
    folder, _ = cli_run_5_1
    with open(folder / "timeseries.csv") as f:
        header = f.readline().strip().split(",")
        first = [float(v) if v else math.nan for v in f.readline().strip().split(",")]
    series = python_run_5_1.timeseries
    assert list(series) == header
    rows = {len(a) for a in series.values()}
    assert rows == {python_run_5_1.metrics["input_statistics_samples"]}
    assert numpy.array_equal([series[name][0] for name in header], first, equal_nan=True)
    assert series["t"][-1] == python_run_5_1.t_final
    assert all(a.dtype == numpy.float64 for a in series.values())


def test_to_pandas_has_the_columns_and_rows_of_the_timeseries(python_run_5_1):
    pandas = pytest.importorskip("pandas")
    frame = python_run_5_1.to_pandas()
    assert isinstance(frame, pandas.DataFrame)
    assert list(frame.columns) == list(python_run_5_1.timeseries)
    assert numpy.array_equal(frame["t"].to_numpy(), python_run_5_1.timeseries["t"])


def test_the_one_line_of_the_readme_prints_the_iae_of_the_cli(cli_run_5_1):
    _, summary = cli_run_5_1
    line = ("import usvtrack; r = usvtrack.run(usvtrack.Scenario.from_config('configs/paper-5.1.ini')); "
            "print(r.metrics['iae'])")
    done = subprocess.run([sys.executable, "-c", line], capture_output=True, text=True, cwd=SOURCE_DIR,
                          env=dict(os.environ))
    assert done.returncode == 0, done.stderr
    assert done.stdout == f"{summary['metrics']['iae']}\n"


def test_an_override_changes_the_run_as_set_does(tmp_path, python_run_5_1):
    scenario = usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides={"pt-ntsmc.predefined_time": 3})
    assert scenario.overrides == ["pt-ntsmc.predefined_time=3"]
    result = usvtrack.run(scenario)
    assert result.folder is None
    assert result.summary["scenario"]["pt-ntsmc.predefined_time"] == "3"
    assert result.metrics["predefined_time"] == 3.0
    assert result.metrics["iae"] != python_run_5_1.metrics["iae"]
    done = cli("run", "--config", config("paper-5.1.ini"), "--set", "pt-ntsmc.predefined_time=3",
               "--out", str(tmp_path / "cli"))
    assert done.returncode == 0, done.stderr
    with open(tmp_path / "cli" / "summary.json") as f:
        assert result.metrics == json.load(f)["metrics"]


def test_a_temporary_folder_is_removed_after_the_run():
    result = usvtrack.run(usvtrack.Scenario.from_config(config("paper-5.1.ini"),
                                                        overrides={"simulation.duration": 2}))
    assert result.folder is None
    assert result.summary["scenario"]["simulation.duration"] == "2"
    assert result.timeseries["t"][-1] == 2.0
