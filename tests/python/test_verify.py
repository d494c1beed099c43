"""usvtrack.verify is `usvtrack verify`: the same claims, verdicts and margins as claims.json, and
the same refusals."""
import json
import math

import numpy
import pytest

import usvtrack
from conftest import cli, cli_error, config

BASE = {"simulation.duration": 6}


@pytest.fixture(scope="module")
def cli_verify(tmp_path_factory):
    folder = tmp_path_factory.mktemp("cli-verify") / "claims"
    done = cli("verify", "--config", config("paper-5.1.ini"), "--set", "simulation.duration=6", "--no-figures",
               "--out", str(folder))
    assert done.returncode == 0, done.stderr
    with open(folder / "claims.json") as f:
        return folder, json.load(f)


def test_the_claims_are_those_of_claims_json(tmp_path, cli_verify):
    folder, report = cli_verify
    v = usvtrack.verify(usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides=BASE), out=tmp_path / "v")
    assert v.completed and v.failure is None
    expected = report["claims"]
    assert [c["name"] for c in v.claims] == [c["name"] for c in expected]
    for mine, theirs in zip(v.claims, expected):
        assert mine["verdict"] == theirs["verdict"], mine["name"]
        if theirs.get("margin") is not None:
            assert mine["margin"] == theirs["margin"], mine["name"]
    assert (tmp_path / "v" / "claims.json").read_bytes() == (folder / "claims.json").read_bytes()
    assert (tmp_path / "v" / "timeseries.csv").read_bytes() == (folder / "timeseries.csv").read_bytes()


def test_the_trace_holds_the_lyapunov_function_of_eq_33(cli_verify):
    v = usvtrack.verify(usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides=BASE))
    assert v.folder is None
    # V1 = s^T s / 2 (eq. 33), from the recorded sliding variables.
    s = numpy.stack([v.trace[f"s_{d}"] for d in ("x", "y", "psi")])
    assert numpy.allclose(v.trace["V1"], 0.5 * numpy.sum(s * s, axis=0), rtol=1e-12, atol=1e-300)
    held = [c for c in v.claims if c["holds"]]
    assert all(c["verdict"] in ("holds", "holds within tolerance", "holds vacuously") for c in held)
    assert v["theorem1.sliding_mode"]["name"] == "theorem1.sliding_mode"
    with pytest.raises(KeyError, match="no claim named"):
        v["no.such.claim"]


def test_a_controller_without_the_manifold_is_refused_with_the_cli_message(tmp_path):
    scenario = usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides={"controller.name": "ftsmc"})
    with pytest.raises(usvtrack.ConfigError) as raised:
        usvtrack.verify(scenario, out=tmp_path / "v")
    assert str(raised.value) == cli_error("verify", "--config", config("paper-5.1.ini"), "--controller", "ftsmc",
                                          "--out", str(tmp_path / "cli"))
    assert not (tmp_path / "v").exists()
    with pytest.raises(usvtrack.ConfigError, match="s_tolerance"):
        usvtrack.verify(usvtrack.Scenario.from_config(config("paper-5.1.ini")), s_tolerance=0)


def test_the_cross_run_claim_of_a_sweep_is_the_cli_one(tmp_path):
    scenario = usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides=BASE)
    study = usvtrack.sweep(scenario, {"pt-ntsmc.predefined_time": [2, 3]}, out=tmp_path / "sweep")
    assert study.failed == 0
    claim = usvtrack.verify_sweep(tmp_path / "sweep", out=tmp_path / "claims")
    done = cli("verify", "--sweep", str(tmp_path / "sweep"), "--out", str(tmp_path / "cli"))
    assert done.returncode == 0, done.stderr
    with open(tmp_path / "cli" / "claims.json") as f:
        theirs = json.load(f)["claims"][0]
    assert (claim["name"], claim["verdict"]) == (theirs["name"], theirs["verdict"])


