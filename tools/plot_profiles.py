#!/usr/bin/python3
"""Deposit profiles h(x) of one run at several times (like the paper's Figs. 6 and 8), or
of several runs at one time (Fig. 7), optionally over a reference CSV of the user's.

  plot_profiles.py RUN_DIR [RUN_DIR...] --times 0,0.5,1 --out profiles.png
                   [--reference digitised.csv] [--label-key coupling.conductivity]
                   [--mark 0.096:"Lube et al. 2005"]
  plot_profiles.py --campaign fig7.yaml --times 2 --out fig7.png   (one curve per case)

Several runs at several times: one panel per time, each run in the same colour in
every panel. --xmax zooms on the deposit (default: the whole tank).

The numbers come from the mixsph package (python/mixsph: the surface as `mixsph extract
profile` defines it, docs/tools.md), read from the frames; no binary is needed but for
--campaign, whose cases the queue lists. A reference CSV has columns x,height (m),
optionally a third column naming the curve. The figure's format is its name's (.png,
.pdf, .svg); --dpi sets a raster's resolution.
"""
import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from figure_common import (add_output_options, check_output, fail, mixsph, open_campaign,  # noqa: E402
                           open_run, save_figure, script_main)


def profile(run, t=None):
    """(time, x, h) of the frame nearest t of a run (a directory or a mixsph.Run); t None:
    the last frame."""
    p = (run if isinstance(run, mixsph.Run) else mixsph.Run(run)).profile(t)
    return p["time"], p["x"], p["height"]


def config_value(run, key):
    """A key of the run's resolved config, as text ("?" if the config has no such key)."""
    section, _, name = key.partition(".")
    v = run.config.get(section, {}).get(name, "?") if name else run.config.get(section, "?")
    return "%g" % v if isinstance(v, float) else str(v)


def read_reference(path):
    """The reference CSV's curves {label: [(x, height), ...]}, read before anything is drawn:
    a header line and blank lines are skipped; any other row that is not two numbers (and
    an optional label) is refused with its line, as a file with no point at all is."""
    curves = {}
    try:
        with open(path, newline="") as f:
            for n, row in enumerate(csv.reader(f), start=1):
                if not row or not "".join(row).strip():
                    continue
                try:
                    x, h = float(row[0]), float(row[1])
                except (ValueError, IndexError):
                    if n == 1:
                        continue  # the header
                    fail("%s:%d: %r: expected x,height[,label] with x and height in m" % (path, n, ",".join(row)))
                curves.setdefault(row[2] if len(row) > 2 else "reference", []).append((x, h))
    except OSError as e:
        fail("--reference %s: %s" % (path, e.strerror))
    if not curves:
        fail("--reference %s: no x,height rows" % path)
    return curves


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="*")
    ap.add_argument("--campaign", help="a campaign manifest: every case that has frames, labelled by its parameters")
    ap.add_argument("--root", help="with --campaign: the campaign root given to jobs run --root")
    ap.add_argument("--times", default="", help="comma-separated times, s (default: last frame)")
    add_output_options(ap)
    ap.add_argument("--reference", help="CSV x,height[,label] to overlay")
    ap.add_argument("--label-key", help="label each run by this config key (e.g. coupling.conductivity)")
    ap.add_argument("--xmax", type=float, help="right end of the x axis, m (default: the tank)")
    ap.add_argument("--mark", action="append", default=[], metavar="X[:LABEL]",
                    help="a dashed vertical line at x = X m, e.g. a published runout (repeatable)")
    a = ap.parse_args()
    check_output(a)
    marks = []
    for mark in a.mark:
        x, _, label = mark.partition(":")
        try:
            marks.append((float(x), label))
        except ValueError:
            ap.error("--mark %r: X must be a number (m)" % mark)
    try:
        times = [float(t) for t in a.times.split(",") if t] or [None]
    except ValueError:
        ap.error("--times %r: comma-separated numbers (s)" % a.times)
    reference = read_reference(a.reference) if a.reference else {}
    labels = {}
    runs = [open_run(r) for r in a.runs]
    if a.campaign:
        for c in open_campaign(a.campaign, a.root):
            run = c.run
            if run is not None:
                runs.append(run)
                labels[run.path] = ", ".join("%s = %s" % kv for kv in sorted(c.parameters.items())) or c.name
    if not runs:
        ap.error("no run to draw (give run directories or a campaign with frames)")
    panels = len(runs) > 1 and len(times) > 1  # Fig. 7 style: a panel per time
    fig, axes = plt.subplots(len(times) if panels else 1, 1, sharex=True, squeeze=False,
                             figsize=(8, 2.5 * len(times) + 0.5 if panels else 3.5), dpi=120)
    axes = [row[0] for row in axes]
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for r, run in enumerate(runs):
        for k, t in enumerate(times):
            tt, x, h = profile(run, t)
            parts = []
            if run.path in labels:
                parts.append(labels[run.path])
            elif len(runs) > 1:
                parts.append(("%s = %s" % (a.label_key, config_value(run, a.label_key))) if a.label_key
                             else os.path.basename(os.path.normpath(run.path)))
            if panels:
                ax = axes[k]
                ax.set_title("t = %.2f s" % tt, fontsize=9)
                ax.plot(x, h, color=colours[r % len(colours)], label=", ".join(parts))
            else:
                ax = axes[0]
                parts.append("t = %.2f s" % tt)
                ax.plot(x, h, label=", ".join(parts))
    for name, pts in reference.items():
        for ax in axes:
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "k.", ms=3, label=name)
    for x, label in marks:
        for k, ax in enumerate(axes):
            ax.axvline(x, color="k", ls="--", lw=0.8, label=(label or None) if k == 0 else None)
    for ax in axes:
        ax.set_ylabel("deposit height h (m)")
        ax.set_ylim(bottom=0)
        if a.xmax:
            ax.set_xlim(0, a.xmax)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    axes[-1].set_xlabel("x (m)")
    fig.tight_layout()
    save_figure(fig, a.out, a.dpi)
    print(a.out)


if __name__ == "__main__":
    script_main(main)
