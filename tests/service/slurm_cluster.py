"""A throwaway single-node Slurm (slurmctld + slurmd) on 127.0.0.1, for the Slurm executor's tests.

auth/none and cred/none: no munged to start. Free ports, a temporary folder for its state and logs,
every daemon started in the foreground under its own session and stopped by its PID (never by name).
`Cluster.start()` raises `Unavailable` when Slurm is not installed or does not come up: the caller
reports the test as skipped then.

Where the host has a writable cgroup v1 memory controller, the cluster enforces `--mem` as a real
one does (task/cgroup, ConstrainRAMSpace, memory a consumable resource): a job past its limit is
killed by the kernel's out-of-memory handler and ends OUT_OF_MEMORY. Elsewhere (cgroup v2 only, a
read-only /sys/fs/cgroup), or when slurmd will not start that way, it runs without
(`enforces_memory` False) and jobs may use any memory.
"""
import os
import shutil
import signal
import socket
import subprocess
import tempfile
import time


class Unavailable(Exception):
    pass


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def real_memory_mb():
    with open("/proc/meminfo") as meminfo:
        for line in meminfo:
            if line.startswith("MemTotal:"):
                return int(line.split()[1]) // 1024 * 9 // 10
    return 1000


CONFIG = """ClusterName=slopesphtest
SlurmctldHost={host}(127.0.0.1)
SlurmctldPort={ctld_port}
SlurmdPort={d_port}
AuthType=auth/none
CredType=cred/none
SlurmUser=root
SlurmdUser=root
StateSaveLocation={d}/state
SlurmdSpoolDir={d}/spool
SlurmctldPidFile={d}/run/slurmctld.pid
SlurmdPidFile={d}/run/slurmd.pid
SlurmctldLogFile={d}/log/slurmctld.log
SlurmdLogFile={d}/log/slurmd.log
ProctrackType=proctrack/linuxproc
{task_and_memory}SelectType=select/cons_tres
SchedulerType=sched/backfill
SchedulerParameters=batch_sched_delay=0,sched_min_interval=100000
MpiDefault=none
MailProg=/bin/true
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MinJobAge=3600
KillWait=2
MaxArraySize={max_array}
ReturnToService=2
NodeName={host} NodeAddr=127.0.0.1 CPUs={cpus} RealMemory={memory} State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
"""


# task/none, memory not tracked: no job is ever limited.
WITHOUT_MEMORY_LIMITS = "TaskPlugin=task/none\nSelectTypeParameters=CR_Core\n"
# A job gets DefMemPerCPU unless it asks (`--mem`), far above what the tests' runs use (< 50 MB).
# MinRAMSpace: Slurm's floor of 30 MB under any --mem would be above a tiny run's charge
# (10-14 MB).
WITH_MEMORY_LIMITS = ("TaskPlugin=task/cgroup\nSelectTypeParameters=CR_Core_Memory\n"
                      "DefMemPerCPU=1000\n")
CGROUP_CONFIG = """CgroupPlugin=cgroup/v1
CgroupMountpoint=/sys/fs/cgroup
ConstrainRAMSpace=yes
MinRAMSpace=1
ConstrainSwapSpace=yes
AllowedSwapSpace=0
"""
MEMORY_CGROUP = "/sys/fs/cgroup/memory"


def memory_cgroup_writable():
    """A cgroup v1 memory controller that slurmd can make job cgroups in."""
    return (os.path.exists(os.path.join(MEMORY_CGROUP, "memory.limit_in_bytes"))
            and os.access(MEMORY_CGROUP, os.W_OK))


