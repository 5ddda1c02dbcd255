"""The deposit's geometry from soil positions, as `mixsph extract` defines it
(extract/deposit.cpp, docs/tools.md "Definitions"): the surface h(x), the front L_f and
the height H_f. Functions of arrays and a grid; no files."""
import math
from dataclasses import dataclass

import numpy as np

from .errors import ExtractError

#: Cells a particle's neighbour search reaches on each side (core/sph/cell_grid.hpp):
#: the solver's cell edge is the kernel support over this.
_REACH_CELLS = 2


def wendland(r, h):
    """The run's kernel, Wendland's quintic (C2) in 2D (core/sph/kernel.hpp):
    W(r, h) = 7 / (4 pi h^2) (1 - q/2)^4 (2q + 1), q = r / h, zero for q >= 2."""
    alpha = 7.0 / (4.0 * math.pi * h * h)
    q = np.asarray(r, dtype=np.float64) * (1.0 / h)
    t = 1.0 - 0.5 * q
    t2 = t * t
    return np.where(q < 2.0, alpha * t2 * t2 * (2.0 * q + 1.0), 0.0)


@dataclass
class DepositGrid:
    """The surface grid of a run: x = (i + 1/2) dx over [0, length)."""
    dx: float         #: particle spacing, m: the grid spacing in x
    h: float          #: smoothing length, m
    length: float     #: tank length, m
    phi_bulk: float   #: the soil's bulk solid fraction phi_s0

    @property
    def cell_mass(self):
        """phi_s0 dx^2: a soil particle's m / rho~_s (m^2)."""
        return self.phi_bulk * self.dx * self.dx

    @classmethod
    def of(cls, config):
        """The grid of a resolved config (a dict of config.yaml)."""
        r = config["resolution"]
        return cls(r["dx"], r["h_over_dx"] * r["dx"], config["tank"]["length"],
                   config["soil"]["volume_fraction"])


def _lround(v):
    """C's lround: half away from zero."""
    return int(math.copysign(math.floor(abs(v) + 0.5), v))


def _search_heights(top, reach, step):
    """The y of the downward search, each one step below the last, as the C++ loop
    steps them (a running subtraction, so the same doubles)."""
    ys = []
    y = top + reach - step
    while y >= 0.0:
        ys.append(y)
        y -= step
    return np.array(ys)


def _inside_share(g, x, ys, reach):
    """The share of the kernel support around (x, y) inside the tank, for every y:
    1 - sum over the walls' lattice sites outside it of dx^2 W, at least 1/4 (the
    solver's correction near the floor and side walls, Wang et al. 2017, Eq. (19))."""
    R = int(math.ceil(reach / g.dx)) + 1
    ci = _lround(x / g.dx - 0.5)
    cj_lo = _lround(float(ys.min()) / g.dx - 0.5) if len(ys) else 0
    cj_hi = _lround(float(ys.max()) / g.dx - 0.5) if len(ys) else 0
    i = np.arange(ci - R, ci + R + 1)
    j = np.arange(cj_lo - R, cj_hi + R + 1)
    px, py = np.meshgrid((i + 0.5) * g.dx, (j + 0.5) * g.dx)
    out = ~((px > 0) & (px < g.length) & (py > 0))
    px, py = px[out], py[out]
    # every site of the window of every y: those beyond a y's support add exact zeros
    w = wendland(np.hypot(x - px[None, :], ys[:, None] - py[None, :]), g.h)
    return np.maximum(1.0 - (g.dx * g.dx * w).sum(axis=1), 0.25)


