"""The campaign queue as users meet it (issue 6): a strict manifest, cases run W at a
time, SIGTERM and kill -9 of the runner with exact resume, two runners on one manifest,
stale locks, failures classified, and `jobs status` for people and scripts."""
import glob
import json
import os
import shutil
import signal
import socket
import subprocess
import tempfile
import time
import unittest

import numpy as np
import h5py

from support import BIN, SRC, slurp, spit

DAM = os.path.join(SRC, "configs", "dam_break.yaml")
# ~800 water particles; 0.16 s is 4000 steps, about 2 s a case on one thread
SMALL = {"resolution.dx": 0.0028575, "numerics.dt": 4e-5, "time.end": 0.16, "output.every": 0.02,
         "checkpoint.every": 0.02}


def manifest_text(cases="", sweep="", defaults_extra="", end=None, root="camp"):
    s = dict(SMALL)
    if end is not None:
        s["time.end"] = end
    sets = ", ".join("%s: %r" % kv for kv in s.items())
    return ("campaign: test\nroot: %s\nbase: %s\ndefaults:\n  set: {%s}\n  threads: 1\n  retries: 1\n%s"
            "%s%s" % (root, DAM, sets, defaults_extra, cases, sweep))


THREE = "sweep:\n  water.viscosity: [0.001, 0.002, 0.004]\n"


def jobs(*args, timeout=600):
    return subprocess.run([BIN, "jobs", *args], capture_output=True, text=True, timeout=timeout)


def status(manifest):
    r = jobs("status", manifest, "--json")
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


def wait_until(pred, timeout=120, what="condition", interval=0.1, while_running=None):
    """Until pred() holds: with `while_running`, the process that is to make it so, for as
    long as that process runs, however slow this machine (a hang is the test's timeout's
    to catch); otherwise for at most `timeout` seconds."""
    deadline = time.time() + timeout
    while while_running is not None or time.time() < deadline:
        if pred():
            return
        if while_running is not None and while_running.poll() is not None:
            if pred():
                return
            raise AssertionError("%s ended (exit %d) before %s" % (while_running.args[:3], while_running.returncode,
                                                                    what))
        time.sleep(interval)
    raise AssertionError("timed out waiting for " + what)


def frame_bytes(run_dir):
    out = {}
    for f in sorted(glob.glob(os.path.join(run_dir, "frames", "frame_*.h5"))):
        with h5py.File(f, "r") as h:
            out[os.path.basename(f)] = {k: h["water"][k][...].tobytes() for k in h["water"]}
    return out


def assert_matches_straight_run(test, case, scratch):
    """A case's frames equal, byte for byte, those of one uninterrupted run of its
    resolved config (CASE/case.yaml), made in `scratch`."""
    ref = os.path.join(scratch, "straight_" + case["name"])
    r = subprocess.run([BIN, "run", os.path.join(case["dir"], "case.yaml"), "--out", ref, "--threads", "1"],
                       capture_output=True, text=True, timeout=300)
    test.assertEqual(r.returncode, 0, r.stderr)
    a, b = frame_bytes(os.path.join(case["dir"], "run")), frame_bytes(ref)
    test.assertEqual(sorted(a), sorted(b))
    for f in b:
        test.assertEqual(a[f], b[f], "%s: frame %s differs from the uninterrupted run" % (case["name"], f))


