"""usvtrack.compare is `usvtrack compare`: the same metrics.csv and table.md, byte for byte."""
import pytest

import usvtrack
from conftest import cli, cli_error, config

# A variant that acts without saturation (section 5.1 has none): the clamp of the integral.
CONTROLLERS = ["pt-ntsmc", "ai-ftsmc", "ftsmc[anti_windup=clamp,integral_limit=(1,1,0.5)]"]


@pytest.fixture(scope="module")
def cli_compare(tmp_path_factory):
    folder = tmp_path_factory.mktemp("cli-compare") / "study"
    done = cli("compare", "--config", config("paper-5.1.ini"), "--set", "simulation.duration=5",
               "--controllers", ",".join(CONTROLLERS), "--jobs", "2", "--no-figures", "--out", str(folder))
    assert done.returncode == 0, done.stderr
    return folder


def test_metrics_csv_and_table_md_are_the_cli_ones(tmp_path, cli_compare):
    scenario = usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides={"simulation.duration": 5})
    study = usvtrack.compare(scenario, CONTROLLERS, out=tmp_path / "study", jobs=1)
    assert (study.count, study.failed) == (3, 0)
    for name in ["metrics.csv", "table.md"]:
        assert (tmp_path / "study" / name).read_bytes() == (cli_compare / name).read_bytes(), name


def test_each_row_holds_the_doubles_of_a_run_of_that_controller():
    scenario = usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides={"simulation.duration": 5})
    study = usvtrack.compare(scenario, ["pt-ntsmc", "ai-ftsmc"])
    alone = usvtrack.run(scenario.with_overrides({"controller.name": "ai-ftsmc"}))
    assert list(study.runs["status"]) == ["completed", "completed"]
    assert [study.runs[f"iae_{c}"][1] for c in ("x", "y", "psi")] == alone.metrics["iae"]


def test_an_unknown_controller_is_refused_as_by_the_cli(tmp_path):
    scenario = usvtrack.Scenario.from_config(config("paper-5.1.ini"))
    with pytest.raises(usvtrack.ConfigError) as caught:
        usvtrack.compare(scenario, ["pt-ntsmc", "no-such"])
    assert str(caught.value) == cli_error("compare", "--config", config("paper-5.1.ini"),
                                          "--controllers", "pt-ntsmc,no-such", "--out", str(tmp_path / "out"))
