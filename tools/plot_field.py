#!/usr/bin/python3
"""One field of one frame over the particles, as a picture (called by `mixsph extract field`).

usage: plot_field.py FRAME.h5 FIELD OUT.png [--dpi N]
FIELD: pressure, pressure_excess, density, volume_fraction, speed_water (water), speed_soil,
mean_stress, deviatoric_stress, plastic_strain (soil). Axes in m, colour bar with units, time in
title. The frame is read with the mixsph package; the picture's format is its name's (.png,
.pdf, .svg).
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from figure_common import add_output_options, check_output, fail, mixsph, save_figure, script_main  # noqa: E402


# each field and the phase it is of
FIELDS = {"pressure": "water", "pressure_excess": "water", "density": "water",
          "volume_fraction": "water", "speed_water": "water",
          "speed_soil": "soil", "mean_stress": "soil", "deviatoric_stress": "soil",
          "plastic_strain": "soil"}


def field_values(frame, name):
    """(positions, values, label) of the field."""
    g = frame[FIELDS[name]]
    if FIELDS[name] == "water":
        if name == "speed_water":
            return g["position"], np.linalg.norm(g["velocity"], axis=1), "water speed (m/s)"
        label = {"pressure": "water pressure", "pressure_excess": "excess pore pressure",
                 "density": "water intrinsic density", "volume_fraction": "water volume fraction"}[name]
        return g["position"], g[name].reshape(-1), "%s (%s)" % (label, g.units[name])
    if name == "speed_soil":
        return g["position"], np.linalg.norm(g["velocity"], axis=1), "soil speed (m/s)"
    if name == "plastic_strain":
        return g["position"], g["plastic_strain"].reshape(-1), "equivalent plastic strain (1)"
    s = g["stress"]  # xx, yy, xy, zz; tension positive
    mean = (s[:, 0] + s[:, 1] + s[:, 3]) / 3.0
    if name == "mean_stress":
        return g["position"], -mean, "mean effective stress -I1/3 (Pa)"
    dev = s.copy()
    for c in (0, 1, 3):
        dev[:, c] -= mean
    j2 = 0.5 * (dev[:, 0] ** 2 + dev[:, 1] ** 2 + dev[:, 3] ** 2) + dev[:, 2] ** 2
    return g["position"], np.sqrt(j2), "deviatoric stress sqrt(J2) (Pa)"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("frame", help="a frame, RUN/frames/frame_NNNNNN.h5")
    ap.add_argument("field", help=", ".join(FIELDS))
    add_output_options(ap, positional=True)
    a = ap.parse_args()
    frame_path, name, out = a.frame, a.field, a.out
    if name not in FIELDS:
        fail("unknown field '%s' (known: %s)" % (name, ", ".join(FIELDS)))
    check_output(a)
    if not os.path.isfile(frame_path):
        fail("%s: no such frame" % frame_path)
    f = mixsph.read_frame(frame_path)
    if FIELDS[name] not in f:
        fail("%s: %s is a field of the %s phase, which this frame does not have"
             % (frame_path, name, FIELDS[name]))
    pos, val, label = field_values(f, name)
    t = f.time
    others = [f[p]["position"] for p in ("water", "soil") if p in f]
    allpos = np.vstack(others)
    (x0, y0), (x1, y1) = allpos.min(axis=0), allpos.max(axis=0)
    # about one particle spacing across each marker, so the field reads as a surface
    spacing = np.sqrt(max(x1 - x0, 1e-9) * max(y1 - y0, 1e-9) / len(allpos))
    xr, yr = x1 - x0 + 2 * spacing, y1 - y0 + 2 * spacing
    # the plot's longer side 8 inches whatever the domain's shape (a wide tank, or a
    # dam break's column before it has spread), so the markers are sized from the
    # actual scale, not the figure's width
    side = 8.0
    w, h = (side, max(side * yr / xr, 1.0)) if xr >= yr else (max(side * xr / yr, 1.0), side)
    fig, ax = plt.subplots(figsize=(w + 2.4, h + 1.2), dpi=120)
    ax.set_xlim(x0 - spacing, x1 + spacing)
    ax.set_ylim(y0 - spacing, y1 + spacing)
    points_per_metre = 72.0 * min(w / xr, h / yr)
    size = (0.9 * spacing * points_per_metre) ** 2
    for o in others:  # context: every particle in light grey
        ax.scatter(o[:, 0], o[:, 1], s=0.3 * size, c="0.85", linewidths=0)
    # colour limits from the 1st-99th percentiles: a few outliers do not wash it out
    lo, hi = np.percentile(val, [1, 99]) if len(val) else (0, 1)
    cmap = "viridis"
    if name == "pressure_excess":  # signed: diverging, centred on zero
        lim = max(abs(lo), abs(hi), 1e-12)
        lo, hi, cmap = -lim, lim, "RdBu_r"
    sc = ax.scatter(pos[:, 0], pos[:, 1], c=val, s=size, cmap=cmap, vmin=lo, vmax=hi, linewidths=0)
    fig.colorbar(sc, ax=ax, label=label, fraction=0.05, pad=0.02)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_aspect("equal")
    run = os.path.dirname(os.path.dirname(os.path.abspath(frame_path)))
    if os.path.basename(run) == "run":  # a campaign case's run: name the case (docs/jobs.md)
        run = os.path.dirname(run)
    ax.set_title("%s, t = %.3f s" % (os.path.basename(run), t))
    fig.tight_layout()
    save_figure(fig, out, a.dpi)


if __name__ == "__main__":
    script_main(main)