class Jobs(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()
        self.manifest = os.path.join(self.tmp, "campaign.yaml")

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def write(self, text):
        spit(self.manifest, text)

    def start_runner(self, *extra):
        return subprocess.Popen([BIN, "jobs", "run", self.manifest, *extra], stdout=subprocess.DEVNULL,
                                stderr=subprocess.PIPE, text=True)

    def assertMatchesStraightRun(self, case):
        assert_matches_straight_run(self, case, self.tmp)

    def test_bad_manifest_lists_every_error_and_writes_nothing(self):
        self.write("campaign: test\nroot: camp\nbase: %s\nworkers: 3\n"
                   "cases:\n  - name: ../evil\n    set: {water.viscosity: 1}\n"
                   "  - name: ok\n    set: {water.viscosity: -1, water.visc: 2}\n"
                   "zip:\n  water.viscosity: [0.001, 0.002]\n  water.density: [1000]\n" % DAM)
        r = jobs("run", self.manifest)
        self.assertEqual(r.returncode, 2, r.stderr)
        m = self.manifest
        self.assertIn(m + ":4:1: workers: unknown key", r.stderr)
        self.assertIn(m + ":6:11: cases[0].name: '../evil' is not a safe name", r.stderr)
        self.assertIn(m + ":9:32: cases[1].set.water.visc: unknown config key", r.stderr)
        self.assertIn(m + ":9:28: water.viscosity: case ok: value -1 out of range", r.stderr)
        self.assertIn(m + ":12:18: zip.water.density: has 1 values", r.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.tmp, "camp")))
        # a value the config schema refuses points at the manifest line that set it
        self.write(manifest_text(cases="cases:\n  - name: ok\n    set: {water.viscosity: -1}\n"))
        r = jobs("run", self.manifest)
        self.assertEqual(r.returncode, 2)
        self.assertIn(m + ":10:28: water.viscosity: case ok: value -1 out of range", r.stderr)
        for root in ("/tmp/elsewhere", "../up", "a/../../b"):
            self.write(manifest_text(sweep=THREE, root=root))
            r = jobs("status", self.manifest)
            self.assertEqual(r.returncode, 2, root)
            self.assertIn(m + ":2:7: root:", r.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.tmp, "camp")))
        # a --root that cannot be made is the user's path: exit 2 (it was "internal error")
        self.write(manifest_text(sweep=THREE))
        blocker = os.path.join(self.tmp, "a_file")
        spit(blocker, "")
        for action in (["run"], ["slurm"], ["worker", "--index", "0"]):
            r = jobs(*action[:1], self.manifest, "--root", os.path.join(blocker, "camp"), *action[1:])
            self.assertEqual(r.returncode, 2, action)
            self.assertIn("cannot create the campaign root " + os.path.join(blocker, "camp"), r.stderr)

    def test_ids_are_stable_names_readable_duplicates_run_once(self):
        self.write(manifest_text(cases="cases:\n  - name: same_as_sweep\n    set: {water.viscosity: 0.002}\n",
                                 sweep=THREE))
        a, b = status(self.manifest), status(self.manifest)
        self.assertEqual([c["id"] for c in a["cases"]], [c["id"] for c in b["cases"]])
        self.assertEqual([c["name"] for c in a["cases"]], ["same_as_sweep", "viscosity_0.001", "viscosity_0.004"])
        for c in a["cases"]:
            self.assertEqual(os.path.basename(c["dir"]), c["name"] + "-" + c["id"][:8])
            self.assertEqual(c["state"], "pending")
        self.assertEqual(len(a["duplicates"]), 1)
        self.assertIn("viscosity_0.002 resolves to the same config as case same_as_sweep", a["duplicates"][0])
        # a SLURM task pinned to an id refuses a case that moved to its index
        r = jobs("worker", self.manifest, "--index", "0", "--id", a["cases"][1]["id"])
        self.assertEqual(r.returncode, 2)
        self.assertIn("the manifest changed since the sbatch script was written", r.stderr)
        # a name longer than the table's usual 40 columns widens the column, not the row
        self.write(manifest_text(cases="cases:\n  - name: %s\n    set: {water.viscosity: 0.002}\n" % ("n" * 60),
                                 sweep=THREE))
        table = jobs("status", self.manifest).stdout.splitlines()
        column = table[1].index("STATE")
        self.assertEqual([line[column:column + 7] for line in table[2:5]], ["pending"] * 3, "\n".join(table))
        over = str(len(os.sched_getaffinity(0)) + 1)  # more workers x threads than cores is refused
        self.assertEqual(jobs("run", self.manifest, "--workers", over).returncode, 2)

    def test_a_campaign_whose_end_time_moves_on_resumes_its_cases(self):
        # a later time.end gave every case a new id, and `jobs run` ran them all again
        # from t = 0 in new directories (before commit 9d4422f)
        self.write(manifest_text(sweep="sweep:\n  water.viscosity: [0.001, 0.002]\n", end=0.08))
        started = time.time()
        self.assertEqual(jobs("run", self.manifest, "--workers", "2", "--oversubscribe").returncode, 0)
        elapsed = time.time() - started
        before = status(self.manifest)["cases"]
        self.assertEqual([c["state"] for c in before], ["done", "done"])
        # each case's wall time is its process's, inside the queue's own
        for c in before:
            self.assertTrue(0 < c["wall_seconds"] <= elapsed, (c["wall_seconds"], elapsed))
        self.assertIn("wall time of the queue's runs so far", jobs("status", self.manifest).stdout)
        self.write(manifest_text(sweep="sweep:\n  water.viscosity: [0.001, 0.002]\n", end=0.16))
        after = status(self.manifest)["cases"]
        self.assertEqual([c["dir"] for c in after], [c["dir"] for c in before])
        self.assertEqual([c["state"] for c in after], ["pending", "pending"])
        self.assertIn("done to 0.08 s; the manifest ends at 0.16 s", after[0]["message"])
        r = jobs("run", self.manifest, "--workers", "2", "--oversubscribe")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("case.yaml follows the manifest: time.end: was 0.08, now 0.16", r.stderr)
        for c in status(self.manifest)["cases"]:
            self.assertEqual((c["state"], c["restarts"]), ("done", 1))
            self.assertMatchesStraightRun(c)  # the extended case is the run to 0.16 s
        # moved back, or to an end its run's last step already covers (the run stops at the
        # first step at or past the end: 0.15999 s is step 4000 of 4e-5 s too), nothing runs
        for end in (0.08, 0.15999):
            self.write(manifest_text(sweep="sweep:\n  water.viscosity: [0.001, 0.002]\n", end=end))
            self.assertEqual([c["state"] for c in status(self.manifest)["cases"]], ["done", "done"], end)

    def test_a_renamed_case_goes_on_where_it_ran_and_an_edited_one_leaves_its_old_run(self):
        # renaming a case used to start it again from t = 0 in a new directory
        self.write(manifest_text(cases="cases:\n  - {name: one, set: {water.viscosity: 0.002}}\n"))
        self.assertEqual(jobs("run", self.manifest).returncode, 0)
        ran = status(self.manifest)["cases"][0]
        self.write(manifest_text(cases="cases:\n  - {name: uno, set: {water.viscosity: 0.002}}\n"))
        renamed = status(self.manifest)
        self.assertEqual((renamed["cases"][0]["dir"], renamed["cases"][0]["state"]), (ran["dir"], "done"))
        self.assertIn("case uno ran before under another name: it goes on in " + os.path.basename(ran["dir"]),
                      renamed["duplicates"])
        self.assertEqual(renamed["other_case_directories"], [])
        r = jobs("run", self.manifest)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(status(self.manifest)["cases"][0]["attempts"], 1)  # nothing ran again
        # an edited setting is another case: the old run is named, and left as it is
        self.write(manifest_text(cases="cases:\n  - {name: uno, set: {water.viscosity: 0.003}}\n"))
        edited = status(self.manifest)
        self.assertEqual(edited["cases"][0]["state"], "pending")
        self.assertEqual(edited["other_case_directories"], [os.path.basename(ran["dir"])])
        self.assertIn("belongs to no case of this manifest", jobs("status", self.manifest).stdout)

    def test_a_damaged_job_record_or_case_config_is_kept_aside_and_the_case_goes_on(self):
        # an unreadable job.json was overwritten by a fresh record, its contents lost
        self.write(manifest_text(cases="cases:\n  - name: one\n"))
        self.assertEqual(jobs("run", self.manifest).returncode, 0)
        case = status(self.manifest)["cases"][0]
        spit(os.path.join(case["dir"], "job.json"), "{\"attempts\": [")
        r = jobs("run", self.manifest)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("job.json cannot be read; kept as job.json.damaged", r.stderr)
        self.assertEqual(slurp(os.path.join(case["dir"], "job.json.damaged")), "{\"attempts\": [")
        after = status(self.manifest)["cases"][0]
        self.assertEqual((after["state"], after["restarts"]), ("done", 1))  # resumed, not run again
        # an unreadable case.yaml failed the case as bad input; the queue wrote it from the
        # manifest, which still holds it: written again, the damaged one kept
        spit(os.path.join(case["dir"], "case.yaml"), "case: [broken")
        self.write(manifest_text(cases="cases:\n  - name: one\n", end=0.2))
        r = jobs("run", self.manifest)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("kept as case.yaml.damaged and written again from the manifest", r.stderr)
        self.assertEqual(slurp(os.path.join(case["dir"], "case.yaml.damaged")), "case: [broken")
        self.assertEqual(status(self.manifest)["cases"][0]["state"], "done")

    def test_a_case_whose_run_directory_is_busy_waits_and_is_not_failed(self):
        # a `mixsph run` still in the case's run directory (a killed runner's process
        # writing its last checkpoint, or a user's own) makes the case's run exit 5; the
        # queue tries again later instead of failing the case as bad input
        self.write(manifest_text(cases="cases:\n  - name: one\n"))
        case = status(self.manifest)["cases"][0]
        os.makedirs(case["dir"])
        # the case's own config, as the queue would write it, run further than the case
        sets = [a for k, v in SMALL.items() for a in ("--set", "%s=%r" % (k, v))]
        resolved = subprocess.run([BIN, "check", DAM, *sets], capture_output=True, text=True, check=True).stdout
        spit(os.path.join(case["dir"], "case.yaml"), resolved)
        foreign = subprocess.Popen([BIN, "run", os.path.join(case["dir"], "case.yaml"), "--out",
                                    os.path.join(case["dir"], "run"), "--threads", "1", "--set", "time.end=100"],
                                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        wait_until(lambda: os.path.exists(os.path.join(case["dir"], "run", "status.json")), what="the foreign run",
                   while_running=foreign)
        runner = self.start_runner("--backoff", "0.5")
        wait_until(lambda: "in use by another process" in status(self.manifest)["cases"][0]["message"],
                   what="the queue to find the directory busy", while_running=runner)
        self.assertEqual(status(self.manifest)["cases"][0]["state"], "pending")
        foreign.send_signal(signal.SIGTERM)
        foreign.wait(timeout=60)
        # once free, the case resumes from where the other run stopped and ends
        _, err = runner.communicate(timeout=600)
        runner.stderr.close()
        self.assertEqual(runner.returncode, 0, err)
        after = status(self.manifest)["cases"][0]
        self.assertEqual(after["state"], "done", err)
        self.assertEqual(after["attempts"], 2)  # the busy one, then the one that ran

    def test_sigterm_then_kill_9_of_the_runner_resume_exactly(self):
        self.write(manifest_text(sweep=THREE, end=0.4))
        # two cases at once, on a machine of one core too
        p = self.start_runner("--workers", "2", "--oversubscribe")
        wait_until(lambda: sum(c["state"] == "running" and c["time"] > 0.05 for c in status(self.manifest)["cases"]) == 2,
                   what="two cases running", while_running=p)
        p.send_signal(signal.SIGTERM)
        _, err = p.communicate(timeout=600)
        self.assertEqual(p.returncode, 3, err)
        states = [c["state"] for c in status(self.manifest)["cases"]]
        self.assertEqual(sorted(states), ["interrupted", "interrupted", "pending"], err)
        # kill -9: the runner cannot tell anyone; its cases see it die and stop after a checkpoint
        p = self.start_runner("--workers", "2", "--oversubscribe")
        wait_until(lambda: any(c["state"] == "running" and c["restarts"] >= 1
                               for c in status(self.manifest)["cases"]), what="a resumed case", while_running=p)
        time.sleep(1.0)
        p.kill()
        p.communicate()
        wait_until(lambda: not subprocess.run(["pgrep", "-f", "run.*" + self.tmp], capture_output=True).stdout,
                   what="the cases to stop")
        self.assertIn("lost", [c["state"] for c in status(self.manifest)["cases"]])
        r = jobs("run", self.manifest, "--workers", "2", "--oversubscribe")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("took over the lock", r.stderr)
        final = status(self.manifest)["cases"]
        self.assertEqual([c["state"] for c in final], ["done"] * 3)
        self.assertGreaterEqual(max(c["restarts"] for c in final), 2)
        for c in final:
            self.assertMatchesStraightRun(c)
        # finished cases are never run again
        attempts = [c["attempts"] for c in final]
        self.assertEqual(jobs("run", self.manifest).returncode, 0)
        self.assertEqual([c["attempts"] for c in status(self.manifest)["cases"]], attempts)
        rec = json.loads(slurp(os.path.join(final[0]["dir"], "job.json")))
        for key in ("manifest_path", "manifest_sha256", "config_sha256", "version", "git_revision"):
            self.assertTrue(rec[key], key)
        self.assertTrue(all(a["host"] and a["start"] > 0 for a in rec["attempts"]))

    def test_two_runners_never_run_a_case_twice(self):
        self.write(manifest_text(sweep="sweep:\n  water.viscosity: [0.001, 0.002, 0.003, 0.004]\n"))
        a, b = self.start_runner(), self.start_runner()
        _, ea = a.communicate(timeout=600)
        _, eb = b.communicate(timeout=600)
        self.assertEqual((a.returncode, b.returncode), (0, 0), ea + eb)
        cases = status(self.manifest)["cases"]
        self.assertEqual([c["state"] for c in cases], ["done"] * 4)
        self.assertEqual([c["attempts"] for c in cases], [1] * 4, ea + eb)
        holders = {json.loads(slurp(os.path.join(c["dir"], "job.json")))["attempts"][0]["pid"] for c in cases}
        self.assertEqual(len(holders), 4)

    def test_stale_and_dead_locks_are_taken_over_a_live_one_is_not(self):
        self.write(manifest_text(sweep=THREE))
        cases = status(self.manifest)["cases"]
        now = time.time()
        p = subprocess.Popen(["true"])  # its PID is free once it exited
        p.wait()
        locks = [{"host": socket.gethostname(), "pid": p.pid, "child_pid": 0, "start": now - 50, "heartbeat": now - 1,
                  "holder": "local runner"},
                 {"host": "other-node", "pid": 1, "child_pid": 0, "start": now - 900, "heartbeat": now - 600,
                  "holder": "slurm job 7_1"},
                 {"host": "other-node", "pid": 1, "child_pid": 0, "start": now, "heartbeat": now,
                  "holder": "slurm job 7_2"}]
        for c, lock in zip(cases, locks):
            os.makedirs(c["dir"])
            spit(os.path.join(c["dir"], "lock"), json.dumps(lock))

        def beat():  # the live holder's heartbeat, as it refreshes it
            spit(os.path.join(cases[2]["dir"], "lock"), json.dumps(dict(locks[2], heartbeat=time.time())))
        st = [c["state"] for c in status(self.manifest)["cases"]]
        self.assertEqual(st, ["lost", "lost", "running"])
        beat()
        r = jobs("worker", self.manifest, "--index", "2")  # the live holder keeps its case
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("run by slurm job 7_2", r.stderr)
        for i in (0, 1):
            r = jobs("worker", self.manifest, "--index", str(i))
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("took over the lock of " + locks[i]["holder"], r.stderr)
        beat()
        self.assertEqual([c["state"] for c in status(self.manifest)["cases"]], ["done", "done", "running"])
        self.assertIn("took over the lock", slurp(os.path.join(self.tmp, "camp", "queue.log")))
        # a lock file that is not JSON holds nothing: said so, not as "pid 0 on ?"
        spit(os.path.join(cases[2]["dir"], "lock"), "{ torn")
        lost = status(self.manifest)["cases"][2]
        self.assertEqual(lost["state"], "lost")
        self.assertIn("its lock file could not be read", lost["message"])
        r = jobs("worker", self.manifest, "--index", "2")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("took over a lock file that could not be read", r.stderr)

    def test_a_heartbeat_ahead_of_the_clock_is_trusted_no_further_than_the_locks_interval(self):
        # a lock on another host whose heartbeat lay far in the future blocked its case for
        # ever (live until the clock caught up). A heartbeat ahead by less than the lock's
        # stated interval is a clock that is a little off: its holder keeps the case.
        self.write(manifest_text(sweep=THREE))
        cases = status(self.manifest)["cases"]
        lock = {"host": "other-node", "pid": 1, "child_pid": 0, "holder": "slurm job 8_1"}
        ahead = [(1e9, None), (60, 30), (60, 120)]  # (s ahead, stale_after stated)

        def write_locks(which):
            for i in which:
                by, stated = ahead[i]
                now = time.time()
                extra = {} if stated is None else {"stale_after": stated}
                spit(os.path.join(cases[i]["dir"], "lock"),
                     json.dumps(dict(lock, start=now, heartbeat=now + by, **extra)))
        for c in cases:
            os.makedirs(c["dir"])
        write_locks((0, 1, 2))
        st = status(self.manifest)["cases"]
        self.assertEqual([c["state"] for c in st], ["lost", "lost", "running"])
        self.assertIn("heartbeat 1e+09 s ahead of this host's clock", st[0]["message"])
        r = jobs("worker", self.manifest, "--index", "2")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("run by slurm job 8_1", r.stderr)
        for i in (0, 1):
            r = jobs("worker", self.manifest, "--index", str(i))
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("took over the lock of slurm job 8_1", r.stderr)
            self.assertIn(" s ahead of this host's clock", r.stderr)
        write_locks((2,))  # as its holder refreshes it (the cases above took a while)
        self.assertEqual([c["state"] for c in status(self.manifest)["cases"]], ["done", "done", "running"])

    def test_failures_are_classified_and_do_not_stop_the_others(self):
        blowup = ("cases:\n  - name: blows_up\n    set: {water.sound_speed: 0.3, numerics.dt: 2.0e-4, numerics.cfl: 1,"
                  " time.end: 2, tank.height: 0.115}\n    retries: 3\n"
                  # a viscosity each: cases that differ only in time.end would be one run
                  "  - name: killed\n    set: {time.end: 1.0, water.viscosity: 0.0011}\n    retries: 1\n"
                  "  - name: crashed\n    set: {time.end: 0.9, water.viscosity: 0.0012}\n    retries: 0\n"
                  "  - name: fine\n")
        self.write(manifest_text(cases=blowup))
        p = self.start_runner("--workers", "2", "--backoff", "0.5", "--oversubscribe")
        dirs = {c["name"]: c["dir"] for c in status(self.manifest)["cases"]}

        def run_status(name):
            try:
                return json.loads(slurp(os.path.join(dirs[name], "run", "status.json")))
            except (OSError, ValueError):
                return {}
        for name, sig in (("killed", signal.SIGKILL), ("crashed", signal.SIGSEGV)):
            # a kill from outside (resumed, counted as a retry), a crash (internal error)
            wait_until(lambda: run_status(name).get("time", 0) > 0.1, what="the case to " + name, while_running=p)
            os.kill(run_status(name)["pid"], sig)
        killed_dir = dirs["killed"]
        _, err = p.communicate(timeout=600)
        self.assertEqual(p.returncode, 4, err)  # a case failed
        cases = {c["name"]: c for c in status(self.manifest)["cases"]}
        self.assertEqual(cases["blows_up"]["state"], "failed")
        self.assertEqual(cases["blows_up"]["attempts"], 1)  # physics failures are not retried unless asked
        self.assertIn("physics failure", cases["blows_up"]["message"])
        self.assertEqual(cases["killed"]["state"], "done")  # killed from outside: resumed
        self.assertEqual(cases["killed"]["attempts"], 2)
        self.assertEqual(cases["killed"]["restarts"], 1)
        self.assertEqual(cases["fine"]["state"], "done")
        self.assertEqual(cases["crashed"]["state"], "failed")  # retries: 0
        self.assertIn("internal error, SIGSEGV (signal 11)", cases["crashed"]["message"])
        rec = json.loads(slurp(os.path.join(killed_dir, "job.json")))
        self.assertEqual([a["outcome"] for a in rec["attempts"]], ["killed", "done"])
        table = jobs("status", self.manifest)
        self.assertEqual(table.returncode, 0)
        self.assertRegex(table.stdout, r"blows_up-\w+\s+failed .*physics failure")

    def test_status_keeps_each_case_on_one_row_whatever_its_message(self):
        # a failure message longer than a terminal line, with a newline in it: the table
        # shows one row per case and the summary on its own; --json keeps the message whole
        self.write(manifest_text(sweep=THREE))
        cases = status(self.manifest)["cases"]
        message = "bad input: line one\nline two \u00e9" + "x" * 900
        for c in cases[:2]:
            os.makedirs(c["dir"])
            spit(os.path.join(c["dir"], "job.json"),
                 json.dumps({"campaign": "test", "name": c["name"], "id": c["id"], "final_state": "failed",
                             "message": message, "attempts": []}))
        r = jobs("status", self.manifest)
        self.assertEqual(r.returncode, 0, r.stderr)
        lines = r.stdout.splitlines()
        for c in cases:
            rows = [ln for ln in lines if os.path.basename(c["dir"]) in ln]
            self.assertEqual(len(rows), 1, r.stdout)
            self.assertTrue(rows[0].startswith(os.path.basename(c["dir"]) + " "), rows[0])
        self.assertIn("2 failed, 1 pending", lines)
        failed = [ln for ln in lines if " failed " in ln]
        self.assertEqual(len(failed), 2)
        for ln in failed:
            self.assertIn("bad input: line one line two \u00e9xxx", ln)
            self.assertTrue(ln.endswith("..."), ln)
            self.assertLess(len(ln), 400)
        self.assertEqual(len(lines), 1 + 1 + 3 + 2)  # title, header, cases, summary, cost
        self.assertEqual([c["message"] for c in status(self.manifest)["cases"]], [message, message, ""])

    def test_slurm_script_requeues_its_own_task_and_writes_validated_site_directives(self):
        site = ("slurm: {time_minutes: 5, account: proj-42, qos: normal, memory: 4G, constraint: 'intel&(a|b)',\n"
                "        extra: [--mail-type=END, --comment=mixsph]}\n")
        self.write(manifest_text(sweep=THREE) + site)
        r = jobs("slurm", self.manifest)
        self.assertEqual(r.returncode, 0, r.stderr)
        script = slurp(os.path.join(self.tmp, "camp", "slurm", "test.sbatch"))
        # one task's SLURM_JOB_ID is the array's id, which scontrol reads as the whole array
        self.assertIn('scontrol requeue "${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}"', script)
        self.assertNotIn('requeue "${SLURM_JOB_ID}"', script)
        directives = [ln for ln in script.splitlines() if ln.startswith("#SBATCH")]
        for d in ('#SBATCH --account="proj-42"', '#SBATCH --qos="normal"', "#SBATCH --mem=4G",
                  '#SBATCH --constraint="intel&(a|b)"', "#SBATCH --mail-type=END", "#SBATCH --comment=mixsph"):
            self.assertIn(d, directives)
        self.assertNotIn("--follow-symlinks", script)
        r = jobs("slurm", self.manifest, "--follow-symlinks")  # passed on to every task's worker
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertRegex(slurp(os.path.join(self.tmp, "camp", "slurm", "test.sbatch")),
                         r"jobs worker .* --follow-symlinks")
        # each refused, naming its key and line; nothing written
        shutil.rmtree(os.path.join(self.tmp, "camp"))
        bad = ("slurm: {account: 'a b', qos: ../q, memory: 4 GB, constraint: 'x;rm',\n"
               "        extra: [--arr=0-9, \"--comment=a\\nb\", -A, '--mail-user=x y', --time=5, 3]}\n")
        self.write(manifest_text(sweep=THREE) + bad)
        r = jobs("slurm", self.manifest)
        self.assertEqual(r.returncode, 2, r.stderr)
        m = self.manifest
        self.assertIn(m + ":10:18: slurm.account: not a valid account name", r.stderr)
        self.assertIn(m + ":10:30: slurm.qos: not a valid QoS name", r.stderr)
        self.assertIn(m + ":10:44: slurm.memory: expected a size such as 4G", r.stderr)
        self.assertIn(m + ":10:62: slurm.constraint: not a node-feature expression", r.stderr)
        self.assertIn("slurm.extra: --arr: the script sets --array itself", r.stderr)
        self.assertIn("slurm.extra: --time: the script sets --time itself", r.stderr)
        self.assertEqual(r.stderr.count("is not one sbatch long option"), 4, r.stderr)
        self.assertIn("'--comment=a?b' is not one", r.stderr)  # shown on one line
        self.assertFalse(os.path.exists(os.path.join(self.tmp, "camp")))


if __name__ == "__main__":
    unittest.main()
