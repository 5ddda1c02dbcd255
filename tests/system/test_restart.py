"""Checkpoint/restart as users meet it (issue 5): exact continuation across a stop,
kill -9 at random moments, damaged checkpoints, config drift, STOP file, wall-clock
limit, a full disk, a finished run extended, and a reader fed mutated checkpoints; and
the run directory's creation (issue 38): a kill at any point of it, two runs started at
once, a case too large for the memory, a start that failed."""
import fcntl
import glob
import hashlib
import json
import os
import random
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

from support import BIN, SRC, slurp, spit

DAM = os.path.join(SRC, "configs", "dam_break.yaml")
# 800 water particles, 4000 steps: ~2 s a run
CASE = ["--set", "resolution.dx=0.0028575", "--set", "numerics.dt=4e-5", "--set", "time.end=0.16",
        "--set", "output.every=0.01", "--set", "checkpoint.every=0.02"]


def run(out, *extra, threads=1, **kw):
    return subprocess.run([BIN, "run", DAM, "--out", out, "--threads", str(threads), *CASE, *extra],
                          capture_output=True, text=True, timeout=600, **kw)


def start(out, *extra, threads=1):
    return subprocess.Popen([BIN, "run", DAM, "--out", out, "--threads", str(threads), *CASE, *extra],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)


def wait_for_step(out, min_step, proc):
    """Until the run `proc` in `out` has reached min_step, however long that takes on this
    machine (a hang is the test's timeout's to catch); an error if it ends before."""
    while True:
        try:
            if json.loads(slurp(os.path.join(out, "status.json")))["step"] >= min_step:
                return
        except (OSError, ValueError):
            pass
        if proc.poll() is not None:
            raise AssertionError("the run ended (exit %d) before step %d" % (proc.returncode, min_step))
        time.sleep(0.02)


def stop_midway(out, min_step, *extra, sig=signal.SIGTERM, threads=1):
    """Starts a run, lets it reach min_step, stops it with sig; returns its stderr."""
    p = start(out, *extra, threads=threads)
    wait_for_step(out, min_step, p)
    p.send_signal(sig)
    _, err = p.communicate(timeout=600)
    p.stderr.close()
    assert p.returncode == 3, err
    return err


def files_at_most(limit):
    """A preexec_fn that makes every write past `limit` bytes of a file fail (EFBIG), as
    a full disk does, instead of killing the process with SIGXFSZ."""
    def small_disk():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
    return small_disk


def frames(out):
    d = os.path.join(out, "frames")
    return sorted(f for f in os.listdir(d) if f.startswith("frame_"))


def hdf5_content(path):
    """Every dataset's bytes and every attribute of an HDF5 file but the config's text
    and hash."""
    found = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            for k, v in obj.attrs.items():
                found[name + "@" + k] = np.asarray(v).tobytes()
            if isinstance(obj, h5py.Dataset):
                found[name] = obj[...].tobytes()
        visit("/", f)
        f.visititems(visit)
    for k in ("/@config_yaml", "/@config_sha256"):
        found.pop(k)
    return found


def last_checkpoint(out):
    d = os.path.join(out, "checkpoints")
    return os.path.join(d, sorted(f for f in os.listdir(d) if f.endswith(".h5"))[-1])


def checkpoint_arrays(path):
    with h5py.File(path, "r") as f:
        return {g + "/" + k: f[g][k][...] for g in ("water", "soil", "walls") for k in f[g]}


