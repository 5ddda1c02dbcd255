#!/usr/bin/python3
"""A run's deposit surface against a measured one: the height at the wall, where the
deposit is 2 mm and 4 mm deep (or the depths given), and the RMS misfit of h(x) over the
measured span.

  compare_surface.py RUN_DIR SURFACE.csv [--time T] [--depths 0.002,0.004] [--json]

SURFACE.csv: x, h in metres, one point a row, '#' comments and one header row allowed
(e.g. tests/data/bui2008_experimental_surface.csv, the Bui et al. 2008 experiment).
The run's surface is its profile (the mixsph package, as `mixsph extract profile`
defines it) at the frame nearest T (default: the last), linearly interpolated onto the
measured x, and 0 beyond the deposit.
"""
import argparse
import io
import json

import numpy as np

from figure_common import fail, open_run, script_main


def read_surface(path):
    try:
        rows = [line for line in open(path) if line.strip() and not line.startswith("#")]
    except OSError as e:
        fail("%s: %s" % (path, e.strerror))
    if rows and not rows[0][0].isdigit() and rows[0][0] not in "-.":
        rows = rows[1:]  # the header
    try:
        xh = np.loadtxt(io.StringIO("".join(rows)), delimiter=",", ndmin=2)
    except ValueError as e:
        fail("%s: not x,h rows of numbers (%s)" % (path, e))
    if xh.shape[0] < 2 or xh.shape[1] != 2 or not np.all(np.isfinite(xh)):
        fail("%s: needs at least two rows of two finite numbers, x and h" % path)
    if np.any(np.diff(xh[:, 0]) <= 0):
        fail("%s: x must increase from row to row" % path)
    return xh[:, 0], xh[:, 1]


def front(x, h, depth):
    """The largest x where h falls through `depth`, interpolated; x[0] if it never reaches it."""
    deep = np.nonzero(h >= depth)[0]
    if len(deep) == 0:
        return float(x[0])
    i = deep[-1]
    if i + 1 == len(x):
        return float(x[i])
    return float(x[i] + (h[i] - depth) / (h[i] - h[i + 1]) * (x[i + 1] - x[i]))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("run_dir")
    ap.add_argument("surface")
    ap.add_argument("--time", type=float)
    ap.add_argument("--depths", default="0.002,0.004")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    try:
        depths = [float(d) for d in a.depths.split(",")]
    except ValueError:
        fail("--depths: comma-separated depths in metres, e.g. 0.002,0.004")
    xm, hm = read_surface(a.surface)
    prof = open_run(a.run_dir).profile(a.time)
    t, x, h = prof["time"], prof["x"], prof["height"]
    h_on_measured = np.interp(xm, x, h, right=0.0)
    out = {
        "time": float(t),
        "wall_height": float(h[0]),
        "measured_wall_height": float(hm[0]),
        "fronts": {repr(d): front(x, h, d) for d in depths},
        "measured_fronts": {repr(d): front(xm, hm, d) for d in depths},
        "rms_misfit": float(np.sqrt(np.mean((h_on_measured - hm) ** 2))),
    }
    if a.json:
        print(json.dumps(out, indent=2))
        return
    print("t = %.3f s" % t)
    print("height at the wall  %.4f m   measured %.4f m  (%+.1f%%)"
          % (out["wall_height"], out["measured_wall_height"],
             100 * (out["wall_height"] / out["measured_wall_height"] - 1)))
    for d in depths:
        f, fm = out["fronts"][repr(d)], out["measured_fronts"][repr(d)]
        print("front at %.4f m deep  %.4f m   measured %.4f m  (%+.1f%%)" % (d, f, fm, 100 * (f / fm - 1)))
    print("RMS misfit of h(x) over x = %.3f..%.3f m: %.2f mm" % (xm[0], xm[-1], 1e3 * out["rms_misfit"]))


if __name__ == "__main__":
    script_main(main)
