"""What `mixsph extract` computes, computed in Python from a run's frames, with its
definitions (extract/*.cpp, docs/tools.md "Definitions"): the deposit profile, the runout
numbers, the excess pore pressure over a box (and relative to free water), a field at
probe points, the series per frame, and Terzaghi consolidation. Each takes a `Run`; results are dicts of numpy
arrays (one entry per frame) or, for one frame, a dataclass."""
import math
from dataclasses import asdict, dataclass

import numpy as np

from .deposit import DepositGrid, deposit_shape, soil_positions, surface_profile, wendland
from .errors import ExtractError

#: The soil kinetic energy below this share of its peak so far is a deposit at rest.
STOPPED_SHARE = 1e-4


def profile(run, t=None):
    """{time, x, height}: the surface h(x) (m) on x = (i + 1/2) dx at the frame nearest t
    (default the last), as `extract profile`."""
    f = run.frame(t)
    x, h = surface_profile(DepositGrid.of(run.config), *soil_positions(f, run.config))
    return {"time": f.time, "x": x, "height": h}


@dataclass
class Runout:
    """The deposit of one frame, as `extract runout` prints it."""
    time: float                 #: s
    front: float                #: L_f, m
    front_min_height: float     #: how deep the deposit is at L_f, m
    height: float               #: H_f, m
    slope: float                #: H_f / L_f (the paper's Fig. 10 ordinate)
    initial_length: float       #: L_i, m
    initial_height: float       #: H_i, m
    runout: float               #: (L_f - L_i) / L_i
    kinetic_energy_soil: float  #: J/m at that frame (series.csv); NaN if unknown
    stopped: bool               #: soil kinetic energy below 1e-4 of its peak so far

    @property
    def aspect_ratio(self):
        """H_i / L_i."""
        return self.initial_height / self.initial_length

    def asdict(self):
        d = asdict(self)
        d["aspect_ratio"] = self.aspect_ratio
        return d


def front_min_height(config, front_height=None):
    """How deep the deposit must be at L_f: dx, or with `front_height` F (0 < F <= 1, as
    `--front-height`) F H_i."""
    if front_height is None:
        return config["resolution"]["dx"]
    if not (1e-6 <= front_height <= 1.0):
        raise ExtractError("front_height %r: a share of H_i in [1e-06, 1]" % (front_height,))
    return front_height * config["column"]["height"]


def runout(run, t=None, front_height=None):
    """The runout numbers at the frame nearest t (default the last): the front is the
    right edge of the last profile cell at least dx deep, or with `front_height` F at
    least F H_i deep (`extract runout --front-height F`)."""
    cfg = run.config
    depth = front_min_height(cfg, front_height)
    f = run.frame(t)
    grid = DepositGrid.of(cfg)
    d = deposit_shape(grid, *surface_profile(grid, *soil_positions(f, cfg)), depth)
    Li, Hi = cfg["column"]["length"], cfg["column"]["height"]
    series = run.series
    ke, peak = math.nan, 0.0
    if "kinetic_energy_soil" in series and "time" in series:
        for ts, e in zip(series["time"], series["kinetic_energy_soil"]):
            if ts > f.time + 1e-12:
                break
            peak = max(peak, e)
            ke = e
    stopped = bool(not math.isnan(ke) and peak > 0 and ke < STOPPED_SHARE * peak)
    return Runout(f.time, d.front, depth, d.height, d.height / d.front if d.front > 0 else 0.0,
                  Li, Hi, (d.front - Li) / Li, float(ke), stopped)


def _box(box, name):
    """(x0, x1, y0, y1) checked as extract's --box: four finite numbers, x0 < x1, y0 < y1."""
    try:
        b = tuple(float(v) for v in (box.split(",") if isinstance(box, str) else box))
    except (TypeError, ValueError):
        raise ExtractError("%s %r: expected x0,x1,y0,y1 (four numbers, m)" % (name, box))
    if len(b) != 4 or not all(math.isfinite(v) for v in b):
        raise ExtractError("%s %r: expected x0,x1,y0,y1 (four finite numbers, m)" % (name, box))
    if not (b[0] < b[1] and b[2] < b[3]):
        raise ExtractError("%s %r: needs x0 < x1 and y0 < y1" % (name, box))
    return b