class Cluster:
    def __init__(self, max_array_size=1001):
        self.dir = tempfile.mkdtemp(prefix="slopesph-slurm-")
        self.max_array_size = max_array_size
        self.env = dict(os.environ, SLURM_CONF=os.path.join(self.dir, "slurm.conf"))
        self.daemons = []  # Popen objects, started in this order
        self.enforces_memory = False
        self.host = socket.gethostname().split(".")[0]
        # slurmd's cgroup of this node, removed at stop() unless it was there before.
        self.node_cgroup = os.path.join(MEMORY_CGROUP, "slurm_" + self.host)
        self.node_cgroup_existed = os.path.exists(self.node_cgroup)

    def run(self, *args, check=True):
        result = subprocess.run(list(args), env=self.env, capture_output=True, text=True,
                                timeout=30)
        if check and result.returncode != 0:
            raise RuntimeError("%s failed: %s" % (" ".join(args), result.stderr.strip()))
        return result.stdout

    def start(self):
        for tool in ("slurmctld", "slurmd", "sbatch", "squeue", "scancel", "scontrol"):
            if shutil.which(tool) is None and not os.path.exists("/usr/sbin/" + tool):
                raise Unavailable(tool + " is not installed (deploy/install-deps.sh installs it)")
        for sub in ("state", "spool", "run", "log"):
            os.makedirs(os.path.join(self.dir, sub))
        if memory_cgroup_writable():
            try:
                return self._start_daemons(memory_limits=True)
            except Unavailable:
                self._stop_daemons()  # and once more without
        try:
            return self._start_daemons(memory_limits=False)
        except Unavailable:
            self.stop()
            raise

    def _start_daemons(self, memory_limits):
        with open(self.env["SLURM_CONF"], "w") as conf:
            conf.write(CONFIG.format(
                host=self.host, d=self.dir, ctld_port=free_port(), d_port=free_port(),
                cpus=os.cpu_count(), memory=real_memory_mb(), max_array=self.max_array_size,
                task_and_memory=WITH_MEMORY_LIMITS if memory_limits else WITHOUT_MEMORY_LIMITS))
        cgroup_conf = os.path.join(self.dir, "cgroup.conf")
        if memory_limits:
            with open(cgroup_conf, "w") as conf:
                conf.write(CGROUP_CONFIG)
        elif os.path.exists(cgroup_conf):
            os.remove(cgroup_conf)
        self._daemon(["slurmctld", "-D", "-i"],
                     lambda: "is UP" in self.run("scontrol", "ping", check=False))
        self._daemon(["slurmd", "-D"],
                     lambda: self.run("sinfo", "-h", "-o", "%t", check=False).strip()
                     in ("idle", "mix", "alloc"))
        self.enforces_memory = memory_limits
        return self

    def _daemon(self, command, ready, wait_s=30):
        path = shutil.which(command[0]) or "/usr/sbin/" + command[0]
        log = open(os.path.join(self.dir, "log", command[0] + ".out"), "w")
        process = subprocess.Popen([path] + command[1:], env=self.env, stdout=log,
                                   stderr=subprocess.STDOUT, start_new_session=True)
        self.daemons.append(process)
        deadline = time.time() + wait_s
        while time.time() < deadline:
            if process.poll() is not None:
                raise Unavailable("%s exited with %d: %s" % (command[0], process.returncode,
                                                            self.log_tail(command[0])))
            if ready():
                return
            time.sleep(0.2)
        raise Unavailable("%s did not become ready in %d s: %s" % (command[0], wait_s,
                                                                  self.log_tail(command[0])))

    def log_tail(self, name, lines=20):
        text = ""
        for path in (os.path.join(self.dir, "log", name + ".log"),
                     os.path.join(self.dir, "log", name + ".out")):
            if os.path.exists(path):
                with open(path) as f:
                    text += "".join(f.readlines()[-lines:])
        return text

    def stop(self):
        """Cancels every job (a running slurmstepd outlives slurmd), then stops the daemons by PID,
        the last started first, and removes the folder and the node's cgroup it made."""
        self._stop_daemons()
        if not self.node_cgroup_existed and os.path.isdir(self.node_cgroup):
            # Its job and step cgroups too, the deepest first: slurmstepd leaves some behind.
            for folder, _, _ in os.walk(self.node_cgroup, topdown=False):
                try:
                    os.rmdir(folder)  # an empty cgroup; one still holding a process stays
                except OSError:
                    pass
        shutil.rmtree(self.dir, ignore_errors=True)

    def _stop_daemons(self):
        if self.daemons and self.daemons[0].poll() is None:
            self.run("scancel", "--full", "-u", str(os.getuid()), check=False)
            deadline = time.time() + 15
            while time.time() < deadline and self.run(
                    "squeue", "-h", "-t", "PD,R,CF,CG,S", check=False).strip():
                time.sleep(0.2)
        for process in reversed(self.daemons):
            if process.poll() is None:
                process.send_signal(signal.SIGTERM)
                try:
                    process.wait(timeout=15)
                except subprocess.TimeoutExpired:
                    process.kill()
                    process.wait()
        self.daemons = []

    def __enter__(self):
        return self.start()

    def __exit__(self, *exc):
        self.stop()