def surface_profile(grid, xs, ys):
    """(x, h): the surface on x = (i + 1/2) dx over the tank, the highest y where the
    kernel-interpolated solid fraction phi_s(x, y) = sum_j (m_j / rho~_s) W(|x - x_j|)
    is at least half phi_bulk (0 where it never is), searched on a dx/8 grid in y and
    refined linearly between the last point outside and the first inside."""
    g = grid
    xs = np.asarray(xs, dtype=np.float64)
    ys = np.asarray(ys, dtype=np.float64)
    reach = 2.0 * g.h
    threshold = 0.5 * g.phi_bulk
    top = max(0.0, float(ys.max())) if len(ys) else 0.0
    step = g.dx / 8
    # the first value is the one above the search, fraction(top + reach)
    search = np.concatenate(([top + reach], _search_heights(top, reach, step)))
    columns = _lround(g.length / g.dx)
    cx = (np.arange(columns) + 0.5) * g.dx
    height = np.zeros(columns)
    for c, x in enumerate(cx):
        near = (xs >= x - reach) & (xs <= x + reach)
        nx, ny = xs[near], ys[near]
        s = (g.cell_mass * wendland(np.hypot(x - nx[None, :], search[:, None] - ny[None, :]),
                                    g.h)).sum(axis=1)
        fraction = s / _inside_share(g, x, search, reach)
        hits = np.nonzero(fraction[1:] >= threshold)[0]
        if len(hits):
            k = hits[0] + 1
            here, above = fraction[k], fraction[k - 1]
            height[c] = search[k] + step * (here - threshold) / (here - above)
    return cx, height


@dataclass
class DepositShape:
    front: float   #: L_f: the right edge of the last cell with h >= min_height, m
    height: float  #: H_f: the largest h, m


def deposit_shape(grid, x, h, min_height):
    """L_f and H_f of a profile; min_height is how deep the deposit must be to count as
    reached (dx by default in `extract runout`; --front-height makes it a share of H_i)."""
    x, h = np.asarray(x), np.asarray(h)
    height = max(0.0, float(h.max())) if len(h) else 0.0
    reached = x[h >= min_height]
    # the column's right edge by one product, (c + 1) dx, as extract computes it
    front = float(((np.floor(reached / grid.dx) + 1) * grid.dx).max()) if len(reached) else 0.0
    return DepositShape(max(front, 0.0), height)


def domain_bounds(config):
    """(x0, x1, y0, y1): the solver's domain grid (core/case_builder.cpp, domain_grid):
    the tank, its walls and a margin of 2 h, in whole cells of edge 2 h / 2. The solver
    keeps every particle inside it."""
    r, tank = config["resolution"], config["tank"]
    dx = r["dx"]
    h = r["h_over_dx"] * dx
    layers = r.get("wall_layers", 0) or int(math.ceil(2.0 * h / dx - 1e-9))
    wall, margin = layers * dx, 2.0 * h
    cell = 2.0 * h / _REACH_CELLS
    ymin, ymax = -wall - margin, tank["height"] + margin
    if tank.get("x_boundary", "walls") == "periodic":
        # x in [0, length), in whole cells of at least the minimum edge that tile it
        n = int(math.floor(tank["length"] / cell * (1 + 1e-12)))
        cell = tank["length"] / n
        xmin, nx = 0.0, n
    else:
        xmin, xmax = -wall - margin, tank["length"] + wall + margin
        nx = max(1, int(math.ceil((xmax - xmin) / cell)))
    ny = max(1, int(math.ceil((ymax - ymin) / cell)))
    return xmin, xmin + nx * cell, ymin, ymin + ny * cell


def soil_positions(frame, config):
    """(x, y) of the frame's soil particles. ExtractError naming the frame, the dataset
    and the row if the frame has no soil, or a position is not finite or lies outside the
    run's domain: the solver never writes such a frame, and a deposit computed from part
    of one would read as the whole."""
    if "soil" not in frame:
        raise ExtractError("%s: the run has no soil phase" % frame.path)
    pos = frame["soil"]["position"]
    if pos.ndim != 2 or pos.shape[1] != 2:
        raise ExtractError("%s: /soil/position: not N x 2" % frame.path)
    x, y = pos[:, 0], pos[:, 1]
    x0, x1, y0, y1 = domain_bounds(config)
    finite = np.isfinite(x) & np.isfinite(y)
    inside = finite & (x >= x0) & (y >= y0) & (x < x1) & (y < y1)
    if not inside.all():
        i = int(np.nonzero(~inside)[0][0])
        why = ("is not finite" if not finite[i] else
               "lies outside the run's domain, x in [%.6g, %.6g), y in [%.6g, %.6g)" % (x0, x1, y0, y1))
        raise ExtractError("%s: /soil/position row %d: (x, y) = (%.6g, %.6g) %s"
                           % (frame.path, i, x[i], y[i], why))
    return x, y
