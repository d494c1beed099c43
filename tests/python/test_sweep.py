"""usvtrack.sweep is `usvtrack sweep`: the same runs.csv, byte for byte, for any number of jobs."""
import numpy
import pytest

import usvtrack
from conftest import cli, cli_error, config

GRID = {"pt-ntsmc.predefined_time": [1, 2, 3]}
BASE = {"simulation.duration": 5}


@pytest.fixture(scope="module")
def cli_sweep(tmp_path_factory):
    folder = tmp_path_factory.mktemp("cli-sweep") / "study"
    done = cli("sweep", "--config", config("paper-5.1.ini"), "--set", "simulation.duration=5",
               "--grid", "pt-ntsmc.predefined_time=1,2,3", "--jobs", "2", "--no-figures", "--out", str(folder))
    assert done.returncode == 0, done.stderr
    return folder


@pytest.mark.parametrize("jobs", [1, 2])
def test_runs_csv_is_the_cli_one_byte_for_byte(tmp_path, cli_sweep, jobs):
    scenario = usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides=BASE)
    study = usvtrack.sweep(scenario, GRID, out=tmp_path / "study", jobs=jobs)
    assert (study.count, study.failed) == (3, 0)
    assert (tmp_path / "study" / "runs.csv").read_bytes() == (cli_sweep / "runs.csv").read_bytes()
    assert (tmp_path / "study" / "journal").exists()


def test_the_rows_are_the_numbers_of_runs_csv(cli_sweep):
    study = usvtrack.sweep(usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides=BASE), GRID)
    assert study.folder is None
    with open(cli_sweep / "runs.csv") as f:
        header = f.readline().strip().split(",")
    assert list(study.runs) == header
    assert numpy.array_equal(study.runs["pt-ntsmc.predefined_time"], [1.0, 2.0, 3.0])
    assert study.runs["iae_x"].dtype == numpy.float64
    assert list(study.runs["status"]) == ["completed"] * 3


def test_a_sweep_s_index_and_counts_are_integers(cli_sweep):
    study = usvtrack.sweep(usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides=BASE), GRID)
    assert study.runs["index"].dtype == numpy.int64
    assert list(study.runs["index"]) == [0, 1, 2]
    for column in ("steps", "rhs_evals", "tolerance_crossings_x"):
        assert study.runs[column].dtype == numpy.int64, column
    assert study.runs["pt-ntsmc.predefined_time"].dtype == numpy.float64  # a real key stays a real
    assert study.runs["converged"].dtype == numpy.float64  # a 1/0 flag is a proportion


def test_a_grid_key_also_overridden_is_refused_as_by_the_cli(tmp_path):
    scenario = usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides={"pt-ntsmc.predefined_time": 2})
    with pytest.raises(usvtrack.ConfigError) as caught:
        usvtrack.sweep(scenario, GRID)
    assert str(caught.value) == cli_error("sweep", "--config", config("paper-5.1.ini"), "--set",
                                          "pt-ntsmc.predefined_time=2", "--grid", "pt-ntsmc.predefined_time=1,2,3",
                                          "--out", str(tmp_path / "out"))


def test_a_study_runs_the_config_its_scenario_read_not_the_file_as_it_is_now(tmp_path):
    path = tmp_path / "edited.ini"
    path.write_text("[simulation]\nduration = 0.3\n[output]\ntimeseries = false\n")
    scenario = usvtrack.Scenario.from_config(path)
    path.write_text("[simulation]\nduration = 5\n")
    study = usvtrack.sweep(scenario, {"pt-ntsmc.predefined_time": [1, 2]})
    assert list(study.runs["duration"]) == [0.3, 0.3]
    path.unlink()  # with_overrides reads no file either
    shorter = usvtrack.sweep(scenario.with_overrides({"simulation.duration": 0.2}), {"pt-ntsmc.predefined_time": [1]})
    assert list(shorter.runs["duration"]) == [0.2]
