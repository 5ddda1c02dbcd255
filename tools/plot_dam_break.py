#!/usr/bin/python3
"""Dam-break surge front of a run against Martin & Moyce (1952).

usage: tools/plot_dam_break.py RUN_DIR OUT.png [--dpi N]
Reads the run's series and resolved config (the mixsph package); Z = (front + dx/2)/a,
T = t sqrt(2g/a). The figure's format is its name's (.png, .pdf, .svg).
"""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from figure_common import HERE, run_and_output, save_figure, script_main  # noqa: E402


def main():
    run, a = run_and_output(__doc__, ["dam_break"])
    cfg = run.config
    L, dx, g = cfg["column"]["length"], cfg["resolution"]["dx"], cfg["numerics"]["gravity"]
    s = run.series
    T = s["time"] * np.sqrt(2 * g / L)
    Z = (s["water_front"] + 0.5 * dx) / L
    mm = martin_moyce(os.path.join(HERE, "..", "tests", "data", "martin_moyce_1952.csv"))
    fig, ax = plt.subplots(figsize=(6, 4.2), dpi=110)
    ax.plot(T, Z, "-", color="C0", label="mixsph, dx = a/%d" % round(L / dx))
    ax.plot(mm["T"], mm["Z"], "o", color="k", label="Martin & Moyce (1952), a = 2.25 in")
    ax.fill_between(mm["T"], 0.85 * mm["Z"], 1.15 * mm["Z"], color="0.85", label="test tolerance ±15%")
    ax.set_xlabel(r"$T = t\,\sqrt{2g/a}$")
    ax.set_ylabel(r"$Z = x_{front}/a$")
    ax.set_xlim(0, min(T.max(), 5))
    ax.set_ylim(1, 7)
    ax.legend(loc="upper left")
    ax.set_title("2D dam break, n$^2$ = 2: surge front")
    fig.tight_layout()
    save_figure(fig, a.out, a.dpi)
    print(a.out)


def martin_moyce(path):
    """The digitised surge front (T, Z), a CSV with a header row and # comments."""
    rows = [line for line in open(path) if line.strip() and not line.startswith("#")]
    return np.genfromtxt(rows, delimiter=",", names=True)


if __name__ == "__main__":
    script_main(main)
