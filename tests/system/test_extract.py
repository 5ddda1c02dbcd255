"""`mixsph extract` and the figure scripts on a small real run (issue 7): the surface
definition against the known initial column, the runout numbers, the series, the PNGs,
and bad input (exit 2, nothing written)."""
import csv
import io
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import h5py
import matplotlib.image as mpimg
import numpy as np

from support import BIN, SRC, spit

LOOSE = os.path.join(SRC, "configs", "submerged_loose.yaml")
SMALL = ["--set", "resolution.dx=0.005", "--set", "numerics.dt=1e-5", "--set", "time.end=0.2",
         "--set", "output.every=0.05", "--threads", "1"]
DX, LI, HI = 0.005, 0.06, 0.048


def mixsph(*args):
    return subprocess.run([BIN, *args], capture_output=True, text=True, timeout=600)


def rows(text):
    return list(csv.DictReader(io.StringIO(text)))


def valid_png(test, path, width, height):
    with open(path, "rb") as f:
        test.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
    img = mpimg.imread(path)
    test.assertEqual(img.shape[:2], (height, width))
    test.assertGreater(float(np.std(img[..., :3])), 0.01)  # not blank


class OneRun(unittest.TestCase):
    """A test class over one run of CONFIG with ARGS, made once in a temporary directory
    (its `rundir`) and removed after the class."""
    CONFIG, NAME, ARGS = None, None, ()

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.rundir = os.path.join(cls.tmp.name, cls.NAME)
        r = mixsph("run", cls.CONFIG, "--out", cls.rundir, *cls.ARGS)
        assert r.returncode == 0, r.stderr

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()


