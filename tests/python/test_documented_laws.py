"""The PID law docs/PLUGINS.md and docs/PYTHON.md show, written once in C++ and once in Python, runs as
documented: the C++ block is examples/plugin/pd_controller.cpp (built and loaded here as the test plugin),
the Python blocks are run as they stand, and the two laws give the same metrics to the integration error.
The compiled Python law gives the interpreted one's metrics to round-off."""
import math
import os
import re

import numpy
import pytest

import usvtrack
from conftest import SOURCE_DIR, config

PLUGIN = os.environ.get("USVTRACK_TEST_PD_PLUGIN")


def documented_block(page, label):
    """The fenced block after the marker <!-- documented law: LABEL --> of docs/PAGE."""
    with open(os.path.join(SOURCE_DIR, "docs", page)) as f:
        text = f.read()
    found = re.search(r"<!-- documented law: %s -->\n```[a-z+]*\n(.*?)```" % re.escape(label), text, re.S)
    assert found, f"docs/{page} has no block marked 'documented law: {label}'"
    return found.group(1)


def numba_missing():
    try:
        import numba  # noqa: F401
        return False
    except ImportError:
        return True


@pytest.fixture(scope="module")
def laws():
    names = {}
    exec(compile(documented_block("PYTHON.md", "python"), "docs/PYTHON.md (pid)", "exec"), names)
    if not numba_missing():
        exec(compile(documented_block("PYTHON.md", "compiled"), "docs/PYTHON.md (compiled)", "exec"), names)
    if PLUGIN:
        usvtrack.load_plugins([PLUGIN])
    return names


def run(name, overrides):
    return usvtrack.run(usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides={
        "simulation.duration": 8, "solver.rtol": 1e-8, "solver.atol": 1e-10, "controller.name": name,
        **{(name + k if k.startswith(".") else k): v for k, v in overrides.items()}}))


SATURATED = {"saturation.enabled": True, "saturation.limits": [5, 5, 2], ".ki": [2, 2, 2]}


def test_the_cpp_block_of_plugins_md_is_the_example_plugin_the_tests_build():
    with open(os.path.join(SOURCE_DIR, "examples", "plugin", "pd_controller.cpp")) as f:
        assert documented_block("PLUGINS.md", "c++") == f.read()


def test_the_python_pid_declares_every_item_a_cpp_law_has(laws):
    keys = {k["key"]: k for k in usvtrack.keys()}
    for key in ("kp", "kd", "ki", "feedforward", "settling_bound", "anti_windup", "anti_windup_gain",
                "integral_limit", "saturation_threshold", "saturation_band"):
        assert "pid-py." + key in keys, key
    assert "conditional" in keys["pid-py.anti_windup"]["allowed"]
    with pytest.raises(usvtrack.ConfigError, match="pid-py.feedforward"):
        run("pid-py", {".feedforward": "nothing"})
    with pytest.raises(usvtrack.ConfigError, match="pid-py.kp"):
        run("pid-py", {".kp": [0, 1, 1]})
    r = run("pid-py", {**SATURATED, ".anti_windup": "back_calculation"})
    assert r.status == "completed", r.reason
    assert r.summary["controller_parameters"]["anti_windup"] == "back_calculation"
    assert r.metrics["predefined_time"] == 3.0  # the event "pid_settling_bound", by its role
    assert r.metrics["converged_within_T"] is not None
    assert r.metrics["anti_windup_active_fraction"] > 0
    ts = r.timeseries
    for axis in "XYN":  # the delivered force the law was told is the loop's applied force
        assert numpy.max(numpy.abs(ts["ctrl_applied_" + axis] - ts["tau_" + axis])) < 1e-9
    assert numpy.max(ts["ctrl_anti_windup_correction"]) > 0
    events = [e["name"] for e in r.summary["events"]] if "events" in r.summary else None
    if events is not None:
        assert "pid_settling_bound" in events


@pytest.mark.skipif(not PLUGIN, reason="the example PD plugin is not built")
@pytest.mark.parametrize("scheme", ["none", "back_calculation", "conditional"])
def test_the_python_and_cpp_pid_give_the_same_metrics_to_the_integration_error(laws, scheme):
    overrides = {**SATURATED, ".anti_windup": scheme} if scheme != "none" else SATURATED
    python, cpp = run("pid-py", overrides), run("pd", overrides)
    assert python.status == cpp.status == "completed"
    for name in ("iae", "itae", "sup_abs_error_after_T", "control_energy"):
        assert numpy.allclose(python.metrics[name], cpp.metrics[name], rtol=1e-5, atol=1e-9), name
    for name in ("predefined_time", "converged_within_T", "fraction_in_band_after_T"):
        assert python.metrics[name] == pytest.approx(cpp.metrics[name], rel=1e-3), name
    if scheme != "none":
        assert python.metrics["anti_windup_largest_correction"] == pytest.approx(
            cpp.metrics["anti_windup_largest_correction"], rel=1e-4)
        assert python.metrics["anti_windup_active_fraction"] == pytest.approx(
            cpp.metrics["anti_windup_active_fraction"], abs=0.02)


