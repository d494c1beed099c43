"""A controller written in Python is a controller like the framework's own: registered under a
name, its keys checked, run by usvtrack.run and by the drivers, and the law it computes is the
law of the same controller written in C++ (examples/plugin/pd_controller.cpp)."""
import math
import os

import numpy
import pytest

import usvtrack
from conftest import config


class PythonPd(usvtrack.Controller):
    """The PD law with model feedforward of examples/plugin/pd_controller.cpp (Ki = 0), in Python:
    a = eta_d_ddot - Kp eta_e - Kd omega_e, tau = M_n (R^T a - S(r) nu) + C_n nu + D_n nu."""

    name = "py-pd"
    parameters = {"kp": ([25.0, 25.0, 25.0], "proportional gains Kp per axis x, y, psi"),
                  "kd": ([10.0, 10.0, 10.0], "derivative gains Kd per axis x, y, psi")}

    def __init__(self, setup, parameters):
        super().__init__(setup, parameters)
        self.kp = numpy.array(parameters["kp"])
        self.kd = numpy.array(parameters["kd"])

    def compute(self, input):
        eta_e = input.eta - input.eta_d
        omega_e = input.eta_dot - input.eta_d_dot
        accel = input.eta_d_ddot - self.kp * eta_e - self.kd * omega_e
        inertia, coriolis, damping = input.nominal()
        c, s = math.cos(input.eta[2]), math.sin(input.eta[2])
        rotation = numpy.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        u, v, r = input.nu
        skew_nu = numpy.array([-r * v, r * u, 0.0])
        return inertia @ (rotation.T @ accel - skew_nu) + coriolis @ input.nu + damping @ input.nu


class IntegralOfError(usvtrack.Controller):
    """A state of its own: z_dot = eta_e, with the PD law on top (Ki = 0: the state is only recorded)."""

    name = "py-pd-integral"
    states = ("z_x", "z_y", "z_psi")

    def compute(self, input):
        tau = self._pd.compute(input)
        return tau, list(input.eta - input.eta_d)

    def __init__(self, setup, parameters):
        super().__init__(setup, parameters)
        self._pd = PythonPd(setup, {"kp": [25.0] * 3, "kd": [10.0] * 3})


class Failing(usvtrack.Controller):
    name = "py-failing"
    summary = "raises from compute()"

    def compute(self, input):
        raise ArithmeticError("no law here")


@pytest.fixture(scope="module", autouse=True)
def registered():
    for cls in (PythonPd, IntegralOfError, Failing):
        usvtrack.register_controller(cls)
    plugin = os.environ.get("USVTRACK_TEST_PD_PLUGIN")
    if plugin:
        usvtrack.load_plugins([plugin])


SHORT = {"simulation.duration": 10}


def test_a_python_controller_is_listed_with_its_keys():
    assert usvtrack.controllers()["py-pd"].startswith("The PD law with model feedforward")
    keys = {k["key"]: k for k in usvtrack.keys()}
    assert keys["py-pd.kp"]["default"] == "25.0,25.0,25.0"
    assert keys["py-pd.kp"]["allowed"] == "three comma-separated real numbers"
    assert keys["py-pd.kp"]["description"] == "proportional gains Kp per axis x, y, psi"


def test_its_keys_are_checked_as_any_other():
    with pytest.raises(usvtrack.ConfigError) as caught:
        usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides={"controller.name": "py-pd", "py-pd.kq": 1})
    assert "py-pd.kq" in str(caught.value)


def test_a_name_taken_is_refused():
    class Again(PythonPd):
        pass
    with pytest.raises(usvtrack.ConfigError, match="already registered"):
        usvtrack.register_controller(Again)


@pytest.mark.skipif(not os.environ.get("USVTRACK_TEST_PD_PLUGIN"), reason="the example PD plugin is not built")
def test_the_python_pd_runs_the_law_of_the_cpp_pd():
    # The same law with its arithmetic in another order: the rounding differs, so the solver takes other
    # steps, and the two runs differ by the integration error, which shrinks with the tolerances
    # (measured: 1e-7 m at rtol 1e-7, 3e-10 m at rtol 1e-10).
    def run(name, rtol, atol):
        return usvtrack.run(usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides={
            **SHORT, "controller.name": name, "solver.rtol": rtol, "solver.atol": atol}))
    for rtol, atol, bound in [(1e-7, 1e-9, 1e-6), (1e-10, 1e-12, 1e-9)]:
        python, cpp = run("py-pd", rtol, atol), run("pd", rtol, atol)
        assert python.status == cpp.status == "completed"
        for column in ["x", "y", "psi"]:
            assert numpy.max(numpy.abs(python.timeseries[column] - cpp.timeseries[column])) < bound, column
        assert python.metrics["iae"] == pytest.approx(cpp.metrics["iae"], rel=1e-4)