class Extract(OneRun):
    CONFIG, NAME, ARGS = LOOSE, "loose", SMALL

    def test_initial_profile_is_the_column(self):
        # the surface sits on the lattice's edge, H_i rounded to whole rows (dx = 5 mm:
        # 10 rows, 0.05 m), flat to dx/100 away from the column's corner, zero beyond it
        r = mixsph("extract", "profile", self.rundir, "--time", "0")
        self.assertEqual(r.returncode, 0, r.stderr)
        prof = rows(r.stdout)
        self.assertEqual(len(prof), round(0.30 / DX))
        top = round(HI / DX) * DX
        for p in prof:
            x, h = float(p["x"]), float(p["height"])
            if x < LI - 2 * DX:
                self.assertAlmostEqual(h, top, delta=DX / 100, msg="x = %g" % x)
            if x > LI + 2 * DX:
                self.assertEqual(h, 0.0, msg="x = %g" % x)

    def test_runout_json_and_text(self):
        r0 = mixsph("extract", "runout", self.rundir, "--time", "0", "--json")
        self.assertEqual(r0.returncode, 0, r0.stderr)
        d0 = json.loads(r0.stdout)
        self.assertAlmostEqual(d0["front"], LI, delta=DX)
        self.assertAlmostEqual(d0["runout"], 0.0, delta=DX / LI)
        r1 = mixsph("extract", "runout", self.rundir, "--json")  # the last frame
        d1 = json.loads(r1.stdout)
        self.assertAlmostEqual(d1["time"], 0.2, places=9)
        self.assertGreater(d1["front"], d0["front"])  # the loose column is collapsing
        self.assertLess(d1["height"], d0["height"])
        self.assertAlmostEqual(d1["slope"], d1["height"] / d1["front"], places=5)
        self.assertFalse(d1["stopped"])
        text = mixsph("extract", "runout", self.rundir).stdout
        self.assertIn("front: ", text)
        self.assertAlmostEqual(d1["front_min_height"], DX, places=12)
        # the front where the deposit is half the column deep is behind the dx-deep one
        half = json.loads(mixsph("extract", "runout", self.rundir, "--json", "--front-height", "0.5").stdout)
        self.assertAlmostEqual(half["front_min_height"], 0.5 * HI, places=12)
        self.assertLess(half["front"], d1["front"])
        self.assertEqual(half["height"], d1["height"])
        self.assertEqual(mixsph("extract", "runout", self.rundir, "--front-height", "2").returncode, 2)

    def test_series_has_a_row_per_frame(self):
        r = mixsph("extract", "series", self.rundir)
        self.assertEqual(r.returncode, 0, r.stderr)
        s = rows(r.stdout)
        self.assertEqual([float(x["time"]) for x in s], [0.0, 0.05, 0.1, 0.15, 0.2])
        with open(os.path.join(self.rundir, "series.csv")) as f:
            native = list(csv.DictReader(f))
        for a, b in zip(s, native):
            self.assertEqual(float(a["kinetic_energy_soil"]), float("%.6g" % float(b["kinetic_energy_soil"])))
        self.assertGreater(float(s[-1]["max_excess_pore_pressure"]), 0.0)

    def test_series_of_a_run_without_soil_leaves_the_deposit_empty(self):
        # a dam break has no deposit: its front and height were printed as 0 m
        run = os.path.join(self.tmp.name, "dam")
        r = mixsph("run", os.path.join(SRC, "configs", "dam_break.yaml"), "--out", run, "--threads", "1",
                   "--set", "resolution.dx=0.0028575", "--set", "numerics.dt=4e-5", "--set", "time.end=0.02",
                   "--set", "output.every=0.01")
        self.assertEqual(r.returncode, 0, r.stderr)
        s = rows(mixsph("extract", "series", run).stdout)
        self.assertEqual(len(s), 3)
        self.assertEqual({(x["front"], x["height"]) for x in s}, {("", "")})
        self.assertGreater(float(s[-1]["kinetic_energy_water"]), 0.0)

    def test_field_and_profile_pictures(self):
        png = os.path.join(self.tmp.name, "p.png")
        r = mixsph("extract", "field", self.rundir, "--time", "0.2", "--field", "pressure_excess", "--png", png)
        self.assertEqual(r.returncode, 0, r.stderr)
        # the plot's longer side is 8 in at 120 dpi plus the colour bar's and labels' room:
        # the particles span about 0.30 x 0.08 m, a picture of 1248 x 416 pixels
        valid_png(self, png, 1248, 416)
        for field in ("pressure", "density", "volume_fraction", "speed_soil", "mean_stress", "deviatoric_stress", "plastic_strain"):
            self.assertEqual(mixsph("extract", "field", self.rundir, "--field", field, "--png", png).returncode, 0)
        ref = os.path.join(self.tmp.name, "ref.csv")
        with open(ref, "w") as f:
            f.write("x,height,experiment\n0.0,0.03,lab\n0.1,0.01,lab\n")
        fig = os.path.join(self.tmp.name, "profiles.png")
        r = subprocess.run(["/usr/bin/python3", os.path.join(SRC, "tools", "plot_profiles.py"), self.rundir,
                            "--times", "0,0.1,0.2", "--reference", ref, "--out", fig],
                           capture_output=True, text=True, env={**os.environ, "MIXSPH_BIN": BIN})
        self.assertEqual(r.returncode, 0, r.stderr)
        valid_png(self, fig, 960, 420)
        # several runs at several times: a panel per time (8 x (2.5 n + 0.5) in at 120 dpi)
        panels = os.path.join(self.tmp.name, "panels.png")
        r = subprocess.run(["/usr/bin/python3", os.path.join(SRC, "tools", "plot_profiles.py"), self.rundir,
                            self.rundir, "--times", "0,0.2", "--xmax", "0.12", "--mark", "0.1:lab", "--out", panels],
                           capture_output=True, text=True, env={**os.environ, "MIXSPH_BIN": BIN})
        self.assertEqual(r.returncode, 0, r.stderr)
        valid_png(self, panels, 960, 660)
        r = subprocess.run(["/usr/bin/python3", os.path.join(SRC, "tools", "plot_profiles.py"), self.rundir,
                            "--mark", "far", "--out", os.path.join(self.tmp.name, "bad.png")],
                           capture_output=True, text=True, env={**os.environ, "MIXSPH_BIN": BIN})
        self.assertEqual(r.returncode, 2)
        self.assertIn("--mark 'far': X must be a number", r.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.tmp.name, "bad.png")))
        # a reference row that is not numbers is refused with its line, before anything is drawn
        with open(ref, "a") as f:
            f.write("0.2,abc,lab\n")
        r = subprocess.run(["/usr/bin/python3", os.path.join(SRC, "tools", "plot_profiles.py"), self.rundir,
                            "--reference", ref, "--out", os.path.join(self.tmp.name, "bad.png")],
                           capture_output=True, text=True, env={**os.environ, "MIXSPH_BIN": BIN})
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn(ref + ":4: '0.2,abc,lab'", r.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.tmp.name, "bad.png")))
        # without --times the figure is of the last frame (it once drew frame 0)
        sys.path.insert(0, os.path.join(SRC, "tools"))
        import plot_profiles  # noqa: E402 (the tools directory is not a package)
        self.assertAlmostEqual(plot_profiles.profile(self.rundir)[0], 0.2, places=9)
        self.assertAlmostEqual(plot_profiles.profile(self.rundir, 0.1)[0], 0.1, places=9)
        fig10 = os.path.join(self.tmp.name, "fig10.png")
        r = subprocess.run(["/usr/bin/python3", os.path.join(SRC, "tools", "plot_fig10.py"), "--series", "loose",
                            self.rundir, "--series", "again", self.rundir, "--out", fig10],
                           capture_output=True, text=True, env={**os.environ, "MIXSPH_BIN": BIN})
        self.assertEqual(r.returncode, 0, r.stderr)
        valid_png(self, fig10, 660, 480)

    def test_paths_with_quotes_and_spaces_are_paths(self):
        # the plotting script is run without a shell: a quote, a space or a `$` in the run
        # directory or the picture's path is part of the path, never a command
        odd = os.path.join(self.tmp.name, "it's a $HOME; run")
        os.makedirs(odd)
        run = os.path.join(odd, "run 'one'")
        os.symlink(self.rundir, run)
        png = os.path.join(odd, "p'ic $x.png")
        r = mixsph("extract", "field", run, "--field", "volume_fraction", "--png", png)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(r.stdout.strip(), png)
        valid_png(self, png, 1248, 416)
        self.assertEqual(sorted(os.listdir(odd)), sorted(["run 'one'", "p'ic $x.png"]))

    def test_pressure_is_the_box_mean_a_reader_of_the_frames_gets(self):
        # the column's core against free water at the same depths, frame by frame; the
        # numbers are printed to 6 digits, so they agree to 1e-5 of the largest value
        core, free = (0.0, 0.04, 0.0, 0.02), (0.2, 0.28, 0.0, 0.02)
        box = lambda b: ",".join(str(v) for v in b)
        r = mixsph("extract", "pressure", self.rundir, "--box", box(core), "--relative-to", box(free))
        self.assertEqual(r.returncode, 0, r.stderr)
        got = rows(r.stdout)
        frames = sorted(os.listdir(os.path.join(self.rundir, "frames")))
        self.assertEqual(len(got), len(frames))
        for row, name in zip(got, frames):
            with h5py.File(os.path.join(self.rundir, "frames", name), "r") as f:
                x, y = f["water/position"][:, 0], f["water/position"][:, 1]
                p = f["water/pressure_excess"][:]
                self.assertAlmostEqual(float(row["time"]), float(f.attrs["time"]), places=9)
            inside = lambda b: (x >= b[0]) & (x < b[1]) & (y >= b[2]) & (y < b[3])
            c, q = p[inside(core)], p[inside(free)]
            self.assertEqual(int(row["count"]), c.size)
            self.assertEqual(int(row["reference_count"]), q.size)
            scale = max(1.0, float(np.abs(p).max()))
            for key, want in (("mean", c.mean()), ("min", c.min()), ("max", c.max()),
                              ("reference_mean", q.mean()), ("relative", c.mean() - q.mean())):
                self.assertLess(abs(float(row[key]) - want), 1e-5 * scale, (name, key))
        # the initial water is hydrostatic by construction: only round-off is left
        first = rows(mixsph("extract", "pressure", self.rundir, "--time", "0").stdout)
        self.assertEqual(len(first), 1)
        self.assertGreater(int(first[0]["count"]), 0)  # the default box, the column, holds pore water
        self.assertLess(abs(float(first[0]["mean"])), 1e-6)

    def test_probe_reads_the_hydrostatic_pressure_in_free_water(self):
        # at t = 0 the water is hydrostatic by construction, p = rho0 g (d - y) at every
        # particle: a field linear in y, which a Shepard-normalised kernel sum over the
        # symmetric lattice reproduces to within 1e-3 of itself, two kernel radii (2h =
        # 15 mm) away from the floor and the free surface (d = 0.08 m)
        r = mixsph("extract", "probe", self.rundir, "--line", "0.2,0.02,0.2,0.06,5", "--field", "pressure",
                   "--time", "0")
        self.assertEqual(r.returncode, 0, r.stderr)
        got = rows(r.stdout)
        self.assertEqual([g["point"] for g in got], ["0", "1", "2", "3", "4"])
        for g, y in zip(got, (0.02, 0.03, 0.04, 0.05, 0.06)):
            self.assertAlmostEqual(float(g["y"]), y, places=12)
            self.assertAlmostEqual(float(g["x"]), 0.2, places=12)
            self.assertLess(abs(float(g["pressure"]) / (1000 * 9.81 * (0.08 - y)) - 1), 1e-3, g)
            self.assertLess(abs(float(g["kernel_sum"]) - 1), 0.01, g)  # a full support of water
        # every frame, one row per point; above the water (beyond 2h) nothing to weigh:
        # an empty value
        got = rows(mixsph("extract", "probe", self.rundir, "--points", "0.25,0.01;0.25,0.11",
                          "--field", "water/velocity").stdout)
        self.assertEqual(len(got), 2 * len(os.listdir(os.path.join(self.rundir, "frames"))))
        self.assertEqual(list(got[0]), ["time", "point", "x", "y", "kernel_sum", "velocity_x", "velocity_y"])
        for g in got[1::2]:
            self.assertEqual((g["kernel_sum"], g["velocity_x"], g["velocity_y"]), ("0", "", ""))
        stress = rows(mixsph("extract", "probe", self.rundir, "--points", "0.01,0.01", "--field", "stress",
                             "--time", "0").stdout)
        self.assertEqual(list(stress[0])[5:], ["stress_xx", "stress_yy", "stress_xy", "stress_zz"])
        self.assertLess(float(stress[0]["stress_yy"]), 0)  # the column's weight: compression

    def test_probe_bad_input_exits_2_and_writes_nothing(self):
        out = os.path.join(self.tmp.name, "never_probe.csv")
        for args, why in (([], "--points x,y;x,y;... or --line"),
                          (["--points", "0,0", "--line", "0,0,1,1,3"], "one of them"),
                          (["--points", "0,0;1"], "not a point x,y"),
                          (["--points", "0,nan"], "not a number"),
                          (["--line", "0,0,1,1,2.5"], "whole number from 2"),
                          (["--line", "0,0,1,1"], "x0,y0,x1,y1,N"),
                          (["--points", "0,0", "--field", "velocity"], "say which, e.g. soil/velocity"),
                          (["--points", "0,0", "--field", "nothing"], "no phase has a field 'nothing'"),
                          (["--points", "0,0", "--field", "platen/velocity"], "no phase 'platen'")):
            if "--field" not in args:
                args = args + ["--field", "pressure"]
            r = mixsph("extract", "probe", self.rundir, *args, "--out", out)
            self.assertEqual(r.returncode, 2, args)
            self.assertIn(why, r.stderr)
        self.assertFalse(os.path.exists(out))

    def test_pressure_with_a_bad_box_exits_2_and_writes_nothing(self):
        out = os.path.join(self.tmp.name, "never_pressure.csv")
        for bad, why in (("0,0.1,0", "four numbers"), ("0,0.1,0.05,0.01", "y0 < y1"), ("0,x,0,1", "not a number")):
            r = mixsph("extract", "pressure", self.rundir, "--box", bad, "--out", out)
            self.assertEqual(r.returncode, 2, bad)
            self.assertIn("--box", r.stderr)
            self.assertIn(why, r.stderr)
        self.assertFalse(os.path.exists(out))

    def test_a_figure_script_refuses_a_run_of_another_case(self):
        # plot_dam_break.py drew a "surge front" from this column collapse's water, and
        # plot_hydrostatic.py a pressure profile, without a word (since fixed)
        for script, args, message in (
                ("plot_dam_break.py", [], "a column_collapse run; this figure is for dam_break"),
                ("plot_hydrostatic.py", [], "this figure is for hydrostatic_tank"),
                ("plot_channel_flow.py", ["--out"], "this figure is for hydrostatic_tank")):
            out = os.path.join(self.tmp.name, script + ".png")
            p = subprocess.run(["/usr/bin/python3", os.path.join(SRC, "tools", script), self.rundir,
                                *args, out], capture_output=True, text=True)
            self.assertNotEqual(p.returncode, 0, script)
            self.assertIn(message, p.stderr, script)
            self.assertFalse(os.path.exists(out), script)
        p = subprocess.run(["/usr/bin/python3", os.path.join(SRC, "tools", "plot_dam_break.py"),
                            os.path.join(self.tmp.name, "nowhere"), os.path.join(self.tmp.name, "x.png")],
                           capture_output=True, text=True)
        self.assertIn("not a run directory", p.stderr)

    def test_the_field_script_refuses_a_field_it_does_not_know_and_help_is_exit_0(self):
        # called by hand, plot_field.py drew an unknown field as the deviatoric stress
        frame = os.path.join(self.rundir, "frames", sorted(os.listdir(os.path.join(self.rundir, "frames")))[-1])
        script = os.path.join(SRC, "tools", "plot_field.py")
        out = os.path.join(self.tmp.name, "field.png")
        p = subprocess.run(["/usr/bin/python3", script, frame, "colour", out], capture_output=True, text=True)
        self.assertEqual(p.returncode, 2)
        self.assertIn("unknown field 'colour'", p.stderr)
        self.assertFalse(os.path.exists(out))
        for name in ("plot_field.py", "plot_dam_break.py", "plot_hydrostatic.py"):
            p = subprocess.run(["/usr/bin/python3", os.path.join(SRC, "tools", name), "--help"],
                               capture_output=True, text=True)
            self.assertEqual(p.returncode, 0, name)
            self.assertIn("usage:", p.stdout, name)

    def test_bad_input_exits_2_and_writes_nothing(self):
        out = os.path.join(self.tmp.name, "never.csv")
        r = mixsph("extract", "profile", self.tmp.name, "--out", out)  # not a run
        self.assertEqual(r.returncode, 2)
        self.assertIn("not a mixsph run directory", r.stderr)
        # a campaign's case directory, given for its run: the message names the run
        case = os.path.join(self.tmp.name, "case-0123abcd")
        os.makedirs(case, exist_ok=True)
        if not os.path.exists(os.path.join(case, "run")):
            os.symlink(self.rundir, os.path.join(case, "run"))
        spit(os.path.join(case, "job.json"), "{}")  # the queue's record marks a case directory
        r = mixsph("extract", "profile", case, "--out", out)
        self.assertEqual(r.returncode, 2)
        self.assertIn("its run is " + os.path.join(case, "run"), r.stderr)
        # a manifest where a run directory goes, and a campaign's root (its queue.log)
        manifest = os.path.join(self.tmp.name, "campaign.yaml")
        spit(manifest, "campaign: c\n")
        r = mixsph("extract", "runout", manifest)
        self.assertEqual(r.returncode, 2)
        self.assertIn("for a campaign manifest: --campaign " + manifest, r.stderr)
        spit(os.path.join(self.tmp.name, "queue.log"), "")
        r = mixsph("extract", "runout", self.tmp.name)
        self.assertEqual(r.returncode, 2)
        self.assertIn("a campaign's root; give its manifest with --campaign", r.stderr)
        os.remove(os.path.join(self.tmp.name, "queue.log"))
        r = mixsph("extract", "profile", self.rundir, "--time", "7", "--out", out)
        self.assertEqual(r.returncode, 2)
        self.assertIn("outside the run's frames", r.stderr)
        r = mixsph("extract", "field", self.rundir, "--field", "colour", "--png", out)
        self.assertEqual(r.returncode, 2)
        self.assertIn("unknown field", r.stderr)
        # an --out or --png that cannot be written is the user's path, not a bug (it was exit 1)
        nowhere = os.path.join(self.tmp.name, "no_such_dir")
        for args in (["profile", self.rundir, "--out", os.path.join(nowhere, "p.csv")],
                     ["field", self.rundir, "--field", "speed_soil", "--png", os.path.join(nowhere, "f.png")]):
            r = mixsph("extract", *args)
            self.assertEqual(r.returncode, 2, args)
            self.assertIn(nowhere, r.stderr, args)
            self.assertNotIn("internal error", r.stderr, args)
        self.assertFalse(os.path.exists(nowhere))
        broken = os.path.join(self.tmp.name, "broken")
        shutil.copytree(self.rundir, broken)
        last = sorted(os.listdir(os.path.join(broken, "frames")))[-1]
        with open(os.path.join(broken, "frames", last), "r+b") as f:
            f.truncate(2000)
        r = mixsph("extract", "runout", broken, "--out", out)
        self.assertEqual(r.returncode, 2)
        self.assertIn("damaged frame", r.stderr)
        self.assertFalse(os.path.exists(out))

    def test_a_frame_with_a_position_not_finite_or_outside_the_tank_exits_2(self):
        # frames are data from outside: a soil particle at y = 1e10 or inf made the surface
        # search run for ever, a NaN x gave a negative runout with exit 0. Each is refused,
        # naming the frame, the dataset and the row, and nothing is written. The timeout
        # only keeps a hang from blocking the suite; the test asserts the exit and message.
        out = os.path.join(self.tmp.name, "never.csv")
        for k, (col, value) in enumerate([(1, np.inf), (1, 1e10), (1, 1e3), (0, np.nan),
                                          (0, -np.inf), (0, -5.0)]):
            bad = os.path.join(self.tmp.name, "bad_position_%d" % k)
            shutil.copytree(self.rundir, bad)
            last = sorted(n for n in os.listdir(os.path.join(bad, "frames"))
                          if n.startswith("frame_"))[-1]
            with h5py.File(os.path.join(bad, "frames", last), "r+") as f:
                pos = f["soil/position"][...]
                pos[7, col] = value
                f["soil/position"][...] = pos
            for what in ("runout", "profile", "series"):
                try:
                    r = subprocess.run([BIN, "extract", what, bad, "--out", out],
                                       capture_output=True, text=True, timeout=120)
                except subprocess.TimeoutExpired:
                    self.fail("extract %s hangs on a position of %r" % (what, value))
                self.assertEqual(r.returncode, 2, (what, value, r.stdout, r.stderr))
                self.assertIn(last, r.stderr, (what, value))
                self.assertIn("/soil/position row 7", r.stderr, (what, value))
                self.assertFalse(os.path.exists(out), (what, value))
            shutil.rmtree(bad)