def _in_box(pos, b):
    x, y = pos[:, 0], pos[:, 1]
    return (x >= b[0]) & (x < b[1]) & (y >= b[2]) & (y < b[3])


def pressure(run, box=None, relative_to=None, t=None):
    """The water's excess pore pressure (Pa) inside `box` (x0, x1, y0, y1 in m; default the
    initial column, x < L_i, y < H_i), per frame or at the frame nearest t, as `extract
    pressure`: {time, count, mean, min, max}, and with `relative_to` (a box of free water
    at the same depths) also {reference_count, reference_mean, relative}, relative being
    mean less reference_mean. A box without water at a frame has NaN there."""
    cfg = run.config
    b = (_box(box, "box") if box is not None
         else (0.0, cfg["column"]["length"], 0.0, cfg["column"]["height"]))
    ref = _box(relative_to, "relative_to") if relative_to is not None else None
    frames = [run.frame(t)] if t is not None else run.frames()
    keys = ["time", "count", "mean", "min", "max"]
    if ref:
        keys += ["reference_count", "reference_mean", "relative"]
    out = {k: [] for k in keys}
    for f in frames:
        if "water" not in f or "pressure_excess" not in f["water"]:
            raise ExtractError("%s: no water pressure in the frame" % f.path)
        w = f["water"]
        p = w["pressure_excess"].reshape(-1)
        inside = p[_in_box(w["position"], b)]
        mean = inside.mean() if inside.size else math.nan
        out["time"].append(f.time)
        out["count"].append(inside.size)
        out["mean"].append(mean)
        out["min"].append(inside.min() if inside.size else math.nan)
        out["max"].append(inside.max() if inside.size else math.nan)
        if ref:
            q = p[_in_box(w["position"], ref)]
            out["reference_count"].append(q.size)
            out["reference_mean"].append(q.mean() if q.size else math.nan)
            out["relative"].append(mean - out["reference_mean"][-1])
    return {k: np.array(v, dtype=np.int64 if k.endswith("count") else np.float64)
            for k, v in out.items()}


#: More points than any sensor layout or profile line needs (extract/probe.cpp).
MAX_POINTS = 100000


def probe_points(points=None, line=None):
    """The probe's points as an (n, 2) array: `points` as [(x, y), ...] or the text
    "x,y;x,y;..." (`--points`), or `line` as (x0, y0, x1, y1, N) or its text (`--line`):
    N >= 2 points evenly from (x0, y0) to (x1, y1), both ends included."""
    if (points is None) == (line is None):
        raise ExtractError("probe needs points or line (one of them)")
    try:
        if points is not None:
            items = points.split(";") if isinstance(points, str) else points
            pts = [tuple(float(v) for v in (p.split(",") if isinstance(p, str) else p)) for p in items]
            if not pts or any(len(p) != 2 for p in pts):
                raise ValueError
            pts = np.array(pts, dtype=np.float64)
        else:
            v = [float(x) for x in (line.split(",") if isinstance(line, str) else line)]
            if len(v) != 5:
                raise ValueError
            n = v[4]
            if n != math.floor(n) or not (2 <= n <= MAX_POINTS):
                raise ExtractError("line %r: N must be a whole number from 2 to %d" % (line, MAX_POINTS))
            s = np.arange(int(n)) / (n - 1)
            pts = np.stack([v[0] + s * (v[2] - v[0]), v[1] + s * (v[3] - v[1])], axis=1)
    except (TypeError, ValueError):
        raise ExtractError("%s %r: expected %s" % (("points", points, "x,y;x,y;... (m)") if points is not None
                                                 else ("line", line, "x0,y0,x1,y1,N (m, and a count)")))
    if not np.isfinite(pts).all() or len(pts) > MAX_POINTS:
        raise ExtractError("probe points: finite numbers, at most %d points" % MAX_POINTS)
    return pts


