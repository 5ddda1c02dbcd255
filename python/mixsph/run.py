"""A run directory (docs/outputs.md, docs/cli.md), finished or still running: its resolved
config, status, series and frames."""
import json
import os

import numpy as np

from . import extract
from .errors import RunError
from .frames import read_frame, read_frame_time, read_walls
from .yaml_text import load_file


def read_series(path):
    """series.csv (or any CSV of numbers with a header) as {column: float array}. Only
    whole lines count: a running run flushes one row at a time, and a row being written
    is left for the next read. Empty cells read as NaN."""
    try:
        with open(path) as f:
            text = f.read()
    except FileNotFoundError:
        return {}
    lines = text.split("\n")
    if len(lines) < 2:  # not even a whole header
        return {}
    names = lines[0].split(",")
    rows = [line.split(",") for line in lines[1:-1] if line]  # lines[-1]: after the last newline
    cols = {name: [] for name in names}
    for row in rows:
        for k, name in enumerate(names):
            cell = row[k] if k < len(row) else ""
            cols[name].append(float(cell) if cell else np.nan)
    return {name: np.array(v, dtype=np.float64) for name, v in cols.items()}


def _not_a_run(path):
    """Why `path` is not a run directory, as `mixsph extract` says it."""
    if os.path.isfile(path):
        hint = ("; for a campaign manifest: mixsph.Campaign(%r)" % path
                if path.endswith((".yaml", ".yml")) else "")
        return "%s: a file, not a run directory (a run's --out)%s" % (path, hint)
    if not os.path.isdir(path):
        return "%s: not a run directory (no such directory)" % path
    if os.path.isfile(os.path.join(path, "job.json")) and os.path.isdir(os.path.join(path, "run")):
        return "%s: a campaign case's directory; its run is %s" % (path, os.path.join(path, "run"))
    if os.path.isfile(os.path.join(path, "queue.log")):
        return ("%s: a campaign's root; open its manifest with mixsph.Campaign, or one case's "
                "run (%s/<case>/run)" % (path, path))
    return "%s: not a run directory (no config.yaml or frames/)" % path


class Run:
    """A run directory. Everything is read from the files when asked for, so a `Run` of
    a running run sees its new frames and rows; a frame being written (its `.tmp`) is
    not listed, and one removed since it was listed (a resume removes the frames its
    checkpoint had not seen) is left out.

        run = mixsph.Run("runs/submerged_loose_quick")
        run.config["coupling"]["conductivity"]   # the resolved config, a dict
        run.times                                # frame times, s
        f = run.frame(0.5)                       # the frame nearest 0.5 s
        f["water"]["pressure"], f["water"].units["pressure"]
        run.runout().front
    """

    def __init__(self, path):
        self.path = os.fspath(path)
        if not (os.path.isfile(os.path.join(self.path, "config.yaml"))
                and os.path.isdir(os.path.join(self.path, "frames"))):
            raise RunError(_not_a_run(self.path))
        try:
            self.config = load_file(os.path.join(self.path, "config.yaml"))
        except Exception as e:
            raise RunError("%s: unreadable config: %s" % (os.path.join(self.path, "config.yaml"), e))
        if not isinstance(self.config, dict):
            raise RunError("%s/config.yaml: not a config" % self.path)
        self._times = {}  # frame file -> ((inode, mtime), time)

    def __repr__(self):
        return "Run(%r)" % self.path

    @property
    def status(self):
        """status.json as a dict (state, step, time, end_time, ...), None before the run
        has written one."""
        try:
            with open(os.path.join(self.path, "status.json")) as f:
                return json.load(f)
        except FileNotFoundError:
            return None

    @property
    def walls(self):
        """The tank's wall particles (walls.h5) as a Phase (`position`, `normal`, `mass`),
        None for a run without the file (one written before it existed, or a case
        without walls)."""
        try:
            return read_walls(os.path.join(self.path, "walls.h5"))
        except FileNotFoundError:
            return None

    @property
    def series(self):
        """series.csv as {column: array} (docs/outputs.md; J/m, m/s, m)."""
        return read_series(os.path.join(self.path, "series.csv"))

    def _frame_list(self):
        """[(path, time)] of the frames now on disk, in time order (by name, as mixsph
        numbers them)."""
        d = os.path.join(self.path, "frames")
        names = sorted(n for n in os.listdir(d) if n.startswith("frame_") and n.endswith(".h5"))
        out = []
        for name in names:
            path = os.path.join(d, name)
            try:
                st = os.stat(path)
                key = (st.st_ino, st.st_mtime_ns)
                cached = self._times.get(path)
                if cached is None or cached[0] != key:
                    cached = (key, read_frame_time(path))
                    self._times[path] = cached
            except FileNotFoundError:
                continue
            out.append((path, cached[1]))
        return out

    @property
    def frame_files(self):
        """The frame files now on disk, in time order."""
        return [p for p, _ in self._frame_list()]

    @property
    def times(self):
        """The frame times now on disk, s, as an array."""
        return np.array([t for _, t in self._frame_list()])

    def _listed(self):
        frames = self._frame_list()
        if not frames:
            raise RunError("%s: the run has no frames yet" % self.path)
        return frames

    def nearest(self, t):
        """(path, time) of the frame nearest t (the first of two as near); RunError when t
        is outside the frames' span by more than half an output interval, as in
        `mixsph extract --time`."""
        frames = self._listed()
        every = self.config.get("output", {}).get("every", 0.0)
        first, last = frames[0][1], frames[-1][1]
        if t < first - 0.5 * every or t > last + 0.5 * every:
            raise RunError("%s: time %g s is outside the run's frames (%g to %g s)"
                           % (self.path, t, first, last))
        return min(frames, key=lambda f: abs(f[1] - t))

    def frame(self, t=None):
        """The frame nearest t (s), or the last one; a Frame (mixsph.frames)."""
        path = self._listed()[-1][0] if t is None else self.nearest(t)[0]
        return read_frame(path)

    def frames(self):
        """Every frame in time order, one at a time (a frame removed while the iteration
        goes on is left out)."""
        for path, _ in self._frame_list():
            try:
                yield read_frame(path)
            except FileNotFoundError:
                continue

    # the extractions of `mixsph extract`, computed here from the frames (mixsph.extract)

    def profile(self, t=None):
        """The deposit surface h(x) at the frame nearest t: {time, x, height}."""
        return extract.profile(self, t)

    def runout(self, t=None, front_height=None):
        """The runout numbers at the frame nearest t (default the last): a Runout."""
        return extract.runout(self, t, front_height)

    def pressure(self, box=None, relative_to=None, t=None):
        """The water's excess pore pressure over a box, per frame (or at t)."""
        return extract.pressure(self, box, relative_to, t)

    def probe(self, field, points=None, line=None, t=None):
        """`field` ("pressure_excess", or "soil/velocity") interpolated at points
        [(x, y), ...] or along line (x0, y0, x1, y1, N), per frame or at t
        (`mixsph extract probe`)."""
        return extract.probe(self, field, points, line, t)

    def frame_series(self):
        """Per frame: time, step, the deposit's front and height, kinetic energies, the
        largest excess pore pressure (`mixsph extract series`)."""
        return extract.frame_series(self)
