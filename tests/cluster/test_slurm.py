"""The Slurm job array of docs/benchmarks.md, run as written: the test starts
a one-node cluster (munge, slurmctld and slurmd on localhost, with a
configuration of its own in a temporary folder), submits the documented
batch script and merge for a small suite in two shards, requeues the first
task while it runs, and checks that the merged runs.csv equals the runs.csv
of one process, timing columns aside.

It needs root (the daemons run as root here) and Debian's slurm-wlm and
munge, which scripts/install-deps.sh installs; elsewhere it is skipped with
the reason."""

import json
import os
import re
import shutil
import signal
import socket
import subprocess
import time

import pytest

from test_bench_resume_cli import untimed, write_suite
from test_terrain_cli import CLI

DOCS = os.environ.get("FOOTFALL_DOCS",
                      os.path.join(os.path.dirname(__file__), "..", "..", "docs", "benchmarks.md"))
DAEMONS = ("munged", "slurmctld", "slurmd", "sbatch", "squeue", "scontrol", "scancel", "sinfo")
PAIRS = 100  # 2 kinds x 100 pairs x 2 scorers = 400 runs: two seconds or more per shard on 2 cores
SHARDS = 2


def why_slurm_cannot_start():
    if os.geteuid() != 0:
        return "starting slurmctld and slurmd on this machine needs root"
    missing = [d for d in DAEMONS if shutil.which(d) is None and
               not os.path.exists(os.path.join("/usr/sbin", d))]
    if missing:
        return "Slurm is not installed (missing " + ", ".join(missing) + \
            "; bash scripts/install-deps.sh installs slurm-wlm and munge)"
    if not os.path.exists("/etc/munge/munge.key"):
        return "munge has no key (/etc/munge/munge.key)"
    return None


def documented_blocks():
    """The batch script and the submission from docs/benchmarks.md, as written."""
    blocks = re.findall(r"```sh\n(.*?)```", open(DOCS).read(), re.S)
    script = [b for b in blocks if b.startswith("#!/bin/bash") and "#SBATCH" in b]
    submit = [b for b in blocks if "sbatch --parsable" in b]
    assert len(script) == 1 and len(submit) == 1, "docs/benchmarks.md: one batch script and one submission"
    return script[0], submit[0]


def sbin(name):
    return shutil.which(name) or os.path.join("/usr/sbin", name)


def free_ports(n):
    socks = [socket.socket() for _ in range(n)]
    for s in socks:
        s.bind(("127.0.0.1", 0))
    ports = [s.getsockname()[1] for s in socks]
    for s in socks:
        s.close()
    return ports


def wait_for(what, condition, timeout_s, poll_s=0.2):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        value = condition()
        if value:
            return value
        time.sleep(poll_s)
    pytest.fail("timed out after %g s waiting for %s" % (timeout_s, what))