@pytest.mark.skipif(numba_missing(), reason="numba is not installed")
def test_the_compiled_pd_gives_the_interpreted_metrics_to_round_off(laws):
    # The same class with compute() in place of the cfunc: the same law, states, events and parameters,
    # its arithmetic in the cfunc's order.
    class InterpretedPd(laws["CompiledPd"]):
        name = "pd-interpreted"
        compiled = None

        def compute(self, input):
            kp, kd = self.parameters["kp"], self.parameters["kd"]
            a = [input.eta_d_ddot[i] - kp[i] * (input.eta[i] - input.eta_d[i])
                 - kd[i] * (input.eta_dot[i] - input.eta_d_dot[i]) for i in range(3)]
            c, s = math.cos(input.eta[2]), math.sin(input.eta[2])
            u, v, r = input.nu
            b = (c * a[0] + s * a[1] + r * v, -s * a[0] + c * a[1] - r * u, a[2])
            m, cor, dmp = input.nominal()
            tau = []
            for i in range(3):
                t = 0.0
                for j in range(3):
                    t += m[i][j] * b[j] + (cor[i][j] + dmp[i][j]) * input.nu[j]
                tau.append(t)
            return tau

    usvtrack.register_controller(InterpretedPd)
    compiled, interpreted = run("pd-numba", {}), run("pd-interpreted", {})
    assert compiled.status == interpreted.status == "completed", interpreted.reason
    assert compiled.metrics["predefined_time"] == 3.0
    for name in ("iae", "itae", "control_energy"):
        assert numpy.allclose(compiled.metrics[name], interpreted.metrics[name], rtol=1e-12, atol=1e-15), name


@pytest.mark.skipif(numba_missing(), reason="numba is not installed")
def test_a_compiled_law_that_returns_non_zero_fails_its_run(laws):
    from numba import cfunc

    @cfunc(usvtrack.compiled.signature())
    def refuses(input, state, parameters, tau, state_derivative, signals):
        return 3

    class Refusing(usvtrack.Controller):
        name = "refusing-numba"
        compiled = refuses

    usvtrack.register_controller(Refusing)
    r = run("refusing-numba", {})
    assert r.status == "failed"
    assert "returned 3" in r.reason


def test_a_compiled_law_with_anti_windup_or_a_bad_compiled_value_is_refused():
    class Bad(usvtrack.Controller):
        name = "bad-compiled"
        compiled = "not a function"
    with pytest.raises(usvtrack.ConfigError, match="compiled must be a numba cfunc"):
        usvtrack.register_controller(Bad)

    class Both(usvtrack.Controller):
        name = "both-compiled"
        compiled = 12345
        anti_windup = "integral"
    with pytest.raises(usvtrack.ConfigError, match="compiled law cannot use the anti-windup"):
        usvtrack.register_controller(Both)


@pytest.mark.skipif(numba_missing(), reason="numba is not installed")
def test_a_compiled_law_runs_while_python_holds_the_gil(laws, tmp_path):
    # The main thread keeps the GIL (a switch interval longer than the test) while a run goes on in
    # another: a compiled law needs no GIL, so the run writes its summary.json meanwhile; an interpreted
    # law would wait at its first call.
    import sys
    import threading
    import time
    scenario = usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides={
        "controller.name": "pd-numba", "simulation.duration": 400,
        "solver.rtol": 1e-12, "solver.atol": 1e-14, "output.timeseries": False})
    import ctypes
    libc = ctypes.PyDLL(None)  # a PyDLL call keeps the GIL (os.stat would give it up)
    summary_path = os.fsencode(tmp_path / "run" / "summary.json")

    def summary_written():
        return libc.access(summary_path, 0) == 0

    started, results = threading.Event(), []
    worker = threading.Thread(target=lambda: (started.set(), results.append(usvtrack.run(scenario, out=tmp_path / "run"))))
    interval = sys.getswitchinterval()
    worker.start()
    started.wait()
    time.sleep(0.05)  # the worker builds the run (with the GIL) and starts integrating
    sys.setswitchinterval(100.0)
    try:
        written_before = summary_written()
        end = time.perf_counter() + 10.0
        while time.perf_counter() < end and not summary_written():
            pass  # the GIL is never given up
        written = summary_written()
    finally:
        sys.setswitchinterval(interval)
    worker.join()
    assert results[0].status == "completed"
    assert not written_before, "the run ended before the GIL was held: too short to tell"
    assert written, "the run waited for the GIL"