TERZAGHI = os.path.join(SRC, "configs", "consolidation.yaml")


class ConsolidationExtract(OneRun):
    """`extract consolidation` and its figure on the first 0.04 s of the Terzaghi case;
    the long-time comparison is the validation test's."""
    CONFIG, NAME = TERZAGHI, "terzaghi"
    ARGS = ("--set", "time.end=0.04", "--set", "output.every=0.02", "--threads", "1")

    def test_a_row_per_frame_beside_the_series(self):
        r = mixsph("extract", "consolidation", self.rundir)
        self.assertEqual(r.returncode, 0, r.stderr)
        t = rows(r.stdout)
        self.assertEqual([float(x["time"]) for x in t], [0.0, 0.02, 0.04])
        # T_v = c_v t / H^2 with c_v = 4.318e-3 m^2/s, H = 0.05 m (the config's header)
        self.assertAlmostEqual(float(t[2]["time_factor"]), 4.318e-3 * 0.04 / 0.05**2, 3)
        # before the load nothing is in excess; once it is on (10 ms) the base carries
        # about B q, as the series says at this early T_v (within its ripple, 0.03 B q)
        self.assertLess(abs(float(t[0]["base_excess"])), 0.01)
        def series(z, tv, H=0.05):  # Terzaghi's u / (B q), computed here independently
            return sum(4 / ((2 * m + 1) * np.pi) * np.sin((2 * m + 1) * np.pi * z / (2 * H))
                       * np.exp(-((2 * m + 1) * np.pi / 2) ** 2 * tv) for m in range(200))
        tv = float(t[2]["time_factor"])
        # the bottom two rows of water, at dx / 2 and 3 dx / 2 (moved by < 0.01 dx)
        expected = 0.5 * (series(0.05 - 0.00125, tv) + series(0.05 - 0.00375, tv))
        self.assertAlmostEqual(float(t[2]["base_series"]), expected, 3)
        self.assertLess(abs(float(t[2]["base_excess"]) - float(t[2]["base_series"])), 0.05)
        out = os.path.join(self.tmp.name, "terzaghi.png")
        p = subprocess.run(["/usr/bin/python3", os.path.join(SRC, "tools", "plot_consolidation.py"),
                            self.rundir, "--out", out], capture_output=True, text=True,
                           env=dict(os.environ, MIXSPH_BIN=BIN))
        self.assertEqual(p.returncode, 0, p.stderr)
        valid_png(self, out, 640, 420)

    def test_a_run_without_a_surcharge_exits_2(self):
        plain = os.path.join(self.tmp.name, "plain")
        # the same layer as a plain soil_layer: case consolidation requires the surcharge
        r = mixsph("run", TERZAGHI, "--out", plain, "--set", "case=soil_layer",
                   "--set", "soil.surcharge=0", "--set", "time.end=0.01", "--threads", "1")
        self.assertEqual(r.returncode, 0, r.stderr)
        r = mixsph("extract", "consolidation", plain)
        self.assertEqual(r.returncode, 2)
        self.assertIn("not a consolidation run", r.stderr)


