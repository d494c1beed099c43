"""The installed package holds the module: installed to one prefix and moved, it imports from
there with the libraries installed beside it, and runs as the build tree's does."""
import os
import shutil
import subprocess
import sys

import pytest

from conftest import SOURCE_DIR

BUILD_DIR = os.environ.get("USVTRACK_BUILD_DIR", os.path.join(SOURCE_DIR, "build"))

CHECK = """
import os, usvtrack, usvtrack._core as core
r = usvtrack.run(usvtrack.Scenario.from_config(CONFIG, overrides={"simulation.duration": 2}))
print(core.__file__)
for line in open("/proc/self/maps"):
    if "libusvtrack_" in line:
        print(line.split()[-1])
out = os.path.join(FOLDER, "run")
usvtrack.run(usvtrack.Scenario.from_config(CONFIG, overrides={"simulation.duration": 2}), out=out)
print(usvtrack.draw_figures(out)[0])
print(r.metrics["iae"])
"""


def test_the_moved_install_imports_and_runs_with_its_own_libraries(tmp_path):
    if not os.path.exists(os.path.join(BUILD_DIR, "cmake_install.cmake")):
        pytest.skip(f"no build tree at {BUILD_DIR}")
    done = subprocess.run(["cmake", "--install", BUILD_DIR, "--prefix", str(tmp_path / "staging")],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr
    prefix = tmp_path / "prefix"
    shutil.move(tmp_path / "staging", prefix)
    packages = [p for p in prefix.glob("**/dist-packages") if (p / "usvtrack" / "__init__.py").exists()]
    assert len(packages) == 1, list(prefix.glob("**/usvtrack"))
    config = prefix / "share" / "usvtrack" / "configs" / "paper-5.1.ini"
    env = dict(os.environ, PYTHONPATH=str(packages[0]))
    check = CHECK.replace("CONFIG", repr(str(config))).replace("FOLDER", repr(str(tmp_path)))
    done = subprocess.run([sys.executable, "-c", check],
                          capture_output=True, text=True, env=env, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    *paths, figure, iae = done.stdout.strip().splitlines()
    # The plotting script is found in the moved prefix's share/usvtrack, from the library's place.
    assert figure.startswith(str(tmp_path / "run" / "figures")) and os.path.getsize(figure) > 0
    real_prefix = os.path.realpath(prefix)
    assert all(os.path.realpath(p).startswith(real_prefix + os.sep) for p in paths), paths
    assert {os.path.basename(p).split(".so")[0] for p in paths[1:]} == {"libusvtrack_simulation",
                                                                       "libusvtrack_studies"}
    assert iae.startswith("[") and iae.count(",") == 2


def test_the_installed_tool_takes_the_bundled_configs_by_name_from_anywhere(tmp_path):
    if not os.path.exists(os.path.join(BUILD_DIR, "cmake_install.cmake")):
        pytest.skip(f"no build tree at {BUILD_DIR}")
    prefix = tmp_path / "prefix"
    done = subprocess.run(["cmake", "--install", BUILD_DIR, "--prefix", str(prefix)], capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr
    tool = str(prefix / "bin" / "usvtrack")
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    ran = subprocess.run([tool, "run", "--config", "paper-5.1", "--set", "simulation.duration=0.5", "--set",
                          "output.timeseries=false", "--out", str(tmp_path / "run")],
                         capture_output=True, text=True, cwd=elsewhere)
    assert ran.returncode == 0, ran.stderr
    # A path that is not there says where the bundled configs are, and what to give instead.
    missing = subprocess.run([tool, "run", "--config", "configs/paper-5.1.ini", "--out", str(tmp_path / "no")],
                             capture_output=True, text=True, cwd=elsewhere)
    assert missing.returncode == 2
    assert str(prefix / "share" / "usvtrack" / "configs") in missing.stderr
    assert "--config paper-5.1" in missing.stderr
    packages = [p for p in prefix.glob("**/dist-packages") if (p / "usvtrack" / "__init__.py").exists()]
    assert len(packages) == 1
    check = "import usvtrack; print(usvtrack.Scenario.from_config('paper-5.2').controller)"
    done = subprocess.run([sys.executable, "-c", check], capture_output=True, text=True,
                          env=dict(os.environ, PYTHONPATH=str(packages[0])), cwd=elsewhere)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "adaptive-pt-ntsmc"
