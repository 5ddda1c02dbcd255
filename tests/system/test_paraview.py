"""ParaView (Debian's, headless: pvbatch) opens a two-phase run's frames.xdmf with the
water, the soil and the walls and every field, and its SPH interpolation filter gives
what `mixsph extract probe` gives (docs/outputs.md, "In ParaView"). Skipped where
ParaView is not installed: `apt-get install paraview python3-paraview`."""
import csv
import io
import json
import os
import shutil
import subprocess
import tempfile
import unittest

import h5py

from support import BIN, SRC

PVBATCH = shutil.which("pvbatch")
SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "paraview_frames.py")
H = 1.5 * 0.005
LINE = "0.01,0.002,0.01,0.07,8"  # up through the column into the water above it


@unittest.skipIf(PVBATCH is None, "ParaView's pvbatch is not installed (apt-get install paraview "
                                  "python3-paraview, about 440 MB): the ParaView check is skipped")
class ParaView(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = os.path.join(cls.tmp.name, "dense")
        r = subprocess.run([BIN, "run", os.path.join(SRC, "configs", "submerged_dense.yaml"), "--out", cls.dir,
                            "--set", "resolution.dx=0.005", "--set", "numerics.dt=1e-5", "--set", "time.end=0.04",
                            "--set", "output.every=0.02", "--threads", "1"],
                           capture_output=True, text=True, timeout=600)
        assert r.returncode == 0, r.stderr
        r = subprocess.run([PVBATCH, SCRIPT, os.path.join(cls.dir, "frames.xdmf"), "0.04", LINE, repr(H),
                            "pressure_excess"], capture_output=True, text=True, timeout=600)
        assert r.returncode == 0, r.stdout + r.stderr
        line = [x for x in r.stdout.splitlines() if x.startswith("RESULT ")]
        assert line, r.stdout + r.stderr
        cls.seen = json.loads(line[0][len("RESULT "):])

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_both_readers_show_every_phase_with_every_field_and_the_walls(self):
        frame = os.path.join(self.dir, "frames", "frame_000002.h5")
        want = []
        with h5py.File(frame, "r") as f, h5py.File(os.path.join(self.dir, "walls.h5"), "r") as w:
            for group in (f["water"], f["soil"], w["walls"]):
                want.append((group["id"].shape[0], {k: (group[k].shape + (1,))[1] for k in group if k != "position"}))
        for reader in ("Xdmf3ReaderS", "XDMFReader"):
            seen = self.seen[reader]
            self.assertEqual(seen["times"], [0.0, 0.02, 0.04], reader)
            self.assertEqual(len(seen["blocks"]), 3, reader)
            for block, (count, arrays) in zip(seen["blocks"], want):
                self.assertEqual(block["points"], count, reader)
                self.assertEqual(set(block["arrays"]), set(arrays), reader)
                for name, comps in arrays.items():
                    # the older reader pads 2-vectors to 3 components
                    self.assertIn(block["arrays"][name], (comps, 3) if comps == 2 else (comps,), (reader, name))

    def test_its_sph_interpolation_is_extract_probe(self):
        # the same kernel, h, volumes m / (density volume_fraction) and Shepard sum:
        # ParaView holds point coordinates in single precision (a relative 6e-8 of 0.07 m,
        # which moves a weight by a relative 1e-6 of h = 7.5 mm), and extract prints six
        # digits: they agree to 1e-5 of the field's scale and of the kernel sum
        r = subprocess.run([BIN, "extract", "probe", self.dir, "--line", LINE, "--field", "pressure_excess",
                            "--time", "0.04"], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        probe = list(csv.DictReader(io.StringIO(r.stdout)))
        sph = self.seen["sph_line"]
        self.assertEqual(len(sph), len(probe))
        scale = max(abs(float(p["pressure_excess"])) for p in probe)
        self.assertGreater(scale, 1.0)  # the collapse has begun: a pressure field to compare
        for s, p in zip(sph, probe):
            self.assertAlmostEqual(s["x"], float(p["x"]), places=6)
            self.assertAlmostEqual(s["y"], float(p["y"]), places=6)
            self.assertLess(abs(s["shepard"] - float(p["kernel_sum"])), 1e-5, (s, p))
            self.assertLess(abs(s["sum"] / s["shepard"] - float(p["pressure_excess"])), 1e-5 * scale, (s, p))


if __name__ == "__main__":
    unittest.main()
