"""tools/compare_surface.py, a run's deposit surface against a measured one, on a small
real run: the surface it reads is `extract profile`'s, its numbers follow from the two
curves, and bad input is exit 2."""
import json
import os
import subprocess
import tempfile
import unittest

import numpy as np

from support import BIN, SRC, spit

BUI = os.path.join(SRC, "configs", "bui2008_aluminium.yaml")
MEASURED = os.path.join(SRC, "tests", "data", "bui2008_experimental_surface.csv")
SCRIPT = os.path.join(SRC, "tools", "compare_surface.py")
DX = 0.01


def compare(*args):
    return subprocess.run(["/usr/bin/python3", SCRIPT, *args], capture_output=True, text=True,
                          timeout=300, env=dict(os.environ, MIXSPH_BIN=BIN))


class CompareSurface(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.run_dir = os.path.join(cls.tmp.name, "bui")
        # the Bui column at 1 cm, frames at 0 and 0.01 s: a column, before it has moved
        r = subprocess.run([BIN, "run", BUI, "--out", cls.run_dir, "--threads", "1",
                            "--set", "resolution.dx=%g" % DX, "--set", "numerics.dt=1e-4",
                            "--set", "time.end=0.01", "--set", "output.every=0.01"],
                           capture_output=True, text=True, timeout=300)
        assert r.returncode == 0, r.stderr

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def measure(self, surface, *extra):
        r = compare(self.run_dir, surface, "--json", "--time", "0", *extra)
        self.assertEqual(r.returncode, 0, r.stderr)
        return json.loads(r.stdout)

    def test_the_initial_column_against_itself_and_against_the_experiment(self):
        # the column at t = 0 drawn as a measured surface: no misfit, the same fronts
        column = os.path.join(self.tmp.name, "column.csv")
        spit(column, "x,h\n0.0,0.1\n0.195,0.1\n0.205,0.0\n0.6,0.0\n")
        got = self.measure(column)
        self.assertAlmostEqual(got["wall_height"], 0.1, delta=DX / 2)
        self.assertAlmostEqual(got["fronts"]["0.002"], got["measured_fronts"]["0.002"], delta=DX)
        self.assertLess(got["rms_misfit"], DX / 2)
        # the experiment's numbers come from its file alone: the height at the wall is its
        # first row, and the 2 mm front lies between its last two rows
        exp = self.measure(MEASURED)
        self.assertAlmostEqual(exp["measured_wall_height"], 0.099231753, places=9)
        self.assertTrue(0.422094348 < exp["measured_fronts"]["0.002"] < 0.442348498)
        # a surface 1 cm below the column everywhere: the misfit is that centimetre
        lower = os.path.join(self.tmp.name, "lower.csv")
        spit(lower, "x,h\n0.0,0.09\n0.19,0.09\n")
        self.assertAlmostEqual(self.measure(lower)["rms_misfit"], 0.01, delta=DX / 10)

    def test_bad_surfaces_exit_2(self):
        for name, text in [("decreasing.csv", "x,h\n0.2,0.1\n0.1,0.05\n"),
                           ("words.csv", "x,h\n0.1,high\n0.2,low\n"),
                           ("one_row.csv", "x,h\n0.1,0.1\n"),
                           ("nan.csv", "x,h\n0.1,nan\n0.2,0.1\n")]:
            path = os.path.join(self.tmp.name, name)
            spit(path, text)
            r = compare(self.run_dir, path)
            self.assertEqual(r.returncode, 2, name + ": " + r.stderr)
            self.assertIn(name, r.stderr)
        r = compare(self.run_dir, os.path.join(self.tmp.name, "missing.csv"))
        self.assertEqual(r.returncode, 2, r.stderr)
        r = compare(os.path.join(self.tmp.name, "no_run"), MEASURED)
        self.assertEqual(r.returncode, 2, r.stderr)


class BuiDeposit(unittest.TestCase):
    """The shipped Bui et al. (2008) case at 4 mm (1250 particles, 1 s) against the
    experiment's final surface: what this coarse resolution already holds of the full
    validation at 2 and 1 mm (docs/validation.md)."""

    def test_the_deposit_matches_the_experiment_at_four_millimetres(self):
        with tempfile.TemporaryDirectory() as tmp:
            run_dir = os.path.join(tmp, "bui")
            r = subprocess.run([BIN, "run", BUI, "--out", run_dir, "--threads", "2",
                                "--set", "resolution.dx=0.004", "--set", "numerics.dt=8e-5",
                                "--set", "output.every=0.5", "--set", "checkpoint.every=1"],
                               capture_output=True, text=True, timeout=600)
            self.assertEqual(r.returncode, 0, r.stderr)
            r = compare(run_dir, MEASURED, "--json", "--depths", "0.008")
            self.assertEqual(r.returncode, 0, r.stderr)
            got = json.loads(r.stdout)
        # the height at the wall within 3% (the full validation's bound; measured +0.6%)
        self.assertAlmostEqual(got["wall_height"] / got["measured_wall_height"], 1.0, delta=0.03)
        # where the deposit is 8 mm (two particles) deep, within 5% of the experiment's
        # 0.382 m (the full validation's bound; measured -0.2%)
        front, measured = got["fronts"]["0.008"], got["measured_fronts"]["0.008"]
        self.assertAlmostEqual(front / measured, 1.0, delta=0.05)
        # the surface within 2.5 mm RMS over the experiment's span (the full validation's
        # bound, which this spacing meets: measured 2.15 mm)
        self.assertLess(got["rms_misfit"], 0.0025)


if __name__ == "__main__":
    unittest.main()
