"""The mixsph binary as users run it: exit codes, the run directory, the frame schema
(read with h5py, a client we did not write) and the XDMF index (parsed as XML)."""
import hashlib
import json
import os
import re
import resource
import shutil
import signal
import subprocess
import tempfile
import time
import unittest
import xml.etree.ElementTree as ET

import h5py
import numpy as np

from support import BIN, SRC, slurp, spit, text

DAM = os.path.join(SRC, "configs", "dam_break.yaml")
COARSE = ["--set", "resolution.dx=0.0028575", "--set", "numerics.dt=4e-5", "--set", "time.end=0.05",
          "--set", "output.every=0.01"]


def mixsph(*args, **kw):
    return subprocess.run([BIN, *args], capture_output=True, text=True, timeout=300, **kw)


class Cli(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.out = os.path.join(self.tmp.name, "run")

    def tearDown(self):
        self.tmp.cleanup()

    def test_version(self):
        r = mixsph("--version")
        self.assertEqual(r.returncode, 0)
        self.assertIn("mixsph", r.stdout)
        self.assertIn("git revision", r.stdout)
        self.assertIn("HDF5", r.stdout)
        # the revision is the source tree's as of the build, not as of the first cmake
        # configure (it once went stale across commits)
        head = subprocess.run(["git", "-C", SRC, "rev-parse", "--short=12", "HEAD"], capture_output=True, text=True)
        if head.returncode == 0:
            self.assertRegex(r.stdout, r"git revision: %s(-dirty)?\n" % head.stdout.strip())

    def test_bad_config_exits_2_and_writes_nothing(self):
        bad = os.path.join(self.tmp.name, "bad.yaml")
        with open(bad, "w") as f:
            f.write("case: dam_break\ntank:\n  length: 0.3\n  length: 0.4\nwater: {viscosity: -1}\n")
        r = mixsph("run", bad, "--out", self.out)
        self.assertEqual(r.returncode, 2)
        self.assertIn(bad + ":4:3: tank.length: duplicate key", r.stderr)
        self.assertIn(bad + ":5:20: water.viscosity: value -1 out of range", r.stderr)
        self.assertIn("time.end: required key is missing", r.stderr)
        self.assertFalse(os.path.exists(self.out))
        self.assertEqual(mixsph("check", bad).returncode, 2)
        self.assertEqual(mixsph("run", DAM, "--out", self.out, "--threads", "0").returncode, 2)
        self.assertEqual(mixsph("run", os.path.join(self.tmp.name, "missing.yaml")).returncode, 2)

    def test_an_empty_option_value_is_refused_not_read_as_zero(self):
        # CLI11 reads "" as 0 for a number: `extract --time ""` drew frame 0 for a script
        # that meant "the last frame" (tools/plot_profiles.py once did)
        for args in (["extract", "profile", self.tmp.name, "--time", ""],
                     ["run", DAM, "--out", ""],
                     ["bench", DAM, "--set", ""]):
            r = mixsph(*args)
            self.assertEqual(r.returncode, 2, args)
            self.assertIn("an empty value is not allowed", r.stderr, args)
        # an option with its own range check says that one first
        r = mixsph("run", DAM, "--out", self.out, "--threads", "")
        self.assertEqual(r.returncode, 2)
        self.assertIn("--threads", r.stderr)
        self.assertFalse(os.path.exists(self.out))

    def test_the_log_says_what_the_frames_will_take_and_warns_when_they_cannot_fit(self):
        r = mixsph("run", DAM, "--out", self.out, *COARSE)
        self.assertEqual(r.returncode, 0, r.stderr)
        said = re.search(r"frames: ([0-9.e+-]+) MB each; (\d+) more to t = ", slurp(os.path.join(self.out, "log.txt")))
        self.assertIsNotNone(said)
        first = os.path.getsize(os.path.join(self.out, "frames", "frame_000000.h5"))
        self.assertAlmostEqual(float(said.group(1)), first / 1e6, delta=0.001 * first / 1e6 + 5e-4)
        frames = len(os.listdir(os.path.join(self.out, "frames")))
        self.assertIn(int(said.group(2)), (frames - 1, frames - 2))  # + an end-time frame
        # 25 billion frames of this case fill any disk: said before it fills this one
        big = os.path.join(self.tmp.name, "big")
        r = mixsph("run", DAM, "--out", big, *COARSE, "--set", "time.end=1e6", "--set", "output.every=4e-5",
                   "--max-wall", "1")
        self.assertEqual(r.returncode, 3, r.stderr)
        self.assertIn("exceed the", slurp(os.path.join(big, "log.txt")))
        self.assertIn("raise output.every", r.stderr)

    def test_a_duration_out_of_range_is_named_in_a_line(self):
        # CLI11's own check printed the top of its range, DBL_MAX, in 300 digits
        for args, said in ((["run", DAM, "--out", self.out, "--max-wall", "-5"], "must be > 0 seconds"),
                           (["run", DAM, "--out", self.out, "--max-wall", "0"], "must be > 0 seconds"),
                           (["jobs", "run", "m.yaml", "--backoff", "-1"], "must be >= 0 seconds"),
                           (["jobs", "run", "m.yaml", "--backoff", "nan"], "is not a number of seconds")):
            r = mixsph(*args)
            self.assertEqual(r.returncode, 2, args)
            self.assertIn(said, r.stderr, args)
            self.assertLess(len(r.stderr), 200, r.stderr)
        self.assertFalse(os.path.exists(self.out))

    def test_a_time_end_whose_step_count_does_not_fit_is_refused_naming_it(self):
        # time.end = 1e308 "finished" at step 0 with exit 0, and check printed a negative
        # step count above about 3e14 s: the count overflowed its int64
        for end in ("1e308", "1e15", "3e14"):
            for cmd in (["check", DAM], ["run", DAM, "--out", self.out]):
                r = mixsph(*cmd, *COARSE, "--set", "time.end=" + end)
                self.assertEqual(r.returncode, 2, (cmd, end, r.stdout, r.stderr))
                self.assertRegex(r.stderr, r"time\.end: .* steps of dt = 4e-05 s; a run holds at most 2\^53")
                self.assertFalse(os.path.exists(self.out))
        # the largest that fits is counted, never negative
        r = mixsph("check", DAM, *COARSE, "--set", "time.end=3.6e11")
        self.assertEqual(r.returncode, 0, r.stderr)
        steps = int(re.search(r"; (-?\d+) steps of", r.stderr).group(1))
        self.assertAlmostEqual(steps / 9e15, 1.0, places=9)

    def test_yaml_a_reader_would_ignore_is_refused_at_its_line(self):
        # a second document after `---` or `...` passed check silently, a manifest's second
        # `sweep:` lost to its first, and a "\0" in `base:` cut the path short
        body = "case: dam_break\ntime: {end: 0.1}\n"
        for marker in ("---", "..."):
            cfg = os.path.join(self.tmp.name, "two_docs.yaml")
            spit(cfg, body + marker + "\nwater: {viscosity: -1}\n")
            r = mixsph("check", cfg)
            self.assertEqual(r.returncode, 2, (marker, r.stderr))
            self.assertIn(cfg + ":3:1: water: a second YAML document", r.stderr)
        spit(cfg, body + "---\n")  # an empty document after it ignores nothing
        self.assertEqual(mixsph("check", cfg).returncode, 0)
        spit(cfg, "case: dam_break\nname: \"dam\\0break\"\ntime: {end: 0.1}\n")
        r = mixsph("check", cfg)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn(cfg + ":2:7: name: the value holds a NUL byte", r.stderr)
        with open(cfg, "wb") as f:
            f.write(b"case: dam_break\nname: dam\0break\ntime: {end: 0.1}\n")
        r = mixsph("check", cfg)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn(cfg + ":2:10: name: a NUL byte", r.stderr)

        head = "campaign: c\nbase: %s\n" % DAM
        sweep = "sweep:\n  water.viscosity: [0.001, 0.002]\n"
        for text, where in ((head + sweep + "sweep:\n  water.viscosity: [0.003]\n",
                             ":5:1: sweep: duplicate key (first set at line 3)"),
                            (head + "cases:\n  - name: a\n    set: {water.viscosity: 0.001}\n"
                             "    set: {water.viscosity: 0.002}\n",
                             ":6:5: cases[0].set: duplicate key (first set at line 5)"),
                            (head + sweep + "...\nsweep:\n  water.viscosity: [0.003]\n",
                             ":5:1: sweep: a second YAML document"),
                            ("campaign: c\nbase: \"%s\\0.old\"\n" % DAM + sweep,
                             ":2:7: base: the value holds a NUL byte")):
            manifest = os.path.join(self.tmp.name, "m.yaml")
            spit(manifest, text)
            r = mixsph("jobs", "status", manifest)
            self.assertEqual(r.returncode, 2, (text, r.stdout, r.stderr))
            self.assertIn(manifest + where, r.stderr, text)
            self.assertFalse(os.path.exists(os.path.join(self.tmp.name, "c")))

    def test_a_config_or_manifest_that_is_no_regular_file_or_too_large_is_refused(self):
        # `check /dev/zero` read until 20 GB and a FIFO blocked for ever: regular files of
        # at most 1 MiB only. The address-space limit and the timeout keep the old
        # behaviour from taking the machine; the test asserts the exit and the message.
        def limit():
            resource.setrlimit(resource.RLIMIT_AS, (1 << 30, 1 << 30))
        fifo = os.path.join(self.tmp.name, "fifo.yaml")
        os.mkfifo(fifo)
        big = os.path.join(self.tmp.name, "big.yaml")
        spit(big, "case: dam_break\ntime: {end: 0.1}\n" + "#" * (2 << 20) + "\n")
        for path, said in ((fifo, "it is a FIFO, not a regular file"),
                           ("/dev/zero", "it is a device, not a regular file"),
                           (big, "it is larger than the 1 MiB")):
            for cmd in (["check", path], ["run", path, "--out", self.out], ["jobs", "status", path]):
                try:
                    r = subprocess.run([BIN, *cmd], capture_output=True, text=True, timeout=60,
                                       preexec_fn=limit)
                except subprocess.TimeoutExpired:
                    self.fail("%s blocks" % cmd)
                self.assertEqual(r.returncode, 2, (cmd, r.stderr[-500:]))
                self.assertIn(path + ": cannot read the ", r.stderr, cmd)
                self.assertIn(said, r.stderr, cmd)
                self.assertFalse(os.path.exists(self.out))

    def test_check_and_run_refuse_a_case_larger_than_the_machine_naming_resolution_dx(self):
        # resolution.dx = 1e-6 ended as "internal error: std::bad_alloc", exit 1. A dx whose
        # particles need four times this machine's physical memory (whatever it has) is
        # refused before anything is allocated, and by run before anything is created (it
        # made the run directory, then failed out of memory in it, exit 1); the
        # address-space limit keeps the old behaviour (building the case) from taking the
        # machine.
        def limit():
            resource.setrlimit(resource.RLIMIT_AS, (2 << 30, 2 << 30))
        double = ["--set", "water.pair_precision=double", "--set", "numerics.dt=auto"]
        r = mixsph("check", DAM, "--set", "resolution.dx=0.002", *double)
        self.assertEqual(r.returncode, 0, r.stderr)
        m = re.search(r"(\d+) water \+ (\d+) soil particles \(\+ (\d+) wall\)", r.stderr)
        n0 = sum(int(g) for g in m.groups())
        memory = os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGESIZE")
        n = 4 * memory / 840
        if n > 1.5e9:
            self.skipTest("this machine's memory is beyond what 32-bit particle indices reach")
        dx = 0.002 * (n0 / n) ** 0.5
        for dx_text, said in (("%.4g" % dx, "ulimit -v if less): use a coarser resolution.dx"),
                              ("1e-6", "more than the 2.15e+09 that mixsph indexes")):
            for cmd in (["check", DAM], ["run", DAM, "--out", self.out]):
                r = subprocess.run([BIN, *cmd, "--set", "resolution.dx=" + dx_text, *double],
                                   capture_output=True, text=True, timeout=120, preexec_fn=limit)
                self.assertEqual(r.returncode, 2, (cmd, dx_text, r.stderr[-1000:]))
                self.assertIn("--set:1:1: resolution.dx: %.4g m makes about" % float(dx_text), r.stderr)
                self.assertIn(said, r.stderr)
                self.assertFalse(os.path.exists(self.out))

    def test_a_checkpoint_claiming_more_particles_than_it_stores_is_refused_before_allocating(self):
        # an 80 KB checkpoint with a count of 2e7 (its datasets unallocated, read as fill
        # values) passed inspect and made every resume fail "out of memory". It is refused
        # by inspect, and a resume falls back to the checkpoint before it. The address-space
        # limit keeps the old behaviour (allocating 3.4 GB) from taking the machine.
        import hashlib
        def limit():
            resource.setrlimit(resource.RLIMIT_AS, (2 << 30, 2 << 30))
        run = [DAM, "--out", self.out, *COARSE, "--set", "checkpoint.every=0.02", "--threads", "1"]
        self.assertEqual(mixsph("run", *run).returncode, 0)
        ckdir = os.path.join(self.out, "checkpoints")
        newest = sorted(n for n in os.listdir(ckdir) if n.endswith(".h5"))[-1]
        path = os.path.join(ckdir, newest)
        forged = path + ".forged"
        claimed = 20000000
        with h5py.File(path, "r") as src, h5py.File(forged, "w") as dst:
            for k, v in src.attrs.items():
                dst.attrs[k] = v
            for g in src:
                grp = dst.create_group(g)
                for k, v in src[g].attrs.items():
                    grp.attrs[k] = v
                for name, ds in src[g].items():
                    if g != "water":
                        src.copy(ds, grp, name=name)
                        continue
                    shape = (claimed,) + ds.shape[1:]
                    grp.create_dataset(name, shape=shape, dtype=ds.dtype, chunks=True,
                                       compression="gzip", shuffle=True, fletcher32=True)
                grp.attrs["count"] = np.int64(claimed if g == "water" else grp.attrs["count"])
        os.replace(forged, path)
        with open(path, "rb") as f:
            spit(path + ".sha256", "%s  %s\n" % (hashlib.sha256(f.read()).hexdigest(), newest))
        self.assertLess(os.path.getsize(path), 1 << 20)
        r = subprocess.run([BIN, "inspect", path], capture_output=True, text=True, timeout=120,
                           preexec_fn=limit)
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
        self.assertIn("dataset 'acceleration' claims 20000000 particles but stores only", r.stderr)
        # the resume (extending the run) skips it, naming why, and goes on from the one before
        r = subprocess.run([BIN, "run", *run, "--set", "time.end=0.06"], capture_output=True,
                           text=True, timeout=300, preexec_fn=limit)
        self.assertEqual(r.returncode, 0, r.stderr[-2000:])
        self.assertIn("claims 20000000 particles", slurp(os.path.join(self.out, "log.txt")))
        self.assertEqual(json.loads(slurp(os.path.join(self.out, "status.json")))["state"], "finished")

    def test_a_subcommand_given_alone_names_its_choices(self):
        # "what is required" named a variable of ours, not what the user should type
        for args, choices in ((["extract"], "profile, runout, series, field, consolidation, pressure or probe"),
                              (["jobs"], "run, status, slurm or worker")):
            r = mixsph(*args)
            self.assertEqual(r.returncode, 2, args)
            self.assertIn(choices, r.stderr, args)
            self.assertNotIn("what is required", r.stderr)

    def test_an_option_that_does_not_apply_is_refused_not_ignored(self):
        # `jobs run --submit` ran the campaign here instead of on SLURM, and
        # `extract profile --json` printed CSV, without a word (since fixed)
        manifest = os.path.join(SRC, "configs", "campaigns", "fig7_quick.yaml")
        root = os.path.join(self.tmp.name, "campaign")
        for args, message in (
                (["extract", "profile", self.tmp.name, "--json"], "--json does not apply to profile"),
                (["extract", "series", self.tmp.name, "--time", "1"], "--time does not apply to series"),
                (["extract", "runout", self.tmp.name, "--box", "0,1,0,1"], "--box does not apply to runout"),
                (["jobs", "run", manifest, "--root", root, "--submit"], "--submit does not apply to run"),
                (["jobs", "status", manifest, "--root", root, "--workers", "2"],
                 "--workers does not apply to status")):
            r = mixsph(*args)
            self.assertEqual(r.returncode, 2, args)
            self.assertIn(message, r.stderr, args)
        self.assertFalse(os.path.exists(root), "a refused jobs command must not touch the campaign")
        r = mixsph("jobs", "worker", manifest, "--root", root)
        self.assertEqual(r.returncode, 2)
        self.assertIn("--index N (0 or more) is required", r.stderr)
        # the reference is of every key, not of a config: a config given with it was ignored
        r = mixsph("check", "--reference", DAM)
        self.assertEqual(r.returncode, 2)
        self.assertIn("excludes --reference", r.stderr)

    def test_run_directory_frames_and_xdmf(self):
        r = mixsph("run", DAM, "--out", self.out, "--threads", "2", *COARSE)
        self.assertEqual(r.returncode, 0, r.stderr)
        for name in ["config.yaml", "status.json", "log.txt", "series.csv", "frames.xdmf"]:
            self.assertTrue(os.path.isfile(os.path.join(self.out, name)), name)
        status = json.loads(slurp(os.path.join(self.out, "status.json")))
        self.assertEqual(status["state"], "finished")
        for key in ["step", "time", "end_time", "wall_seconds", "eta_seconds", "pid", "host", "version",
                    "config_sha256", "last_checkpoint", "message"]:
            self.assertIn(key, status)
        self.assertGreaterEqual(status["time"], 0.05 - 4e-5)
        # the resolved config is itself a valid config that resolves to the same text
        again = mixsph("check", os.path.join(self.out, "config.yaml"))
        self.assertEqual(again.returncode, 0, again.stderr)
        self.assertEqual(again.stdout, slurp(os.path.join(self.out, "config.yaml")))
        # series: header plus one row per frame
        series = np.genfromtxt(os.path.join(self.out, "series.csv"), delimiter=",", names=True)
        frames = sorted(os.listdir(os.path.join(self.out, "frames")))
        self.assertEqual(len(frames), 6)  # t = 0, 0.01, ..., 0.05
        # check's plan (on stderr) said beforehand what the run then did: its particles
        # (as the run's log counts them), its steps and its frames
        plan = re.search(r"(\d+) water \+ (\d+) soil particles \(\+ (\d+) wall\); (\d+) steps"
                         r".*: ([0-9.e+]+) particle-steps.* (\d+) frames", again.stderr)
        self.assertIsNotNone(plan, again.stderr)
        water, soil, wall, steps, particle_steps, nframes = plan.groups()
        logged = re.search(r"(\d+) water, (\d+) soil, (\d+) wall particles",
                           slurp(os.path.join(self.out, "log.txt")))
        self.assertEqual((water, soil, wall), logged.groups())
        self.assertEqual(int(steps), status["step"])
        self.assertEqual(int(nframes), len(frames))
        # printed to 3 significant digits
        self.assertAlmostEqual(float(particle_steps) / (int(steps) * (int(water) + int(soil))), 1,
                               delta=0.005)
        self.assertEqual(len(series), len(frames))
        self.assertTrue(np.all(np.diff(series["time"]) > 0))
        # frame schema (docs/outputs.md)
        with h5py.File(os.path.join(self.out, "frames", frames[-1]), "r") as f:
            self.assertEqual(f.attrs["schema_version"], 1)
            self.assertAlmostEqual(float(f.attrs["time"]), series["time"][-1])
            self.assertEqual(int(f.attrs["step"]), int(series["step"][-1]))
            w = f["water"]
            n = w["position"].shape[0]
            self.assertEqual(n, 800)
            expect = {"position": ((n, 2), "m"), "velocity": ((n, 2), "m/s"), "pressure": ((n,), "Pa"),
                      "pressure_excess": ((n,), "Pa"), "density": ((n,), "kg/m^3"),
                      "volume_fraction": ((n,), "1")}
            for name, (shape, units) in expect.items():
                self.assertEqual(w[name].shape, shape, name)
                self.assertEqual(w[name].attrs["units"].decode() if isinstance(w[name].attrs["units"], bytes)
                                 else w[name].attrs["units"], units, name)
                self.assertTrue(np.all(np.isfinite(w[name][...])), name)
            self.assertTrue(np.all(w["volume_fraction"][...] == 1.0))
            self.assertTrue(np.all(np.abs(w["density"][...] - 1000) < 20))
            self.assertEqual(sorted(w["id"][...].tolist()), list(range(n)))
            self.assertEqual(text(w["id"].attrs["units"]), "1")
            self.assertEqual(text(w["mass"].attrs["units"]), "kg/m")
            self.assertEqual(w["mass"].shape, (n,))
            self.assertEqual(float(w.attrs["smoothing_length"]), 1.5 * 0.0028575)
            # what a frame read alone says of the run that wrote it
            config = slurp(os.path.join(self.out, "config.yaml"))
            self.assertEqual(text(f.attrs["config_yaml"]), config)
            self.assertEqual(text(f.attrs["config_sha256"]), status["config_sha256"])
            self.assertEqual(text(f.attrs["config_sha256"]), hashlib.sha256(config.encode()).hexdigest())
            self.assertEqual(text(f.attrs["version"]) + "+" + text(f.attrs["git_revision"]), status["version"])
            self.assertEqual((float(f.attrs["dx"]), float(f.attrs["h"]), int(f.attrs["dimension"])),
                             (0.0028575, 1.5 * 0.0028575, 2))
            self.assertEqual((text(f.attrs["time_units"]), text(f.attrs["length_units"])), ("s", "m"))
        # a particle starts as its lattice cell: its volume m / (density volume_fraction)
        # is dx^2 at t = 0, to round-off
        with h5py.File(os.path.join(self.out, "frames", frames[0]), "r") as f:
            w = f["water"]
            volume = w["mass"][...] / (w["density"][...] * w["volume_fraction"][...])
            self.assertTrue(np.allclose(volume, 0.0028575 ** 2, rtol=1e-12, atol=0))
        # the tank's walls, once per run: the floor and two side walls, ceil(2h/dx) = 3 layers
        with h5py.File(os.path.join(self.out, "walls.h5"), "r") as f:
            walls = f["walls"]
            x, y = walls["position"][:, 0], walls["position"][:, 1]
            self.assertTrue(np.all((x < 0) | (x > 0.4) | (y < 0)))
            self.assertAlmostEqual(float(-y.min()), 2.5 * 0.0028575, places=12)
            self.assertEqual(walls["normal"].shape, (walls["id"].shape[0], 2))
            self.assertEqual(text(f.attrs["config_yaml"]), config)
        # every dataset the XDMF index references exists with the stated dimensions
        root = ET.parse(os.path.join(self.out, "frames.xdmf")).getroot()
        items = root.iter("DataItem")
        count = 0
        for item in items:
            path, dataset = item.text.strip().split(":")
            with h5py.File(os.path.join(self.out, path), "r") as f:
                self.assertIn(dataset, f)
                dims = tuple(int(d) for d in item.attrib["Dimensions"].split())
                self.assertEqual(f[dataset].shape, dims, item.text)
            count += 1
        # per frame: the water's geometry, id and 6 attributes; the walls' geometry, id,
        # normal and mass
        self.assertEqual(count, 6 * (8 + 4))
        times = [float(t.attrib["Value"]) for t in root.iter("Time")]
        self.assertEqual(len(times), 6)

    def test_rerunning_a_finished_run_changes_nothing_and_fresh_keeps_it(self):
        self.assertEqual(mixsph("run", DAM, "--out", self.out, *COARSE).returncode, 0)
        files = ["series.csv", "frames.xdmf"] + ["frames/" + f for f in os.listdir(os.path.join(self.out, "frames"))]
        before = {n: slurp(os.path.join(self.out, n), "rb") for n in files}
        r = mixsph("run", DAM, "--out", self.out, *COARSE)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("already at the end time", r.stderr)
        self.assertEqual(before, {n: slurp(os.path.join(self.out, n), "rb") for n in files})
        r = mixsph("run", DAM, "--out", self.out, "--fresh", *COARSE)
        self.assertEqual(r.returncode, 0, r.stderr)
        kept = [d for d in os.listdir(self.tmp.name) if d.startswith("run.old-")]
        self.assertEqual(len(kept), 1)
        self.assertEqual(before["series.csv"], slurp(os.path.join(self.tmp.name, kept[0], "series.csv"), "rb"))

    def test_a_users_own_config_yaml_in_the_out_directory_is_never_overwritten(self):
        # `run case/config.yaml --out case` replaced the user's commented config with
        # the resolved one (since fixed): a config.yaml mixsph did not write is
        # not a run, and a run does not start on top of it
        os.makedirs(self.out)
        mine = os.path.join(self.out, "config.yaml")
        text = slurp(DAM) + "# my notes on this case\n"
        spit(mine, text)
        r = mixsph("run", mine, "--out", self.out, *COARSE)
        self.assertEqual(r.returncode, 2)
        self.assertIn("is not a run directory but holds config.yaml", r.stderr)
        self.assertEqual(slurp(mine), text)
        self.assertEqual(os.listdir(self.out), ["config.yaml"])
        # --fresh moves the directory aside whole, as it does a run
        r = mixsph("run", mine, "--out", self.out, "--fresh", *COARSE)
        self.assertEqual(r.returncode, 0, r.stderr)
        kept = [d for d in os.listdir(self.tmp.name) if d.startswith("run.old-")]
        self.assertEqual(len(kept), 1)
        self.assertEqual(slurp(os.path.join(self.tmp.name, kept[0], "config.yaml")), text)
        # a directory with only other files in it takes a run beside them
        other = os.path.join(self.tmp.name, "other")
        os.makedirs(other)
        spit(os.path.join(other, "notes.txt"), "keep")
        self.assertEqual(mixsph("run", DAM, "--out", other, *COARSE).returncode, 0)
        self.assertEqual(slurp(os.path.join(other, "notes.txt")), "keep")

    def test_inspect_takes_a_run_directory_as_its_newest_checkpoint(self):
        self.assertEqual(mixsph("run", DAM, "--out", self.out, *COARSE).returncode, 0)
        r = mixsph("inspect", self.out)
        self.assertEqual(r.returncode, 0, r.stderr)
        newest = sorted(f for f in os.listdir(os.path.join(self.out, "checkpoints")) if f.endswith(".h5"))[-1]
        self.assertIn("newest of", r.stdout)
        self.assertIn(newest + ": mixsph checkpoint", r.stdout)
        # the same newest checkpoint from the run's checkpoints/ itself
        r = mixsph("inspect", os.path.join(self.out, "checkpoints"))
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn(newest + ": mixsph checkpoint", r.stdout)
        r = mixsph("inspect", self.tmp.name)  # a directory that holds a run but is none
        self.assertEqual(r.returncode, 2)
        self.assertIn("not a run directory", r.stderr)
        # a checkpoint's checksum sidecar is not HDF5; a cut-off checkpoint is damaged HDF5
        checkpoint = os.path.join(self.out, "checkpoints", newest)
        r = mixsph("inspect", checkpoint + ".sha256")
        self.assertEqual(r.returncode, 2)
        self.assertIn("not an HDF5 file", r.stderr)
        cut = os.path.join(self.tmp.name, "cut.h5")
        with open(checkpoint, "rb") as f:
            spit(cut, f.read(4096), "wb")
        r = mixsph("inspect", cut)
        self.assertEqual(r.returncode, 2)
        self.assertIn("truncated or damaged", r.stderr)

    def test_inspect_says_a_checkpoint_without_its_checksum_file_is_not_usable_as_a_resume_does(self):
        # inspect passed the newest checkpoint, its .sha256 gone, that the resume then skipped
        run = [DAM, "--out", self.out, *COARSE, "--set", "checkpoint.every=0.02"]
        self.assertEqual(mixsph("run", *run).returncode, 0)
        ckdir = os.path.join(self.out, "checkpoints")
        newest = os.path.join(ckdir, sorted(f for f in os.listdir(ckdir) if f.endswith(".h5"))[-1])
        os.remove(newest + ".sha256")
        why = "its checksum file %s.sha256 is missing" % newest
        for given in (self.out, ckdir, newest):
            r = mixsph("inspect", given)
            self.assertEqual(r.returncode, 2, given + ": " + r.stdout + r.stderr)
            self.assertIn(os.path.basename(newest) + ": mixsph checkpoint", r.stdout)  # what it holds, shown
            self.assertIn(newest + ": not usable, a resume skips it: " + why, r.stderr)
        # the resume says the same of it, and goes on from the one before
        r = mixsph("run", *run, "--set", "time.end=0.06")
        self.assertEqual(r.returncode, 0, r.stderr[-2000:])
        self.assertIn("skipping damaged checkpoint " + newest + ": " + why, r.stderr)
        self.assertEqual(mixsph("inspect", self.out).returncode, 0)  # the new newest has its own

    def test_inspect_and_extract_refuse_a_frame_outside_its_schema(self):
        # inspect accepted schema_version 999, a NaN time, a stress of 2 columns and
        # duplicate ids: frames are validated as strictly as checkpoints, exit 2 naming what
        soil = os.path.join(SRC, "configs", "submerged_loose_quick.yaml")
        r = mixsph("run", soil, "--out", self.out, "--set", "time.end=0.002",
                   "--set", "output.every=0.001", "--threads", "1")
        self.assertEqual(r.returncode, 0, r.stderr)
        frames = os.path.join(self.out, "frames")
        last = sorted(n for n in os.listdir(frames) if n.startswith("frame_"))[-1]
        path = os.path.join(frames, last)
        pristine = path + ".pristine"
        shutil.copyfile(path, pristine)
        self.assertEqual(mixsph("inspect", path).returncode, 0)

        def attr(name, value):
            def change(f):
                f.attrs[name] = value
            return change

        def stress_of_two_columns(f):
            two = f["soil/stress"][:, :2]
            del f["soil/stress"]
            f["soil/stress"] = two

        def duplicate_id(f):
            ids = f["water/id"][...]
            ids[5] = ids[4]
            f["water/id"][...] = ids

        def float_ids(f):
            ids = f["soil/id"][...].astype(np.float64)
            del f["soil/id"]
            f["soil/id"] = ids

        for change, said in ((attr("schema_version", np.int64(999)), "schema_version 999"),
                             (attr("time", np.float64(np.nan)), "time nan is not a finite time"),
                             (attr("time", np.float64(-1.0)), "is not a finite time >= 0"),
                             (attr("step", np.int64(-3)), "step -3 is negative"),
                             (stress_of_two_columns, "/soil/stress: 2 component(s), the schema's is 4"),
                             (duplicate_id, "/water/id: id"),
                             (float_ids, "/soil/id: not integers")):
            shutil.copyfile(pristine, path)
            with h5py.File(path, "r+") as f:
                change(f)
            r = mixsph("inspect", path)
            self.assertEqual(r.returncode, 2, (said, r.stdout))
            self.assertIn(path, r.stderr, said)
            self.assertIn(said, r.stderr)
            r = mixsph("extract", "series", self.out)
            self.assertEqual(r.returncode, 2, (said, r.stdout))
            self.assertIn(last, r.stderr, said)
        shutil.copyfile(pristine, path)
        self.assertEqual(mixsph("extract", "series", self.out).returncode, 0)

    def test_inspect_of_a_frame_lists_each_dataset_with_its_units_and_range(self):
        self.assertEqual(mixsph("run", DAM, "--out", self.out, *COARSE).returncode, 0)
        frame = os.path.join(self.out, "frames", "frame_000001.h5")
        r = mixsph("inspect", frame)
        self.assertEqual(r.returncode, 0, r.stderr)
        with h5py.File(frame, "r", locking=False) as f:
            n = f["water/position"].shape[0]
            y = f["water/position"][:, 1]
            p = f["water/pressure"][:]
        self.assertIn(f"/water: {n} particles", r.stdout)
        lines = {l.split(" [")[0].strip(): l for l in r.stdout.splitlines() if " [" in l}
        self.assertIn(f"y {y.min():.6g} .. {y.max():.6g}", lines["position"])
        self.assertIn(f"[Pa]: {p.min():.6g} .. {p.max():.6g}", lines["pressure"])
        self.assertIn("velocity [m/s]", lines["velocity"])
        # a dataset one row short of its group is refused, and named
        cut = os.path.join(self.tmp.name, "short.h5")
        with open(frame, "rb") as src:
            spit(cut, src.read(), "wb")
        with h5py.File(cut, "a", locking=False) as f:
            del f["water/pressure"]
            f["water/pressure"] = np.zeros(n - 1)
        r = mixsph("inspect", cut)
        self.assertEqual(r.returncode, 2)
        self.assertIn("/water/pressure: shape does not match", r.stderr)

    def start_long_run(self):
        """A dam break to t = 100 s on one thread, once its status.json exists."""
        p = subprocess.Popen([BIN, "run", DAM, "--out", self.out, "--threads", "1", "--set", "time.end=100"],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        status = os.path.join(self.out, "status.json")
        while not os.path.exists(status):  # however long the start takes on this machine
            self.assertIsNone(p.poll(), "the run ended before its status.json")
            time.sleep(0.1)
        return p, status

    def test_sigterm_stops_cleanly_with_exit_3(self):
        p, status = self.start_long_run()
        time.sleep(0.5)
        p.send_signal(signal.SIGTERM)
        _, err = p.communicate(timeout=60)
        p.stdout.close()
        p.stderr.close()
        self.assertEqual(p.returncode, 3, err)
        self.assertEqual(json.loads(slurp(status))["state"], "interrupted")
        self.assertIn("signal 15", err)

    def test_a_second_run_in_a_busy_run_directory_is_refused(self):
        # two runs in one --out once interleaved their series.csv rows
        p, _ = self.start_long_run()
        series = slurp(os.path.join(self.out, "series.csv"))
        for extra in ([], ["--fresh"]):
            r = mixsph("run", DAM, "--out", self.out, "--set", "time.end=100", *extra)
            self.assertEqual(r.returncode, 5, extra)  # busy: nothing changed, try again later
            self.assertIn("is in use by another mixsph run (pid %d on host" % p.pid, r.stderr)
        self.assertFalse([d for d in os.listdir(self.tmp.name) if d.startswith("run.old-")])
        p.send_signal(signal.SIGTERM)
        _, err = p.communicate(timeout=60)
        p.stdout.close()
        p.stderr.close()
        self.assertEqual(p.returncode, 3, err)
        self.assertTrue(slurp(os.path.join(self.out, "series.csv")).startswith(series))
        # the kernel dropped the lock with the process: the run resumes
        r = mixsph("run", DAM, "--out", self.out, "--set", "time.end=100", "--max-wall", "1")
        self.assertEqual(r.returncode, 3, r.stderr)
        self.assertIn("resumed from", r.stderr)

    def test_a_file_system_without_locks_runs_unguarded_and_says_so(self):
        # Lustre mounted without flock, NFS without lockd: flock fails with ENOLCK or
        # ENOSYS. Refusing to run there would make mixsph useless on such a cluster.
        shim_c = os.path.join(self.tmp.name, "nolock.c")
        shim = os.path.join(self.tmp.name, "nolock.so")
        spit(shim_c, "#include <errno.h>\nint flock(int fd, int op) { (void)fd; (void)op; errno = ENOLCK; return -1; }\n")
        subprocess.run(["cc", "-shared", "-fPIC", "-o", shim, shim_c], check=True)
        env = dict(os.environ, LD_PRELOAD=shim)

        def nolock(*args):
            return subprocess.run([BIN, *args], capture_output=True, text=True, env=env, timeout=300)
        # HDF5 flocks every file it opens unless told not to: frames failed to write here
        # ("internal error: HDF5: cannot create frame_000000.h5.tmp") before that was fixed
        r = nolock("run", DAM, "--out", self.out, *COARSE)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("this file system has no locks", slurp(os.path.join(self.out, "log.txt")))
        for args in (["inspect", self.out], ["extract", "series", self.out],
                     ["inspect", os.path.join(self.out, "frames", "frame_000001.h5")],
                     ["extract", "field", self.out, "--field", "speed_water",  # h5py's open too
                      "--png", os.path.join(self.tmp.name, "f.png")]):
            r = nolock(*args)
            self.assertEqual(r.returncode, 0, (args, r.stderr))
        # the queue runs too, and says what it cannot guard
        manifest = os.path.join(self.tmp.name, "m.yaml")
        spit(manifest, "campaign: nolock\nroot: camp\nbase: %s\ndefaults:\n  set: {%s}\n"
             "cases:\n  - name: one\n" % (DAM, ", ".join("%s: %s" % tuple(COARSE[i + 1].split("="))
                                                         for i in range(0, len(COARSE), 2))))
        r = nolock("jobs", "run", manifest)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("run one runner per campaign here", r.stderr)

    def test_progress_lines_reach_log_txt_while_the_run_is_going(self):
        # `tail -f log.txt` must show progress between checkpoints (a long run's are 30 wall
        # minutes apart). A line every 0.5 s fills a stdio buffer (8 KiB, ~80 lines) in 40 s:
        # seeing one before the run has gone 15 s means it was flushed, not pushed out by
        # the buffer. The run's own clock says how long it has gone (status.json, written
        # at each progress line), so a slow start on a busy machine counts for nothing.
        p = subprocess.Popen([BIN, "run", DAM, "--out", self.out, "--threads", "1", "--set", "time.end=100",
                              "--set", "checkpoint.every=50", "--set", "output.progress_every=0.5"],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        log, status = os.path.join(self.out, "log.txt"), os.path.join(self.out, "status.json")
        seen, gone = False, 0.0
        while not seen and gone < 15 and p.poll() is None:
            try:
                gone = json.loads(slurp(status))["wall_seconds"]
            except (OSError, ValueError):
                pass
            seen = os.path.exists(log) and "steps/s" in slurp(log)
            time.sleep(0.05)
        p.send_signal(signal.SIGTERM)
        p.wait(timeout=60)
        self.assertTrue(seen, "no progress line in log.txt while the run was going")

    def test_physics_failure_exits_4_with_diagnostics(self):
        # a sound speed far too low for the column: particles are thrown out of the tank
        r = mixsph("run", DAM, "--out", self.out, "--set", "water.sound_speed=0.3", "--set", "numerics.dt=2e-4",
                   "--set", "numerics.cfl=1", "--set", "time.end=2", "--set", "resolution.dx=0.0028575",
                   "--set", "tank.height=0.115")
        self.assertEqual(r.returncode, 4, r.stderr[-2000:])
        self.assertIn("physics failure", r.stderr)
        # which particle, where and how fast, against the domain's bounds, not only how
        # many left: the one named is outside the bounds named
        num = r"([-\d.e+]+)"
        m = re.search(r"left the domain \(first: water particle id \d+ at \(%s, %s\) m moving \(%s, %s\) m/s; "
                      r"the domain is x in \[%s, %s\), y in \[%s, %s\) m\)" % ((num,) * 8), r.stderr)
        self.assertIsNotNone(m, r.stderr[-2000:])
        x, y, _, _, x0, x1, y0, y1 = map(float, m.groups())
        self.assertFalse(x0 <= x < x1 and y0 <= y < y1, m.group(0))
        self.assertEqual(json.loads(slurp(os.path.join(self.out, "status.json")))["state"], "failed")
        self.assertTrue(os.path.isfile(os.path.join(self.out, "frames", "diagnostic.h5")))

    def test_a_case_too_big_for_the_memory_limit_fails_with_a_message_not_an_abort(self):
        # 690,000 particles under a 700 MiB address-space limit: the pair list's growth
        # inside an OpenMP region threw std::bad_alloc there, and std::terminate aborted
        # the run (exit 134, no status) before that was fixed. Their 0.58 GB at 840 bytes a
        # particle fit the limit, so the run is not refused beforehand; with h = 3 dx the
        # pair lists take four times what they do at the default 1.5 dx (1.1 GB at its
        # peak, measured), and the run fails out of memory.
        def limit():
            resource.setrlimit(resource.RLIMIT_AS, (700 << 20, 700 << 20))
        r = subprocess.run([BIN, "run", os.path.join(SRC, "configs", "submerged_loose.yaml"), "--out", self.out,
                            "--set", "resolution.dx=0.0002", "--set", "resolution.h_over_dx=3",
                            "--set", "numerics.dt=4e-7", "--set", "time.end=0.001"],
                           capture_output=True, text=True, preexec_fn=limit, timeout=120)
        self.assertEqual(r.returncode, 1, r.stderr[-2000:])
        self.assertIn("out of memory", r.stderr)
        self.assertIn("resolution.dx", r.stderr)
        self.assertNotIn("terminate called", r.stderr)
        status = os.path.join(self.out, "status.json")
        if os.path.exists(status):  # absent only if building the case itself failed
            self.assertEqual(json.loads(slurp(status))["state"], "failed")

    def test_check_plans_a_multi_rate_case_and_bench_times_both_rates_in_one_run(self):
        # numerics.substeps: auto on the quick loose case: 0.3 h / (c_f + sqrt(2 g H)) =
        # 1.6e-4 s holds 19 soil steps of 8e-6 s. check resolves it to the number in the
        # config it prints, and its plan names both steps and the count
        loose = os.path.join(SRC, "configs", "submerged_loose_quick.yaml")
        r = mixsph("check", loose, "--set", "numerics.substeps=auto")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("  substeps: 19\n", r.stdout)
        self.assertRegex(r.stderr, r"; (\d+) water steps of 0.000152 s, each 19 soil steps of 8e-06 s, "
                                   r"to t = 1.5 s")
        # a water step beyond the water's limit is refused at its key
        r = mixsph("check", loose, "--set", "numerics.substeps=25")
        self.assertEqual(r.returncode, 2)
        self.assertIn("numerics.substeps", r.stderr)
        # bench --substeps: each value at each thread count, the wall time per simulated
        # second of each, in one run (figures measured, so only their signs asserted)
        r = mixsph("bench", loose, "--steps", "2", "--warmup", "1", "--threads", "1",
                   "--substeps", "1", "auto", "--json")
        self.assertEqual(r.returncode, 0, r.stderr[-2000:])
        results = json.loads(r.stdout)["results"]
        self.assertEqual([e["substeps"] for e in results], [1, 19])
        for e in results:
            self.assertGreater(e["wall_per_simulated_second"], 0)
            self.assertGreater(e["simulated_speed_up"], 0)

    def test_bench_reports_its_parts_and_precision_as_json(self):
        # `mixsph bench` (docs/performance.md) on the coupled quick case scaled to about
        # 3000 particles: one result per thread count (and for 2, two one-thread copies), the parts of the step (which the
        # step is made of, timed around each group of passes) adding up to no more than the
        # total, the precision it ran in said.
        loose = os.path.join(SRC, "configs", "submerged_loose_quick.yaml")
        runs = {}
        for precision in ("single", "double"):
            r = mixsph("bench", loose, "--particles", "3000", "--steps", "4", "--warmup", "1",
                       "--threads", "1", "2", "--json", "--side-by-side", "--passes",
                       "--set", "water.pair_precision=" + precision,
                       "--set", "soil.pair_precision=" + precision,
                       "--set", "coupling.pair_precision=" + precision)
            self.assertEqual(r.returncode, 0, r.stderr[-2000:])
            runs[precision] = json.loads(r.stdout)
        for precision, j in runs.items():
            self.assertEqual(j["water_pair_precision"], precision)
            self.assertEqual(j["soil_pair_precision"], precision)
            self.assertEqual(j["coupling_pair_precision"], precision)
            n = j["water_particles"] + j["soil_particles"]
            # the lattice rounds tank and column to whole particles: within 20% of the ask
            self.assertLess(abs(n - 3000), 600, n)
            self.assertGreater(j["soil_particles"], 0)
            self.assertEqual([e["threads"] for e in j["results"]], [1, 2])
            for e in j["results"]:
                total = e["ns_per_particle_step"]
                parts = e["parts_ns"]
                self.assertGreater(total, 0)
                for name in ("water", "soil", "coupling"):
                    self.assertGreater(parts[name], 0, name)
                # the parts are timed inside the total, so they cannot exceed it; how much of
                # the total they cover is not asserted: over 4 steps one preemption of a
                # thread in the untimed glue between groups moves it (measured 39% once on a
                # loaded 2-core machine, 99.8-99.9% unloaded)
                self.assertLessEqual(sum(parts.values()), 1.01 * total)
                # --passes: no pass is timed inside another (it would count twice and break
                # the upper bound). No lower bound: the glue between passes is untimed, and
                # on a loaded CI machine one 4 ms preemption there is most of these 4 steps
                # (seen: passes 241 of 582 ns); StepTimings.* tests the sums themselves
                passes = e["passes_ns"]
                for name in ("water_rates", "soil_rates", "drag_step", "soil_water_pair_list"):
                    self.assertGreater(passes[name], 0, name)
                self.assertLessEqual(sum(passes.values()), 1.01 * total)
            self.assertGreater(j["peak_rss_bytes"], 0)
            # --side-by-side: two one-thread copies at once, each ending bit for bit where
            # the one-thread run did (same inputs, same bits: nothing shared between
            # simulations in one process); throughput is measured, so only its sign is
            self.assertNotIn("side_by_side", j["results"][0])
            side = j["results"][1]["side_by_side"]
            self.assertTrue(side["same_positions"])
            self.assertGreater(side["throughput"], 0)
            self.assertGreater(side["ns_per_particle_step"], 0)
        # a bad config is refused as by run and check
        r = mixsph("bench", loose, "--set", "resolution.dx=-1")
        self.assertEqual(r.returncode, 2)
        self.assertIn("resolution.dx", r.stderr)


if __name__ == "__main__":
    unittest.main()