class Cluster:
    """munged (unless one already answers), slurmctld and slurmd, stopped on close."""

    def __init__(self, folder):
        self.folder = folder
        self.conf = os.path.join(folder, "slurm.conf")
        self.env = dict(os.environ, SLURM_CONF=self.conf)
        self.started_munge = False
        self.pid_files = []

    def run(self, *args, check=True, **kwargs):
        r = subprocess.run(args, env=self.env, capture_output=True, text=True, timeout=60, **kwargs)
        if check and r.returncode != 0:
            pytest.fail("%s failed (%d): %s%s" % (" ".join(args), r.returncode, r.stdout, r.stderr))
        return r

    def munge_answers(self):
        encoded = subprocess.run(["munge", "-n"], capture_output=True)
        return encoded.returncode == 0 and subprocess.run(
            ["unmunge"], input=encoded.stdout, capture_output=True).returncode == 0

    def write_config(self):
        host = socket.gethostname().split(".")[0]
        ctld_port, slurmd_port = free_ports(2)
        with open("/proc/meminfo") as f:
            mem_mb = int(f.readline().split()[1]) // 1024
        for sub in ("state", "spool"):
            os.makedirs(os.path.join(self.folder, sub), exist_ok=True)
        f = self.folder
        lines = [
            "ClusterName=footfall-test", "SlurmctldHost=" + host,
            "SlurmUser=root", "SlurmdUser=root", "AuthType=auth/munge",
            "StateSaveLocation=%s/state" % f, "SlurmdSpoolDir=%s/spool" % f,
            "SlurmctldPidFile=%s/slurmctld.pid" % f, "SlurmdPidFile=%s/slurmd.pid" % f,
            "SlurmctldLogFile=%s/slurmctld.log" % f, "SlurmdLogFile=%s/slurmd.log" % f,
            "SlurmctldPort=%d" % ctld_port, "SlurmdPort=%d" % slurmd_port,
            "ProctrackType=proctrack/linuxproc", "TaskPlugin=task/none",
            "SelectType=select/cons_tres", "SelectTypeParameters=CR_CPU",
            "ReturnToService=2", "MpiDefault=none", "JobRequeue=1", "KillWait=10",
            "NodeName=%s CPUs=%d RealMemory=%d State=UNKNOWN" % (host, os.cpu_count(), mem_mb // 2),
            "PartitionName=test Nodes=%s Default=YES MaxTime=INFINITE State=UP" % host,
        ]
        with open(self.conf, "w") as out:
            out.write("\n".join(lines) + "\n")

    def start(self):
        self.write_config()
        if not self.munge_answers():
            os.makedirs("/run/munge", exist_ok=True)
            shutil.chown("/run/munge", "munge", "munge")
            subprocess.run(["runuser", "-u", "munge", "--", sbin("munged")], check=True)
            self.started_munge = True
            wait_for("munged to answer", self.munge_answers, 10)
        for daemon in ("slurmctld", "slurmd"):
            self.run(sbin(daemon), "-f", self.conf)
            self.pid_files.append(os.path.join(self.folder, daemon + ".pid"))
        wait_for("the node to be idle",
                 lambda: self.run("sinfo", "-h", "-o", "%t", check=False).stdout.strip() == "idle", 30)

    def stop(self):
        self.run("scancel", "--user=root", check=False)
        pids = []
        for pid_file in self.pid_files + (["/run/munge/munged.pid"] if self.started_munge else []):
            try:
                pids.append(int(open(pid_file).read()))
            except (OSError, ValueError):
                continue
        for pid in pids:
            try:
                os.kill(pid, signal.SIGTERM)
            except ProcessLookupError:
                pass
        for pid in pids:
            deadline = time.monotonic() + 10
            while time.monotonic() < deadline and os.path.exists("/proc/%d" % pid):
                time.sleep(0.1)

    def log(self):
        text = ""
        for name in ("slurmctld.log", "slurmd.log"):
            path = os.path.join(self.folder, name)
            if os.path.exists(path):
                text += "--- %s (last lines)\n%s" % (name, "".join(open(path).readlines()[-20:]))
        return text


@pytest.fixture
def cluster(tmp_path):
    reason = why_slurm_cannot_start()
    if reason:
        pytest.skip(reason)
    c = Cluster(str(tmp_path / "slurm"))
    os.makedirs(c.folder)
    try:
        c.start()
        yield c
    finally:
        c.stop()


def shard_process(shard, folder):
    """The pid of the `footfall bench ... --shard K/N` process running in
    `folder` (the job's), if one runs: other tests may run shards too."""
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            args = open("/proc/%s/cmdline" % pid, "rb").read().split(b"\0")
            cwd = os.readlink("/proc/%s/cwd" % pid)
        except OSError:
            continue
        if b"bench" in args and shard.encode() in args and cwd == str(folder):
            return int(pid)
    return None


def catches_sigterm(pid):
    """True once the process has a handler for SIGTERM (its SigCgt mask, /proc/PID/status)."""
    try:
        for line in open("/proc/%d/status" % pid):
            if line.startswith("SigCgt:"):
                return bool(int(line.split()[1], 16) >> (signal.SIGTERM - 1) & 1)
    except OSError:
        pass
    return False


def task_state(cluster, task):
    return cluster.run("squeue", "-h", "-j", task, "-o", "%T %r", check=False).stdout.strip()


def test_the_documented_job_array_survives_a_requeue_and_merges_to_a_one_process_run(
        cluster, tmp_path):
    script, submit = documented_blocks()
    work = tmp_path / "work"
    work.mkdir()
    (work / "bench.sbatch").write_text(script)
    suite = write_suite(tmp_path / "slurm-suite.json", name="slurm", pairs=PAIRS)
    env = dict(cluster.env, SUITE=suite, SHARDS=str(SHARDS),
               PATH=os.path.dirname(os.path.abspath(CLI)) + os.pathsep + os.environ["PATH"])

    # The docs' submission, as written, then the job id it made.
    r = subprocess.run(["bash", "-c", submit + "\necho \"$jid\""], cwd=work, env=env,
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stdout + r.stderr + cluster.log()
    jid = r.stdout.split()[-1]
    first = "%s_1" % jid

    # Requeue the first task while its bench runs: as soon as it catches
    # SIGTERM (before that the signal would kill it outright), long before it
    # can finish its 200 runs.
    pid = wait_for("the first task's footfall bench",
                   lambda: shard_process("1/%d" % SHARDS, work.resolve()), 60, 0.01)
    wait_for("the first task's bench to catch SIGTERM", lambda: catches_sigterm(pid), 30, 0.01)
    assert os.path.exists("/proc/%d" % pid), "the first shard finished before it could be requeued"
    cluster.run("scontrol", "requeue", first)

    # Held back for the credential lifetime, the task has left a partial folder.
    wait_for("the requeued task to wait", lambda: task_state(cluster, first).startswith("PENDING"), 30)
    info = (work / "out" / "shard1" / "bench.json")
    wait_for("the interrupted shard's partial folder", info.exists, 30)
    assert json.loads(info.read_text())["complete"] is False
    assert (work / "out" / "shard1" / "runs.partial.csv").exists()
    assert "Restarts=1" in cluster.run("scontrol", "show", "job", first).stdout

    # Let it start again now, rather than in two minutes, and wait for the merge.
    cluster.run("scontrol", "update", "jobid=" + first, "StartTime=now")
    wait_for("every job to finish", lambda: cluster.run("squeue", "-h").stdout.strip() == "", 180, 0.5)
    merged = work / "out" / "all" / "runs.csv"
    assert merged.exists(), "no merged runs.csv\n" + "\n".join(
        p.name + ":\n" + p.read_text() for p in sorted(work.glob("slurm-*.out"))) + cluster.log()

    ref = tmp_path / "one-process"
    r = subprocess.run([CLI, "bench", "--suite", suite, "--out", str(ref), "--threads", "2", "--quiet"],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert untimed(merged) == untimed(ref / "runs.csv")
