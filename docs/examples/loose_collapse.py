#!/usr/bin/python3
"""A worked example: run the quick loose column collapse, load it with the mixsph package,
and draw its deposit profiles and the history of a pore-pressure sensor at the base of
the column (where Rondon et al. 2011 measured it).

  /usr/bin/python3 docs/examples/loose_collapse.py                  # the quick case, ~3 min
  /usr/bin/python3 docs/examples/loose_collapse.py --dx 0.005 --end 0.15  # coarser and shorter: seconds

It runs `mixsph run configs/submerged_loose_quick.yaml --out OUT` (OUT defaults to
runs/loose_collapse_example; running it again resumes or reuses the run), then reads the
run with the package: the deposit surface h(x) at four times (`run.profile`), the runout
(`run.runout`), and the excess pore pressure interpolated at a sensor under the column's
middle, one particle spacing above the floor, and at a point of free water at the same
height (`run.probe`). The figure goes to OUT/example.pdf (or --figure, any format
matplotlib writes by its name). The binary is $MIXSPH_BIN, else build/mixsph of this
clone (--mixsph).
"""
import argparse
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(TOP, "python"))  # what `export PYTHONPATH=$PWD/python` does

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import mixsph  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=os.path.join("runs", "loose_collapse_example"), help="run directory")
    ap.add_argument("--figure", help="the figure (default OUT/example.pdf)")
    ap.add_argument("--dx", type=float, help="particle spacing, m (default the config's, 4 mm)")
    ap.add_argument("--end", type=float, help="end time, s (default the config's, 1.5 s)")
    ap.add_argument("--mixsph", default=os.environ.get("MIXSPH_BIN", os.path.join(TOP, "build", "mixsph")))
    ap.add_argument("--threads", type=int, default=2)
    a = ap.parse_args()

    # 1. the run (a coarser dx takes a longer time step: the soil's acoustic limit scales with dx)
    cmd = [a.mixsph, "run", os.path.join(TOP, "configs", "submerged_loose_quick.yaml"), "--out", a.out,
           "--threads", str(a.threads)]
    if a.dx:
        cmd += ["--set", "resolution.dx=%g" % a.dx, "--set", "numerics.dt=%g" % (8e-6 * a.dx / 0.004)]
    if a.end:
        cmd += ["--set", "time.end=%g" % a.end]
    subprocess.run(cmd, check=True, stderr=subprocess.DEVNULL)

    # 2. the run as the package reads it
    run = mixsph.Run(a.out)
    cfg = run.config
    Li, Hi, dx = cfg["column"]["length"], cfg["column"]["height"], cfg["resolution"]["dx"]
    end = run.times[-1]
    times = [0.0, end / 3, 2 * end / 3, end]
    r = run.runout()
    print("t = %.3g s: front L_f = %.4f m, height H_f = %.4f m, runout (L_f - L_i)/L_i = %.3f"
          % (r.time, r.front, r.height, r.runout))

    # 3. a pore-pressure sensor under the column's middle, and free water at its height
    sensor, free = (0.5 * Li, dx), (0.8 * cfg["tank"]["length"], dx)
    p = run.probe("pressure_excess", points=[sensor, free])
    t_s, u_s = p["time"][p["point"] == 0], p["pressure_excess"][p["point"] == 0]
    u_f = p["pressure_excess"][p["point"] == 1]
    over = u_s - u_f
    print("sensor at (%.3f, %.3f) m: excess pore pressure over free water from %.1f to %.1f Pa"
          % (sensor[0], sensor[1], round(np.nanmin(over), 1) + 0.0, round(np.nanmax(over), 1) + 0.0))

    # 4. the figure
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 3.6))
    for t in times:
        prof = run.profile(t)
        left.plot(prof["x"] / Li, prof["height"] / Hi, label="t = %.2f s" % prof["time"])
    left.set_xlabel("x / L_i")
    left.set_ylabel("h / H_i")
    left.set_xlim(0, max(3.0, 1.2 * r.front / Li))
    left.legend()
    left.set_title("deposit profiles")
    right.plot(t_s, u_s, label="sensor under the column")
    right.plot(t_s, u_f, label="free water, same height")
    right.plot(t_s, u_s - u_f, "k--", label="difference")
    right.set_xlabel("t (s)")
    right.set_ylabel("excess pore pressure (Pa)")
    right.legend()
    right.set_title("pore pressure at the base")
    fig.tight_layout()
    figure = a.figure or os.path.join(a.out, "example.pdf")
    fig.savefig(figure)
    print("figure:", figure)


if __name__ == "__main__":
    main()
