"""What a run directory or a campaign root may hold that mixsph did not put there: a file
that is not YAML where a config goes (its contents stay out of messages and logs),
symlinks leading out of the directory (refused unless allowed), and the permissions of
what mixsph creates (never wider than the user's umask)."""
import json
import os
import shutil
import subprocess
import tempfile
import unittest

from support import BIN, SRC, slurp, spit
from test_jobs import THREE, manifest_text

DAM = os.path.join(SRC, "configs", "dam_break.yaml")
SHORT = ["--set", "resolution.dx=0.0028575", "--set", "numerics.dt=4e-5", "--set", "output.every=0.01",
         "--set", "checkpoint.every=0.01", "--threads", "1"]
MARKER = "SECRETMARKER"
# a shadow-like file: the marker sits where a password hash does
SECRET = ("root:$6$salt$%s0123456789abcdef:19000:0:99999:7:::\nuser:$y$j9T$%s:19001:0:99999:7:::\n"
          % (MARKER, MARKER))


def mixsph(*args, **kw):
    return subprocess.run([BIN, *args], capture_output=True, text=True, timeout=300, **kw)


class Untrusted(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()
        self.secret = os.path.join(self.tmp, "secret")
        spit(self.secret, SECRET)

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def run_dir(self, name="run", end="0.01"):
        out = os.path.join(self.tmp, name)
        r = mixsph("run", DAM, *SHORT, "--set", "time.end=" + end, "--out", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        return out

    def test_a_file_that_is_not_yaml_is_not_quoted_into_messages_or_logs(self):
        r = mixsph("check", self.secret)
        self.assertEqual(r.returncode, 2)
        self.assertIn(self.secret + ":1:1: root...: unknown key", r.stderr)
        self.assertNotIn(MARKER, r.stdout + r.stderr)
        self.assertNotIn("$6$", r.stdout + r.stderr)
        # a value is quoted at most 40 printable characters long
        spit(os.path.join(self.tmp, "long.yaml"), "case: {name: x}\ntime: {end: %s%s}\n" % ("a" * 50, MARKER))
        r = mixsph("check", os.path.join(self.tmp, "long.yaml"))
        self.assertEqual(r.returncode, 2)
        self.assertIn("time.end: expected a number, got '" + "a" * 40 + "...'", r.stderr)
        self.assertNotIn(MARKER, r.stderr)
        # a run directory's config.yaml overwritten with such a file: restored from the
        # checkpoint, and neither the warning nor log.txt quotes it
        out = self.run_dir()
        spit(os.path.join(out, "config.yaml"), SECRET)
        r = mixsph("run", DAM, *SHORT, "--set", "time.end=0.02", "--out", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("could not be read", r.stderr)
        self.assertNotIn(MARKER, r.stdout + r.stderr)
        self.assertNotIn(MARKER, slurp(os.path.join(out, "log.txt")))
        # the manifest's reader likewise
        manifest = os.path.join(self.tmp, "m.yaml")
        spit(manifest, manifest_text(sweep=THREE) + SECRET)
        r = subprocess.run([BIN, "jobs", "status", manifest], capture_output=True, text=True, timeout=60)
        self.assertEqual(r.returncode, 2)
        self.assertIn(manifest + ":10:1: root...: unknown key", r.stderr)
        self.assertNotIn(MARKER, r.stderr)

    def test_what_mixsph_creates_is_no_wider_than_the_umask(self):
        manifest = os.path.join(self.tmp, "m.yaml")
        old = os.umask(0o077)
        try:
            out = self.run_dir()
            spit(manifest, manifest_text(cases="cases:\n  - name: one\n", end=0.02))
            r = subprocess.run([BIN, "jobs", "run", manifest], capture_output=True, text=True, timeout=300)
            self.assertEqual(r.returncode, 0, r.stderr)
            spit(manifest, manifest_text(sweep=THREE, end=0.02))  # three cases to submit
            r = subprocess.run([BIN, "jobs", "slurm", manifest], capture_output=True, text=True, timeout=60)
            self.assertEqual(r.returncode, 0, r.stderr)
        finally:
            os.umask(old)
        script = os.path.join(self.tmp, "camp", "slurm", "test.sbatch")
        self.assertTrue(os.access(script, os.X_OK))
        wide = []
        for top in (out, os.path.join(self.tmp, "camp")):
            for d, dirs, files in os.walk(top):
                for p in [d] + [os.path.join(d, f) for f in files]:
                    if os.lstat(p).st_mode & 0o077:
                        wide.append("%o %s" % (os.lstat(p).st_mode & 0o777, p))
        self.assertEqual(wide, [])


if __name__ == "__main__":
    unittest.main()
