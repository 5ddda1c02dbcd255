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

    def listing(self, d):
        return sorted((os.path.relpath(os.path.join(p, f), d), os.path.getsize(os.path.join(p, f)))
                      for p, _, fs in os.walk(d) for f in fs)

    def test_a_run_directory_with_a_link_leading_out_of_it_is_refused_unless_allowed(self):
        out = self.run_dir()
        elsewhere = os.path.join(self.tmp, "elsewhere")
        os.makedirs(elsewhere)
        cont = ["run", DAM, *SHORT, "--set", "time.end=0.02", "--out", out]
        # frames/ linked out: the run would write its frames there
        shutil.move(os.path.join(out, "frames"), os.path.join(elsewhere, "frames"))
        os.symlink(os.path.join(elsewhere, "frames"), os.path.join(out, "frames"))
        before = self.listing(elsewhere)
        r = mixsph(*cont)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn(os.path.join(out, "frames") + " is a symbolic link to " + os.path.join(elsewhere, "frames"),
                      r.stderr)
        self.assertIn("--follow-symlinks", r.stderr)
        self.assertEqual(self.listing(elsewhere), before)  # nothing written through it
        self.assertEqual(json.loads(slurp(os.path.join(out, "status.json")))["time"], 0.01)
        # asked for: followed
        r = mixsph(*cont, "--follow-symlinks")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertGreater(len(os.listdir(os.path.join(elsewhere, "frames"))), len(before))
        os.unlink(os.path.join(out, "frames"))
        shutil.move(os.path.join(elsewhere, "frames"), os.path.join(out, "frames"))
        # even allowed, a file written by replacement is never written through a link
        # where its temporary goes (O_NOFOLLOW): the link is replaced, its target kept
        keep = os.path.join(elsewhere, "keep")
        spit(keep, "KEEP")
        os.symlink(keep, os.path.join(out, "config.yaml.tmp"))
        r = mixsph("run", DAM, *SHORT, "--set", "time.end=0.025", "--out", out, "--follow-symlinks")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(slurp(keep), "KEEP")
        self.assertFalse(os.path.islink(os.path.join(out, "config.yaml")))
        # a link inside the directory is no escape: allowed
        shutil.move(os.path.join(out, "frames"), os.path.join(out, "frames_real"))
        os.symlink("frames_real", os.path.join(out, "frames"))
        r = mixsph("run", DAM, *SHORT, "--set", "time.end=0.03", "--out", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        # a checkpoint file linked out: refused, naming it
        ckpts = sorted(f for f in os.listdir(os.path.join(out, "checkpoints")) if f.endswith(".h5"))
        last = os.path.join(out, "checkpoints", ckpts[-1])
        shutil.move(last, os.path.join(elsewhere, "ckpt.h5"))
        os.symlink(os.path.join(elsewhere, "ckpt.h5"), last)
        r = mixsph("run", DAM, *SHORT, "--set", "time.end=0.04", "--out", out)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn(last + " is a symbolic link to ", r.stderr)
        os.unlink(last)
        shutil.move(os.path.join(elsewhere, "ckpt.h5"), last)
        # a dangling link (the run would create its file where it points): refused
        shutil.move(os.path.join(out, "log.txt"), os.path.join(self.tmp, "log.txt"))
        os.symlink(os.path.join(elsewhere, "new_log.txt"), os.path.join(out, "log.txt"))
        r = mixsph("run", DAM, *SHORT, "--set", "time.end=0.04", "--out", out)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn(os.path.join(out, "log.txt") + " is a symbolic link to ", r.stderr)
        self.assertFalse(os.path.exists(os.path.join(elsewhere, "new_log.txt")))
        os.unlink(os.path.join(out, "log.txt"))
        shutil.move(os.path.join(self.tmp, "log.txt"), os.path.join(out, "log.txt"))
        # config.yaml linked to a file that is not YAML: refused, its contents not shown
        os.unlink(os.path.join(out, "config.yaml"))
        os.symlink(self.secret, os.path.join(out, "config.yaml"))
        r = mixsph("run", DAM, *SHORT, "--set", "time.end=0.04", "--out", out)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn(os.path.join(out, "config.yaml") + " is a symbolic link to " + self.secret, r.stderr)
        self.assertNotIn(MARKER, r.stderr + slurp(os.path.join(out, "log.txt")))
        self.assertTrue(os.path.islink(os.path.join(out, "config.yaml")))  # left as it is

    def test_inspect_and_extract_do_not_read_through_a_link_out_of_the_run_unless_allowed(self):
        # run refused such a link; inspect and extract read through it, from anywhere
        out = self.run_dir(end="0.02")
        elsewhere = os.path.join(self.tmp, "elsewhere")
        os.makedirs(elsewhere)
        ckpts = sorted(f for f in os.listdir(os.path.join(out, "checkpoints")) if f.endswith(".h5"))
        readers = (["inspect", out], ["extract", "series", out])
        for k, rel in enumerate(("frames", os.path.join("frames", "frame_000001.h5"), "checkpoints",
                                 os.path.join("checkpoints", ckpts[-1]), "series.csv")):
            with self.subTest(linked=rel):
                p, moved = os.path.join(out, rel), os.path.join(elsewhere, "moved%d" % k)
                shutil.move(p, moved)
                os.symlink(moved, p)
                try:
                    for args in readers:
                        r = mixsph(*args)
                        self.assertEqual(r.returncode, 2, "%s: %s" % (args, r.stdout + r.stderr))
                        self.assertIn(p + " is a symbolic link to " + moved, r.stderr)
                        self.assertIn("--follow-symlinks", r.stderr)
                        self.assertEqual(r.stdout, "")
                        r = mixsph(*args, "--follow-symlinks")  # asked for: read through it
                        self.assertEqual(r.returncode, 0, "%s: %s" % (args, r.stderr))
                finally:
                    os.unlink(p)
                    shutil.move(moved, p)
        # a config.yaml linked to a file that is not YAML: refused, its contents not shown
        os.rename(os.path.join(out, "config.yaml"), os.path.join(self.tmp, "config.yaml"))
        os.symlink(self.secret, os.path.join(out, "config.yaml"))
        for args in readers[1:]:
            r = mixsph(*args)
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertIn(os.path.join(out, "config.yaml") + " is a symbolic link to " + self.secret, r.stderr)
            self.assertNotIn(MARKER, r.stdout + r.stderr)
        os.unlink(os.path.join(out, "config.yaml"))
        os.rename(os.path.join(self.tmp, "config.yaml"), os.path.join(out, "config.yaml"))
        # a campaign: a case's run/ linked out of the root, for its runouts and its case directory
        manifest, root, case = self.campaign_of_one_case()
        run = os.path.join(case, "run")
        shutil.move(run, os.path.join(elsewhere, "run"))
        os.symlink(os.path.join(elsewhere, "run"), run)
        for args, what in ((["extract", "runout", "--campaign", manifest], "campaign root " + root),
                           (["extract", "series", "--campaign", manifest], "campaign root " + root),
                           (["inspect", case], "campaign case directory " + case)):
            r = mixsph(*args)
            self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
            self.assertIn(run + " is a symbolic link to " + os.path.join(elsewhere, "run") + ", out of the " + what,
                          r.stderr)
            r = mixsph(*args, "--follow-symlinks")
            self.assertEqual(r.returncode, 0, r.stderr)
        # a link inside the run is no escape: read as it is
        os.unlink(run)
        shutil.move(os.path.join(elsewhere, "run"), run)
        shutil.move(os.path.join(out, "frames"), os.path.join(out, "frames_real"))
        os.symlink("frames_real", os.path.join(out, "frames"))
        for args in readers:
            self.assertEqual(mixsph(*args).returncode, 0)

    def campaign_of_one_case(self):
        """A finished campaign of one case: (its manifest, its root, the case's directory)."""
        manifest = os.path.join(self.tmp, "m.yaml")
        spit(manifest, manifest_text(cases="cases:\n  - name: one\n", end=0.02))
        r = subprocess.run([BIN, "jobs", "run", manifest], capture_output=True, text=True, timeout=300)
        self.assertEqual(r.returncode, 0, r.stderr)
        root = os.path.join(self.tmp, "camp")
        return manifest, root, [os.path.join(root, d) for d in os.listdir(root) if d.startswith("one-")][0]

    def test_a_campaign_root_with_a_link_leading_out_of_it_is_refused_unless_allowed(self):
        manifest, root, case = self.campaign_of_one_case()
        elsewhere = os.path.join(self.tmp, "elsewhere")
        os.makedirs(elsewhere)
        spit(manifest, manifest_text(cases="cases:\n  - name: one\n", end=0.04))  # more to run

        def refused(link, *extra):
            before = self.listing(elsewhere)
            for action in ("run", "worker", "slurm"):
                args = ["--index", "0"] if action == "worker" else []
                r = subprocess.run([BIN, "jobs", action, manifest, *args, *extra], capture_output=True, text=True,
                                   timeout=300)
                self.assertEqual(r.returncode, 2, action + ": " + r.stderr)
                self.assertIn(link + " is a symbolic link to ", r.stderr)
                self.assertIn("out of the campaign root " + root, r.stderr)
                self.assertIn("--follow-symlinks", r.stderr)
            self.assertEqual(self.listing(elsewhere), before)
        # a case directory, a case's run/, queue.log: each linked out
        for rel in (os.path.basename(case), os.path.join(os.path.basename(case), "run"), "queue.log"):
            p = os.path.join(root, rel)
            shutil.move(p, os.path.join(elsewhere, "moved"))
            os.symlink(os.path.join(elsewhere, "moved"), p)
            refused(p)
            os.unlink(p)
            shutil.move(os.path.join(elsewhere, "moved"), p)
        # a frame of a case's run, three levels down
        frame = os.path.join(case, "run", "frames", "frame_000001.h5")
        shutil.move(frame, os.path.join(elsewhere, "frame.h5"))
        os.symlink(os.path.join(elsewhere, "frame.h5"), frame)
        refused(frame)
        os.unlink(frame)
        shutil.move(os.path.join(elsewhere, "frame.h5"), frame)
        # asked for: the queue and its runs go through the link
        run = os.path.join(case, "run")
        shutil.move(run, os.path.join(elsewhere, "run"))
        os.symlink(os.path.join(elsewhere, "run"), run)
        r = subprocess.run([BIN, "jobs", "run", manifest, "--follow-symlinks"], capture_output=True, text=True,
                           timeout=300)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(json.loads(slurp(os.path.join(elsewhere, "run", "status.json")))["time"], 0.04)


if __name__ == "__main__":
    unittest.main()
