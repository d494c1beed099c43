"""What a Python controller declares and uses beyond docs/PYTHON.md's PID (tests/python/test_documented_laws.py):
the actuators' limits, the depth of saturation, an adaptive estimate under adaptation_when_saturated, signals
given by name, time events as tuples with and without a role, and the refusals of what does not fit."""
import numpy
import pytest

import usvtrack
from conftest import config


class Probe(usvtrack.Controller):
    """A PD law that records what the input tells it about the actuators."""

    name = "py-probe"
    states = ("l_hat",)
    signals = ("limit_X", "limit_N", "depth_X", "estimate_rate")
    anti_windup = "estimate"

    def time_events(self):
        return [("switch", 1.0), ("bound", 2.5, "settling_bound")]

    def compute(self, input):
        kp, kd = 25.0, 10.0
        inertia, _, _ = input.nominal()
        accel = input.eta_d_ddot - kp * (input.eta - input.eta_d) - kd * (input.eta_dot - input.eta_d_dot)
        tau = inertia @ accel
        limits, depth = input.limits(), input.saturation_depth(tau)
        rate = input.estimate_rate(1.0, tau)  # a growing estimate, frozen in proportion to the depth
        return {"tau": tau, "state_derivative": [rate],
                "signals": {"limit_X": limits[0], "limit_N": limits[2], "depth_X": depth[0], "estimate_rate": rate}}


@pytest.fixture(scope="module", autouse=True)
def registered():
    usvtrack.register_controller(Probe)


def run(**overrides):
    return usvtrack.run(usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides={
        "simulation.duration": 4, "controller.name": "py-probe", "saturation.enabled": True,
        "saturation.limits": [5, 5, 2], **overrides}))


def test_a_python_law_reads_the_limits_and_the_depth_and_freezes_its_estimate_as_a_cpp_law_does():
    r = run(**{"py-probe.adaptation_when_saturated": "freeze"})
    assert r.status == "completed", r.reason
    ts = r.timeseries
    assert numpy.all(ts["ctrl_limit_X"] == 5.0) and numpy.all(ts["ctrl_limit_N"] == 2.0)
    saturated = numpy.abs(ts["tau_cmd_X"]) > 5.0 * 1.1  # past the band: depth 1
    assert saturated.any()
    assert numpy.all(ts["ctrl_depth_X"][saturated] == 1.0)
    assert numpy.all(ts["ctrl_estimate_rate"][saturated] == 0.0)
    # what the freeze did, as the framework reports it for a C++ law
    assert r.metrics["estimate_freeze_active_fraction"] > 0
    assert r.metrics["estimate_freeze_largest_correction"] == pytest.approx(1.0)
    assert r.metrics["predefined_time"] == 2.5  # the event "bound", by its role


def test_with_the_estimate_continuing_nothing_is_frozen():
    r = run()
    assert numpy.all(r.timeseries["ctrl_estimate_rate"] == 1.0)
    assert r.metrics.get("estimate_freeze_active_fraction") is None


def test_what_does_not_fit_is_refused_naming_it():
    class BadRole(Probe):
        name = "py-bad-role"

        def time_events(self):
            return [("bound", 2.0, "deadline")]
    usvtrack.register_controller(BadRole)
    with pytest.raises(usvtrack.UserCodeError, match="the role 'deadline'; allowed: none, settling_bound"):
        run(**{"controller.name": "py-bad-role"})

    class TwoBounds(Probe):
        name = "py-two-bounds"

        def time_events(self):
            return [usvtrack.TimeEvent("a", 1.0, "settling_bound"), usvtrack.TimeEvent("b", 2.0, "settling_bound")]
    usvtrack.register_controller(TwoBounds)
    with pytest.raises(usvtrack.UserCodeError, match="more than one time event with the role settling_bound"):
        run(**{"controller.name": "py-two-bounds"})

    with pytest.raises(usvtrack.ConfigError, match="the role 'late'"):
        usvtrack.TimeEvent("x", 1.0, role="late")

    class WrongWindup(usvtrack.Controller):
        name = "py-wrong-windup"
        anti_windup = "integrals"
    with pytest.raises(usvtrack.ConfigError, match="anti_windup names 'integrals'"):
        usvtrack.register_controller(WrongWindup)

    class Clash(usvtrack.Controller):
        name = "py-clash"
        anti_windup = "integral"
        parameters = {"anti_windup": "mine"}
    with pytest.raises(usvtrack.ConfigError, match="is a key of its anti-windup"):
        usvtrack.register_controller(Clash)


def test_signals_missing_from_the_output_fail_the_run_naming_them():
    class Quiet(Probe):
        name = "py-quiet"

        def compute(self, input):
            return {"tau": [0.0, 0.0, 0.0], "state_derivative": [0.0], "signals": {"limit_X": 1.0}}
    usvtrack.register_controller(Quiet)
    r = run(**{"controller.name": "py-quiet"})
    assert r.status == "failed"
    assert "signals have no 'limit_N'" in r.reason
