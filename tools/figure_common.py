"""What the figure scripts share: the mixsph binary they ask for numbers, and saving a
figure so that a crash never leaves a half-written PNG."""
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
BIN = os.environ.get("MIXSPH_BIN", os.path.join(HERE, "..", "build", "mixsph"))


def fail(message, code=2):
    """Ends the script with one line on stderr and, as mixsph does (docs/cli.md), exit 2 for
    bad input: a script's caller tells a wrong argument from a crash (exit 1)."""
    print(message, file=sys.stderr)
    sys.exit(code)


def positional_arguments(doc, count):
    """sys.argv's `count` positional arguments. -h or --help prints `doc` and exits 0;
    any other number of arguments prints it and exits 2."""
    args = sys.argv[1:]
    if any(a in ("-h", "--help") for a in args):
        print(doc.strip())
        sys.exit(0)
    if len(args) != count:
        fail(doc.strip())
    return args


def mixsph_extract(*args):
    """stdout of `mixsph extract ARGS`; ends with its message and exit code when it fails."""
    r = subprocess.run([BIN, "extract", *args], capture_output=True, text=True)
    if r.returncode != 0:
        fail(r.stderr.strip() or "mixsph extract %s failed" % " ".join(args), r.returncode)
    return r.stdout


def run_config(run_dir, cases=None, needs=None):
    """RUN_DIR's resolved config (config.yaml) as a dict. Exits with one line when RUN_DIR
    is not a run, or when its case is not one of `cases` or it fails `needs` (a function
    of the config returning what is missing, or None): a dam-break figure drawn from a
    column collapse is a picture of nothing."""
    import yaml
    path = os.path.join(run_dir, "config.yaml")
    if not os.path.isfile(path):
        # a campaign case's directory, known by the queue's job.json (io/campaign_layout.hpp)
        if os.path.isfile(os.path.join(run_dir, "job.json")) and os.path.isdir(os.path.join(run_dir, "run")):
            fail("%s: a campaign case's directory; its run is %s"
                 % (run_dir, os.path.join(run_dir, "run")))
        fail("%s: not a run directory (no config.yaml)" % run_dir)
    with open(path) as f:
        cfg = yaml.safe_load(f)
    if cases and cfg.get("case") not in cases:
        fail("%s: a %s run; this figure is for %s" % (run_dir, cfg.get("case"), " or ".join(cases)))
    missing = needs(cfg) if needs else None
    if missing:
        fail("%s: %s" % (run_dir, missing))
    return cfg


def open_frame(path):
    """A frame or checkpoint opened read-only without HDF5's file locking, as mixsph opens
    them: on a file system without locks (NFS without lockd, Lustre without flock) a
    locking open fails."""
    import h5py
    return h5py.File(path, "r", locking=False)


def save_atomically(fig, out):
    """Writes `out` whole or not at all; a path that cannot be written (no such
    directory, no permission, a full disk) is one line and exit 2, not a traceback."""
    tmp = out + ".tmp.png"
    try:
        fig.savefig(tmp)
        os.replace(tmp, out)
    except OSError as e:
        if os.path.exists(tmp):
            os.remove(tmp)
        fail("%s: cannot write the figure (%s)" % (out, e.strerror or e))


def campaign_cases(manifest, root=None):
    """The cases of a campaign manifest (`mixsph jobs status --json`): dicts with name,
    dir, state and parameters; a case's run directory is dir/run. `root` as given to
    `jobs run --root`."""
    r = subprocess.run([BIN, "jobs", "status", manifest, "--json"] + (["--root", root] if root else []),
                       capture_output=True, text=True)
    if r.returncode != 0:
        fail(r.stderr.strip() or "mixsph jobs status %s failed" % manifest, r.returncode)
    return json.loads(r.stdout)["cases"]
