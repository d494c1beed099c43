"""Parameters as typed Python values, from the schema every component's struct declares: Scenario.parameters
gives each key of a section as its kind (int, float, bool, a tuple of three floats, a choice's word, None for
an unset optional), Scenario.with_parameters sets them from typed values, refusing a value of another type.
A plugin's struct is seen the same way: tests/plugins/typed_law_plugin.cpp, built as "typed-law" and, with
one field more (active_axes), as "typed-law-plus"."""
import os

import pytest

import usvtrack
from conftest import cli_error, config

BUILD_DIR = os.environ.get("USVTRACK_BUILD_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "build"))
PLUGINS = os.path.join(BUILD_DIR, "tests", "plugins")
TYPED_PLUGIN = os.environ.get("USVTRACK_TEST_TYPED_PLUGIN", os.path.join(PLUGINS, "libusvtrack_test_typed_plugin.so"))
TYPED_PLUS_PLUGIN = os.environ.get("USVTRACK_TEST_TYPED_PLUS_PLUGIN",
                                   os.path.join(PLUGINS, "libusvtrack_test_typed_plus_plugin.so"))


@pytest.fixture(scope="module")
def paper_5_1():
    return usvtrack.Scenario.from_config(config("paper-5.1.ini"))


@pytest.fixture(scope="module")
def typed_plugins():
    usvtrack.load_plugins([TYPED_PLUGIN, TYPED_PLUS_PLUGIN])


def sections():
    return list(dict.fromkeys(k["key"].split(".", 1)[0] for k in usvtrack.keys()))


def test_every_key_of_every_section_is_typed_by_its_kind(paper_5_1):
    kinds = {k["key"]: k for k in usvtrack.keys()}
    seen = set()
    for section in sections():
        for name, value in paper_5_1.parameters(section).items():
            key = kinds[section + "." + name]
            seen.add(key["kind"])
            if value is None:
                assert key["optional"] and paper_5_1.values[key["key"]] == "", key
            elif key["kind"] == "real":
                assert type(value) is float, key
            elif key["kind"] == "integer":
                assert type(value) is int and int(paper_5_1.values[key["key"]]) == value, key
            elif key["kind"] == "boolean":
                assert type(value) is bool, key
            elif key["kind"] == "vec3":
                assert type(value) is tuple and len(value) == 3 and all(type(v) is float for v in value), key
            elif key["kind"] == "choice":
                assert value in key["choices"] and value == paper_5_1.values[key["key"]], key
            else:
                assert type(value) is str and value == paper_5_1.values[key["key"]], key
    assert seen == {"real", "integer", "boolean", "vec3", "choice", "text"}


def test_a_section_gives_its_values_typed(paper_5_1):
    p = paper_5_1.parameters("pt-ntsmc")
    assert p["alpha"] == 27 / 19 and p["predefined_time"] == 1.0
    assert p["settling_time"] is None  # empty: T_c = T
    assert p["switching"] == "sat"
    assert paper_5_1.parameters("initial")["eta"] == (-1.0, -2.0, -0.5235987755982988)
    assert paper_5_1.parameters("ftsmc")["K1"] == (20.0, 20.0, 20.0)
    solver = paper_5_1.parameters("solver")
    assert type(solver["max_steps"]) is int
    assert solver["quadrature_error_control"] is False
    with pytest.raises(usvtrack.ConfigError, match="no config section 'nosuch'; allowed sections: simulation"):
        paper_5_1.parameters("nosuch")


def test_typed_values_set_keys_as_the_command_line_does(paper_5_1):
    typed = paper_5_1.with_parameters("pt-ntsmc", predefined_time=2, switching="sign", settling_time=2.5)
    assert typed.overrides == ["pt-ntsmc.predefined_time=2", "pt-ntsmc.switching=sign", "pt-ntsmc.settling_time=2.5"]
    assert typed.values == paper_5_1.with_overrides({"pt-ntsmc.predefined_time": "2", "pt-ntsmc.switching": "sign",
                                                    "pt-ntsmc.settling_time": "2.5"}).values
    assert typed.parameters("pt-ntsmc")["predefined_time"] == 2.0
    assert typed.with_parameters("pt-ntsmc", settling_time=None).parameters("pt-ntsmc")["settling_time"] is None
    assert paper_5_1.with_parameters("solver", max_steps=2000).parameters("solver")["max_steps"] == 2000
    assert paper_5_1.with_parameters("initial", eta=[-1, -2.5, 0.25]).parameters("initial")["eta"] == (-1.0, -2.5, 0.25)
    assert paper_5_1.with_parameters("solver", quadrature_error_control=True).values[
        "solver.quadrature_error_control"] == "true"


@pytest.mark.parametrize("section, values, message", [
    ("solver", {"max_steps": 1000.0}, "key 'solver.max_steps' = 1000.0 is of type float; allowed: an int"),
    ("solver", {"max_steps": True}, "key 'solver.max_steps' = True is of type bool; allowed: an int"),
    ("pt-ntsmc", {"alpha": "27/19"}, "key 'pt-ntsmc.alpha' = '27/19' is of type str; allowed: an int or a float"),
    ("pt-ntsmc", {"alpha": None}, "key 'pt-ntsmc.alpha' = None is of type NoneType; allowed: an int or a float ("),
    ("pt-ntsmc", {"switching": 1}, "key 'pt-ntsmc.switching' = 1 is of type int; allowed: a str (one of: sat, sign)"),
    ("solver", {"quadrature_error_control": 1}, "is of type int; allowed: a bool"),
    ("initial", {"eta": (1.0, 2.0)}, "key 'initial.eta' = (1.0, 2.0) is of type tuple; allowed: three ints or floats"),
    ("initial", {"eta": "-1,-2,0"}, "is of type str; allowed: three ints or floats"),
    ("pt-ntsmc", {"settling_time": "3"}, "allowed: an int or a float, or None to unset it"),
])
def test_a_value_of_another_type_is_refused_naming_the_key(paper_5_1, section, values, message):
    with pytest.raises(usvtrack.ConfigError) as refused:
        paper_5_1.with_parameters(section, **values)
    key = section + "." + next(iter(values))
    assert str(refused.value).startswith("--set " + key + ": ")
    assert message in str(refused.value)


def test_a_typed_value_out_of_range_or_unknown_is_refused_as_the_command_line_refuses_it(paper_5_1):
    for section, name, value, text in [("pt-ntsmc", "alpha", 3.0, "3"), ("pt-ntsmc", "switching", "smooth", "smooth"),
                                       ("solver", "max_steps", 0, "0"), ("pt-ntsmc", "alpah", 1.5, "1.5")]:
        with pytest.raises(usvtrack.ConfigError) as refused:
            paper_5_1.with_parameters(section, **{name: value})
        assert str(refused.value) == cli_error("run", "--config", config("paper-5.1.ini"), "--set",
                                               f"{section}.{name}={text}", "--out", os.devnull + "/x")


def test_typed_values_are_resolved_from_the_config_the_scenario_read_not_the_file_as_it_is_now(tmp_path):
    path = tmp_path / "edited.ini"
    path.write_text("[pt-ntsmc]\nrho = 0.03\n[simulation]\nduration = 0.3\n")
    scenario = usvtrack.Scenario.from_config(path)
    path.write_text("[pt-ntsmc]\nrho = 0.05\n[simulation]\nduration = 5\n")
    edited = scenario.with_parameters("pt-ntsmc", predefined_time=2.0)
    assert edited.parameters("pt-ntsmc")["rho"] == 0.03
    assert edited.parameters("simulation")["duration"] == 0.3
    path.unlink()
    shorter = scenario.with_parameters("simulation", duration=0.2)
    assert shorter.parameters("simulation")["duration"] == 0.2
    assert shorter.parameters("pt-ntsmc")["rho"] == 0.03


def test_a_field_added_to_a_plugins_struct_is_seen_typed_and_the_struct_without_it_shows_none(typed_plugins):
    plus = usvtrack.Scenario.from_config(config("paper-5.1.ini"), {"controller.name": "typed-law-plus"})
    base = usvtrack.Scenario.from_config(config("paper-5.1.ini"), {"controller.name": "typed-law"})
    p, b = plus.parameters("typed-law-plus"), base.parameters("typed-law")
    assert p["active_axes"] == 3 and type(p["active_axes"]) is int
    assert "active_axes" not in b
    assert {k: v for k, v in p.items() if k != "active_axes"} == b == {
        "kp": (25.0, 25.0, 25.0), "kd": (10.0, 10.0, 10.0), "feedforward": "model", "force_limit": None}
    keys = {k["key"]: k for k in usvtrack.keys()}
    added = keys["typed-law-plus.active_axes"]
    assert (added["kind"], added["default"], added["allowed"]) == ("integer", "3", "an integer 1 <= value <= 3")
    assert not any(k.startswith("typed-law.active_axes") for k in keys)
    assert keys["typed-law.feedforward"]["choices"] == ["model", "none"]

    # Set typed, it reaches summary.json and the law (no yaw moment with two axes).
    two = plus.with_parameters("typed-law-plus", active_axes=2, force_limit=100.0)
    assert two.parameters("typed-law-plus")["active_axes"] == 2
    r = usvtrack.run(two.with_overrides({"simulation.duration": 2}))
    assert r.completed, r.reason
    assert r.summary["controller_parameters"]["active_axes"] == 2
    assert r.summary["controller_parameters"]["force_limit"] == 100.0
    assert not r.timeseries["tau_cmd_N"].any()
    assert abs(r.timeseries["tau_cmd_X"]).max() == 100.0
    with pytest.raises(usvtrack.ConfigError, match="active_axes' = 2.0 is of type float; allowed: an int"):
        plus.with_parameters("typed-law-plus", active_axes=2.0)
    with pytest.raises(usvtrack.ConfigError, match="active_axes' = '4' is out of range; allowed: an integer 1 <= value"):
        plus.with_parameters("typed-law-plus", active_axes=4)
    with pytest.raises(usvtrack.ConfigError, match="unknown key 'typed-law.active_axes'"):
        base.with_parameters("typed-law", active_axes=2)


class Typed(usvtrack.Controller):
    """Records the parameters it is made with."""
    name = "py-typed-parameters"
    parameters = {"kp": [1.0, 2.0, 3.0], "gain": 2, "on": True, "mode": usvtrack.Parameter("a", choices=["a", "b"])}
    seen = None

    def __init__(self, setup, parameters):
        super().__init__(setup, parameters)
        Typed.seen = parameters

    def compute(self, input):
        return [0.0, 0.0, 0.0]


def test_a_python_controller_is_made_with_the_same_typed_values():
    usvtrack.register_controller(Typed)
    scenario = usvtrack.Scenario.from_config(config("paper-5.1.ini"), {"controller.name": Typed.name})
    typed = scenario.with_parameters(Typed.name, kp=(4, 5, 6), mode="b")
    r = usvtrack.run(typed.with_overrides({"simulation.duration": 0.1}))
    assert r.completed, r.reason
    assert Typed.seen == {"kp": (4.0, 5.0, 6.0), "gain": 2.0, "on": True, "mode": "b"}
    assert typed.parameters(Typed.name) == Typed.seen
