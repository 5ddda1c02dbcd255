#!/usr/bin/python3
"""Laminar open-channel flow: each particle row's velocity against the series solution.

usage: tools/plot_channel_flow.py RUN_DIR [RUN_DIR ...] --out OUT.png [--labels A B ...]
                                  [--times 0.1 0.25 0.5] [--dpi N]

For runs of configs/open_channel.yaml (docs/validation.md): the mean x velocity of
every particle row at the frames nearest the given times, with
u(y, t) = (g i / nu) [H y - y^2/2 - sum_n 2 / (H l_n^3) sin(l_n y) exp(-nu l_n^2 t)],
l_n = (2n + 1) pi / (2H), taken from the run's own resolved config. The frames are read
with the mixsph package; the figure's format is its name's (.png, .pdf, .svg).
"""
import argparse
import math
import os

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from figure_common import add_output_options, check_output, fail, open_run, save_figure, script_main  # noqa: E402


def series(y, t, H, nu, drive):
    s = H * y - 0.5 * y * y
    for n in range(400):
        l = (2 * n + 1) * math.pi / (2 * H)
        s = s - 2.0 / (H * l**3) * np.sin(l * y) * math.exp(-nu * l * l * t)
    return drive / nu * s


def rows_at(frame, dx):
    """(y, u): each particle row's mean height and mean x velocity."""
    y = frame["water"]["position"][:, 1]
    u = frame["water"]["velocity"][:, 0]
    row = np.rint(y / dx - 0.5).astype(int)
    ys, us = [], []
    for r in np.unique(row):
        m = row == r
        ys.append(y[m].mean())
        us.append(u[m].mean())
    return np.array(ys), np.array(us)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+")
    add_output_options(ap)
    ap.add_argument("--labels", nargs="*")
    ap.add_argument("--times", nargs="*", type=float, default=[0.1, 0.25, 0.5])
    a = ap.parse_args()
    check_output(a)
    labels = a.labels or [os.path.basename(os.path.normpath(r)) for r in a.runs]
    if len(labels) != len(a.runs):
        fail("--labels: one label per run")
    def driven_channel(cfg):
        t = cfg["tank"]
        if t.get("x_boundary") != "periodic" or not t.get("hydraulic_gradient"):
            return "not a channel flow: it needs tank.x_boundary: periodic and a tank.hydraulic_gradient"
        return None

    runs = [open_run(run, ["hydrostatic_tank"], driven_channel) for run in a.runs]
    cfg = runs[0].config
    H = cfg["tank"]["water_depth"]
    dx = cfg["resolution"]["dx"]
    nu = cfg["water"]["viscosity"] / cfg["water"]["density"]
    drive = cfg["tank"]["hydraulic_gradient"] * cfg["numerics"]["gravity"]
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    markers = ["o", "x", "s", "^"]
    yy = np.linspace(0, H, 200)
    for k, t in enumerate(a.times):
        colour = "C%d" % k
        ax.plot(series(yy, t, H, nu, drive), yy * 1e3, "-", color=colour,
                label="series, t = %g s" % t)
        for j, run in enumerate(runs):
            times = run.times  # the frame nearest t, however far (none: the run's refusal)
            frame = run.frame(times[np.argmin(np.abs(times - t))] if len(times) else t)
            ys, us = rows_at(frame, dx)
            ax.plot(us, ys * 1e3, markers[j % len(markers)], ms=4, color=colour, mfc="none",
                    label="%s, t = %g s" % (labels[j], frame.time))
    ax.set_xlabel("velocity along the channel u (m/s)")
    ax.set_ylabel("height above the floor y (mm)")
    ax.set_ylim(0, H * 1e3)
    ax.set_title("Laminar open channel started from rest (mu = %g Pa s, i = %g)"
                 % (cfg["water"]["viscosity"], cfg["tank"]["hydraulic_gradient"]), fontsize=9)
    ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    save_figure(fig, a.out, a.dpi)
    print(a.out)


if __name__ == "__main__":
    script_main(main)