CHANNEL = os.path.join(SRC, "configs", "open_channel.yaml")


class ChannelFlowFigure(unittest.TestCase):
    """tools/plot_channel_flow.py on the first 0.1 s of the laminar channel; the
    comparison with the series is the validation test's (ChannelFlow.*)."""

    def test_the_figure_and_a_directory_without_frames(self):
        with tempfile.TemporaryDirectory() as tmp:
            run = os.path.join(tmp, "channel")
            r = mixsph("run", CHANNEL, "--out", run, "--set", "time.end=0.1", "--threads", "1")
            self.assertEqual(r.returncode, 0, r.stderr)
            out = os.path.join(tmp, "channel.png")
            script = os.path.join(SRC, "tools", "plot_channel_flow.py")
            p = subprocess.run(["/usr/bin/python3", script, run, "--out", out, "--times", "0.05",
                                "0.1"], capture_output=True, text=True)
            self.assertEqual(p.returncode, 0, p.stderr)
            valid_png(self, out, 640, 480)
            empty = os.path.join(tmp, "empty")
            os.makedirs(os.path.join(empty, "frames"))
            shutil.copy(os.path.join(run, "config.yaml"), empty)
            bad = os.path.join(tmp, "bad.png")
            p = subprocess.run(["/usr/bin/python3", script, empty, "--out", bad],
                               capture_output=True, text=True)
            self.assertNotEqual(p.returncode, 0)
            self.assertIn("no frames", p.stderr)
            self.assertFalse(os.path.exists(bad))


