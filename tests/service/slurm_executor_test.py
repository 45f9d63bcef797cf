"""What only the Slurm executor does, against a real single-node Slurm (slurm_cluster.py); what
both executors do (a job's result and progress, DELETE, a failing run, a restart, a sweep) is
executor_behaviour_test.py's, run against each. Here: a job Slurm keeps pending is `accepted`
with squeue's reason in its message, running once Slurm starts it, and DELETE cancels it in
Slurm; a job cancelled in Slurm, a bad executable, a bad partition, Slurm's time limit and (where
the host lets Slurm enforce --mem) its memory limit each end the job failed with their reason and
retryable flag; a Slurm job whose id the store missed (a
stop between sbatch and storing it) is found by its name on restart and submitted nothing twice.
`slopesph sweep --slurm` sends a sweep as job arrays, split where the cluster's MaxArraySize (2
here) is smaller than the sweep, and `--collect` gives the local sweep's table. Exit 77 (skipped)
when Slurm cannot be started here.

Usage: slurm_executor_test.py SLOPESPH
"""
import json
import os
import shutil
import sqlite3
import subprocess
import sys
import tempfile
import unittest

import service_client
from executor_cases import long_scenario, log_events, scenario
import slurm_cluster

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "results"))
import result_compare  # noqa: E402

SKIPPED = 77
SLOPESPH = None
CLUSTER = None
POLL = ("--slurm-poll-s", "0.3")
MAX_ARRAY_SIZE = 2  # so that a 3-member sweep needs two arrays


def slurm_jobs(job_id):
    """Slurm's jobs named for the service's job: [(Slurm id, state)], any state."""
    out = CLUSTER.run("squeue", "-h", "-t", "all", "--name", "slopesph-" + job_id, "-o", "%i %T")
    return [tuple(line.split()) for line in out.splitlines()]


def slurm_server(*extra):
    return service_client.Server([SLOPESPH, "serve"],
                                 extra=("--executor", "slurm", "--threads-per-job", "1") + POLL
                                 + extra)


