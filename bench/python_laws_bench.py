#!/usr/bin/python3
"""Python laws against the same law in C++, per paper-5.1 run and across a sweep's jobs.

The PD law of examples/plugin/pd_controller.cpp (the C++ plugin `pd`), of docs/PYTHON.md's `Pid`
(interpreted, Ki = 0) and of its `CompiledPd` (a numba cfunc called without the GIL). Each run is
configs/paper-5.1.ini (50 s, BDF 1e-7/1e-9) without the time series; the figure is the median of
--repeat runs. Then a sweep of --runs runs of each law at 1 and at 2 jobs (best of --repeat), and its speed-up.

usage: PYTHONPATH=build/python bench/python_laws_bench.py [--build build] [--repeat 3] [--runs 40]
(the example plugin is build/tests/plugins/libusvtrack_test_pd_plugin.so; docs/PERFORMANCE.md,
"Compiled Python laws", holds the numbers measured).
"""
import argparse
import os
import re
import statistics
import tempfile
import time

import usvtrack

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def documented_block(label):
    with open(os.path.join(ROOT, "docs", "PYTHON.md")) as f:
        text = f.read()
    return re.search(r"<!-- documented law: %s -->\n```python\n(.*?)```" % label, text, re.S).group(1)


def scenario(name):
    return usvtrack.Scenario.from_config(os.path.join(ROOT, "configs", "paper-5.1.ini"), overrides={
        "controller.name": name, "output.timeseries": False})


def median_run(name, repeat):
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        r = usvtrack.run(scenario(name))
        times.append(time.perf_counter() - start)
        assert r.status == "completed", r.reason
    return statistics.median(times), r.metrics["iae"]


def sweep_time(name, runs, jobs):
    grid = {name + ".kp": [[25.0 + k, 25.0 + k, 25.0 + k] for k in range(runs)]}
    with tempfile.TemporaryDirectory() as folder:
        start = time.perf_counter()
        study = usvtrack.sweep(scenario(name), grid, out=os.path.join(folder, "sweep"), jobs=jobs)
        elapsed = time.perf_counter() - start
    assert study.failed == 0
    return elapsed


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--runs", type=int, default=40)
    args = parser.parse_args()
    usvtrack.load_plugins([os.path.join(args.build, "tests", "plugins", "libusvtrack_test_pd_plugin.so")])
    names = {}
    exec(documented_block("python"), names)
    exec(documented_block("compiled"), names)
    usvtrack.run(scenario("pd-numba"))  # the first call compiles nothing more, but warms the caches

    rows = [(label, *median_run(name, args.repeat)) for label, name in
            [("C++ plugin (pd)", "pd"), ("Python, compiled (pd-numba)", "pd-numba"),
             ("Python, interpreted (pid-py)", "pid-py")]]
    cpp = rows[0][1]
    print("| law | wall time per paper-5.1 run (median of %d) | against C++ | IAE_x |" % args.repeat)
    print("|---|---|---|---|")
    for label, wall, iae in rows:
        print("| %s | %.1f ms | %.2fx | %.9g |" % (label, 1e3 * wall, wall / cpp, iae[0]))
    print()
    print("| sweep of %d runs | 1 job | 2 jobs | speed-up |" % args.runs)
    print("|---|---|---|---|")
    for label, name in [("C++ plugin (pd)", "pd"), ("Python, compiled (pd-numba)", "pd-numba"),
                        ("Python, interpreted (pid-py)", "pid-py")]:
        one = min(sweep_time(name, args.runs, 1) for _ in range(args.repeat))
        two = min(sweep_time(name, args.runs, 2) for _ in range(args.repeat))
        print("| %s | %.2f s | %.2f s | %.2fx |" % (label, one, two, one / two))
    print()
    print("load average during the measurement: %.1f %.1f %.1f on %d cores" % (*os.getloadavg(), os.cpu_count()))


if __name__ == "__main__":
    main()