DRY = os.path.join(SRC, "configs", "dry_column.yaml")


class DenseColumnProbe(OneRun):
    """A pore-pressure sensor in a dense column (dx = 5 mm, to 0.1 s): the dense packing
    dilates as it starts to collapse and draws water in (Rondon et al. 2011)."""

    CONFIG, NAME = os.path.join(SRC, "configs", "submerged_dense.yaml"), "dense"
    ARGS = ("--set", "resolution.dx=0.005", "--set", "numerics.dt=1e-5", "--set", "time.end=0.1",
            "--set", "output.every=0.05", "--threads", "1")

    def test_a_probe_in_the_column_reads_what_a_box_around_it_reads(self):
        # the probe at (x, y) weighs the water particles within 2h = 15 mm; the box of
        # half-width 2h around it holds every one of them. A Shepard-normalised sum of
        # positive weights lies between the least and the largest of the values it
        # weighs, and its difference from the box's plain mean, two averages of the same
        # neighbourhood, is within the spread of the values averaged (their standard
        # deviation).
        x, y, reach = 0.03, 0.01, 2 * 1.5 * 0.005
        box = "%g,%g,%g,%g" % (x - reach, x + reach, y - reach, y + reach)
        probe = rows(mixsph("extract", "probe", self.rundir, "--points", "%g,%g" % (x, y),
                            "--field", "pressure_excess").stdout)
        boxed = rows(mixsph("extract", "pressure", self.rundir, "--box", box).stdout)
        frames = sorted(os.listdir(os.path.join(self.rundir, "frames")))
        self.assertEqual(len(probe), len(frames))
        for p, b, name in zip(probe[1:], boxed[1:], frames[1:]):
            with h5py.File(os.path.join(self.rundir, "frames", name), "r") as f:
                pos, u = f["water/position"][...], f["water/pressure_excess"][...]
            inside = (np.abs(pos[:, 0] - x) < reach) & (np.abs(pos[:, 1] - y) < reach)
            value, mean = float(p["pressure_excess"]), float(b["mean"])
            self.assertGreaterEqual(value, float(b["min"]))
            self.assertLessEqual(value, float(b["max"]))
            self.assertLess(abs(value - mean), float(np.std(u[inside])), (name, value, mean))
            # the sensor reads suction, as the box does: a real number to agree on
            self.assertLess(value, 0)
            self.assertLess(mean, 0)


