"""usvtrack from Python: the framework's scenarios and runs, with results as numpy arrays.

The compiled part (usvtrack._core) is the application library the `usvtrack` executable runs, so a
scenario is loaded and checked, and a run integrated and written, by the same code (docs/PYTHON.md).
"""
from ._core import (ConfigError, ControlInput, Interrupted, IoError, Scenario, SolverError, UserCodeError,
                    __version__, controllers, disturbances, git_revision, keys, load_plugins, loaded_plugins,
                    references, vessel_models)
from .claims import Verification, verify, verify_sweep
from . import compiled
from .controller import Controller, Parameter, TimeEvent, register_controller
from .result import Result
from .runs import run
from .studies import Study, compare, draw_figures, ensemble, montecarlo, sweep

__all__ = ["ConfigError", "ControlInput", "compiled", "Controller", "Interrupted", "IoError", "Parameter", "Result", "Scenario",
           "SolverError", "Study", "TimeEvent", "UserCodeError", "Verification", "compare", "controllers", "disturbances", "draw_figures", "ensemble",
           "git_revision", "keys", "load_plugins", "loaded_plugins", "montecarlo", "references",
           "register_controller", "run", "sweep", "verify", "verify_sweep", "vessel_models"]
