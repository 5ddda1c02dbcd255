#!/usr/bin/python3
"""Pressure against depth in the last frame of a hydrostatic-tank run.

usage: tools/plot_hydrostatic.py RUN_DIR OUT.png [--dpi N]
The figure's format is its name's (.png, .pdf, .svg).
"""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from figure_common import run_and_output, save_figure, script_main  # noqa: E402


def main():
    run, a = run_and_output(__doc__, ["hydrostatic_tank"])
    cfg = run.config
    H, rho, g = cfg["tank"]["water_depth"], cfg["water"]["density"], cfg["numerics"]["gravity"]
    f = run.frame()
    w = f["water"]
    y, p = w["position"][:, 1], w["pressure"]
    v = np.linalg.norm(w["velocity"], axis=1)
    fig, ax = plt.subplots(1, 2, figsize=(9, 4.2), dpi=110)
    ax[0].plot(p, H - y, ".", ms=2, label="mixsph particles")
    d = np.linspace(0, H, 20)
    ax[0].plot(rho * g * d, d, "k-", label=r"$\rho g d$")
    ax[0].invert_yaxis()
    ax[0].set_xlabel("pressure (Pa)")
    ax[0].set_ylabel("depth d (m)")
    ax[0].legend()
    ax[0].set_title("t = %.2f s" % f.time)
    ax[1].hist(v * 1e3, bins=40)
    ax[1].set_xlabel("speed (mm/s)")
    ax[1].set_ylabel("particles")
    ax[1].set_title("max %.2f mm/s" % (v.max() * 1e3))
    fig.tight_layout()
    save_figure(fig, a.out, a.dpi)
    print(a.out)


if __name__ == "__main__":
    script_main(main)
