"""A campaign (docs/jobs.md): the cases of a manifest with their parameters, states and
runs, selected by parameter, and one result across the cases as a table.

The cases are the queue's own: their ids, directories and states come from `mixsph jobs
status MANIFEST --json`, the one place that resolves a manifest's configs, names its
case directories and judges its locks. That needs the mixsph binary: $MIXSPH_BIN, else
build/mixsph of the source tree this package is in, else `mixsph` on the PATH. A case's
run, and every number computed from it, is read by this package alone."""
import json
import math
import os
import shutil
import subprocess

import numpy as np

from .errors import CampaignError, Error
from .run import Run

_HERE = os.path.dirname(os.path.abspath(__file__))


def mixsph_binary():
    """The mixsph binary to ask: $MIXSPH_BIN, build/mixsph of this source tree, or
    `mixsph` on the PATH; CampaignError if there is none."""
    for candidate in (os.environ.get("MIXSPH_BIN"),
                      os.path.join(_HERE, "..", "..", "build", "mixsph"),
                      shutil.which("mixsph")):
        if candidate and os.access(candidate, os.X_OK):
            return os.path.normpath(candidate)
    raise CampaignError("no mixsph binary to read the campaign's queue with: build it "
                        "(cmake --build build) or set MIXSPH_BIN")


def _same_value(given, wanted):
    """A parameter as the manifest wrote it ("5.0e-5") against a value asked for (5e-5
    or "5.0e-5"): equal as numbers when both are numbers, else as text."""
    try:
        return float(given) == float(wanted)
    except (TypeError, ValueError):
        return str(given) == str(wanted)


class Case:
    """One case of a campaign: `name`, `id`, `dir`, `state` (pending, running, done,
    failed, interrupted, lost), `parameters` ({key: value as written in the manifest}),
    `status` (the queue's whole record of it, a dict) and `run`."""

    def __init__(self, status):
        self.status = status
        self.name = status["name"]
        self.id = status["id"]
        self.dir = status["dir"]
        self.state = status["state"]
        self.parameters = dict(status.get("parameters", {}))

    @property
    def run_dir(self):
        return os.path.join(self.dir, "run")

    @property
    def run(self):
        """The case's Run, or None while it has none (a pending case)."""
        try:
            return Run(self.run_dir)
        except Error:
            return None

    def parameter(self, key):
        """A parameter's value as a number where it is one, else as written."""
        v = self.parameters[key]
        try:
            return float(v)
        except ValueError:
            return v

    def __repr__(self):
        return "Case(%r, %s, %s)" % (self.name, self.state, ", ".join(
            "%s = %s" % kv for kv in sorted(self.parameters.items())))


