#!/usr/bin/python3
"""Terzaghi consolidation: a run's excess pore pressure against the series.

usage: tools/plot_consolidation.py RUN_DIR --out OUT.png [--dpi N]

The numbers are those of `mixsph extract consolidation RUN_DIR` (docs/tools.md), computed
by the mixsph package from the frames: the base excess pore pressure (bottom two rows of
water) and the column's mean, over B q, against the time factor T_v, each beside
Terzaghi's series. The figure's format is its name's (.png, .pdf, .svg).
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from figure_common import add_output_options, check_output, mixsph, open_run, save_figure, script_main  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_dir")
    add_output_options(ap)
    a = ap.parse_args()
    check_output(a)
    c = mixsph.extract.consolidation(open_run(a.run_dir))
    tv = c["time_factor"]
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.plot(tv, c["base_excess"], "o", ms=4, color="C0", label="base, mixsph")
    ax.plot(tv, c["base_series"], "-", color="C0", label="base, Terzaghi")
    ax.plot(tv, c["mean_excess"], "s", ms=4, color="C1", label="column mean, mixsph")
    ax.plot(tv, c["mean_series"], "-", color="C1", label="column mean (1 - U), Terzaghi")
    ax.axvspan(0.05, 1.0, color="0.93", zorder=0, label="asserted by the test (both)")
    ax.set_xlabel(r"time factor $T_v = c_v t / H^2$")
    ax.set_ylabel(r"excess pore pressure / $B q$")
    ax.set_xlim(0, max(tv))
    ax.set_ylim(-0.1, 1.15)
    ax.legend(fontsize=8)
    ax.set_title("one-dimensional consolidation (%s)" % a.run_dir.rstrip("/").split("/")[-1])
    fig.tight_layout()
    save_figure(fig, a.out, a.dpi)
    print(a.out)


if __name__ == "__main__":
    script_main(main)