class SlurmExecutor(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        # The time-limit job first: Slurm ends it a minute or more after its start (the limit is
        # in whole minutes, checked every 30 s), so it runs beside the other tests.
        cls.limited = slurm_server("--slurm-time-limit", "1").start()
        cls.limited_id = cls.limited.request("POST", "/jobs", long_scenario(400.0)).json()["jobID"]
        cls.server = slurm_server().start()

    @classmethod
    def tearDownClass(cls):
        cls.server.close()
        cls.limited.close()

    def finish(self, server, job_id, limit_s=120):
        server.wait_until(lambda: server.job(job_id)["status"] in ("successful", "failed"),
                          "job %s to end" % job_id, limit_s=limit_s)
        return server.job(job_id)

    def test_a_job_pending_in_slurm_is_accepted_until_slurm_starts_it(self):
        held = slurm_server("--slurm-extra=--hold").start()  # pending until released
        try:
            job_id, dismissed = (held.request("POST", "/jobs", scenario()).json()["jobID"]
                                 for _ in range(2))
            for each in (job_id, dismissed):
                held.wait_until(lambda: "reason" in held.job(each)["message"], "squeue's reason")
            (slurm_id, state), = slurm_jobs(job_id)
            self.assertEqual(state, "PENDING")
            pending = held.job(job_id)
            self.assertEqual(pending["status"], "accepted")
            self.assertEqual(pending["message"],
                             "pending in Slurm as job %s (reason JobHeldUser)" % slurm_id)
            self.assertNotIn("started", pending)
            listed = held.request("GET", "/jobs?status=accepted").json()["jobs"]
            self.assertEqual(sorted(j["jobID"] for j in listed), sorted([job_id, dismissed]))

            # DELETE of a pending job is scancel too.
            self.assertEqual(held.request("DELETE", "/jobs/" + dismissed).status, 200)
            held.wait_until(lambda: [s for _, s in slurm_jobs(dismissed)] == ["CANCELLED"],
                            "Slurm to cancel the pending job")
            held.wait_until(lambda: held.result_files(dismissed) == [], "its files to go")
            self.assertEqual(held.job(dismissed)["status"], "dismissed")

            CLUSTER.run("scontrol", "release", slurm_id)
            seen = []
            held.wait_until(lambda: seen.append(held.job(job_id)) or
                            seen[-1]["status"] in ("successful", "failed"), "the job to end")
            self.assertEqual(seen[-1]["status"], "successful", seen[-1])
            self.assertIn("started", seen[-1])
            self.assertTrue(any(s["status"] == "running" for s in seen), seen[-1])
            self.assertEqual(len(log_events(held, job_id, "started")), 1)
            self.assertEqual(len(log_events(held, job_id, "submitted")), 1)
        finally:
            held.close()

    def test_slurms_memory_limit_fails_the_job_out_of_memory(self):
        if not CLUSTER.enforces_memory:
            self.skipTest("Slurm cannot enforce --mem here (no writable cgroup v1 memory "
                          "controller): see slurm_cluster.py")
        # The tiny run's cgroup charge is 10-14 MB (its own memory; the shared libraries' pages
        # are charged to whoever read them first): with --mem=10M the kernel killed it, with 14M
        # it finished. 8 MB leaves the batch shell room to write the exit code.
        small = slurm_server("--slurm-extra=--mem=8M").start()
        try:
            job_id = small.request("POST", "/jobs", scenario()).json()["jobID"]
            done = self.finish(small, job_id)
            self.assertEqual(done["status"], "failed")
            self.assertEqual(done["failure"]["reason"], "out_of_memory", done)
            self.assertFalse(done["failure"]["retryable"])  # the same run needs the same memory
            self.assertIn("exceeded its memory limit", done["failure"]["detail"])
            self.assertEqual([s for _, s in slurm_jobs(job_id)], ["OUT_OF_MEMORY"])
            self.assertEqual(small.result_files(job_id), [])
        finally:
            small.close()

    def test_cancelled_outside_the_service_fails_not_retryable(self):
        job_id = self.server.request("POST", "/jobs", long_scenario(200.0)).json()["jobID"]
        self.server.wait_until(lambda: self.server.job(job_id)["step"] > 0, "the run to start")
        CLUSTER.run("scancel", "--name", "slopesph-" + job_id)
        done = self.finish(self.server, job_id)
        self.assertEqual(done["status"], "failed")
        self.assertEqual(done["failure"]["reason"], "cancelled", done)
        self.assertFalse(done["failure"]["retryable"])
        self.assertEqual(self.server.result_files(job_id), [])

    def test_a_run_that_cannot_start_fails_with_its_exit_code(self):
        broken = slurm_server("--slurm-slopesph", "/nonexistent/slopesph").start()
        try:
            job_id = broken.request("POST", "/jobs", scenario()).json()["jobID"]
            done = self.finish(broken, job_id)
            self.assertEqual(done["status"], "failed")
            self.assertEqual(done["failure"]["reason"], "internal", done)
            self.assertTrue(done["failure"]["retryable"])  # the scenario is not at fault
            self.assertIn("exited with 127", done["failure"]["detail"])
        finally:
            broken.close()

    def test_a_bad_partition_fails_the_job_with_sbatchs_message(self):
        bad = slurm_server("--slurm-partition", "nosuchpartition").start()
        try:
            job_id = bad.request("POST", "/jobs", scenario()).json()["jobID"]
            done = self.finish(bad, job_id)
            self.assertEqual(done["failure"]["reason"], "internal", done)
            self.assertIn("invalid partition", done["failure"]["detail"].lower())
        finally:
            bad.close()

    def test_a_slurm_job_the_store_missed_is_found_by_its_name(self):
        # As if the service had stopped between sbatch and storing the Slurm job's id.
        server = slurm_server()
        try:
            server.start()
            job_id = server.request("POST", "/jobs", long_scenario(6.0)).json()["jobID"]
            server.wait_until(lambda: server.job(job_id)["step"] > 0, "the run to start")
            self.assertEqual(server.stop(), 0)
            self.assertEqual([s for _, s in slurm_jobs(job_id)], ["RUNNING"])  # left alone
            with sqlite3.connect(os.path.join(server.data_dir, "jobs.sqlite3")) as db:
                db.execute("UPDATE jobs SET slurm_job_id = NULL WHERE id = ?", (job_id,))
            server.start()
            done = self.finish(server, job_id)
            self.assertEqual(done["status"], "successful", done)
            self.assertEqual(done["attempt"], 1)
            self.assertEqual(len(slurm_jobs(job_id)), 1)
            self.assertEqual(len(log_events(server, job_id, "submitted")), 1)
            self.assertEqual(len(log_events(server, job_id, "adopted")), 1)
        finally:
            server.close()

    def test_a_sweep_is_job_arrays_and_collect_gives_the_local_table(self):
        work = tempfile.mkdtemp(prefix="slopesph-slurm-sweep-")
        try:
            document = {"scenario": scenario(), "name": "slurm-check",
                        "vary": {"/ground_motion/amplitude_gal": [300, 450, 600]}}
            path = os.path.join(work, "sweep.json")
            with open(path, "w") as stream:
                json.dump(document, stream)
            on_slurm, local = os.path.join(work, "slurm"), os.path.join(work, "local")
            sent = subprocess.run([SLOPESPH, "sweep", path, "--out", on_slurm, "--slurm",
                                   "--threads", "1"], capture_output=True, text=True)
            self.assertEqual(sent.returncode, 0, sent.stderr)
            arrays = sent.stdout.split("job arrays ")[1].split(";")[0].split()
            self.assertEqual(len(arrays), 2, sent.stdout)  # members 0-1, then 2
            self.assertEqual(subprocess.run([SLOPESPH, "sweep", "--collect", on_slurm],
                                            capture_output=True).returncode, 75)  # not ended
            self.server.wait_until(
                lambda: not CLUSTER.run("squeue", "-h", "-j", ",".join(arrays),
                                        "-t", "PD,R,CG", check=False).strip(),
                "the arrays to end", limit_s=120)
            tasks = CLUSTER.run("squeue", "-h", "-r", "-t", "all", "-j", ",".join(arrays),
                                "-o", "%F %K %T").split("\n")
            self.assertEqual(sorted(t for t in tasks if t), sorted(
                ["%s 0 COMPLETED" % arrays[0], "%s 1 COMPLETED" % arrays[0],
                 "%s 0 COMPLETED" % arrays[1]]))
            collected = subprocess.run([SLOPESPH, "sweep", "--collect", on_slurm],
                                       capture_output=True, text=True)
            self.assertEqual(collected.returncode, 0, collected.stderr)
            ran = subprocess.run([SLOPESPH, "sweep", path, "--out", local, "--threads", "1"],
                                 capture_output=True, text=True)
            self.assertEqual(ran.returncode, 0, ran.stderr)
            for table in ("summary.csv", "summary.json"):
                with open(os.path.join(on_slurm, table)) as a, open(os.path.join(local, table)) as b:
                    self.assertEqual(a.read(), b.read(), table)
            for member in range(3):
                differences, _ = result_compare.compare_results(
                    os.path.join(local, "member-%03d" % member),
                    os.path.join(on_slurm, "member-%03d" % member))
                self.assertEqual(differences, [], member)
        finally:
            shutil.rmtree(work, ignore_errors=True)

    def test_z_slurms_time_limit_fails_the_job_with_timeout(self):
        done = self.finish(self.limited, self.limited_id, limit_s=150)
        self.assertEqual(done["status"], "failed")
        self.assertEqual(done["failure"]["reason"], "timeout", done)
        self.assertFalse(done["failure"]["retryable"])
        self.assertEqual(self.limited.result_files(self.limited_id), [])


def main():
    global SLOPESPH, CLUSTER
    SLOPESPH = os.path.abspath(sys.argv[1])
    CLUSTER = slurm_cluster.Cluster(max_array_size=MAX_ARRAY_SIZE)
    try:
        CLUSTER.start()
    except slurm_cluster.Unavailable as why:
        CLUSTER.stop()  # its temporary folder
        print("skipped: no Slurm here:", why)
        return SKIPPED
    os.environ["SLURM_CONF"] = CLUSTER.env["SLURM_CONF"]
    try:
        program = unittest.main(argv=sys.argv[:1], verbosity=2, exit=False)
        return 0 if program.result.wasSuccessful() else 1
    finally:
        CLUSTER.stop()


if __name__ == "__main__":
    sys.exit(main())