def test_a_sweep_still_being_written_or_unfinished_is_not_read(tmp_path):
    """verify_sweep and draw_figures read a study only once it is finished and no process writes it;
    the message names the writer's pid, or how to finish the study."""
    import signal
    import subprocess
    import time
    from conftest import CLI
    folder = tmp_path / "running"
    writer = subprocess.Popen([CLI, "sweep", "--config", config("paper-5.1.ini"), "--controller", "pt-ntsmc", "--grid",
                               "pt-ntsmc.predefined_time=1,2,3", "--set", "simulation.duration=100000", "--set",
                               "output.timeseries=false", "--no-figures", "--quiet", "--jobs", "1", "--out",
                               str(folder)], stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 60
        while not (folder / "journal").exists() and time.monotonic() < deadline:
            time.sleep(0.01)
        held = f"is being written by another usvtrack \\(pid {writer.pid}\\)"
        with pytest.raises(usvtrack.ConfigError, match=held):
            usvtrack.verify_sweep(folder)
        with pytest.raises(usvtrack.ConfigError, match=held):
            usvtrack.verify_sweep(folder, out=tmp_path / "claims")
        with pytest.raises(usvtrack.ConfigError, match=held):
            usvtrack.draw_figures(folder)
        assert not (tmp_path / "claims").exists()
        assert not (folder / "claims.json").exists() and not (folder / "figures").exists()
    finally:
        writer.send_signal(signal.SIGKILL)
        writer.wait(timeout=60)
    with pytest.raises(usvtrack.ConfigError, match="holds a sweep that did not finish: its journal records 0 of 3 runs"
                                                   ".*resume=True"):
        usvtrack.verify_sweep(folder)
    with pytest.raises(usvtrack.ConfigError, match="did not finish"):
        usvtrack.draw_figures(folder)


def test_a_violated_claim_carries_its_confirmation_as_claims_json_does(tmp_path):
    loose = dict(BASE, **{"solver.rtol": 1e-3, "solver.atol": 1e-6})
    v = usvtrack.verify(usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides=loose), out=tmp_path / "v")
    with open(tmp_path / "v" / "claims.json") as f:
        written = {c["name"]: c for c in json.load(f)["claims"]}
    repeated = [c for c in v.claims if c["confirmation"] is not None]
    assert repeated, "a loose run violates some claim"
    for c in repeated:
        conf = c["confirmation"]
        assert conf["conclusion"] in ("numerical", "confirmed", "unconfirmed")
        assert (c["verdict"] == "numerical") == (conf["conclusion"] == "numerical")
        assert [r["rtol"] for r in conf["runs"]] == pytest.approx([1e-3, 1e-4, 1e-5])
        assert conf["summary"] == written[c["name"]]["confirmation"]["summary"]
        assert [r["excess"] for r in conf["runs"]] == pytest.approx(
            [r["excess"] for r in written[c["name"]]["confirmation"]["runs"]])
    held = usvtrack.verify(usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides=loose), confirm=0)
    assert all(c["confirmation"] is None for c in held.claims)
    assert all(c["verdict"] != "numerical" for c in held.claims)
    with pytest.raises(usvtrack.ConfigError, match="confirm = 7; allowed"):
        usvtrack.verify(usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides=BASE), confirm=7)


class ClaimingPd(usvtrack.Controller):
    """The PD law of examples/plugin/pd_controller.cpp (gains 25 and 10) that declares a claim of its own."""

    name = "py-claiming-pd"
    claims = {"py_bounded": "always abs(e_x) <= 50"}

    def compute(self, input):
        eta_e = input.eta - input.eta_d
        omega_e = input.eta_dot - input.eta_d_dot
        accel = input.eta_d_ddot - 25.0 * eta_e - 10.0 * omega_e
        inertia, coriolis, damping = input.nominal()
        c, s = math.cos(input.eta[2]), math.sin(input.eta[2])
        rotation = numpy.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        u, v, r = input.nu
        skew_nu = numpy.array([-r * v, r * u, 0.0])
        return inertia @ (rotation.T @ accel - skew_nu) + coriolis @ input.nu + damping @ input.nu


def test_a_law_without_the_manifold_is_verified_on_its_own_claims_and_those_of_the_call(tmp_path):
    usvtrack.register_controller(ClaimingPd)
    scenario = usvtrack.Scenario.from_config(config("paper-5.1.ini"),
                                             overrides={"controller.name": "py-claiming-pd", "simulation.duration": 1})
    v = usvtrack.verify(scenario, out=tmp_path / "v", confirm=0,
                        claims={"yaw": "always abs(e_psi) <= 10", "never": "eventually abs(e_x) >= 1e6"})
    assert [c["name"] for c in v.claims] == ["yaw", "never", "py_bounded"]
    assert v["yaw"]["verdict"] == "holds"
    assert v["yaw"]["margin"] == pytest.approx(10 - numpy.max(numpy.abs(v.trace["e_psi"])))
    assert v["yaw"]["margin_unit"] == "rad"
    assert v["never"]["verdict"] == "violated"
    assert "controller 'py-claiming-pd'" in v["py_bounded"]["statement"]
    assert "not the claims of section 4" in v.claims_applied
    with open(tmp_path / "v" / "claims.json") as f:
        assert [c["name"] for c in json.load(f)["claims"]] == ["yaw", "never", "py_bounded"]
    with pytest.raises(usvtrack.ConfigError, match=r"claims= of verify\(\): claim 'bad'.*nearest: e_x, e_y"):
        usvtrack.verify(scenario, claims={"bad": "always abs(e_z) <= 1"})
    with pytest.raises(usvtrack.ConfigError, match="allowed: a dict"):
        usvtrack.verify(scenario, claims=["always e_x <= 1"])