class CampaignExtract(unittest.TestCase):
    """A two-case dry aspect-ratio campaign run by the queue, summarised per case."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.manifest = os.path.join(cls.tmp.name, "fig10_dry.yaml")
        with open(cls.manifest, "w") as f:
            f.write("campaign: fig10_dry\nroot: runs\nbase: %s\n"
                    "defaults:\n  set: {resolution.dx: 0.005, numerics.dt: 1.0e-5, time.end: 0.3, output.every: 0.05}\n"
                    "sweep:\n  column.height: [0.03, 0.06]\n" % DRY)
        r = subprocess.run([BIN, "jobs", "run", cls.manifest, "--workers", "2", "--oversubscribe"],
                           capture_output=True, text=True, timeout=600)
        assert r.returncode == 0, r.stderr

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_one_row_per_case_with_its_parameters(self):
        r = mixsph("extract", "runout", "--campaign", self.manifest)
        self.assertEqual(r.returncode, 0, r.stderr)
        table = rows(r.stdout)
        self.assertEqual([t["case"] for t in table], ["height_0.03", "height_0.06"])
        self.assertEqual([t["column.height"] for t in table], ["0.03", "0.06"])
        self.assertEqual([t["state"] for t in table], ["done", "done"])
        for t, aspect in zip(table, (0.5, 1.0)):
            self.assertAlmostEqual(float(t["aspect_ratio"]), aspect, places=12)
            self.assertAlmostEqual(float(t["time"]), 0.3, places=9)
            # the column has spread: its front is past L_i, its top below H_i + dx
            self.assertGreater(float(t["front"]), LI + DX)
            self.assertLess(float(t["height"]), aspect * LI + DX)
            each = json.loads(mixsph("extract", "runout", os.path.join(self.tmp.name, "runs",
                                     [d for d in os.listdir(os.path.join(self.tmp.name, "runs"))
                                      if d.startswith(t["case"] + "-")][0], "run"), "--json").stdout)
            self.assertAlmostEqual(each["slope"], float(t["slope"]), places=5)
        # the taller column runs further (the trend of the paper's Fig. 10)
        self.assertGreater(float(table[1]["runout"]), float(table[0]["runout"]))

    def test_series_and_probe_over_every_case(self):
        # each case's rows after its name, id, state and parameters; the same numbers as
        # the extraction of that case's run alone
        runs = os.path.join(self.tmp.name, "runs")
        for what, extra in (("series", []), ("probe", ["--points", "0.02,0.01;0.1,0.005", "--field", "velocity"])):
            r = mixsph("extract", what, "--campaign", self.manifest, *extra)
            self.assertEqual(r.returncode, 0, r.stderr)
            table = rows(r.stdout)
            self.assertEqual(list(table[0])[:4], ["case", "id", "state", "column.height"])
            self.assertEqual(list(table[0])[-1], "note")
            for case in ("height_0.03", "height_0.06"):
                mine = [dict((k, v) for k, v in t.items() if k not in ("case", "id", "state", "column.height", "note"))
                        for t in table if t["case"] == case]
                run = os.path.join(runs, [d for d in os.listdir(runs) if d.startswith(case + "-")][0], "run")
                self.assertEqual(mine, rows(mixsph("extract", what, run, *extra).stdout), (what, case))
                self.assertEqual({t["note"] for t in table if t["case"] == case}, {""})
        # pressure needs water: a dry case gives a row with the reason
        r = mixsph("extract", "pressure", "--campaign", self.manifest)
        self.assertEqual(r.returncode, 0, r.stderr)
        table = rows(r.stdout)
        self.assertEqual(len(table), 2)
        for t in table:
            self.assertIn("no water pressure in the frame", t["note"])
        # one run directory and a manifest at once, or an extraction with no campaign form
        self.assertEqual(mixsph("extract", "series", runs, "--campaign", self.manifest).returncode, 2)
        r = mixsph("extract", "consolidation", "--campaign", self.manifest)
        self.assertEqual(r.returncode, 2)
        self.assertIn("only to runout, series, pressure and probe", r.stderr)

    def moved_root(self):
        """A copy of the campaign's runs elsewhere, as `jobs run --root` would place them."""
        moved = os.path.join(self.tmp.name, "scratch")
        if not os.path.exists(moved):
            shutil.copytree(os.path.join(self.tmp.name, "runs"), moved)
        return moved

    def test_a_campaign_run_under_another_root_is_found_with_root(self):
        # jobs run --root puts the runs elsewhere (a cluster's scratch); extract must follow
        moved = self.moved_root()
        here = mixsph("extract", "runout", "--campaign", self.manifest)
        there = mixsph("extract", "runout", "--campaign", self.manifest, "--root", moved)
        self.assertEqual(there.returncode, 0, there.stderr)
        self.assertEqual(rows(there.stdout), rows(here.stdout))
        empty = mixsph("extract", "runout", "--campaign", self.manifest, "--root",
                       os.path.join(self.tmp.name, "nowhere"))
        self.assertEqual(empty.returncode, 0, empty.stderr)
        self.assertTrue(all(t["front"] == "" and t["note"] for t in rows(empty.stdout)))

    def test_campaign_figures(self):
        env = {**os.environ, "MIXSPH_BIN": BIN}
        fig10 = os.path.join(self.tmp.name, "fig10.png")
        r = subprocess.run(["/usr/bin/python3", os.path.join(SRC, "tools", "plot_fig10.py"), "--campaign", "dry",
                            self.manifest, "--out", fig10], capture_output=True, text=True, env=env)
        self.assertEqual(r.returncode, 0, r.stderr)
        valid_png(self, fig10, 660, 480)
        fig7 = os.path.join(self.tmp.name, "fig7.png")
        r = subprocess.run(["/usr/bin/python3", os.path.join(SRC, "tools", "plot_profiles.py"), "--campaign",
                            self.manifest, "--times", "0.3", "--out", fig7], capture_output=True, text=True, env=env)
        self.assertEqual(r.returncode, 0, r.stderr)
        valid_png(self, fig7, 960, 420)
        # the same campaign run under another root (jobs run --root) is drawn with --root
        moved = self.moved_root()
        for script, extra in (("plot_fig10.py", ["--campaign", "dry", self.manifest]),
                              ("plot_profiles.py", ["--campaign", self.manifest])):
            out = os.path.join(self.tmp.name, "moved_" + script + ".png")
            r = subprocess.run(["/usr/bin/python3", os.path.join(SRC, "tools", script), *extra,
                                "--root", moved, "--out", out], capture_output=True, text=True, env=env)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertTrue(os.path.getsize(out) > 0)
        r = subprocess.run(["/usr/bin/python3", os.path.join(SRC, "tools", "plot_profiles.py"), "--campaign",
                            self.manifest, "--root", os.path.join(self.tmp.name, "nowhere"), "--out",
                            os.path.join(self.tmp.name, "none.png")], capture_output=True, text=True, env=env)
        self.assertEqual(r.returncode, 2, r.stderr)
        # a campaign with no deposit yet is refused, not drawn as an empty figure
        r = subprocess.run(["/usr/bin/python3", os.path.join(SRC, "tools", "plot_fig10.py"), "--campaign", "dry",
                            self.manifest, "--root", os.path.join(self.tmp.name, "nowhere"), "--out",
                            os.path.join(self.tmp.name, "none10.png")], capture_output=True, text=True, env=env)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("has a deposit to plot yet", r.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.tmp.name, "none10.png")))

    def test_bad_campaign_exits_2(self):
        bad = os.path.join(self.tmp.name, "bad.yaml")
        with open(bad, "w") as f:
            f.write("campaign: x\nbase: nowhere.yaml\n")
        r = mixsph("extract", "runout", "--campaign", bad)
        self.assertEqual(r.returncode, 2)
        self.assertIn(bad + ":2:7: base: no such config", r.stderr)
        self.assertEqual(mixsph("extract", "profile", "--campaign", self.manifest).returncode, 2)


if __name__ == "__main__":
    unittest.main()
