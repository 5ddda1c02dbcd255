"""Mutated inputs from a fixed seed (issue 38): configs, manifests and frames changed at
random, each given to mixsph under an address-space limit and a timeout. Only the
documented outcomes may happen: exit 0, or exit 2 with a message that names the file
(FILE:LINE for configs and manifests); never another exit code, a signal, an internal
error, a hang or memory beyond the limit. The counts are fixed, so every machine runs
the same cases; the timeout only turns a hang into a failure."""
import os
import random
import resource
import shutil
import subprocess
import tempfile
import unittest

import h5py
import numpy as np

from support import BIN, SRC

SEED = 38
MEMORY = 1 << 30  # bytes of address space each mixsph may use
TIMEOUT = 60      # s; a case that takes longer hangs
VALUES = ["0", "-1", "1", "1e308", "-1e308", "nan", ".nan", "inf", ".inf", "-.inf", "1e-300",
          "1e-7", "1e6", "0x10", "017", "''", "~", "[1, 2]", "{a: 1}", '"\\0"', "true",
          "9223372036854775808", "-0", "1e", "auto", "walls", "0.0000001"]


def limit():
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY, MEMORY))


def mixsph(test, args, what):
    try:
        r = subprocess.run([BIN, *args], capture_output=True, timeout=TIMEOUT, preexec_fn=limit)
    except subprocess.TimeoutExpired:
        test.fail("hangs: %s (%s)" % (args, what))
    err = r.stderr.decode("utf-8", "replace")
    test.assertIn(r.returncode, (0, 2), "%s (%s): %s" % (args, what, err[-1500:]))
    test.assertNotIn("internal error", err, (args, what))
    test.assertNotIn("terminate called", err, (args, what))
    return r.returncode, err


def mutate_text(rng, text):
    """One to three random edits of a YAML text, as bytes."""
    data = text.encode()
    for _ in range(rng.randint(1, 3)):
        lines = data.split(b"\n")
        i = rng.randrange(len(lines))
        kind = rng.randrange(10)
        if kind == 0 and b":" in lines[i]:  # a value replaced
            key = lines[i].split(b":", 1)[0]
            lines[i] = key + b": " + rng.choice(VALUES).encode()
        elif kind == 1:
            del lines[i]
        elif kind == 2:
            lines.insert(i, lines[i])
        elif kind == 3:
            lines.insert(i, rng.choice([b"---", b"...", b"--- x", b"... # end"]))
        elif kind == 4:
            lines[i] = b"\t" + lines[i]
        elif kind == 5:
            pos = rng.randrange(len(lines[i]) + 1)
            lines[i] = lines[i][:pos] + bytes([rng.choice([0, 0xff, 0x0d, 0x22, 0x27, 0x7b])]) + lines[i][pos:]
        elif kind == 6:
            lines.insert(i, rng.choice([b"foo: 1", b"time: {end: 1e308}", b"resolution: {dx: 1e-7}",
                                        b"  extra: [", b"&a x: *a", b"<<: {case: dam_break}"]))
        elif kind == 7:
            data = b"\n".join(lines)
            lines = data[:rng.randrange(len(data) + 1)].split(b"\n")
        elif kind == 8 and b":" in lines[i]:  # the key repeated on the next line
            lines.insert(i + 1, lines[i])
        else:
            lines[i] = lines[i] * rng.randint(2, 4)
        data = b"\n".join(lines)
    return data


