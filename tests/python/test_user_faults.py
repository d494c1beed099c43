"""Faults inside a Python controller fail its run as a C++ plugin's do (core/user_code.hpp): the reason
names the controller, its Python class and the call; a study's other runs complete. A law that ends
the process through the C library (exit) or abort() is reported and never taken for success. Names
follow the one rule of every front end (core/names.hpp)."""
import json
import os
import subprocess
import sys
import textwrap

import pytest

import usvtrack
from conftest import config

SHORT = {"simulation.duration": 1}


class Raising(usvtrack.Controller):
    name = "py-fault-raises"

    def compute(self, input):
        if input.t >= 0.5:
            raise ZeroDivisionError("the gain went to zero")
        return [0.0, 0.0, 0.0]


class WrongShape(usvtrack.Controller):
    name = "py-fault-shape"

    def compute(self, input):
        return [1.0, 2.0]


class NotANumber(usvtrack.Controller):
    name = "py-fault-nan"

    def compute(self, input):
        return [0.0, 0.0, float("nan")] if input.t >= 0.5 else [0.0, 0.0, 0.0]


class WrongStates(usvtrack.Controller):
    name = "py-fault-states"
    states = ("z",)

    def compute(self, input):
        return [0.0, 0.0, 0.0], [1.0, 2.0]


class Exiting(usvtrack.Controller):
    name = "py-fault-sys-exit"

    def compute(self, input):
        sys.exit(3)


class FailingConstructor(usvtrack.Controller):
    name = "py-fault-init"

    def __init__(self, setup, parameters):
        super().__init__(setup, parameters)
        raise KeyError("kp")

    def compute(self, input):
        return [0.0, 0.0, 0.0]


@pytest.fixture(scope="module", autouse=True)
def registered():
    for cls in (Raising, WrongShape, NotANumber, WrongStates, Exiting, FailingConstructor):
        usvtrack.register_controller(cls)


def source(cls):
    return f"(Python class '{cls.__module__}.{cls.__qualname__}')"


def run(name, out=None):
    scenario = usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides={**SHORT, "controller.name": name})
    return usvtrack.run(scenario, out=out)


@pytest.mark.parametrize("cls, call, says", [
    (Raising, "compute() at t = ", "ZeroDivisionError: the gain went to zero"),
    (WrongShape, "compute() at t = 0", "compute()'s tau must have 3 components"),
    (NotANumber, "compute() at t = ", "it returned a non-finite tau (N = nan)"),
    (WrongStates, "compute() at t = 0", "state_derivative has 2 values for 1 states"),
    (Exiting, "compute() at t = 0", "SystemExit: 3"),
])
def test_a_fault_in_compute_fails_the_run_naming_the_class_and_the_call(tmp_path, cls, call, says):
    r = run(cls.name, out=tmp_path / "run")
    assert r.status == "failed"
    assert f"controller '{cls.name}' {source(cls)} failed in {call}" in r.reason
    assert says in r.reason
    # The folder is whole: a summary that says so beside the time series, and no temporary file.
    assert sorted(p.name for p in (tmp_path / "run").iterdir() if not p.name.startswith(".usvtrack")) == ["summary.json",
                                                                                            "timeseries.csv"]
    with open(tmp_path / "run" / "summary.json") as f:
        summary = json.load(f)
    assert (summary["status"], summary["failure_reason"]) == ("failed", r.reason)


def test_a_failing_constructor_raises_user_code_error_naming_the_class_and_writes_nothing(tmp_path):
    with pytest.raises(usvtrack.UserCodeError) as caught:
        run(FailingConstructor.name, out=tmp_path / "run")
    assert str(caught.value).startswith(
        f"controller 'py-fault-init' {source(FailingConstructor)} failed in create(): KeyError: 'kp'")
    assert not (tmp_path / "run").exists()


def test_a_value_error_in_init_refuses_the_parameters_as_bad_input_naming_the_class():
    class Refusing(usvtrack.Controller):
        name = "py-fault-refuses"

        def __init__(self, setup, parameters):
            super().__init__(setup, parameters)
            raise ValueError("kp and kd do not go together")

        def compute(self, input):
            return [0.0, 0.0, 0.0]

    usvtrack.register_controller(Refusing)
    with pytest.raises(usvtrack.ConfigError) as caught:
        run(Refusing.name)
    assert str(caught.value).startswith(f"controller 'py-fault-refuses' {source(Refusing)}: ValueError: kp and kd")


def test_a_compare_with_faulty_python_laws_completes_the_good_ones():
    scenario = usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides=SHORT)
    study = usvtrack.compare(scenario, ["pt-ntsmc", "py-fault-raises", "py-fault-init", "ftsmc"], jobs=2)
    assert (study.count, study.failed) == (4, 2)
    assert list(study.runs["status"]) == ["completed", "failed", "failed", "completed"]
    assert source(Raising) in study.runs["reason"][1]
    assert "failed in create(): KeyError: 'kp'" in study.runs["reason"][2]


