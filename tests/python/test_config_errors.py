"""Bad input is refused from Python with the command line's own message, as usvtrack.ConfigError
(a ValueError), before anything runs or is written."""
import pytest

import usvtrack
from conftest import cli_error, config


def refused(path, overrides):
    with pytest.raises(usvtrack.ConfigError) as caught:
        usvtrack.Scenario.from_config(path, overrides=overrides)
    return str(caught.value)


def test_config_error_is_a_value_error():
    assert issubclass(usvtrack.ConfigError, ValueError)


def test_an_unknown_key_is_named_with_the_cli_message(tmp_path):
    message = refused(config("paper-5.1.ini"), {"pt-ntsmc.predefined_tme": 3})
    assert "pt-ntsmc.predefined_tme" in message
    assert message == cli_error("run", "--config", config("paper-5.1.ini"), "--set", "pt-ntsmc.predefined_tme=3",
                                "--out", str(tmp_path / "out"))
    assert not (tmp_path / "out").exists()


def test_a_value_out_of_range_has_the_cli_message(tmp_path):
    message = refused(config("paper-5.1.ini"), {"pt-ntsmc.predefined_time": -1})
    assert message == cli_error("run", "--config", config("paper-5.1.ini"), "--set", "pt-ntsmc.predefined_time=-1",
                                "--out", str(tmp_path / "out"))


def test_a_key_that_acts_on_no_run_is_refused_as_the_cli_refuses_it(tmp_path):
    message = refused(config("paper-5.1.ini"), {"ftsmc.anti_windup": "conditional"})
    assert message == cli_error("run", "--config", config("paper-5.1.ini"), "--set", "ftsmc.anti_windup=conditional",
                                "--out", str(tmp_path / "out"))


def test_a_missing_config_file_has_the_cli_message(tmp_path):
    missing = str(tmp_path / "no-such.ini")
    assert refused(missing, None) == cli_error("run", "--config", missing, "--out", str(tmp_path / "out"))


def test_a_folder_that_is_not_empty_is_refused_as_by_run_out(tmp_path):
    (tmp_path / "taken").mkdir()
    (tmp_path / "taken" / "notes.txt").write_text("mine\n")
    scenario = usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides={"simulation.duration": 1})
    with pytest.raises(usvtrack.ConfigError) as caught:
        usvtrack.run(scenario, out=tmp_path / "taken")
    assert str(caught.value) == cli_error("run", "--config", config("paper-5.1.ini"), "--set", "simulation.duration=1",
                                          "--out", str(tmp_path / "taken"))
    assert (tmp_path / "taken" / "notes.txt").read_text() == "mine\n"


def test_an_empty_config_path_is_refused_not_read_as_no_config(tmp_path):
    import pathlib
    message = refused("", None)
    assert "empty" in message and "bundled config" in message
    assert "is a directory" in refused(pathlib.Path(""), None)  # that is "."
    # None is the way to ask for every default.
    assert usvtrack.Scenario.from_config(None).config_note != ""


def test_a_bundled_config_is_taken_by_name_as_by_the_cli(tmp_path):
    by_name = usvtrack.Scenario.from_config("paper-5.1")
    by_path = usvtrack.Scenario.from_config(config("paper-5.1.ini"))
    assert by_name.values == by_path.values
    assert by_name.config_path.endswith("configs/paper-5.1.ini")
    message = refused("paper-9.9", None)
    assert "paper-5.1" in message and "paper-5.2" in message
    assert message == cli_error("run", "--config", "paper-9.9", "--out", str(tmp_path / "out"))
