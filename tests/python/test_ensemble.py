"""usvtrack.ensemble is `usvtrack ensemble`: the same runs.csv, statistics.csv and comparison.csv,
byte for byte, for any number of jobs, and a paired comparison whose members are shared."""
import pytest

import usvtrack
from conftest import cli, config

BASE = {"simulation.duration": 0.3, "output.timeseries": False}
VARY = {"initial.eta.x": "uniform(-3, 3)", "waves.seed": "integer(1, 1000000)"}
CONTROLLERS = ["pt-ntsmc", "ftsmc[anti_windup=conditional]"]
CLAIM = "pt-ntsmc reduces iae_x by at least 5%"
MEMBERS = 3


@pytest.fixture(scope="module")
def cli_ensemble(tmp_path_factory):
    folder = tmp_path_factory.mktemp("cli-ensemble") / "study"
    done = cli("ensemble", "--config", config("paper-5.2.ini"), "--set", "simulation.duration=0.3", "--set",
               "output.timeseries=false", "--members", str(MEMBERS), "--design", "sobol", "--seed", "9",
               "--vary", "initial.eta.x ~ uniform(-3, 3)", "--vary", "waves.seed ~ integer(1, 1000000)",
               "--controllers", ",".join(CONTROLLERS), "--claim", CLAIM, "--jobs", "2", "--no-figures",
               "--out", str(folder))
    assert done.returncode == 0, done.stderr
    return folder


@pytest.mark.parametrize("jobs", [1, 2])
def test_tables_are_the_cli_ones_byte_for_byte(tmp_path, cli_ensemble, jobs):
    scenario = usvtrack.Scenario.from_config(config("paper-5.2.ini"), overrides=BASE)
    study = usvtrack.ensemble(scenario, MEMBERS, VARY, design="sobol", seed=9, controllers=CONTROLLERS,
                              claims=[CLAIM], out=tmp_path / "e", jobs=jobs)
    assert (study.count, study.failed) == (2 * MEMBERS, 0)
    for name in ("runs.csv", "statistics.csv", "comparison.csv", "claims.csv"):
        assert (tmp_path / "e" / name).read_bytes() == (cli_ensemble / name).read_bytes(), name


def test_the_paired_runs_share_their_members_draws():
    scenario = usvtrack.Scenario.from_config(config("paper-5.2.ini"), overrides=BASE)
    study = usvtrack.ensemble(scenario, MEMBERS, VARY, controllers=CONTROLLERS, claims=CLAIM)
    runs = study.runs
    assert list(runs["variant"]) == CONTROLLERS * MEMBERS
    for key in ("member", "initial.eta.x", "waves.seed"):
        assert list(runs[key][0::2]) == list(runs[key][1::2]), key
    assert len(set(runs["waves.seed"])) == MEMBERS
    comparison = study.tables["comparison.csv"]
    row = list(comparison["metric"]).index("iae_x")
    assert comparison["pairs"][row] == MEMBERS
    diffs = runs["iae_x"][0::2] - runs["iae_x"][1::2]
    assert comparison["difference_mean"][row] == pytest.approx(diffs.mean(), rel=1e-12)
    assert study.tables["claims.csv"]["verdict"][0] in ("holds", "violated", "inconclusive")


def test_a_bad_distribution_names_the_keyword_and_runs_nothing(tmp_path):
    scenario = usvtrack.Scenario.from_config(config("paper-5.2.ini"), overrides=BASE)
    with pytest.raises(usvtrack.ConfigError, match=r"vary 'initial\.eta\.x ~ uniform\(3, -3\)'.*LOW < HIGH"):
        usvtrack.ensemble(scenario, 2, {"initial.eta.x": "uniform(3, -3)"}, out=tmp_path / "a")
    with pytest.raises(usvtrack.ConfigError, match="members = 0"):
        usvtrack.ensemble(scenario, 0, VARY, out=tmp_path / "b")
    assert not (tmp_path / "a").exists() and not (tmp_path / "b").exists()


def test_a_saltelli_ensemble_writes_the_cli_sensitivity_table_byte_for_byte(tmp_path):
    vary = "initial.eta.x ~ uniform(-3, 3)"
    done = cli("ensemble", "--config", config("paper-5.2.ini"), "--set", "simulation.duration=0.2", "--members", "2",
               "--design", "saltelli", "--seed", "2", "--vary", vary, "--controller", "pt-ntsmc", "--no-figures",
               "--out", str(tmp_path / "cli"))
    assert done.returncode == 0, done.stderr
    scenario = usvtrack.Scenario.from_config(config("paper-5.2.ini"), overrides={"simulation.duration": 0.2,
                                                                                 "controller.name": "pt-ntsmc"})
    study = usvtrack.ensemble(scenario, 2, vary, design="saltelli", seed=2, out=tmp_path / "py")
    assert study.count == 6  # 2 base points x (1 key + 2)
    assert (tmp_path / "py" / "sensitivity.csv").read_bytes() == (tmp_path / "cli" / "sensitivity.csv").read_bytes()
    sensitivity = study.tables["sensitivity.csv"]
    assert set(sensitivity["key"]) == {"initial.eta.x"}
    assert "iae_x" in list(sensitivity["metric"])
