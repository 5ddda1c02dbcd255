"""The Python package `mixsph` (python/mixsph, docs/python.md) on a small real run: its
profile, runout, pore pressure, series and consolidation against `mixsph extract` on the
same frames; reading a run that is still being written; the frame schema's checks; the
figure scripts' formats; a campaign's cases selected by parameter."""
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
import numpy as np

from support import BIN, SRC

sys.path.insert(0, os.path.join(SRC, "python"))
import mixsph  # noqa: E402

LOOSE = os.path.join(SRC, "configs", "submerged_loose.yaml")
SMALL = ["--set", "resolution.dx=0.005", "--set", "numerics.dt=1e-5", "--set", "time.end=0.15",
         "--set", "output.every=0.05", "--threads", "1"]
TIMES = [0.0, 0.05, 0.1, 0.15]


def same_times(test, got, want):
    """Frame times are k times the output interval, in double: equal to round-off."""
    test.assertEqual(len(got), len(want), (list(got), want))
    for a, b in zip(got, want):
        test.assertAlmostEqual(a, b, places=12)


def mixsph_cli(*args):
    r = subprocess.run([BIN, *args], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, (args, r.stderr)
    return r.stdout


def rows(text):
    return list(csv.DictReader(io.StringIO(text)))


def agree(test, mine, printed, scale=0.0, what=""):
    """`mixsph extract` prints six significant digits (%.6g): its number is the double
    rounded to within 5e-6 of itself. The package's own arithmetic differs from the C++
    only in the order of its sums (a few ulp of the largest term), which `scale` bounds."""
    if printed in ("", "nan"):
        test.assertTrue(np.isnan(mine), what)
        return
    want = float(printed)
    test.assertLessEqual(abs(mine - want), 5e-6 * abs(want) + 1e-12 * scale, "%s: %r against %s" % (what, mine, printed))


class AgainstExtract(unittest.TestCase):
    """One loose column collapse (dx = 5 mm, 0.15 s, four frames), read by both."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = os.path.join(cls.tmp.name, "loose")
        mixsph_cli("run", LOOSE, "--out", cls.dir, *SMALL)
        cls.loose = mixsph.Run(cls.dir)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_the_run_as_read(self):
        run = self.loose
        same_times(self, run.times, TIMES)
        self.assertEqual(run.config["case"], "column_collapse")
        self.assertEqual(run.config["numerics"]["dt"], 1e-5)  # written "1e-05": a number, not text
        self.assertEqual(run.status["state"], "finished")
        same_times(self, run.series["time"], TIMES)
        f = run.frame(0.1)
        self.assertEqual((f.time, f.step, f.schema_version), (0.1, 10000, 1))
        soil = f["soil"]
        self.assertEqual(soil["position"].shape, (soil.count, 2))
        self.assertEqual(soil["stress"].shape, (soil.count, 4))
        self.assertEqual(f["water"].units["pressure"], "Pa")
        self.assertEqual(soil.units["velocity"], "m/s")
        same_times(self, [g.time for g in run.frames()], TIMES)
        self.assertAlmostEqual(run.frame().time, 0.15, places=12)  # no time: the last frame
        with self.assertRaisesRegex(mixsph.RunError, "outside the run's frames"):
            run.frame(1.0)

    def test_the_readme_example(self):
        # README's one step (PYTHONPATH=$PWD/python at the clone's top) and its example,
        # on this run: it prints the runout the package computes
        with open(os.path.join(SRC, "README.md")) as f:
            readme = f.read()
        self.assertIn("export PYTHONPATH=$PWD/python\n", readme)
        example = readme.split("```python\n", 1)[1].split("```", 1)[0]
        self.assertIn('"runs/submerged_loose_quick"', example)
        r = subprocess.run(["/usr/bin/python3", "-c", example.replace("runs/submerged_loose_quick", self.dir)],
                           capture_output=True, text=True, cwd=self.tmp.name,
                           env={**os.environ, "PYTHONPATH": os.path.join(SRC, "python")})
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("runout (L_f - L_i)/L_i = %.3f" % self.loose.runout().runout, r.stdout)

    def test_profile(self):
        for t in TIMES:
            got = self.loose.profile(t)
            printed = rows(mixsph_cli("extract", "profile", self.dir, "--time", repr(t)))
            self.assertEqual(len(got["x"]), len(printed))
            for x, h, p in zip(got["x"], got["height"], printed):
                agree(self, x, p["x"], what="x at t = %g" % t)
                agree(self, h, p["height"], scale=0.05, what="h(%g) at t = %g" % (x, t))

    def test_runout_and_its_front_height(self):
        for t in TIMES:
            for extra, share in (([], None), (["--front-height", "0.5"], 0.5)):
                printed = json.loads(mixsph_cli("extract", "runout", self.dir, "--time", repr(t), "--json", *extra))
                got = self.loose.runout(t, share).asdict()
                for key, value in printed.items():
                    if isinstance(value, bool):
                        self.assertEqual(got[key], value, (t, key))
                    else:
                        agree(self, got[key], repr(value), scale=0.05, what="%s at t = %g %s" % (key, t, extra))
        # the deposit moved in this run, so the comparison above covers a runout
        self.assertGreater(self.loose.runout().runout, 0.0)
        with self.assertRaises(mixsph.ExtractError):
            self.loose.runout(front_height=2.0)  # as --front-height 2: not a share of H_i

    def test_pore_pressure_in_a_box_and_relative_to_free_water(self):
        core, free = "0,0.04,0,0.02", "0.2,0.28,0,0.02"
        printed = rows(mixsph_cli("extract", "pressure", self.dir, "--box", core, "--relative-to", free))
        got = self.loose.pressure(core, (0.2, 0.28, 0.0, 0.02))
        self.assertEqual(len(printed), len(TIMES))
        for k, p in enumerate(printed):
            scale = float(np.abs(self.loose.frame(TIMES[k])["water"]["pressure_excess"]).max())
            for key, value in p.items():
                agree(self, got[key][k], value, scale=scale, what="%s at frame %d" % (key, k))
        self.assertGreater(got["relative"][-1] ** 2, 1.0)  # the loose core is in deficit: a real number
        # the default box is the initial column, and one frame at a time
        first = rows(mixsph_cli("extract", "pressure", self.dir, "--time", "0"))[0]
        got = self.loose.pressure(t=0)
        for key, value in first.items():
            agree(self, got[key][0], value, scale=1.0, what=key)
        with self.assertRaisesRegex(mixsph.ExtractError, "x0 < x1"):
            self.loose.pressure("0.1,0,0,1")

    def test_series(self):
        printed = rows(mixsph_cli("extract", "series", self.dir))
        got = self.loose.frame_series()
        for k, p in enumerate(printed):
            for key, value in p.items():
                agree(self, got[key][k], value, scale=float(got["max_excess_pore_pressure"][k]), what=key)

    def test_what_a_frame_says_of_its_run_and_the_walls(self):
        f = self.loose.frame(0.05)
        with open(os.path.join(self.dir, "config.yaml")) as c:
            self.assertEqual(f.config_yaml, c.read())
        self.assertEqual(f.config, self.loose.config)
        self.assertEqual(f.config_sha256, self.loose.status["config_sha256"])
        self.assertEqual("%s+%s" % (f.version, f.git_revision), self.loose.status["version"])
        self.assertEqual((f.dx, f.h, f.dimension, f.time_units), (0.005, 0.0075, 2, "s"))
        for phase in ("water", "soil"):
            self.assertEqual(f[phase].smoothing_length, 0.0075)
            self.assertEqual(f[phase].units["mass"], "kg/m")
        self.assertTrue(np.all(f["soil"]["density"] == 2700.0))  # the grains', as configured
        self.assertEqual(self.loose.config["soil"]["density"], 2700.0)
        # each particle's volume m / (density volume_fraction) starts as its lattice cell
        for phase in ("water", "soil"):
            self.assertTrue(np.allclose(self.loose.frame(0)[phase].volume(), 0.005 ** 2, rtol=1e-12, atol=0))
        walls = self.loose.walls
        self.assertEqual(walls["position"].shape, (walls.count, 2))
        self.assertEqual(walls.units["normal"], "1")
        # the floor's top row lies half a spacing below y = 0, three rows (2h/dx) deep
        self.assertAlmostEqual(float(walls["position"][:, 1].max()), self.loose.config["tank"]["height"] - 0.0025,
                               places=12)
        self.assertAlmostEqual(float(walls["position"][:, 1].min()), -0.0125, places=12)

    def test_a_frame_from_before_its_attributes_reads_in_both(self):
        # a frame of an earlier mixsph: no provenance, no smoothing length, no mass, no
        # soil density. The package and extract read it, and the probe takes each
        # particle's volume as dx^2, which it is at t = 0
        old = os.path.join(self.tmp.name, "old")
        shutil.copytree(self.dir, old)
        for name in sorted(os.listdir(os.path.join(old, "frames"))):
            with h5py.File(os.path.join(old, "frames", name), "r+") as f:
                for key in ("version", "git_revision", "config_yaml", "config_sha256", "dx", "h", "dimension",
                            "time_units", "length_units"):
                    del f.attrs[key]
                for phase in ("water", "soil"):
                    del f[phase].attrs["smoothing_length"]
                    del f[phase]["mass"]
                del f["soil"]["density"]
        os.remove(os.path.join(old, "walls.h5"))
        run = mixsph.Run(old)
        f = run.frame(0)
        self.assertEqual((f.version, f.config, f.h, f["water"].smoothing_length, run.walls), (None, None, None, None, None))
        self.assertNotIn("mass", f["water"])
        points = "0.03,0.01;0.2,0.03"
        for t in (0, 0.15):
            new, was = (rows(mixsph_cli("extract", "probe", d, "--points", points, "--field", "pressure",
                                        "--time", repr(t))) for d in (self.dir, old))
            mine = run.probe("pressure", points=points, t=t)
            for k, (a, b) in enumerate(zip(new, was)):
                agree(self, mine["pressure"][k], b["pressure"], scale=1000, what="old frame at %g" % t)
                if t == 0:  # V = dx^2 exactly there, so the same numbers
                    self.assertEqual(a, b)
        self.assertIn("written by mixsph", mixsph_cli("inspect", self.loose.frame_files[0]))
        self.assertNotIn("written by mixsph", mixsph_cli("inspect", run.frame_files[0]))

    def test_probe_against_extract_probe(self):
        for field, where in (("pressure_excess", ["--points", "0.03,0.01;0.03,0.03;0.2,0.01;0.2,0.2"]),
                             ("soil/velocity", ["--line", "0,0.005,0.12,0.005,7"]),
                             ("stress", ["--points", "0.01,0.01"])):
            printed = rows(mixsph_cli("extract", "probe", self.dir, "--field", field, *where))
            kw = {"points": where[1]} if where[0] == "--points" else {"line": where[1]}
            got = self.loose.probe(field, **kw)
            self.assertEqual(len(printed), len(got["time"]))
            self.assertEqual(list(printed[0]), list(got))
            for key in got:
                values = np.asarray(got[key], dtype=np.float64)
                scale = float(np.nanmax(np.abs(values))) if np.isfinite(values).any() else 0.0
                for k, p in enumerate(printed):
                    agree(self, float(got[key][k]), p[key], scale=scale, what="%s %s row %d" % (field, key, k))
        one = self.loose.probe("pressure_excess", points=[(0.03, 0.01)], t=0.1)
        self.assertEqual(list(one["time"]), [0.1])
        with self.assertRaisesRegex(mixsph.ExtractError, "say which"):
            self.loose.probe("velocity", points=[(0, 0)])
        with self.assertRaisesRegex(mixsph.ExtractError, "whole number"):
            self.loose.probe("pressure", line=(0, 0, 1, 1, 1))

    def test_a_running_run_is_read_as_far_as_it_is_written(self):
        # a frame being written is frames/NAME.tmp until it is whole; series.csv's row
        # being written has no newline yet; a resume removes frames its checkpoint had
        # not seen. None of them is read, and none is an error.
        live = os.path.join(self.tmp.name, "live")
        shutil.copytree(self.dir, live)
        with open(os.path.join(live, "frames", "frame_000004.h5.tmp"), "wb") as f:
            f.write(b"\x89HDF\r\n\x1a\n half a frame")
        with open(os.path.join(live, "series.csv"), "a") as f:
            f.write("0.2,20000,0.0041")
        run = mixsph.Run(live)
        same_times(self, run.times, TIMES)
        same_times(self, run.series["time"], TIMES)
        frames = run.frames()
        self.assertEqual(next(frames).time, 0.0)
        os.remove(os.path.join(live, "frames", "frame_000003.h5"))
        same_times(self, [f.time for f in frames], TIMES[1:3])
        same_times(self, run.times, TIMES[:3])

    def test_the_frame_schema_is_checked_as_mixsph_checks_it(self):
        path = os.path.join(self.tmp.name, "frame.h5")
        for change, message in ((None, None), ("no_version", None), ("version_2", "schema_version 2"),
                                ("twice", "appears more than once"), ("nan_time", "not a finite time")):
            shutil.copy(self.loose.frame_files[-1], path)
            with h5py.File(path, "r+") as f:
                if change == "no_version":  # a frame from before the attribute
                    del f.attrs["schema_version"]
                elif change == "version_2":
                    f.attrs["schema_version"] = np.int64(2)
                elif change == "twice":
                    ids = f["soil/id"][...]
                    ids[1] = ids[0]
                    f["soil/id"][...] = ids
                elif change == "nan_time":
                    f.attrs["time"] = np.nan
            if message is None:
                self.assertEqual(mixsph.read_frame(path).schema_version, 0 if change else 1)
            else:
                with self.assertRaisesRegex(mixsph.FrameError, message):
                    mixsph.read_frame(path)

    def test_a_soil_position_outside_the_tank_is_refused_naming_its_row(self):
        bad = os.path.join(self.tmp.name, "bad")
        shutil.copytree(self.dir, bad)
        with h5py.File(os.path.join(bad, "frames", "frame_000003.h5"), "r+") as f:
            pos = f["soil/position"][...]
            pos[7, 1] = 1e10
            f["soil/position"][...] = pos
        with self.assertRaisesRegex(mixsph.ExtractError, "frame_000003.h5: /soil/position row 7"):
            mixsph.Run(bad).runout()

    def test_not_a_run(self):
        with self.assertRaisesRegex(mixsph.RunError, "no such directory"):
            mixsph.Run(os.path.join(self.tmp.name, "nowhere"))
        with self.assertRaisesRegex(mixsph.RunError, "not a run directory"):
            mixsph.Run(self.tmp.name)

    def test_figures_in_the_format_their_name_asks_for(self):
        script = os.path.join(SRC, "tools", "plot_profiles.py")
        # no binary needed for a run's figure: the package reads the frames
        env = {**os.environ, "MIXSPH_BIN": os.path.join(self.tmp.name, "no_mixsph")}
        magic = {"pdf": b"%PDF-", "svg": b"<?xml", "png": b"\x89PNG\r\n\x1a\n"}
        for ext in ("pdf", "svg", "png"):
            out = os.path.join(self.tmp.name, "profiles." + ext)
            r = subprocess.run(["/usr/bin/python3", script, self.dir, "--times", "0,0.15", "--out", out],
                               capture_output=True, text=True, env=env)
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(out, "rb") as f:
                head = f.read(4096)
            self.assertTrue(head.startswith(magic[ext]), (ext, head[:16]))
            if ext == "svg":
                self.assertIn(b"<svg", head)
        # --dpi: 8 x 3.5 in at 60 dpi, half the default's 120
        out = os.path.join(self.tmp.name, "small.png")
        r = subprocess.run(["/usr/bin/python3", script, self.dir, "--out", out, "--dpi", "60"],
                           capture_output=True, text=True, env=env)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(out, "rb") as f:
            png = f.read(24)
        self.assertEqual((int.from_bytes(png[16:20], "big"), int.from_bytes(png[20:24], "big")), (480, 210))
        # the field picture that `mixsph extract field` draws, as a PDF
        pdf = os.path.join(self.tmp.name, "field.pdf")
        mixsph_cli("extract", "field", self.dir, "--field", "pressure_excess", "--png", pdf)
        with open(pdf, "rb") as f:
            self.assertEqual(f.read(5), b"%PDF-")
        # a format matplotlib cannot write is refused before anything is drawn
        bad = os.path.join(self.tmp.name, "profiles.bmp")
        r = subprocess.run(["/usr/bin/python3", script, self.dir, "--out", bad], capture_output=True,
                           text=True, env=env)
        self.assertEqual(r.returncode, 2)
        self.assertIn("no figure format .bmp", r.stderr)
        self.assertFalse(os.path.exists(bad))


class Consolidation(unittest.TestCase):
    def test_against_extract_consolidation(self):
        with tempfile.TemporaryDirectory() as tmp:
            run = os.path.join(tmp, "terzaghi")
            mixsph_cli("run", os.path.join(SRC, "configs", "consolidation.yaml"), "--out", run,
                       "--set", "time.end=0.02", "--set", "output.every=0.01", "--threads", "1")
            got = mixsph.extract.consolidation(mixsph.Run(run))
            printed = rows(mixsph_cli("extract", "consolidation", run))
            self.assertEqual(len(printed), 3)
            for k, p in enumerate(printed):
                for key, value in p.items():
                    agree(self, got[key][k], value, scale=1.0, what="%s at frame %d" % (key, k))
            self.assertGreater(got["base_excess"][-1], 0.5)  # the load is on: a real comparison


DRY = os.path.join(SRC, "configs", "dry_column.yaml")


class CampaignCases(unittest.TestCase):
    """Two dry columns run by the queue; a third, pending, in a manifest that adds it."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        head = ("campaign: tiny\nroot: runs\nbase: %s\n"
                "defaults:\n  set: {resolution.dx: 0.005, numerics.dt: 1.0e-5, time.end: 0.02, output.every: 0.01}\n"
                % DRY)
        cls.manifest = os.path.join(cls.tmp.name, "tiny.yaml")
        with open(cls.manifest, "w") as f:
            f.write(head + "sweep:\n  column.height: [0.03, 0.06]\n")
        cls.more = os.path.join(cls.tmp.name, "more.yaml")
        with open(cls.more, "w") as f:
            f.write(head + "sweep:\n  column.height: [0.03, 0.06, 0.045]\n")
        mixsph_cli("jobs", "run", cls.manifest, "--workers", "1")

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_cases_their_states_and_a_selection_by_parameter(self):
        c = mixsph.Campaign(self.more, binary=BIN)
        self.assertEqual([k.name for k in c], ["height_0.03", "height_0.06", "height_0.045"])
        self.assertEqual([k.state for k in c], ["done", "done", "pending"])
        self.assertEqual(c.parameters, ["column.height"])
        self.assertEqual([k.name for k in c.select({"column.height": 0.06})], ["height_0.06"])
        self.assertEqual([k.name for k in c.select(height="0.03")], ["height_0.03"])
        self.assertEqual([k.name for k in c.select(height=[0.045, 0.03])], ["height_0.03", "height_0.045"])
        self.assertEqual([k.name for k in c.select(state="pending")], ["height_0.045"])
        self.assertEqual(len(c.select(height=0.5)), 0)
        with self.assertRaisesRegex(mixsph.CampaignError, "no parameter 'conductivity'"):
            c.select(conductivity=5e-5)
        self.assertIsNone(c["height_0.045"].run)
        self.assertEqual(c["height_0.06"].run.config["column"]["height"], 0.06)

    def test_a_table_of_the_runout_across_cases_is_extract_runout_campaign(self):
        printed = rows(mixsph_cli("extract", "runout", "--campaign", self.manifest))
        table = mixsph.Campaign(self.manifest, binary=BIN).table("runout")
        self.assertEqual(list(table["case"]), [p["case"] for p in printed])
        self.assertEqual(list(table["column.height"]), [0.03, 0.06])
        for k, p in enumerate(printed):
            for key in ("time", "front", "height", "slope", "aspect_ratio", "runout"):
                agree(self, table[key][k], p[key], scale=0.06, what="%s of %s" % (key, p["case"]))
            self.assertEqual(table["stopped"][k], p["stopped"] == "true")
        # a case without a run has no numbers, and says why
        pending = mixsph.Campaign(self.more, binary=BIN).table("runout")
        self.assertTrue(np.isnan(pending["front"][2]))
        self.assertIn("no such directory", pending["note"][2])
        steps = mixsph.Campaign(self.manifest, binary=BIN).table(lambda run: run.frame().step)
        self.assertEqual(list(steps["value"]), [2000, 2000])

    def test_a_manifest_the_queue_refuses(self):
        bad = os.path.join(self.tmp.name, "bad.yaml")
        with open(bad, "w") as f:
            f.write("campaign: x\nbase: nowhere.yaml\n")
        with self.assertRaisesRegex(mixsph.CampaignError, "bad.yaml:2:7: base: no such config"):
            mixsph.Campaign(bad, binary=BIN)


if __name__ == "__main__":
    unittest.main()
