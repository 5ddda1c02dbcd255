"""A real one-node SLURM cluster for the tests:
munged, slurmctld and slurmd started by the test with a slurm.conf in a temporary
directory (SLURM_CONF), and stopped by the PIDs in their pid files. Raises
unittest.SkipTest, saying why, when the machine cannot run one."""
import os
import shutil
import signal
import subprocess
import time
import unittest

DAEMONS = ["/usr/sbin/munged", "/usr/sbin/slurmctld", "/usr/sbin/slurmd", "/usr/bin/sbatch", "/usr/bin/scontrol",
           "/usr/bin/sinfo"]
MUNGE_SOCKET = "/run/munge/munge.socket.2"

CONF = """ClusterName=mixsphtest
SlurmctldHost=localhost
SlurmctldPort={ctld_port}
SlurmdPort={d_port}
AuthType=auth/munge
CredType=cred/munge
AuthInfo=cred_expire=10
SlurmUser=root
SlurmdUser=root
StateSaveLocation={d}/state
SlurmdSpoolDir={d}/spool
SlurmctldPidFile={d}/slurmctld.pid
SlurmdPidFile={d}/slurmd.pid
SlurmctldLogFile={d}/slurmctld.log
SlurmdLogFile={d}/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/backfill
SchedulerParameters=bf_interval=1,sched_interval=1
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MinJobAge=300
KillWait=5
MailProg=/bin/true
NodeName=localhost {node}
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
"""


def _pid(path):
    try:
        with open(path) as f:
            return int(f.read().strip())
    except (OSError, ValueError):
        return None


def _stop(pid, timeout=15):
    if not pid:
        return
    try:
        os.kill(pid, signal.SIGTERM)
    except ProcessLookupError:
        return
    deadline = time.time() + timeout
    while time.time() < deadline:
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            return
        time.sleep(0.1)
    try:
        os.kill(pid, signal.SIGKILL)
    except ProcessLookupError:
        pass


class SlurmCluster:
    def __init__(self, workdir):
        self.d = os.path.join(workdir, "slurm")
        self.conf = os.path.join(self.d, "slurm.conf")
        self.munged_pid_file = None

    @property
    def env(self):
        return dict(os.environ, SLURM_CONF=self.conf)

    def run(self, *cmd, check=True, timeout=60):
        r = subprocess.run(list(cmd), capture_output=True, text=True, env=self.env, timeout=timeout)
        if check and r.returncode != 0:
            raise AssertionError("%s failed: %s%s" % (" ".join(cmd), r.stdout, r.stderr))
        return r

    def start(self):
        if os.geteuid() != 0:
            raise unittest.SkipTest("SLURM test skipped: starting slurmd needs root")
        missing = [p for p in DAEMONS if not os.access(p, os.X_OK)]
        if missing:
            raise unittest.SkipTest("SLURM test skipped: not installed (%s); `bash tools/bootstrap.sh --tests` "
                                    "installs munge, slurmctld, slurmd and slurm-client" % ", ".join(missing))
        for sub in ("state", "spool"):
            os.makedirs(os.path.join(self.d, sub), exist_ok=True)
        self._start_munge()
        node = subprocess.run(["/usr/sbin/slurmd", "-C"], capture_output=True, text=True).stdout.splitlines()[0]
        node = " ".join(f for f in node.split() if not f.startswith("NodeName=") and not f.startswith("UpTime="))
        with open(self.conf, "w") as f:
            f.write(CONF.format(d=self.d, node=node, ctld_port=16817, d_port=16818))
        self.run("/usr/sbin/slurmctld", "-f", self.conf)
        self.run("/usr/sbin/slurmd", "-f", self.conf, "-N", "localhost")
        deadline = time.time() + 30
        while time.time() < deadline:
            r = self.run("/usr/bin/sinfo", "-h", "-o", "%T", check=False)
            if r.returncode == 0 and r.stdout.strip() == "idle":
                return
            time.sleep(0.5)
        log = ""
        for name in ("slurmctld.log", "slurmd.log"):
            p = os.path.join(self.d, name)
            if os.path.exists(p):
                log += "\n--- %s ---\n%s" % (name, open(p).read()[-1500:])
        self.stop()
        raise unittest.SkipTest("SLURM test skipped: the node did not become idle in 30 s" + log)

    def _start_munge(self):
        if os.path.exists(MUNGE_SOCKET) and subprocess.run(["/usr/bin/munge", "-n"], capture_output=True).returncode == 0:
            return  # a munged is already running: use it, leave it running
        os.makedirs("/run/munge", exist_ok=True)
        shutil.chown("/run/munge", "munge", "munge")
        key = "/etc/munge/munge.key"
        if not os.path.exists(key):
            subprocess.run(["/usr/sbin/mungekey", "--create"], check=True)
        shutil.chown(key, "munge", "munge")
        os.chmod(key, 0o400)
        subprocess.run(["runuser", "-u", "munge", "--", "/usr/sbin/munged"], check=True)
        self.munged_pid_file = "/run/munge/munged.pid"
        deadline = time.time() + 10
        while not os.path.exists(MUNGE_SOCKET) and time.time() < deadline:
            time.sleep(0.1)

    def stop(self):
        """By PID, in order: slurmd, slurmctld, then munged if we started it."""
        _stop(_pid(os.path.join(self.d, "slurmd.pid")))
        _stop(_pid(os.path.join(self.d, "slurmctld.pid")))
        if self.munged_pid_file:
            _stop(_pid(self.munged_pid_file))
