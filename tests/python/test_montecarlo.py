"""usvtrack.montecarlo is `usvtrack montecarlo`: the same runs.csv and statistics.csv, byte for
byte, for any number of jobs, and statistics that are those of the returned runs."""
import numpy
import pytest

import usvtrack
from conftest import cli, config

BASE = {"simulation.duration": 4, "output.timeseries": False}
SEEDS = 5


@pytest.fixture(scope="module")
def cli_montecarlo(tmp_path_factory):
    folder = tmp_path_factory.mktemp("cli-mc") / "study"
    done = cli("montecarlo", "--config", config("paper-5.2.ini"), "--set", "simulation.duration=4", "--set",
               "output.timeseries=false", "--seeds", str(SEEDS), "--first-seed", "3", "--jobs", "2",
               "--no-figures", "--out", str(folder))
    assert done.returncode == 0, done.stderr
    return folder


@pytest.mark.parametrize("jobs", [1, 2])
def test_runs_and_statistics_are_the_cli_ones_byte_for_byte(tmp_path, cli_montecarlo, jobs):
    scenario = usvtrack.Scenario.from_config(config("paper-5.2.ini"), overrides=BASE)
    study = usvtrack.montecarlo(scenario, SEEDS, first_seed=3, out=tmp_path / "mc", jobs=jobs)
    assert (study.count, study.failed) == (SEEDS, 0)
    for name in ("runs.csv", "statistics.csv", "envelope.csv"):
        assert (tmp_path / "mc" / name).read_bytes() == (cli_montecarlo / name).read_bytes(), name


def test_the_statistics_are_those_of_the_returned_runs():
    scenario = usvtrack.Scenario.from_config(config("paper-5.2.ini"), overrides=BASE)
    study = usvtrack.montecarlo(scenario, SEEDS, first_seed=3)
    seeds = study.runs["waves.seed"]
    assert numpy.array_equal(seeds, numpy.arange(3, 3 + SEEDS))
    stats = study.tables["statistics.csv"]
    row = list(stats["metric"]).index("iae_x")
    iae_x = study.runs["iae_x"]
    assert stats["n"][row] == SEEDS
    assert stats["mean"][row] == pytest.approx(numpy.mean(iae_x), rel=1e-12)
    assert stats["std"][row] == pytest.approx(numpy.std(iae_x, ddof=1), rel=1e-9)
    assert stats["min"][row] == numpy.min(iae_x) and stats["max"][row] == numpy.max(iae_x)
    # Distinct seeds give distinct seas: the realizations differ.
    assert len(set(iae_x)) == SEEDS


def test_bad_counts_and_seed_keys_are_refused_before_anything_runs(tmp_path):
    scenario = usvtrack.Scenario.from_config(config("paper-5.2.ini"), overrides=BASE)
    with pytest.raises(usvtrack.ConfigError, match="at least 1"):
        usvtrack.montecarlo(scenario, 0, out=tmp_path / "a")
    with pytest.raises(usvtrack.ConfigError, match="whole number"):
        usvtrack.montecarlo(scenario, 2.5)
    with pytest.raises(usvtrack.ConfigError, match="unknown key .no-such.seed."):
        usvtrack.montecarlo(scenario, 2, seed_key="no-such.seed", out=tmp_path / "b")
    assert not (tmp_path / "a").exists() and not (tmp_path / "b").exists()


def test_a_refusal_names_the_keyword_that_gave_the_value(tmp_path):
    scenario = usvtrack.Scenario.from_config(config("paper-5.2.ini"), overrides=BASE)
    with pytest.raises(usvtrack.ConfigError, match="^seeds = 0: "):
        usvtrack.montecarlo(scenario, 0, out=tmp_path / "a")
    with pytest.raises(usvtrack.ConfigError, match="first_seed = -5"):
        usvtrack.montecarlo(scenario, 2, first_seed=-5, out=tmp_path / "a")
    with pytest.raises(usvtrack.ConfigError, match=r"seeds = 2 from first_seed = 9007199254740992 \(the last seed"):
        usvtrack.montecarlo(scenario, 2, first_seed=2**53, out=tmp_path / "a")
    with pytest.raises(usvtrack.ConfigError, match="^seed_key 'waves.peak_period' is not an integer key"):
        usvtrack.montecarlo(scenario, 2, seed_key="waves.peak_period", out=tmp_path / "a")
    assert not (tmp_path / "a").exists()


def test_the_top_seed_reaches_the_runs_exactly(tmp_path):
    scenario = usvtrack.Scenario.from_config(config("paper-5.2.ini"), overrides={"simulation.duration": 0.05})
    study = usvtrack.montecarlo(scenario, 2, first_seed=2**53 - 1, out=tmp_path / "mc")
    with open(tmp_path / "mc" / "runs.csv") as f:
        seeds = [line.split(",")[1] for line in f.read().splitlines()[1:]]
    assert seeds == ["9007199254740991", "9007199254740992"]
    assert study.failed == 0
