"""A Python controller is sampled by the loop as a C++ law is: at t0 + k h, its tau and its state
rates held until the next sample (docs/SENSING.md)."""
import numpy
import pytest

import usvtrack
from conftest import config


class SampledIntegral(usvtrack.Controller):
    """A proportional law with one state, z_dot = e_x, whose value is only recorded."""

    name = "py-sampled-integral"
    states = ("z_x",)

    def compute(self, input):
        eta_e = input.eta - input.eta_d
        return -20.0 * eta_e, [eta_e[0]]


@pytest.fixture(scope="module", autouse=True)
def registered():
    usvtrack.register_controller(SampledIntegral)


def test_a_sampled_python_law_holds_its_state_rates_as_a_forward_euler_step():
    h = 0.01
    r = usvtrack.run(usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides={
        "simulation.duration": 1, "simulation.output_interval": h, "controller.name": "py-sampled-integral",
        "controller.sample_period": h}))
    assert r.status == "completed"
    assert r.metrics["control_samples"] == 100
    z = [c for c in r.timeseries if "z_x" in c][0]
    # z_dot = e_x held from each sample: z(t_end) = h * the sum of e_x at the samples t_0 .. t_99, the
    # rows at t = k h (each taken before its sample's event, with the state the law read there).
    e = numpy.asarray(r.timeseries["e_x"])
    assert r.timeseries[z][-1] == pytest.approx(h * numpy.sum(e[:-1]), rel=1e-9, abs=1e-12)
    continuous = usvtrack.run(usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides={
        "simulation.duration": 1, "simulation.output_interval": h, "controller.name": "py-sampled-integral"}))
    assert continuous.metrics["control_samples"] == 0
    assert continuous.timeseries[z][-1] != r.timeseries[z][-1]