def _probe_field(frame, field):
    """(phase, dataset name) of `field` ("name" where one phase has it, or "phase/name")."""
    if "/" in field:
        phase, name = field.split("/", 1)
        if phase not in frame:
            raise ExtractError("%s: no phase '%s'" % (frame.path, phase))
        if name not in frame[phase] or name == "id":
            raise ExtractError("%s: /%s has no field '%s'" % (frame.path, phase, name))
        return phase, name
    having = [p for p in frame if field in frame[p] and field != "id"]
    if not having:
        raise ExtractError("%s: no phase has a field '%s'" % (frame.path, field))
    if len(having) > 1:
        raise ExtractError("field %s is a field of %s: say which, e.g. %s/%s"
                           % (field, " and ".join(having), having[0], field))
    return having[0], field


def _component_names(name, comps):
    if comps == 1:
        return [name]
    if comps == 2:
        return [name + "_x", name + "_y"]
    if comps == 4 and name == "stress":
        return [name + s for s in ("_xx", "_yy", "_xy", "_zz")]
    return ["%s_%d" % (name, c) for c in range(comps)]


def probe(run, field, points=None, line=None, t=None):
    """`field` of one phase at each point, per frame (or at the frame nearest t), as
    `extract probe`: {time, point, x, y, kernel_sum, <columns>}, one entry per point per
    frame; a field of several components gives a column each (velocity_x, stress_xx).
    The value at x is sum_j V_j W(|x - x_j|) f_j / sum_j V_j W, with the run's kernel
    and h and V_j = m_j / (density_j volume_fraction_j) (dx^2 for a frame written before
    `mass`); kernel_sum, the denominator, is about 1 inside the phase and 0 beyond its
    edge, where the value is NaN."""
    pts = probe_points(points, line)
    grid = DepositGrid.of(run.config)
    frames = [run.frame(t)] if t is not None else run.frames()
    out, columns, ref = None, None, None
    for f in frames:
        if ref is None:
            ref = _probe_field(f, field)
        phase, name = ref
        if phase not in f or name not in f[phase]:
            raise ExtractError("%s: no field %s/%s" % (f.path, phase, name))
        ph = f[phase]
        values = ph[name].reshape(ph.count, -1)
        if columns is None:
            columns = _component_names(name, values.shape[1])
            out = {k: [] for k in ["time", "point", "x", "y", "kernel_sum"] + columns}
        elif values.shape[1] != len(columns):
            raise ExtractError("%s: no field %s/%s of %d component(s)" % (f.path, phase, name, len(columns)))
        volume = ph.volume(grid.dx)
        pos = ph["position"]
        for k, (x, y) in enumerate(pts):
            near = np.nonzero((pos[:, 0] >= x - 2 * grid.h) & (pos[:, 0] <= x + 2 * grid.h))[0]
            w = volume[near] * wendland(np.hypot(x - pos[near, 0], y - pos[near, 1]), grid.h)
            total = float(w.sum())
            for key, v in zip(("time", "point", "x", "y", "kernel_sum"), (f.time, k, x, y, total)):
                out[key].append(v)
            for c, col in enumerate(columns):
                out[col].append(float((w * values[near, c]).sum()) / total if total > 0 else math.nan)
    if out is None:
        raise ExtractError("%s: the run has no frames" % run.path)
    return {k: np.array(v, dtype=np.int64 if k == "point" else np.float64) for k, v in out.items()}


def frame_series(run):
    """Per frame, as `extract series`: time, step, the deposit's front and height (L_f at
    dx deep and H_f; NaN for a run without soil), the water's and the soil's kinetic
    energy from series.csv at that time (J/m), and the largest excess pore pressure (Pa)."""
    cfg = run.config
    grid = DepositGrid.of(cfg)
    series = run.series
    keys = ["time", "step", "front", "height", "kinetic_energy_water", "kinetic_energy_soil",
            "max_excess_pore_pressure"]
    out = {k: [] for k in keys}

    def value_at(col, t):
        if col not in series or "time" not in series:
            return math.nan
        hit = np.nonzero(np.abs(series["time"] - t) < 1e-9)[0]
        return float(series[col][hit[0]]) if len(hit) else math.nan

    for f in run.frames():
        front = height = math.nan
        if "soil" in f:
            d = deposit_shape(grid, *surface_profile(grid, *soil_positions(f, cfg)), grid.dx)
            front, height = d.front, d.height
        pmax = math.nan
        if "water" in f and "pressure_excess" in f["water"] and f["water"].count:
            pmax = float(f["water"]["pressure_excess"].max())
        for k, v in zip(keys, (f.time, f.step, front, height, value_at("kinetic_energy_water", f.time),
                               value_at("kinetic_energy_soil", f.time), pmax)):
            out[k].append(v)
    return {k: np.array(v, dtype=np.int64 if k == "step" else np.float64) for k, v in out.items()}


