"""What the figure scripts share: the mixsph package (python/ of this source tree) they
read runs with, their exit codes, and saving a figure in the format its name asks for,
whole or not at all."""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "python"))

import mixsph  # noqa: E402


def fail(message, code=2):
    """Ends the script with one line on stderr and, as mixsph does (docs/cli.md), exit 2 for
    bad input: a script's caller tells a wrong argument from a crash (exit 1)."""
    print(message, file=sys.stderr)
    sys.exit(code)


def script_main(main):
    """Runs `main()`, turning the package's refusals (not a run, a damaged frame, a time
    outside the run, a manifest the queue refuses) into one line and exit 2."""
    try:
        main()
    except mixsph.Error as e:
        fail(str(e))


def add_output_options(ap, positional=False):
    """The figure's file (`--out FILE`, or a positional OUT) and `--dpi`."""
    if positional:
        ap.add_argument("out", help="the figure: .png, .pdf, .svg (or another format matplotlib writes)")
    else:
        ap.add_argument("--out", required=True,
                        help="the figure: .png, .pdf, .svg (or another format matplotlib writes)")
    ap.add_argument("--dpi", type=float,
                    help="dots per inch of a raster format (default: the figure's own)")


def output_format(out):
    """The format `out` asks for by its extension (png without one); exit 2 for one
    matplotlib cannot write, before anything is computed."""
    from matplotlib.backend_bases import FigureCanvasBase
    ext = os.path.splitext(out)[1][1:].lower()
    if not ext:
        return "png"
    known = FigureCanvasBase.get_supported_filetypes()
    if ext not in known:
        fail("%s: no figure format .%s (%s)" % (out, ext, ", ".join(sorted(known))))
    return ext


def check_output(a):
    """Checks the output options of parsed arguments `a` (add_output_options)."""
    output_format(a.out)
    if a.dpi is not None and not a.dpi > 0:
        fail("--dpi %g: must be positive" % a.dpi)


def save_figure(fig, out, dpi=None):
    """Writes `out` in the format its name asks for, whole or not at all; a path that
    cannot be written (no such directory, no permission, a full disk) is one line and
    exit 2, not a traceback."""
    tmp = out + ".tmp"
    try:
        fig.savefig(tmp, format=output_format(out), dpi=dpi or "figure")
        os.replace(tmp, out)
    except OSError as e:
        if os.path.exists(tmp):
            os.remove(tmp)
        fail("%s: cannot write the figure (%s)" % (out, e.strerror or e))


def open_run(run_dir, cases=None, needs=None):
    """RUN_DIR as a mixsph.Run. Exits with one line when it is not a run, or when its case
    is not one of `cases` or it fails `needs` (a function of the config returning what is
    missing, or None): a dam-break figure drawn from a column collapse is a picture of
    nothing."""
    try:
        run = mixsph.Run(run_dir)
    except mixsph.Error as e:
        fail(str(e))
    case = run.config.get("case")
    if cases and case not in cases:
        fail("%s: a %s run; this figure is for %s" % (run_dir, case, " or ".join(cases)))
    missing = needs(run.config) if needs else None
    if missing:
        fail("%s: %s" % (run_dir, missing))
    return run


def run_and_output(doc, cases):
    """The arguments RUN_DIR OUT [--dpi N] of a one-run figure script whose first line of
    `doc` describes it: (the run, checked to be of one of `cases`, and the arguments)."""
    import argparse
    ap = argparse.ArgumentParser(description=doc.splitlines()[0])
    ap.add_argument("run_dir")
    add_output_options(ap, positional=True)
    a = ap.parse_args()
    check_output(a)
    return open_run(a.run_dir, cases), a


def open_campaign(manifest, root=None):
    """The campaign of `manifest` (placed under `root` as by `jobs run --root`)."""
    try:
        return mixsph.Campaign(manifest, root=root)
    except mixsph.Error as e:
        fail(str(e))
