"""usvtrack.verify: the numerical check of the paper's stability claims (section 4), as
`usvtrack verify` does it."""
import os
import tempfile

from . import _core
from .result import read_timeseries


class Verification:
    """The claims checked on one run: section 4's (a law on the manifold) and the formula claims.

    claims: one record per claim, as claims.json holds them: name, statement, inequality,
        equations, verdict ("holds", "holds within tolerance", "holds vacuously", "not exercised",
        "violated", "inconclusive", "not reached", "not applicable", "numerical"), holds (the
        verdict says it held), measured and bound ({name: value}), margin (bound - measured, < 0
        when violated), margin_unit, time (where the worst case occurred), tolerance, note, and
        confirmation (None, or for a claim violated in the run: conclusion, summary, rule and runs,
        each with rtol, atol, step, output_interval, status, verdict and excess).
    trace: the run's timeseries.csv with the Lyapunov signals (V1, dV1/dt, V3, ||s||, H, ...), as
        {column: numpy array}; for a law without the manifold, the run's own columns.
    claims_applied: which claims apply to the law, in words.
    completed, t_final, failure: how the run ended (the claims cover it up to there).
    folder: where claims.json, claims.md and timeseries.csv are, or None (a temporary folder).
    """

    def __init__(self, record, trace, folder):
        self.controller = record["controller"]
        self.claims = record["claims"]
        self.completed = record["completed"]
        self.t_final = record["t_final"]
        self.failure = record["failure"]
        self.figures = record["figures"]
        self.claims_applied = record["claims_applied"]
        self.trace = trace
        self.folder = folder

    def violated(self):
        """The claims whose verdict is "violated"."""
        return [c for c in self.claims if c["verdict"] == "violated"]

    def __getitem__(self, name):
        for claim in self.claims:
            if claim["name"] == name:
                return claim
        raise KeyError(f"no claim named {name!r}; the claims: {', '.join(c['name'] for c in self.claims)}")

    def __repr__(self):
        held = sum(1 for c in self.claims if c["holds"])
        return f"<usvtrack.Verification {self.controller}: {held} of {len(self.claims)} claims hold>"


def verify(scenario, out=None, force=False, figures=False, s_tolerance=1e-6, confirm=2, claims=None):
    """Runs the scenario and checks the claims of section 4 on it (a law on the predefined-time
    manifold: PT-NTSMC, adaptive PT-NTSMC) and the formula claims: claims={name: formula} (the claim
    language of docs/OUTPUTS.md, "Claims as formulas"), the config's [claims] section and the law's
    own. A law without the manifold and without any claim raises ConfigError before anything is
    written, as does a formula that does not parse or names an unknown signal. out, force: as run()'s.
    figures=True draws scripts/plot_claims.py's figures into out/figures/ (needs out). s_tolerance:
    the |s_i| that reads as 0 when the switching function is sign, as --s-tolerance. confirm: the
    levels of tighter settings a violated claim is repeated at, as --confirm (0: none).
    """
    if claims is None:
        claims = {}
    if not isinstance(claims, dict):
        raise _core.ConfigError("claims = %r; allowed: a dict {name: formula}" % (claims,))
    pairs = [(str(name), str(formula)) for name, formula in claims.items()]
    if out is None:
        if figures:
            raise _core.ConfigError("figures=True: the figures are drawn into the run's folder; allowed: out=DIR")
        with tempfile.TemporaryDirectory(prefix="usvtrack-verify-") as folder:
            record = _core.verify_run(scenario, folder, "owned", False, s_tolerance, confirm, pairs)
            return Verification(record, read_timeseries(os.path.join(folder, "timeseries.csv")), None)
    folder = os.fspath(out)
    record = _core.verify_run(scenario, folder, "replace" if force else "fresh", figures, s_tolerance, confirm, pairs)
    return Verification(record, read_timeseries(os.path.join(folder, "timeseries.csv")), folder)


def verify_sweep(folder, out=None, force=False):
    """The cross-run claim (the predefined-time property: every run settles by its T) over the runs
    of a sweep's folder, as `usvtrack verify --sweep DIR`; claims.json and claims.md are written to
    out (None: into the sweep's folder). Returns the claim's record."""
    folder = os.fspath(folder)
    if out is None:
        return _core.verify_sweep(folder, folder, "owned")
    return _core.verify_sweep(folder, os.fspath(out), "replace" if force else "fresh")