class FuzzInput(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_mutated_configs_exit_0_or_2_naming_the_file(self):
        rng = random.Random(SEED)
        configs = sorted(os.path.join(SRC, "configs", n) for n in os.listdir(os.path.join(SRC, "configs"))
                         if n.endswith(".yaml"))
        path = os.path.join(self.tmp.name, "fuzz.yaml")
        for k in range(400):
            with open(rng.choice(configs)) as f:
                data = mutate_text(rng, f.read())
            with open(path, "wb") as f:
                f.write(data)
            rc, err = mixsph(self, ["check", path], "config %d: %r" % (k, data[:2000]))
            if rc == 2:
                self.assertTrue(any(line.startswith(path + ":") for line in err.splitlines()),
                                "config %d: no FILE:LINE in %s" % (k, err[-1000:]))

    def test_mutated_manifests_exit_0_or_2_naming_the_file(self):
        rng = random.Random(SEED + 1)
        manifest = ("campaign: fuzz\nbase: %s\nroot: camp\n"
                    "defaults:\n  set: {time.end: 0.1}\n  retries: 1\n"
                    "cases:\n  - name: a\n    set: {water.viscosity: 0.001}\n"
                    "sweep:\n  coupling.conductivity: [1e-3, 1e-4]\n"
                    "zip:\n  soil.friction_angle_deg: [30, 35]\n  soil.dilatancy_angle_deg: [0, 2]\n"
                    "slurm:\n  partition: main\n  time_minutes: 60\n"
                    % os.path.join(SRC, "configs", "submerged_loose_quick.yaml"))
        path = os.path.join(self.tmp.name, "m.yaml")
        root = os.path.join(self.tmp.name, "root")
        for k in range(300):
            data = mutate_text(rng, manifest)
            with open(path, "wb") as f:
                f.write(data)
            rc, err = mixsph(self, ["jobs", "status", path, "--root", root],
                             "manifest %d: %r" % (k, data))
            if rc == 2:
                self.assertTrue(any(line.startswith(path + ":") for line in err.splitlines()),
                                "manifest %d: no FILE:LINE in %s" % (k, err[-1000:]))

    def test_mutated_frames_exit_0_or_2(self):
        rng = random.Random(SEED + 2)
        pristine = os.path.join(self.tmp.name, "run")
        r = subprocess.run([BIN, "run", os.path.join(SRC, "configs", "submerged_loose_quick.yaml"),
                            "--out", pristine, "--set", "time.end=0.002", "--set", "output.every=0.001",
                            "--threads", "1"], capture_output=True, text=True, timeout=300)
        self.assertEqual(r.returncode, 0, r.stderr)
        last = sorted(n for n in os.listdir(os.path.join(pristine, "frames")) if n.startswith("frame_"))[-1]
        run = os.path.join(self.tmp.name, "fuzzed")
        specials = [np.nan, np.inf, -np.inf, 1e308, -1e308, 1e10, -5.0, 0.0]
        for k in range(150):
            shutil.rmtree(run, ignore_errors=True)
            shutil.copytree(pristine, run)
            path = os.path.join(run, "frames", last)
            what = []
            if rng.random() < 0.15:  # the file's bytes
                with open(path, "r+b") as f:
                    size = os.path.getsize(path)
                    if rng.random() < 0.5:
                        f.truncate(rng.randrange(size))
                        what.append("truncated")
                    else:
                        for _ in range(rng.randint(1, 20)):
                            f.seek(rng.randrange(size))
                            f.write(bytes([rng.randrange(256)]))
                        what.append("bytes flipped")
            else:
                with h5py.File(path, "r+") as f:
                    for _ in range(rng.randint(1, 3)):
                        groups = [g for g in f if len(f[g])]
                        if not groups:
                            break
                        g = rng.choice(groups)
                        name = rng.choice(list(f[g]))
                        kind = rng.randrange(7)
                        if kind == 0:
                            attr = rng.choice(["time", "step", "schema_version"])
                            f.attrs[attr] = rng.choice([np.float64(np.nan), np.float64(-1), np.int64(-1),
                                                        np.int64(999), np.int64(2**62), np.float64(1e308)])
                            what.append("attribute %s" % attr)
                        elif kind in (1, 2):
                            ds = f[g][name]
                            a = ds[...]
                            flat = a.reshape(-1)
                            for _ in range(rng.randint(1, 5)):
                                flat[rng.randrange(flat.size)] = rng.choice(specials) \
                                    if a.dtype.kind == "f" else rng.choice([0, -1, 2**40, flat[0]])
                            ds[...] = a
                            what.append("values of %s/%s" % (g, name))
                        elif kind == 3:
                            del f[g][name]
                            what.append("deleted %s/%s" % (g, name))
                        elif kind == 4:
                            a = f[g][name][...]
                            del f[g][name]
                            if a.ndim == 2 and rng.random() < 0.5:
                                a = a[:, :1]
                            else:
                                a = a[:max(0, len(a) - rng.randint(1, 3))]
                            f[g][name] = a
                            what.append("reshaped %s/%s" % (g, name))
                        elif kind == 5:
                            a = f[g][name][...]
                            del f[g][name]
                            with np.errstate(invalid="ignore"):
                                f[g][name] = a.astype(np.int64) if a.dtype.kind == "f" else a.astype(np.float64)
                            what.append("retyped %s/%s" % (g, name))
                        else:
                            del f[g]
                            what.append("deleted %s" % g)
            for args in (["inspect", path], ["extract", "runout", run], ["extract", "series", run],
                         ["extract", "profile", run]):
                mixsph(self, args, "frame %d: %s" % (k, ", ".join(what)))


if __name__ == "__main__":
    unittest.main()
