"""`mixsph jobs slurm` against a real single-node SLURM started by this test: a job
array of small cases completes; a task sent USR1 (SLURM's time-limit warning)
checkpoints, requeues itself and ends with the same frames as an uninterrupted run."""
import json
import os
import shutil
import subprocess
import tempfile
import unittest

from slurm_cluster import SlurmCluster
from support import BIN, slurp, spit
from test_jobs import THREE, assert_matches_straight_run, manifest_text, status, wait_until


class Slurm(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp()
        cls.cluster = SlurmCluster(cls.tmp)
        try:
            cls.cluster.start()
        except BaseException:
            shutil.rmtree(cls.tmp, ignore_errors=True)
            raise

    @classmethod
    def tearDownClass(cls):
        cls.cluster.stop()
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def submit(self, manifest):
        r = subprocess.run([BIN, "jobs", "slurm", manifest, "--submit"], capture_output=True, text=True,
                           env=self.cluster.env, timeout=60)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        return r.stdout.split("submitted job")[-1].strip()

    def diagnostics(self, root):
        out = ""
        for f in sorted(os.listdir(os.path.join(root, "slurm"))):
            if f.endswith(".out"):
                out += "\n--- %s ---\n%s" % (f, slurp(os.path.join(root, "slurm", f))[-1500:])
        return out + self.cluster.run("/usr/bin/scontrol", "show", "job", check=False).stdout[-3000:]

    def test_array_of_three_cases_completes(self):
        # a space in the campaign's path: sbatch splits an unquoted #SBATCH --output at it
        # and refused the whole script ("Invalid directive") before the path was quoted
        d = os.path.join(self.tmp, "array with space")
        os.makedirs(d)
        manifest = os.path.join(d, "campaign.yaml")
        spit(manifest, manifest_text(sweep=THREE) + "slurm: {time_minutes: 5, signal_seconds: 60, throttle: 2}\n")
        job = self.submit(manifest)
        script = slurp(os.path.join(d, "camp", "slurm", "test.sbatch"))
        self.assertIn("#SBATCH --array=0,1,2%2", script)
        self.assertIn("#SBATCH --signal=B:USR1@60", script)
        self.assertIn("#SBATCH --cpus-per-task=1", script)
        try:
            wait_until(lambda: [c["state"] for c in status(manifest)["cases"]] == ["done"] * 3, 240, "three cases", 0.5)
        except AssertionError:
            raise AssertionError("job %s: %s" % (job, self.diagnostics(os.path.join(d, "camp"))))
        for c in status(manifest)["cases"]:
            rec = json.loads(slurp(os.path.join(c["dir"], "job.json")))
            self.assertTrue(rec["attempts"][0]["holder"].startswith("slurm job " + job + "_"), rec["attempts"])
        outs = [f for f in os.listdir(os.path.join(d, "camp", "slurm")) if f.endswith(".out")]
        self.assertEqual(len(outs), 3, outs)  # each task's log where --output, quoted, says
        # nothing left to do: no script, no submission
        r = subprocess.run([BIN, "jobs", "slurm", manifest], capture_output=True, text=True, env=self.cluster.env)
        self.assertEqual(r.returncode, 0)
        self.assertIn("nothing to submit", r.stdout)

    def test_usr1_checkpoints_requeues_and_matches_an_uninterrupted_run(self):
        d = os.path.join(self.tmp, "requeue")
        os.makedirs(d)
        manifest = os.path.join(d, "campaign.yaml")
        spit(manifest, manifest_text(cases="cases:\n  - name: long\n", end=0.8) +
             "slurm: {time_minutes: 10, signal_seconds: 60, throttle: 1}\n")
        job = self.submit(manifest)
        case = status(manifest)["cases"][0]
        run_status = os.path.join(case["dir"], "run", "status.json")

        def progressed():
            try:
                return json.loads(slurp(run_status))["time"] > 0.1
            except (OSError, ValueError):
                return False
        wait_until(progressed, 120, "the case to start", 0.5)
        self.cluster.run("/usr/bin/scancel", "--signal=USR1", "--batch", job + "_0")
        try:
            wait_until(lambda: status(manifest)["cases"][0]["state"] == "done", 300, "the requeued case", 0.5)
        except AssertionError:
            raise AssertionError(self.diagnostics(os.path.join(d, "camp")))
        rec = json.loads(slurp(os.path.join(case["dir"], "job.json")))
        self.assertEqual([a["outcome"] for a in rec["attempts"]], ["interrupted", "done"], rec["attempts"])
        self.assertEqual([a["slurm_restart_count"] for a in rec["attempts"]], ["", "1"])
        self.assertIn("SLURM_RESTART_COUNT=1", slurp(os.path.join(case["dir"], "run", "log.txt")))
        self.assertEqual(status(manifest)["cases"][0]["restarts"], 1)
        assert_matches_straight_run(self, case, d)

    def test_requeue_of_the_task_whose_job_id_is_the_array_id_leaves_its_sibling_running(self):
        # two tasks running at once; the one whose SLURM_JOB_ID equals the array's id is
        # sent USR1: it requeues itself alone (`scontrol requeue <that id>` requeued the
        # whole array, killing and restarting its running sibling)
        d = os.path.join(self.tmp, "array_requeue")
        os.makedirs(d)
        manifest = os.path.join(d, "campaign.yaml")
        two = "cases:\n  - name: a\n    set: {water.viscosity: 0.0011}\n  - name: b\n    set: {water.viscosity: 0.0012}\n"
        spit(manifest, manifest_text(cases=two, end=0.8) +
             "slurm: {time_minutes: 10, signal_seconds: 60, throttle: 2, memory: 500M, extra: [--comment=mixsph-site]}\n")
        job = self.submit(manifest)
        cases = status(manifest)["cases"]

        def sim_time(c):
            try:
                return json.loads(slurp(os.path.join(c["dir"], "run", "status.json")))["time"]
            except (OSError, ValueError, KeyError):
                return 0

        def tasks():  # array task index -> its own job id, of the running tasks
            r = self.cluster.run("/usr/bin/squeue", "-h", "-r", "-j", job, "-t", "RUNNING", "-o", "%K %A", check=False)
            return {int(k): a for k, a in (ln.split() for ln in r.stdout.splitlines() if ln.strip())}
        try:
            wait_until(lambda: len(tasks()) == 2 and all(sim_time(c) > 0.05 for c in cases), 180,
                       "both tasks running", 0.5)
        except AssertionError:
            raise AssertionError(self.diagnostics(os.path.join(d, "camp")))
        running = tasks()
        self.assertIn(job, running.values(), running)  # one task has the array's own id
        target = [k for k, a in running.items() if a == job][0]
        sibling = 1 - target
        # the site's directives reached SLURM
        shown = self.cluster.run("/usr/bin/scontrol", "show", "job", job + "_%d" % sibling).stdout
        self.assertIn("Comment=mixsph-site", shown)
        self.assertRegex(shown, r"MinMemoryNode=500M")
        self.assertLess(sim_time(cases[sibling]), 0.8)  # still running when the signal goes
        self.cluster.run("/usr/bin/scancel", "--signal=USR1", "--batch", "%s_%d" % (job, target))
        try:
            wait_until(lambda: [c["state"] for c in status(manifest)["cases"]] == ["done"] * 2, 300,
                       "both cases", 0.5)
        except AssertionError:
            raise AssertionError(self.diagnostics(os.path.join(d, "camp")))
        recs = [json.loads(slurp(os.path.join(c["dir"], "job.json"))) for c in cases]
        self.assertEqual([a["outcome"] for a in recs[target]["attempts"]], ["interrupted", "done"])
        # the sibling started once, ran through and was never requeued
        self.assertEqual([a["outcome"] for a in recs[sibling]["attempts"]], ["done"], recs[sibling]["attempts"])
        self.assertEqual([a["slurm_restart_count"] for a in recs[sibling]["attempts"]], [""])
        out = slurp(os.path.join(d, "camp", "slurm", "%s_%d.out" % (job, sibling)))
        self.assertEqual(out.count("task %d of job %s" % (sibling, job)), 1, out)
        self.assertEqual(status(manifest)["cases"][sibling]["restarts"], 0)
        for c in cases:
            assert_matches_straight_run(self, c, d)


if __name__ == "__main__":
    unittest.main()