class Restart(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp()
        cls.ref = {}
        for threads in (1, 2):
            out = os.path.join(cls.tmp, "straight%d" % threads)
            r = run(out, threads=threads)
            assert r.returncode == 0, r.stderr
            cls.ref[threads] = out

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def setUp(self):
        self.out = tempfile.mkdtemp(dir=self.tmp)
        shutil.rmtree(self.out)

    def assertSameRun(self, out, ref, config_changed=False):
        """The same frames, walls, series and last checkpoint, byte for byte; with
        config_changed (a restartable key changed on the resume), the frames and walls
        written since record the new config: every dataset and every other attribute is
        still the same."""
        self.assertEqual(frames(out), frames(ref))
        for f in ["frames/" + f for f in frames(ref)] + ["walls.h5"]:
            if config_changed:
                self.assertEqual(hdf5_content(os.path.join(out, f)), hdf5_content(os.path.join(ref, f)), f)
                continue
            with open(os.path.join(out, f), "rb") as a, open(os.path.join(ref, f), "rb") as b:
                self.assertEqual(a.read(), b.read(), "%s differs" % f)
        self.assertEqual(slurp(os.path.join(out, "series.csv")), slurp(os.path.join(ref, "series.csv")))
        a, b = checkpoint_arrays(last_checkpoint(out)), checkpoint_arrays(last_checkpoint(ref))
        self.assertEqual(sorted(a), sorted(b))
        for k in a:
            self.assertTrue(np.array_equal(a[k], b[k]), k)
            self.assertEqual(a[k].tobytes(), b[k].tobytes(), k)

    def test_straight_runs_on_1_and_2_threads_are_identical(self):
        self.assertSameRun(self.ref[2], self.ref[1])

    def test_stop_by_signal_and_resume_is_bit_identical(self):
        for first, second, sig in ((1, 2, signal.SIGTERM), (2, 1, signal.SIGUSR1), (1, 1, signal.SIGINT),
                                   (2, 2, signal.SIGHUP)):
            out = self.out + "_%d%d" % (first, second)
            # The stop must fall between output frames (step not a multiple of 250), where
            # a resume has to recompute steps it already took. A signal that arrives during
            # a frame write stops on the frame; that is a valid stop but not this test's
            # case, so it is tried again (on a loaded machine one stop in three landed there).
            for attempt in range(5):
                shutil.rmtree(out, ignore_errors=True)
                p = start(out, threads=first)
                wait_for_step(out, random.randint(500, 2500), p)
                time.sleep(random.uniform(0.02, 0.08))  # status is written at frames: land between them
                p.send_signal(sig)
                _, err = p.communicate(timeout=600)
                self.assertEqual(p.returncode, 3, err)
                status = json.loads(slurp(os.path.join(out, "status.json")))
                self.assertEqual(status["state"], "interrupted")
                if status["step"] % 250 != 0:
                    break
            self.assertNotEqual(status["step"] % 250, 0, "no stop fell between output frames in 5 tries")
            r = run(out, threads=second)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("resumed from", r.stderr)
            self.assertEqual(json.loads(slurp(os.path.join(out, "status.json")))["restarts"], 1)
            self.assertSameRun(out, self.ref[1])

    def assertStopResumeMatches(self, args, name, stop_step):
        """A straight run on 1 thread against one stopped by SIGTERM on 2 and resumed on 1."""
        ref, out = self.out + "_%s_ref" % name, self.out + "_" + name
        r = subprocess.run([BIN, "run", args[0], "--out", ref, "--threads", "1", *args[1:]], capture_output=True,
                           text=True, timeout=600)
        self.assertEqual(r.returncode, 0, r.stderr)
        p = subprocess.Popen([BIN, "run", args[0], "--out", out, "--threads", "2", *args[1:]],
                             stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        wait_for_step(out, stop_step, p)
        time.sleep(random.uniform(0.02, 0.1))
        p.send_signal(signal.SIGTERM)
        _, err = p.communicate(timeout=600)
        p.stderr.close()
        self.assertEqual(p.returncode, 3, err)
        r = subprocess.run([BIN, "run", args[0], "--out", out, "--threads", "1", *args[1:]], capture_output=True,
                           text=True, timeout=600)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertSameRun(out, ref)
        return out

    def test_dry_soil_column_stop_and_resume_is_bit_identical(self):
        dry = [os.path.join(SRC, "configs", "dry_column.yaml"), "--set", "resolution.dx=0.003", "--set",
               "numerics.dt=5e-6", "--set", "time.end=0.06", "--set", "output.every=0.01", "--set",
               "checkpoint.every=0.02"]
        out = self.assertStopResumeMatches(dry, "dry", 4000)
        with h5py.File(last_checkpoint(out), "r") as f:
            self.assertGreater(f["soil"]["plastic_strain"][...].max(), 0.0)  # the plastic path was exercised

    def test_submerged_collapse_stop_and_resume_is_bit_identical(self):
        # the coupled step: volume fraction, pore pressure, the split implicit drag (whose
        # cached stiffness a restart recomputes) and the volume-fraction re-initialisation schedule
        wet = [os.path.join(SRC, "configs", "submerged_loose.yaml"), "--set", "resolution.dx=0.005", "--set",
               "numerics.dt=1e-5", "--set", "time.end=0.05", "--set", "output.every=0.01", "--set",
               "checkpoint.every=0.02"]
        out = self.assertStopResumeMatches(wet, "wet", 2500)
        with h5py.File(last_checkpoint(out), "r") as f:
            self.assertLess(f["water"]["volume_fraction"][...].min(), 0.6)  # the mixture is there
            self.assertGreater(np.abs(f["soil"]["velocity"][...]).max(), 0.01)  # and collapsing

    def test_multi_rate_submerged_collapse_stop_and_resume_is_bit_identical(self):
        # multi-rate: 19 soil steps of dt in each water step, the soil's held pore-pressure
        # gradient carried by the checkpoint, which lands on a water step's end
        wet = [os.path.join(SRC, "configs", "submerged_loose.yaml"), "--set", "resolution.dx=0.005", "--set",
               "numerics.dt=1e-5", "--set", "numerics.substeps=auto", "--set", "time.end=0.05", "--set",
               "output.every=0.01", "--set", "checkpoint.every=0.02"]
        out = self.assertStopResumeMatches(wet, "multirate", 130)
        with open(os.path.join(out, "config.yaml")) as f:
            self.assertIn("substeps: 19", f.read())  # auto, resolved and recorded
        with h5py.File(last_checkpoint(out), "r") as f:
            self.assertGreater(np.abs(f["soil"]["velocity"][...]).max(), 0.01)  # collapsing
            self.assertGreater(np.abs(f["soil"]["pore_pressure_gradient"][...]).max(), 1e3)  # held

    def test_multi_rate_platen_consolidation_stop_and_resume_is_bit_identical(self):
        # the platen's sub-steps with the soil's, and the load's rise on the soil's clock
        tz = [os.path.join(SRC, "configs", "consolidation.yaml"), "--set", "numerics.substeps=2",
              "--set", "time.end=0.03", "--set", "output.every=0.005", "--set", "checkpoint.every=0.01"]
        out = self.assertStopResumeMatches(tz, "multirate_platen", 600)
        with h5py.File(last_checkpoint(out), "r") as f:
            self.assertLess(f["platen"]["velocity"][...][:, 1].max(), -1e-4)  # settling

    def test_periodic_seepage_stop_and_resume_is_bit_identical(self):
        # a periodic tank driven by a hydraulic gradient, the water sped up so that
        # particles cross the periodic edge before the stop and after the resume
        seep = [os.path.join(SRC, "configs", "seepage_channel.yaml"), "--set",
                "coupling.conductivity=0.05", "--set", "tank.hydraulic_gradient=1", "--set",
                "time.end=0.03", "--set", "output.every=0.005", "--set", "checkpoint.every=0.01"]
        out = self.assertStopResumeMatches(seep, "seep", 3000)
        with h5py.File(last_checkpoint(out), "r") as f:
            # k i = 0.05 m/s through phi_f = 0.4: 0.125 m/s, 1.5 dx per 0.03 s: wrapped
            self.assertGreater(f["water"]["velocity"][...][:, 0].mean(), 0.05)

    def test_platen_consolidation_stop_and_resume_is_bit_identical(self):
        # the loading platen: a phase of its own, a rigid body whose force is a sum over
        # the soil, stopped while the load still rises
        tz = [os.path.join(SRC, "configs", "consolidation.yaml"), "--set", "time.end=0.03",
              "--set", "output.every=0.005", "--set", "checkpoint.every=0.01"]
        out = self.assertStopResumeMatches(tz, "platen", 1500)
        with h5py.File(last_checkpoint(out), "r") as f:
            self.assertEqual(f["platen"]["position"].shape[0], 60)  # 3 rows of 20
            self.assertLess(f["platen"]["velocity"][...][:, 1].max(), -1e-4)  # settling

    def test_kill_9_at_random_moments_always_resumes_to_the_same_end(self):
        random.seed(12345)
        out = self.out
        # Frequent checkpoints, so that many kills land inside a checkpoint write, and a
        # frame every 50 steps, so that the run's progress can be read. Each kill waits for
        # a random number of frames past the step the previous process reached, so the
        # moments are chosen by progress, not by a timer: the 12 kills take at most
        # 12 x (300 + 100 redone) steps of the 10,000, on a fast machine as on a slow one.
        extra = ["--set", "checkpoint.every_steps=100", "--set", "time.end=0.4",
                 "--set", "output.every=0.002"]
        reference = os.path.join(self.tmp, "straight_long")
        if not os.path.isdir(reference):
            r = run(reference, *extra)
            self.assertEqual(r.returncode, 0, r.stderr)
        kills = 0
        for trial in range(12):
            try:
                reached = json.loads(slurp(os.path.join(out, "status.json")))["step"]
            except (OSError, ValueError):
                reached = 0
            p = start(out, *extra)
            wait_for_step(out, reached + 50 * random.randint(1, 6), p)
            time.sleep(random.uniform(0, 0.02))
            self.assertIsNone(p.poll(), "the run ended before its kill, at trial %d" % trial)
            p.kill()
            kills += 1
            p.wait()
            p.stderr.close()
            # whatever state it died in, every remaining checkpoint is valid or detected
            if os.path.isdir(os.path.join(out, "checkpoints")):
                for f in os.listdir(os.path.join(out, "checkpoints")):
                    self.assertFalse(f.endswith(".h5") and not os.path.exists(os.path.join(out, "checkpoints", f + ".sha256")),
                                     "committed checkpoint without checksum: " + f)
        self.assertEqual(kills, 12)
        r = run(out, *extra)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertSameRun(out, reference)

    def test_checkpoint_from_before_the_lagged_viscous_stress_resumes(self):
        # A checkpoint written before water/viscous_stress existed (docs/restart.md): the
        # resumed run derives the stress again from the state (one step with the current
        # stress instead of the lagged one) and finishes. Not bit-identical to a straight
        # run, by that one step: its positions at the end are within 1e-6 dx of the
        # straight run's (measured 4.6e-8 dx; a missing or NaN stress fails the read or
        # the health check instead). In double precision: with the single-precision pair
        # passes (the default) any perturbation, however small, differs by their rounding,
        # about a float's resolution of the positions (measured 8.6e-6 dx), which would
        # hide the step's own effect.
        out = self.out
        double = ("--set", "water.pair_precision=double")
        straight = os.path.join(self.tmp, "straight_double")
        shutil.rmtree(straight, ignore_errors=True)
        r = run(straight, *double)
        self.assertEqual(r.returncode, 0, r.stderr)
        stop_midway(out, 2100, *double)
        newest = last_checkpoint(out)
        with h5py.File(newest, "r+") as f:
            self.assertIn("viscous_stress", f["water"])
            del f["water"]["viscous_stress"]
        digest = hashlib.sha256(slurp(newest, "rb")).hexdigest()
        spit(newest + ".sha256", "%s  %s\n" % (digest, os.path.basename(newest)))
        r = run(out, *double)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("resumed from " + newest, r.stderr)
        a, b = checkpoint_arrays(last_checkpoint(out)), checkpoint_arrays(last_checkpoint(straight))
        self.assertIn("water/viscous_stress", a)
        self.assertFalse(np.isnan(a["water/viscous_stress"]).any())
        dx = 0.0028575
        self.assertLess(np.abs(a["water/position"] - b["water/position"]).max(), 1e-6 * dx)

    def test_flipped_byte_in_newest_checkpoint_falls_back_to_previous(self):
        out = self.out
        stop_midway(out, 2100)
        newest = last_checkpoint(out)
        data = bytearray(slurp(newest, "rb"))
        data[len(data) // 2] ^= 0x10
        spit(newest, data, "wb")
        r = run(out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("skipping damaged checkpoint " + newest, r.stderr)
        self.assertIn("SHA-256 mismatch", r.stderr)
        self.assertSameRun(out, self.ref[1])

    def test_truncated_and_all_damaged_checkpoints(self):
        out = self.out
        stop_midway(out, 1200)
        cps = sorted(f for f in os.listdir(os.path.join(out, "checkpoints")) if f.endswith(".h5"))
        self.assertGreaterEqual(len(cps), 2)
        newest = os.path.join(out, "checkpoints", cps[-1])
        os.truncate(newest, os.path.getsize(newest) // 3)
        # break every other one too: the run must refuse, not start over
        saved = {}
        for c in cps[:-1]:
            path = os.path.join(out, "checkpoints", c)
            saved[path] = slurp(path, "rb")
            spit(path, b"x", "ab")
        before = slurp(os.path.join(out, "series.csv"))
        r = run(out)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("none is usable", r.stderr)
        self.assertEqual(slurp(os.path.join(out, "series.csv")), before, "refusal must not touch outputs")
        for path, data in saved.items():
            spit(path, data, "wb")
        r = run(out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("skipping damaged checkpoint " + newest, r.stderr)
        self.assertSameRun(out, self.ref[1])

    def test_config_drift_is_refused_except_restartable_keys(self):
        out = self.out
        stop_midway(out, 800)
        r = run(out, "--set", "water.viscosity=0.002", "--set", "water.delta=0.2")
        self.assertEqual(r.returncode, 2)
        self.assertIn("water.viscosity: was 0.001, now 0.002", r.stderr)
        self.assertIn("water.delta: was 0.1, now 0.2", r.stderr)
        r = run(out, "--set", "output.progress_every=5")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("changed on restart: output.progress_every", r.stderr)
        self.assertSameRun(out, self.ref[1], config_changed=True)
        # a resume with nothing to do still names the checkpoint it stands on
        # (status.json once said null)
        r = run(out)
        self.assertEqual(r.returncode, 0, r.stderr)
        status = json.loads(slurp(os.path.join(out, "status.json")))
        self.assertEqual(status["state"], "finished")
        self.assertEqual(os.path.basename(status["last_checkpoint"] or ""),
                         os.path.basename(last_checkpoint(out)))
        # extending the end time continues from the final checkpoint
        r = run(out, "--set", "time.end=0.2")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(len(frames(out)), 21)

    def test_extending_a_run_that_ended_off_the_output_cadence_is_a_straight_run_to_the_new_end(self):
        # a run to 0.075 s (outputs every 0.01 s) writes a frame at its end; raising time.end
        # and running again kept that frame and its series row, so every later frame had
        # the next number and series.csv one row more than a run straight to the new end
        out = self.out

        def run_to(end):
            r = run(out, "--set", "time.end=" + end)
            self.assertEqual(r.returncode, 0, r.stderr[-800:])
            with h5py.File(os.path.join(out, "frames", frames(out)[-1]), "r") as f:  # a frame at the end
                self.assertAlmostEqual(float(f.attrs["time"]), float(end), delta=4e-5)
            return {f: slurp(os.path.join(out, "frames", f), "rb") for f in frames(out)}, \
                slurp(os.path.join(out, "series.csv"))
        run_to("0.075")
        ended = run_to("0.1234")
        self.assertEqual(run_to("0.1234"), ended)  # a rerun to the same end changes none of it
        run_to("0.16")
        self.assertSameRun(out, self.ref[1], config_changed=True)  # frames record their time.end

    def test_a_damaged_config_yaml_is_restored_from_the_checkpoint(self):
        # the run directory was unusable (exit 2) until someone rebuilt config.yaml by hand;
        # every checkpoint holds the config it was written under, with its SHA-256
        out = self.out
        stop_midway(out, 800)
        spit(os.path.join(out, "config.yaml"), "case: [cut short")
        r = run(out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("config.yaml could not be read", r.stderr)
        self.assertIn("the damaged copy kept as config.yaml.damaged", r.stderr)
        self.assertEqual(slurp(os.path.join(out, "config.yaml.damaged")), "case: [cut short")
        self.assertSameRun(out, self.ref[1])
        # a config.yaml deleted outright is given back the same way
        resolved = slurp(os.path.join(out, "config.yaml"))
        os.remove(os.path.join(out, "config.yaml"))
        r = run(out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("config.yaml could not be read (it is missing); restored from", r.stderr)
        self.assertEqual(slurp(os.path.join(out, "config.yaml")), resolved)

    def test_a_series_cut_short_keeps_its_whole_rows(self):
        # a series.csv shorter than its checkpoint recorded had the resumed rows appended
        # to its cut row: one line with two rows' fields run together
        out = self.out
        stop_midway(out, 2200)
        series = os.path.join(out, "series.csv")
        text = slurp(series)
        cut = text.rfind("\n", 0, len(text) - 1) + 6  # five characters into the last row
        spit(series, text[:cut])
        r = run(out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("series.csv: ", r.stderr)
        self.assertIn("kept as series.csv.damaged", r.stderr)
        self.assertEqual(slurp(series + ".damaged"), text[:cut])
        lines = slurp(series).splitlines()
        width = len(lines[0].split(","))
        self.assertTrue(all(len(l.split(",")) == width for l in lines), lines)
        ref = slurp(os.path.join(self.ref[1], "series.csv")).splitlines()
        self.assertEqual(lines, [l for l in ref if l in lines])  # the straight run's rows, one missing
        self.assertEqual(len(lines), len(ref) - 1)

    def test_a_frame_deleted_or_damaged_before_the_resume_is_left_out_and_the_run_goes_on(self):
        # the frame index was rebuilt by reading every frame, and one it could not read was
        # an internal error (exit 1) on every resume: the run directory could not go on
        out = self.out
        stop_midway(out, 2200)
        frame = lambda k: os.path.join(out, "frames", "frame_%06d.h5" % k)
        os.remove(frame(1))
        spit(frame(2), "not hdf5")
        r = run(out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("frame frames/frame_000001.h5 is missing; frames.xdmf leaves it out", r.stderr)
        self.assertIn("kept as frames/frame_000002.h5.damaged", r.stderr)
        self.assertEqual(slurp(frame(2) + ".damaged"), "not hdf5")
        indexed = [g.get("Name") for g in ET.parse(os.path.join(out, "frames.xdmf")).getroot().iter("Grid")
                   if (g.get("Name") or "").startswith("frames/")]
        want = ["frames/" + f for f in frames(self.ref[1]) if f not in ("frame_000001.h5", "frame_000002.h5")]
        self.assertEqual(indexed, want)
        for f in want:  # the others are the straight run's, byte for byte
            self.assertEqual(slurp(os.path.join(out, f), "rb"), slurp(os.path.join(self.ref[1], f), "rb"), f)

    def test_a_run_whose_checkpoints_were_deleted_is_refused_not_started_over(self):
        # with checkpoints/ emptied (to free the disk) a resume started again from t = 0,
        # deleting every frame the run had written before it had written them again
        out = self.out
        stop_midway(out, 2200)
        before = {f: slurp(os.path.join(out, "frames", f), "rb") for f in frames(out)}
        # checkpoints copied without their checksum files: refused, and the message says so
        for f in glob.glob(os.path.join(out, "checkpoints", "*.sha256")):
            os.remove(f)
        r = run(out)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("without their .sha256 files, copy those too", r.stderr)
        shutil.rmtree(os.path.join(out, "checkpoints"))
        r = run(out)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("its checkpoints are gone", r.stderr)
        self.assertEqual({f: slurp(os.path.join(out, "frames", f), "rb") for f in frames(out)}, before)
        r = run(out, "--fresh")  # what the message offers
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertSameRun(out, self.ref[1])

    def test_stop_file_and_wall_clock_limit(self):
        out = self.out
        p = start(out)
        wait_for_step(out, 600, p)
        spit(os.path.join(out, "STOP"), "")
        _, err = p.communicate(timeout=600)
        self.assertEqual(p.returncode, 3, err)
        self.assertIn("STOP file", err)
        self.assertFalse(os.path.exists(os.path.join(out, "STOP")))
        # the limit leaves room for a checkpoint and three steps, and at least 0.5 s: a
        # limit of 0.5 s stops the run after its first step on any machine (a limit of
        # 1 s and a check on the time it took failed on a slow one, and would let a fast
        # one finish first)
        stopped_at = json.loads(slurp(os.path.join(out, "status.json")))["step"]
        r = run(out, "--max-wall", "0.5")
        self.assertEqual(r.returncode, 3, r.stderr)
        self.assertIn("wall-clock limit", r.stderr)
        self.assertEqual(json.loads(slurp(os.path.join(out, "status.json")))["step"], stopped_at + 1)
        r = run(out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertSameRun(out, self.ref[1])

    def test_disk_full_keeps_the_previous_checkpoint(self):
        out = self.out
        stop_midway(out, 1000)
        good = last_checkpoint(out)
        digest = hashlib.sha256(slurp(good, "rb")).hexdigest()
        # room for frames and the walls' file, not for a checkpoint
        frame = os.path.getsize(os.path.join(out, "frames", frames(out)[-1]))
        self.assertLess(os.path.getsize(os.path.join(out, "walls.h5")), frame)
        limit = (frame + os.path.getsize(good)) // 2
        r = run(out, preexec_fn=files_at_most(limit))
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("cannot write checkpoint", r.stderr)
        self.assertIn("is intact", r.stderr)
        self.assertEqual(hashlib.sha256(slurp(good, "rb")).hexdigest(), digest)
        self.assertFalse([f for f in os.listdir(os.path.join(out, "checkpoints")) if f.endswith(".tmp")])
        r = run(out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertSameRun(out, self.ref[1])

    def test_a_frame_that_cannot_be_written_fails_the_run_resumably(self):
        # a full disk at a frame, not a checkpoint. HDF5's failure at close once went
        # unchecked: the frame was renamed into place truncated, as if whole,
        # and the run went on (or, at the XDMF index, ended as "internal error")
        out = self.out
        stop_midway(out, 1000)
        limit = os.path.getsize(os.path.join(out, "frames", frames(out)[-1])) // 2
        r = run(out, preexec_fn=files_at_most(limit))
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("could not write the output", r.stderr)
        self.assertIn("is intact", r.stderr)
        self.assertNotIn("internal error", r.stderr)
        self.assertFalse([f for f in os.listdir(os.path.join(out, "frames")) if f.endswith(".tmp")])
        sizes = {os.path.getsize(os.path.join(out, "frames", f)) for f in frames(out)}
        self.assertEqual(len(sizes), 1, "a frame was left truncated: %s" % sizes)
        status = json.loads(slurp(os.path.join(out, "status.json")))
        self.assertEqual(status["state"], "failed")
        self.assertIn("could not write the output", status["message"])
        r = run(out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertSameRun(out, self.ref[1])

    def test_reader_survives_1000_mutated_checkpoints(self):
        real = last_checkpoint(self.ref[1])
        data = slurp(real, "rb")
        rng = random.Random(7)
        work = tempfile.mkdtemp(dir=self.tmp)
        outcomes = {}
        for k in range(1000):
            b = bytearray(data)
            kind = k % 4
            if kind == 0:
                for _ in range(rng.randint(1, 8)):
                    b[rng.randrange(len(b))] = rng.randrange(256)
            elif kind == 1:
                b = b[: rng.randrange(len(b))]
            elif kind == 2:
                off = rng.randrange(len(b) - 64)
                b[off : off + 64] = bytes(rng.randrange(256) for _ in range(64))
            path = os.path.join(work, "m%04d.h5" % k)
            spit(path, bytes(b), "wb")
            if kind == 3:  # a well-formed HDF5 file with wrong dataset sizes or types
                with h5py.File(path, "r+") as f:
                    name = rng.choice(["water/position", "water/velocity", "water/id", "walls/mass"])
                    n = f[name].shape[0]
                    del f[name]
                    f[name] = np.zeros((n + rng.choice([-1, 1]), 3)) if rng.random() < 0.5 else np.zeros(n, "i4")
            # a matching checksum, so only the reader's own checks stand between it and the
            # solver (without one it is refused as not usable, whatever it holds)
            spit(path + ".sha256", hashlib.sha256(slurp(path, "rb")).hexdigest() + "\n")
            r = subprocess.run([BIN, "inspect", path], capture_output=True, text=True, timeout=30)
            self.assertIn(r.returncode, (0, 2), "reader crashed on %s: %s" % (path, r.stderr[-500:]))
            if kind == 3:
                self.assertEqual(r.returncode, 2, path)
            outcomes[r.returncode] = outcomes.get(r.returncode, 0) + 1
            os.remove(path)
            if os.path.exists(path + ".sha256"):
                os.remove(path + ".sha256")
        self.assertGreater(outcomes.get(2, 0), 700)



# 500 steps, one frame at t = 0.01 and one at the end: ~0.1 s a run
SHORT = ["--set", "resolution.dx=0.0028575", "--set", "numerics.dt=4e-5", "--set", "time.end=0.02",
         "--set", "output.every=0.01"]
# the syscalls that change a run directory, as strace names them on any architecture
MUTATING = {"mkdir", "mkdirat", "open", "openat", "creat", "rename", "renameat", "renameat2", "unlink",
            "unlinkat", "flock", "ftruncate", "write", "pwrite64", "fsync", "fdatasync"}


def run_short(out, *extra, **kw):
    return subprocess.run([BIN, "run", DAM, "--out", out, "--threads", "1", *SHORT, *extra],
                          capture_output=True, text=True, timeout=600, **kw)


def tree(root):
    """Every file and directory under root, with a file's bytes: what a refusal must not change."""
    found = {}
    for d, dirs, files in os.walk(root):
        for n in dirs:
            found[os.path.relpath(os.path.join(d, n), root) + "/"] = None
        for n in files:
            found[os.path.relpath(os.path.join(d, n), root)] = slurp(os.path.join(d, n), "rb")
    return found


def strace_works():
    try:
        return subprocess.run(["strace", "-o", os.devnull, "true"], capture_output=True,
                              timeout=60).returncode == 0
    except OSError:
        return False


def stopped(pid):
    """True once pid is stopped (by a signal or under a tracer)."""
    try:
        return slurp("/proc/%d/stat" % pid).rsplit(")", 1)[1].split()[0] in ("T", "t")
    except OSError:
        return False


class RunDirectoryCreation(unittest.TestCase):
    """Issue 38: a run directory is made so that each state a kill can leave is either
    recognisably an unstarted run (started again) or a run (resumed or started over);
    a second run beside one making its directory is busy (exit 5), never "not a run
    directory" (exit 2); a start that failed with no checkpoint after t = 0 takes a
    corrected config."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp()
        cls.ref = os.path.join(cls.tmp, "straight")
        r = run_short(cls.ref)
        assert r.returncode == 0, r.stderr

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def setUp(self):
        self.out = tempfile.mkdtemp(dir=self.tmp)
        shutil.rmtree(self.out)

    assertSameRun = Restart.assertSameRun

    def ref_file(self, rel, cut=None):
        data = slurp(os.path.join(self.ref, rel), "rb")
        return data if cut is None else data[: int(len(data) * cut)]

    def creation_states(self):
        """(name, {path: bytes, or None for a directory}) for each point at which a kill
        can stop the creation, in the order this version writes them and in the order an
        older one did (frames/ first, then .lock, then config.yaml)."""
        config = self.ref_file("config.yaml")
        series = self.ref_file("series.csv").splitlines(keepends=True)
        ckpt = "checkpoints/" + checkpoint_name(0)
        states = [
            ("nothing yet", {}),
            ("the lock", {".lock": b""}),
            ("an empty config.yaml.tmp", {".lock": b"", "config.yaml.tmp": b""}),
            ("config.yaml.tmp cut in its first line", {".lock": b"", "config.yaml.tmp": b"# mixsph reso"}),
            ("config.yaml.tmp whole", {".lock": b"", "config.yaml.tmp": config}),
            ("an empty frames/ (older order)", {"frames/": None}),
            ("frames/ and the lock (older order)", {"frames/": None, ".lock": b"pid 1 on host x since 2026"}),
            ("frames/, the lock, config.yaml.tmp cut (older order)",
             {"frames/": None, ".lock": b"", "config.yaml.tmp": config[:200]}),
            ("frames/, the lock, config.yaml.tmp whole (older order)",
             {"frames/": None, ".lock": b"", "config.yaml.tmp": config}),
        ]
        made = {".lock": b"", "config.yaml": config}
        for name, more in [
            ("config.yaml", {}),
            ("frames/", {"frames/": None}),
            ("log.txt begun", {"log.txt": self.ref_file("log.txt")[:300]}),
            ("series.csv's header", {"series.csv": series[0]}),
            ("checkpoints/ and half the first frame", {"checkpoints/": None,
                                                     "frames/frame_000000.h5.tmp": self.ref_file("frames/frame_000000.h5", 0.5)}),
            ("the first frame, frames.xdmf.tmp cut", {"frames/frame_000000.h5": self.ref_file("frames/frame_000000.h5"),
                                                      "series.csv": series[0] + series[1],
                                                      "frames.xdmf.tmp": self.ref_file("frames.xdmf", 0.3)}),
            ("half the first checkpoint", {"frames.xdmf": self.ref_file("frames.xdmf"),
                                           ckpt + ".tmp": self.ref_file(ckpt, 0.5)}),
            ("the first checkpoint whole, its checksum file cut", {ckpt + ".tmp": self.ref_file(ckpt),
                                                                  ckpt + ".sha256.tmp": self.ref_file(ckpt + ".sha256", 0.5)}),
            ("the first checkpoint's checksum file", {ckpt + ".sha256": self.ref_file(ckpt + ".sha256")}),
            ("the first checkpoint committed", {ckpt: self.ref_file(ckpt)}),
        ]:
            made = dict(made, **more)
            if ckpt in made:
                made.pop(ckpt + ".tmp", None)
                made.pop(ckpt + ".sha256.tmp", None)
            states.append((name, dict(made)))
        return states

    def build(self, files):
        os.makedirs(self.out)
        for rel, data in sorted(files.items(), key=lambda kv: kv[0].count("/")):
            path = os.path.join(self.out, rel)
            os.makedirs(os.path.dirname(path) if data is not None else path, exist_ok=True)
            if data is not None:
                spit(path, data, "wb")

    def test_a_kill_at_each_point_of_creating_the_run_directory_leaves_one_that_runs_on(self):
        # a kill in the first milliseconds left .lock, config.yaml.tmp and an empty
        # frames/, and every later run refused it: "not a run directory but holds frames"
        for name, files in self.creation_states():
            with self.subTest(state=name):
                shutil.rmtree(self.out, ignore_errors=True)
                self.build(files)
                r = run_short(self.out)
                self.assertEqual(r.returncode, 0, "%s: %s" % (name, r.stderr[-800:]))
                self.assertSameRun(self.out, self.ref)

    def test_a_kill_at_each_file_system_call_of_the_start_leaves_a_run_that_runs_on(self):
        # the same by the real binary, killed (by strace, at a chosen system call: no
        # timing) at each call that changes the directory from its mkdir to the first
        # status.json; SIGTERM and SIGHUP too, until config.yaml is in place
        if not strace_works():
            self.skipTest("strace cannot trace here")
        trace = os.path.join(self.tmp, "start.strace")
        probe = os.path.join(self.tmp, "probe")
        shutil.rmtree(probe, ignore_errors=True)
        r = subprocess.run(["strace", "-o", trace, "-e", "trace=" + ",".join(sorted(MUTATING)),
                            BIN, "run", DAM, "--out", probe, "--threads", "1", *SHORT],
                           capture_output=True, text=True, timeout=600)
        self.assertEqual(r.returncode, 0, r.stderr[-800:])
        seen, points, inside, config_done = {}, [], False, False
        for line in slurp(trace).splitlines():
            call = line.split("(", 1)[0]
            if call not in MUTATING:
                continue
            seen[call] = seen.get(call, 0) + 1
            inside = inside or (call.startswith("mkdir") and '"%s"' % probe in line)
            if inside:
                points.append((call, seen[call], config_done))
                config_done = config_done or (call.startswith("rename") and probe + "/config.yaml\"" in line)
                if call.startswith("rename") and probe + "/status.json\"" in line:
                    break
        self.assertGreater(len(points), 10, "no creation sequence found in the trace")
        for call, k, config_done in points:
            for sig in ("KILL",) if config_done else ("KILL", "TERM", "HUP"):
                with self.subTest(call=call, k=k, sig=sig):
                    shutil.rmtree(self.out, ignore_errors=True)
                    subprocess.run(["strace", "-o", os.devnull, "-e", "trace=" + call, "-e",
                                    "inject=%s:signal=%s:when=%d" % (call, sig, k),
                                    BIN, "run", DAM, "--out", self.out, "--threads", "1", *SHORT],
                                   capture_output=True, timeout=600)
                    r = run_short(self.out)
                    self.assertEqual(r.returncode, 0, "after SIG%s at %s #%d: %s" % (sig, call, k, r.stderr[-800:]))
                    self.assertSameRun(self.out, self.ref)

    def test_a_second_run_beside_one_creating_its_directory_is_busy_and_changes_nothing(self):
        # two runs started at once on a new directory: the second saw the first's
        # half-made directory and refused it as "not a run directory" (exit 2, bad input)
        # instead of busy (exit 5, come back later). Each state the first can be in while
        # it holds the lock, the lock held here:
        for name, files in self.creation_states()[1:12]:
            with self.subTest(state=name):
                shutil.rmtree(self.out, ignore_errors=True)
                self.build(dict(files, **{".lock": files.get(".lock", b"")}))
                before = tree(self.out)
                with open(os.path.join(self.out, ".lock"), "rb") as held:
                    fcntl.flock(held, fcntl.LOCK_EX)
                    r = run_short(self.out)
                self.assertEqual(r.returncode, 5, "%s: %s" % (name, r.stderr[-800:]))
                self.assertIn("is in use by another mixsph run", r.stderr)
                self.assertEqual(tree(self.out), before, name)

    def test_two_runs_started_at_once_one_is_busy_or_both_finish_the_same_run(self):
        # the first stopped (SIGSTOP by strace, at a chosen system call) inside its
        # creation: just after taking the lock, and just after making the directory,
        # before the lock
        if not strace_works():
            self.skipTest("strace cannot trace here")
        for call, second_code in (("flock", 5), ("mkdir", 0)):
            with self.subTest(stopped_after=call):
                shutil.rmtree(self.out, ignore_errors=True)
                first = None
                trace = os.path.join(self.tmp, "first-%s.strace" % call)
                tracer = subprocess.Popen(["strace", "-o", trace, "-e", "trace=" + call, "-e",
                                           "inject=%s:signal=STOP:when=1" % call,
                                           BIN, "run", DAM, "--out", self.out, "--threads", "1", *SHORT],
                                          stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
                try:
                    deadline = time.time() + 120
                    # strace says so once the SIGSTOP has stopped it (a tracer's own
                    # stops at each traced call are brief and look the same in /proc)
                    in_stop = lambda: os.path.exists(trace) and "stopped by SIGSTOP" in slurp(trace)
                    while time.time() < deadline and not (first and stopped(first) and in_stop()):
                        kids = glob.glob("/proc/%d/task/*/children" % tracer.pid)
                        ids = [int(x) for k in kids for x in slurp(k).split()] if kids else []
                        first = ids[0] if ids else None
                        time.sleep(0.01)
                    self.assertTrue(first and in_stop(), "the first run never reached its %s" % call)
                    r = run_short(self.out)
                    self.assertEqual(r.returncode, second_code, r.stderr[-800:])
                    if second_code == 5:
                        self.assertIn("is in use by another mixsph run", r.stderr)
                    os.kill(first, signal.SIGCONT)
                    _, err = tracer.communicate(timeout=600)
                finally:
                    if tracer.poll() is None:  # failed on the way: no run left stopped behind
                        if first:
                            try:
                                os.kill(first, signal.SIGKILL)
                            except ProcessLookupError:
                                pass
                        tracer.kill()
                        tracer.communicate()
                self.assertEqual(tracer.returncode, 0, err[-800:])
                # one run's frames and rows, not two interleaved or one started over the other
                self.assertSameRun(self.out, self.ref)

    def test_a_case_too_large_for_the_memory_is_refused_before_anything_is_created(self):
        # run built the case in a new run directory and failed there out of memory, exit 1
        def small_memory():
            resource.setrlimit(resource.RLIMIT_AS, (1 << 30, 1 << 30))
        r = run_short(self.out, "--set", "resolution.dx=0.00002", "--set", "numerics.dt=2e-7",
                      "--set", "water.pair_precision=double", preexec_fn=small_memory)
        self.assertEqual(r.returncode, 2, r.stderr[-800:])
        self.assertIn("resolution.dx: 2e-05 m makes about", r.stderr)
        self.assertIn("nothing was written", r.stderr)
        self.assertFalse(os.path.exists(self.out))

    def test_a_start_that_failed_takes_the_corrected_config(self):
        # a run that failed at its start, with no checkpoint but the one at t = 0 (out of
        # memory in its first steps, a physics failure before its second checkpoint),
        # refused the corrected config as drift from the one that failed, though a resume
        # from t = 0 is a start from t = 0 all the same
        ckdir = os.path.join(self.out, "checkpoints")

        def corrected_starts_over(changed):
            r = run_short(self.out)
            self.assertEqual(r.returncode, 0, r.stderr[-800:])
            self.assertIn("changed before any checkpoint after t = 0: " + changed, r.stderr)
            self.assertIn("no checkpoint after t = 0 was written: starting again from t = 0 with the new config",
                          slurp(os.path.join(self.out, "log.txt")))
            self.assertSameRun(self.out, self.ref)
        # out of memory: its 690,000 particles pass the estimate (0.58 GB of 700 MiB), and
        # their pair lists at h = 3 dx do not fit (1.1 GB at their peak)
        def small_memory():
            resource.setrlimit(resource.RLIMIT_AS, (700 << 20, 700 << 20))
        r = subprocess.run([BIN, "run", os.path.join(SRC, "configs", "submerged_loose.yaml"), "--out", self.out,
                            "--set", "resolution.dx=0.0002", "--set", "resolution.h_over_dx=3",
                            "--set", "numerics.dt=4e-7", "--set", "time.end=0.001"],
                           capture_output=True, text=True, timeout=120, preexec_fn=small_memory)
        self.assertEqual(r.returncode, 1, r.stderr[-800:])
        self.assertIn("out of memory", r.stderr)
        corrected_starts_over("name: was submerged_loose, now dam_break")
        # a physics failure at step 1727, its only checkpoint the one at t = 0 (the next
        # was due at 10 s): particles thrown out of a tank too low, at a sound speed too low
        shutil.rmtree(self.out)
        r = run_short(self.out, "--set", "water.sound_speed=0.3", "--set", "numerics.dt=2e-4", "--set", "numerics.cfl=1",
                      "--set", "tank.height=0.115", "--set", "time.end=2", "--set", "checkpoint.every=10")
        self.assertEqual(r.returncode, 4, r.stderr[-800:])
        self.assertEqual(sorted(os.listdir(ckdir)), [checkpoint_name(0), checkpoint_name(0) + ".sha256"])
        self.assertGreater(json.loads(slurp(os.path.join(self.out, "status.json")))["step"], 1000)
        corrected_starts_over("water.sound_speed: was 0.3, now 25")
        # once a checkpoint after t = 0 exists, a change is drift again
        r = run_short(self.out, "--set", "water.viscosity=0.002")
        self.assertEqual(r.returncode, 2, r.stderr[-800:])
        self.assertIn("cannot change on restart", r.stderr)


def checkpoint_name(step):
    return "checkpoint_%012d.h5" % step


if __name__ == "__main__":
    unittest.main()
