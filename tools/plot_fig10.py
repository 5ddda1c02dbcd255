#!/usr/bin/python3
"""The paper's Fig. 10: final deposit slope H_f/L_f against the initial aspect ratio
H_i/L_i, one series per packing (dry, loose, dense).

  plot_fig10.py --series dry runs/dry_a0.25 runs/dry_a0.5 ... --series loose runs/... --out fig10.png
  plot_fig10.py --campaign dry fig10_dry.yaml --campaign loose fig10_loose.yaml --out fig10.png

Each run's numbers are its runout at its last frame (the mixsph package, with the
definitions of `mixsph extract runout`, docs/tools.md), H_i and L_i those of its resolved
config. A run that has not stopped is drawn hollow. The figure's format is its name's
(.png, .pdf, .svg).
"""
import argparse
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from figure_common import (add_output_options, check_output, fail, open_campaign, open_run,  # noqa: E402
                           save_figure, script_main)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--series", nargs="+", action="append", default=[], metavar=("NAME", "RUN"),
                    help="a series name followed by its run directories")
    ap.add_argument("--campaign", nargs=2, action="append", default=[], metavar=("NAME", "MANIFEST"),
                    help="a series name and a campaign manifest (`extract runout --campaign`)")
    ap.add_argument("--root", help="the campaign root given to jobs run --root (every --campaign)")
    add_output_options(ap)
    a = ap.parse_args()
    check_output(a)
    if not a.series and not a.campaign:
        ap.error("give at least one --series or --campaign")
    series = []
    for name, *runs in a.series:
        points = []
        for run in runs:
            d = open_run(run).runout()
            points.append((d.aspect_ratio, d.slope, d.stopped))
        series.append((name, points))
    for name, manifest in a.campaign:
        table = open_campaign(manifest, a.root).table("runout")
        points = []
        for k, case in enumerate(table["case"]):
            if table["note"][k]:  # a case without a deposit yet: said, not silently left out
                print(f"{name}: case {case} ({table['state'][k]}) left out: {table['note'][k]}",
                      file=sys.stderr)
            else:
                points.append((table["aspect_ratio"][k], table["slope"][k], table["stopped"][k]))
        if not points:
            fail(f"plot_fig10.py: no case of {manifest} has a deposit to plot yet "
                     f"(mixsph jobs status {manifest})")
        series.append((name, points))
    fig, ax = plt.subplots(figsize=(5.5, 4), dpi=120)
    for name, points in series:
        xs, ys, stopped = [p[0] for p in points], [p[1] for p in points], [p[2] for p in points]
        order = sorted(range(len(xs)), key=lambda i: xs[i])
        line, = ax.plot([xs[i] for i in order], [ys[i] for i in order], "-", label=name)
        for i in order:
            ax.plot(xs[i], ys[i], "o", color=line.get_color(), mfc=line.get_color() if stopped[i] else "none")
    ax.set_xlabel("initial aspect ratio $H_i/L_i$")
    ax.set_ylabel("deposit slope $H_f/L_f$")
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(title="filled: stopped", fontsize=8)
    fig.tight_layout()
    save_figure(fig, a.out, a.dpi)
    print(a.out)


if __name__ == "__main__":
    script_main(main)