class Campaign:
    """The cases of a campaign manifest, in the manifest's order.

        c = mixsph.Campaign("configs/campaigns/fig7_quick.yaml")
        [case.state for case in c]
        c.select({"coupling.conductivity": 5e-5})   # or c.select(conductivity=5e-5)
        c.table("runout")                           # Fig. 7's and Fig. 10's numbers

    `root` places the campaign as `jobs run --root` did; `binary` is the mixsph to ask
    (mixsph_binary() by default)."""

    def __init__(self, manifest, root=None, binary=None, cases=None):
        self.manifest = os.fspath(manifest)
        self.root_override = root
        self.binary = binary
        if cases is not None:  # a selection of another campaign's cases
            self.cases = cases
            return
        cmd = [binary or mixsph_binary(), "jobs", "status", self.manifest, "--json"]
        if root:
            cmd += ["--root", os.fspath(root)]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            raise CampaignError(r.stderr.strip() or "%s exited with %d" % (" ".join(cmd), r.returncode))
        self.queue = json.loads(r.stdout)
        self.name = self.queue["campaign"]
        self.root = self.queue["root"]
        self.cases = [Case(c) for c in self.queue["cases"]]

    def __iter__(self):
        return iter(self.cases)

    def __len__(self):
        return len(self.cases)

    def __getitem__(self, k):
        """The k-th case, or the case named k."""
        if isinstance(k, str):
            for c in self.cases:
                if c.name == k:
                    return c
            raise KeyError(k)
        return self.cases[k]

    def __repr__(self):
        return "Campaign(%r, %d cases)" % (self.manifest, len(self.cases))

    @property
    def parameters(self):
        """Every parameter any case sets, sorted (the table's parameter columns)."""
        return sorted({k for c in self.cases for k in c.parameters})

    def _key(self, key):
        """A parameter key given whole (coupling.conductivity) or by its last part
        (conductivity) when that names one parameter of the campaign."""
        keys = self.parameters
        if key in keys:
            return key
        short = [k for k in keys if k.rsplit(".", 1)[-1] == key]
        if len(short) == 1:
            return short[0]
        raise CampaignError("%s: no parameter %r (the campaign's: %s)"
                            % (self.manifest, key, ", ".join(keys) or "none"))

    def select(self, where=None, state=None, **by_name):
        """The cases whose parameters have the values asked for, as a Campaign:
        `select({"coupling.conductivity": 5e-5})`, `select(conductivity=5e-5)`, a list
        of values for any of them, and `state="done"` (or a list of states)."""
        wanted = {self._key(k): v for k, v in {**(where or {}), **by_name}.items()}
        states = [state] if isinstance(state, str) else state

        def fits(case):
            if states is not None and case.state not in states:
                return False
            for key, v in wanted.items():
                values = v if isinstance(v, (list, tuple, set)) else [v]
                if key not in case.parameters or not any(
                        _same_value(case.parameters[key], x) for x in values):
                    return False
            return True

        sub = Campaign(self.manifest, self.root_override, self.binary,
                       cases=[c for c in self.cases if fits(c)])
        sub.queue, sub.name, sub.root = self.queue, self.name, self.root
        return sub

    def table(self, result="runout", **options):
        """One result across the cases: {column: array}, a row per case, the columns
        `case`, `id`, `state`, one per parameter (floats where every case's value is a
        number, else as written), then the result's, then
        `note` (why a case has no numbers: no frames yet, not reaching the time asked).
        `result` is "runout" (options `t`, `front_height`: the columns of `extract
        runout --campaign`), or a function of a Run returning a number or a dict of
        numbers."""
        if result == "runout":
            def result(run, t=None, front_height=None):
                return run.runout(t, front_height).asdict()
        cols = {"case": [], "id": [], "state": []}
        params = self.parameters
        for k in params:
            cols[k] = []
        rows, notes = [], []
        for c in self.cases:
            cols["case"].append(c.name)
            cols["id"].append(c.id)
            cols["state"].append(c.state)
            for k in params:
                cols[k].append(c.parameters.get(k, ""))
            value, note = None, ""
            try:
                value = result(Run(c.run_dir), **options)
            except Error as e:
                note = str(e)
            rows.append(value if isinstance(value, dict) or value is None else {"value": value})
            notes.append(note)
        for k in params:  # as numbers where every case's value is one
            try:
                cols[k] = np.array([float(v) for v in cols[k]])
            except ValueError:
                pass
        names = []
        for r in rows:
            for k in r or {}:
                if k not in names:
                    names.append(k)
        for k in names:
            cols[k] = _column([None if r is None else r.get(k) for r in rows])
        cols["note"] = notes
        return {k: v if isinstance(v, np.ndarray) else np.array(v, dtype=object)
                for k, v in cols.items()}


def _column(values):
    """A result column: float64 with NaN where a case has no number, booleans (None where
    missing) as objects, anything else as objects."""
    present = [v for v in values if v is not None]
    if present and all(isinstance(v, (bool, np.bool_)) for v in present):
        return np.array(values, dtype=object)
    if all(isinstance(v, (int, float, np.number)) for v in present):
        return np.array([math.nan if v is None else v for v in values], dtype=np.float64)
    return np.array(values, dtype=object)
