"""usvtrack.run of a C++ controller releases the GIL while it builds and integrates: a Python thread
beside it keeps running (with the GIL held it would stop for the whole run)."""
import threading
import time

import usvtrack
from conftest import config


def test_a_python_thread_runs_on_while_a_cpp_run_integrates():
    # Tight tolerances make the run long enough to tell a released GIL from a held one.
    scenario = usvtrack.Scenario.from_config(config("paper-5.1.ini"), overrides={
        "simulation.duration": 50, "solver.rtol": 1e-11, "solver.atol": 1e-13})
    done = threading.Event()
    results = []

    def work():
        results.append(usvtrack.run(scenario))
        done.set()

    worker = threading.Thread(target=work)
    ticks = []
    worker.start()
    while not done.is_set():
        ticks.append(time.perf_counter())
        time.sleep(0.001)
    worker.join()
    run = results[0]
    assert run.status == "completed"
    assert run.wall_s > 0.05, "the run is too short to tell"
    gaps = [b - a for a, b in zip(ticks, ticks[1:])]
    # Held, the longest gap would be the whole integration; released, it is a scheduling slice.
    assert max(gaps) < run.wall_s / 2, (max(gaps), run.wall_s)