@dataclass
class TerzaghiColumn:
    """Terzaghi's column for a run's parameters (extract/consolidation.hpp): skeleton
    M' = phi_s (K + 4G/3), water K_w = rho~_w c_f^2, B = 1 / (1 + phi_f M' / K_w),
    c_v = (k / gamma_w) / (1 / M' + phi_f / K_w)."""
    height: float     #: H, the drainage path, m
    surcharge: float  #: q, Pa
    B: float          #: share of q the pore water takes at once
    cv: float         #: coefficient of consolidation, m^2/s

    TERMS = 200  # exp(-M^2 T_v) of the last term: below 1e-300 for T_v >= 0.005

    @classmethod
    def of(cls, config):
        s, w = config["soil"], config["water"]
        nu, phi_s = s["poisson_ratio"], s["volume_fraction"]
        M = phi_s * s["youngs_modulus"] * (1 - nu) / ((1 + nu) * (1 - 2 * nu))
        Kw = w["density"] * w["sound_speed"] * w["sound_speed"]
        phi_f = 1 - phi_s
        cv = (config["coupling"]["conductivity"] / (w["density"] * config["numerics"]["gravity"])
              / (1 / M + phi_f / Kw))
        return cls(config["column"]["height"], s["surcharge"], 1 / (1 + phi_f * M / Kw), cv)

    def time_factor(self, t):
        return self.cv * t / (self.height * self.height)

    def _modes(self):
        return math.pi * (2 * np.arange(self.TERMS) + 1) / 2

    def excess(self, z, Tv):
        """u / (B q) at depth z below the drained top (z may be an array)."""
        M = self._modes()
        z = np.asarray(z, dtype=np.float64)[..., None]
        return (2 / M * np.sin(M * z / self.height) * np.exp(-M * M * Tv)).sum(axis=-1)

    def degree(self, Tv):
        """Degree of consolidation U = 1 - mean u / (B q)."""
        M = self._modes()
        return 1 - float((2 / (M * M) * np.exp(-M * M * Tv)).sum())


def consolidation(run):
    """Per frame, as `extract consolidation`: time, time_factor T_v, the excess pore
    pressure over B q at the base (the bottom two rows of water) and over the column,
    each beside Terzaghi's series at the same particles (base_series) or 1 - U."""
    cfg = run.config
    if cfg.get("case") not in ("soil_layer", "consolidation", "column_collapse") \
            or cfg["soil"].get("surcharge", 0) <= 0:
        raise ExtractError("%s: not a consolidation run (no soil surcharge)" % run.path)
    c = TerzaghiColumn.of(cfg)
    dx, Bq = cfg["resolution"]["dx"], c.B * c.surcharge
    keys = ["time", "time_factor", "base_excess", "base_series", "mean_excess", "mean_series"]
    out = {k: [] for k in keys}
    for f in run.frames():
        if "water" not in f:
            raise ExtractError("%s: no water phase" % f.path)
        y = f["water"]["position"][:, 1]
        u = f["water"]["pressure_excess"].reshape(-1) / Bq
        base, column = y < 2 * dx, y < c.height
        if not base.any() or not column.any():
            raise ExtractError("%s: no water in the column" % f.path)
        Tv = c.time_factor(f.time)
        for k, v in zip(keys, (f.time, Tv, u[base].mean(), c.excess(c.height - y[base], Tv).mean(),
                               u[column].mean(), 1 - c.degree(Tv))):
            out[k].append(v)
    return {k: np.array(v) for k, v in out.items()}
