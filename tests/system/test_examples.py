"""The worked examples of docs/examples/ run as a user runs them, so that they cannot
rot: each ends with its figure, and the numbers it prints are the package's."""
import os
import re
import subprocess
import sys
import tempfile
import unittest

from support import BIN, SRC

sys.path.insert(0, os.path.join(SRC, "python"))
import mixsph  # noqa: E402


class LooseCollapse(unittest.TestCase):
    def test_it_runs_draws_and_prints_the_packages_numbers(self):
        with tempfile.TemporaryDirectory() as tmp:
            out, figure = os.path.join(tmp, "run"), os.path.join(tmp, "example.pdf")
            # the quick loose case, coarser and shorter (0.15 s at dx = 5 mm: seconds)
            r = subprocess.run(["/usr/bin/python3", os.path.join(SRC, "docs", "examples", "loose_collapse.py"),
                                "--out", out, "--figure", figure, "--dx", "0.005", "--end", "0.15",
                                "--threads", "1"], capture_output=True, text=True, timeout=600,
                               cwd=tmp, env=dict(os.environ, MIXSPH_BIN=BIN))
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(figure, "rb") as f:
                self.assertEqual(f.read(5), b"%PDF-")
            run = mixsph.Run(out)
            self.assertEqual(run.config["name"], "submerged_loose_quick")
            self.assertEqual(run.config["resolution"]["dx"], 0.005)
            self.assertAlmostEqual(run.times[-1], 0.15, places=9)
            got = re.search(r"runout \(L_f - L_i\)/L_i = (\S+)", r.stdout)
            self.assertIsNotNone(got, r.stdout)
            self.assertEqual(got.group(1), "%.3f" % run.runout().runout)
            self.assertIn("figure: " + figure, r.stdout)


if __name__ == "__main__":
    unittest.main()