def test_summary_json_reports_its_parameters_as_the_cpp_controllers_do():
    r = usvtrack.run(usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides={
        **SHORT, "controller.name": "py-pd", "py-pd.kp": [16, 16, 9]}))
    assert r.summary["controller_parameters"] == {"kp": [16.0, 16.0, 9.0], "kd": [10.0, 10.0, 10.0]}


def test_states_of_a_python_controller_are_integrated_and_recorded():
    r = usvtrack.run(usvtrack.Scenario.from_config(config("paper-5.1.ini"),
                                                   overrides={**SHORT, "controller.name": "py-pd-integral"}))
    assert r.status == "completed"
    columns = [c for c in r.timeseries if "z_x" in c]
    assert columns, list(r.timeseries)
    # z is the integral of e_x: its last value is the trapezoid sum of the e_x column, to the grid's accuracy.
    z_end = r.timeseries[columns[0]][-1]
    assert z_end == pytest.approx(numpy.trapz(r.timeseries["e_x"], r.timeseries["t"]), abs=1e-4)


def test_an_error_in_compute_fails_the_run_with_the_python_message():
    r = usvtrack.run(usvtrack.Scenario.from_config(config("paper-5.1.ini"),
                                                   overrides={**SHORT, "controller.name": "py-failing"}))
    assert r.status == "failed"
    assert "ArithmeticError: no law here" in r.reason


def test_a_python_pd_runs_in_a_sweep_on_threads():
    study = usvtrack.sweep(usvtrack.Scenario.from_config(config("paper-5.1.ini"),
                                                         overrides={**SHORT, "controller.name": "py-pd"}),
                           grid={"py-pd.kp": [[16, 16, 16], [25, 25, 25]]}, jobs=2)
    assert study.count == 2 and study.failed == 0
    assert list(study.runs["status"]) == ["completed", "completed"]
    single = usvtrack.run(usvtrack.Scenario.from_config(config("paper-5.1.ini"),
                                                        overrides={**SHORT, "controller.name": "py-pd"}))
    assert study.runs["iae_x"][1] == single.metrics["iae"][0]


class Bounded(usvtrack.Controller):
    """A PD law whose gains must be positive (for the checks of bounded parameters)."""
    name = "py-bounded"
    parameters = {"kp": usvtrack.Parameter([25.0, 25.0, 25.0], "proportional gains", unit="1/s^2", above=0),
                  "kd": usvtrack.Parameter(10.0, "derivative gain", minimum=0, maximum=100),
                  "frame": usvtrack.Parameter("earth", "the frame of the errors", choices=["earth", "body"])}

    def compute(self, input):
        return [0.0, 0.0, 0.0]


def test_bounded_parameters_are_checked_as_the_framework_checks_its_own_keys():
    usvtrack.register_controller(Bounded)
    keys = {k["key"]: k for k in usvtrack.keys()}
    assert keys["py-bounded.kp"]["allowed"] == "three comma-separated real numbers, each 0 < value"
    assert keys["py-bounded.kp"]["unit"] == "1/s^2"
    assert keys["py-bounded.kd"]["allowed"].endswith("0 <= value <= 100")
    assert keys["py-bounded.frame"]["allowed"] == "one of: earth, body"
    base = {"controller.name": "py-bounded"}
    for key, value, says in [("py-bounded.kp", [1, 0, 1], "each 0 < value"),
                             ("py-bounded.kd", 100.5, "0 <= value <= 100"),
                             ("py-bounded.frame", "ship", "one of: earth, body")]:
        with pytest.raises(usvtrack.ConfigError, match=f"--set {key}: .*{says}"):
            usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides={**base, key: value})
    # Values on the bounds that are allowed are taken.
    scenario = usvtrack.Scenario.from_config(config("paper-5.1.ini"),
                                             overrides={**base, "py-bounded.kd": 100, "py-bounded.frame": "body"})
    assert scenario.values["py-bounded.kd"] == "100"


@pytest.mark.parametrize("parameter, says", [
    (usvtrack.Parameter(-1.0, minimum=0), "its default -1.0 is not allowed"),
    (usvtrack.Parameter(1.0, minimum=2, maximum=1), "its bounds admit no value"),
    (usvtrack.Parameter(True, minimum=0), "has bounds; allowed: bounds on a real, int or vec3"),
    (usvtrack.Parameter("c", choices=["a", "b"]), "its default c is not allowed"),
])
def test_a_parameter_whose_default_or_bounds_cannot_hold_is_refused_at_registration(parameter, says):
    class Broken(usvtrack.Controller):
        name = "py-broken"
        parameters = {"gain": parameter}

        def compute(self, input):
            return [0.0, 0.0, 0.0]

    with pytest.raises(usvtrack.ConfigError, match=says):
        usvtrack.register_controller(Broken)
    assert "py-broken" not in usvtrack.controllers()
    with pytest.raises(usvtrack.ConfigError, match="minimum or above, not both"):
        usvtrack.Parameter(1.0, minimum=0, above=0)
