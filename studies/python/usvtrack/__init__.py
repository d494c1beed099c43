"""usvtrack from Python: the framework's scenarios and runs, with results as numpy arrays.

The compiled part (usvtrack._core) is the application library the `usvtrack` executable runs, so a
scenario is loaded and checked, and a run integrated and written, by the same code (docs/PYTHON.md).
"""
from ._core import (ConfigError, ControlInput, IoError, Scenario, SolverError, __version__, controllers,
                    disturbances, git_revision, keys, load_plugins, loaded_plugins, references, vessel_models)
from .controller import Controller, register_controller
from .result import Result
from .runs import run
from .studies import Study, compare, sweep

__all__ = ["ConfigError", "ControlInput", "Controller", "IoError", "Result", "Scenario", "SolverError", "controllers",
           "disturbances", "git_revision", "keys", "load_plugins", "loaded_plugins", "references",
           "register_controller", "run", "Study", "compare", "sweep", "vessel_models"]