BAD_NAMES = [("../../escape", "it starts with '.'"), ("", None), (".hidden", "it starts with '.'"),
             ("-x", "it starts with '-'"), ("a/b", "it contains '/'"), ("tab\there", "it contains '\\x09'"),
             ("x" * 65, "it has 65 characters, more than 64"), ("caf\u00e9", "it contains '\\xc3'")]


@pytest.mark.parametrize("name, problem", BAD_NAMES)
def test_a_python_controller_name_outside_the_name_rule_is_refused(name, problem):
    cls = type("Badly", (usvtrack.Controller,), {"name": name, "compute": lambda self, input: [0.0] * 3})
    with pytest.raises(usvtrack.ConfigError) as caught:
        usvtrack.register_controller(cls)
    if problem:  # an empty name is refused before: the class has none
        assert str(caught.value).startswith(f"controller name '") and problem in str(caught.value)
        assert "allowed: 1 to 64 characters: ASCII letters, digits, '-' and '_'" in str(caught.value)
    assert name not in usvtrack.controllers()


@pytest.mark.parametrize("key", ["../k", "a/b", ".k", "-k", "k\x01", "k" * 65])
def test_a_python_parameter_name_outside_the_name_rule_is_refused(key):
    cls = type("BadKey", (usvtrack.Controller,), {"name": "py-bad-key", "parameters": {key: 1.0},
                                                  "compute": lambda self, input: [0.0] * 3})
    with pytest.raises(usvtrack.ConfigError, match="parameter name '.*' is not allowed"):
        usvtrack.register_controller(cls)
    assert "py-bad-key" not in usvtrack.controllers()


def test_a_compare_entry_outside_the_name_rule_is_refused_and_nothing_is_written_outside(tmp_path):
    scenario = usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides=SHORT)
    out = tmp_path / "a" / "b" / "study"
    for entry in ["../../escape", "ftsmc[a/b=1]"]:
        with pytest.raises(usvtrack.ConfigError, match="is not allowed"):
            usvtrack.compare(scenario, ["pt-ntsmc", entry], out=out)
    assert not (tmp_path / "a").exists() and not (tmp_path / "escape").exists()


# A law that ends the process: run in a child Python, as it ends that process.
ENDING_LAW = textwrap.dedent("""
    import ctypes, os, sys
    import usvtrack

    class Ending(usvtrack.Controller):
        name = "py-ending"

        def compute(self, input):
            how = os.environ.get("HOW")
            if how == "exit" and input.t >= 0.5:
                ctypes.CDLL(None).exit(0)
            if how == "abort" and input.t >= 0.5:
                os.abort()
            return [0.0, 0.0, 0.0]

    usvtrack.register_controller(Ending)
    scenario = usvtrack.Scenario.from_config(sys.argv[1], overrides={"simulation.duration": 1})
    study = usvtrack.compare(scenario, ["pt-ntsmc", "py-ending", "ftsmc"], out=sys.argv[2], jobs=1,
                             resume=sys.argv[3] == "resume")
    print(list(study.runs["status"]))
""")


def child(tmp_path, how, resume=False):
    script = tmp_path / "ending.py"
    script.write_text(ENDING_LAW)
    env = {**os.environ, "HOW": how}
    return subprocess.run([sys.executable, str(script), config("paper-5.1.ini"), str(tmp_path / "study"),
                           "resume" if resume else "fresh"], capture_output=True, text=True, env=env)


def temporary_files(folder):
    return [os.path.join(d, f) for d, _, files in os.walk(folder) for f in files if f.endswith(".tmp")]


def test_a_python_law_calling_exit_ends_the_process_with_status_5_and_resume_finishes_the_study(tmp_path):
    done = child(tmp_path, "exit")
    assert done.returncode == 5, done.stderr
    assert "controller 'py-ending' (Python class '__main__.Ending') called exit(0) in compute() at t = " in done.stderr
    assert "resume=True from Python" in done.stderr
    assert temporary_files(tmp_path) == []
    assert not (tmp_path / "study" / "py-ending").exists()
    again = child(tmp_path, "none", resume=True)
    assert again.returncode == 0, again.stderr
    assert again.stdout.strip() == "['completed', 'completed', 'completed']"


def test_a_python_law_calling_abort_is_reported_and_ends_by_sigabrt(tmp_path):
    done = child(tmp_path, "abort")
    assert done.returncode == -6, done.stderr
    assert "controller 'py-ending' (Python class '__main__.Ending') raised SIGABRT (abort) in compute()" in done.stderr
    assert temporary_files(tmp_path) == []
