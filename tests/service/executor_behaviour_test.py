"""One set of behaviour tests for both executors of `slopesph serve` (server/service/executor.h),
run once with `--executor local` (the service's worker threads) and once with `--executor slurm`
against a throwaway single-node Slurm (slurm_cluster.py): a job succeeds with its result files,
bitwise those of a `slopesph run` of its scenario with the same thread count, its progress, stage
and ETA shown while it runs; DELETE stops a running job and leaves none of its files; a run whose
soil leaves the model fails `numerical_instability`, not retryable; a service stopped mid-run
finishes the job after its restart with nothing lost and nothing run twice; a sweep's members all
run. What each executor does underneath (a checkpoint resumed, or the same Slurm job followed
again) is checked by its own small class below; the Slurm-only behaviours are in
slurm_executor_test.py. With `slurm`, exit 77 (skipped) where Slurm cannot be started here.

Usage: executor_behaviour_test.py SLOPESPH local|slurm
"""
import json
import os
import shutil
import signal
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
EXECUTOR = None  # Local() or Slurm(), from the command line


def escaping_scenario():
    """Soil without strength under 10 m/s2 of slow shaking: it flows through the left wall at
    about 1.1 s of simulated time (a second of wall time), and `slopesph run` stops with exit 3."""
    document = scenario(shaking_s=2.0)
    document["material"].update(cohesion_peak_pa=0, cohesion_residual_pa=0,
                                friction_angle_peak_deg=0, friction_angle_residual_deg=0)
    document["ground_motion"].update(amplitude_gal=10000, frequency_hz=0.2)
    return document


class Local:
    """The service's own worker threads."""
    name = "local"

    def available(self):
        return True

    def close(self):
        pass

    def serve_args(self):
        return ("--executor", "local", "--workers", "1")

    def assert_stopped(self, case, server, job_id):
        service_client.assert_stopped_after_dismissal(case, server, job_id)

    def assert_ran_once(self, case, server, job_id, step_before_stop):
        # The shutdown wrote a checkpoint and queued the job again; the next start resumed it
        # from there (attempt 1: a shutdown is no failed attempt).
        resumed = log_events(server, job_id, "resumed")
        case.assertEqual(len(resumed), 1, resumed)
        case.assertGreaterEqual(resumed[0]["step"], step_before_stop)
        case.assertEqual(len(log_events(server, job_id, "started")), 2)

    def check_sweep(self, case, server, sweep_id, done):
        pass

    def queue_capacity(self, workers, max_queued):
        # --max-queued counts the jobs waiting for a worker; the running ones are the workers'.
        return workers + max_queued

    def assert_held(self, case, job_id):
        pass


class Slurm:
    """One sbatch per job, polled with squeue."""
    name = "slurm"
    MAX_ARRAY_SIZE = 2  # so that a 3-member sweep needs two arrays

    def __init__(self):
        self.cluster = slurm_cluster.Cluster(max_array_size=self.MAX_ARRAY_SIZE)

    def available(self):
        try:
            self.cluster.start()
        except slurm_cluster.Unavailable as why:
            self.cluster.stop()  # its temporary folder
            print("skipped: no Slurm here:", why)
            return False
        os.environ["SLURM_CONF"] = self.cluster.env["SLURM_CONF"]
        return True

    def close(self):
        self.cluster.stop()

    def serve_args(self):
        return ("--executor", "slurm", "--threads-per-job", "1", "--slurm-poll-s", "0.3")

    def jobs(self, job_id):
        """Slurm's jobs named for the service's job: [(Slurm id, state)], any state."""
        out = self.cluster.run("squeue", "-h", "-t", "all", "--name", "slopesph-" + job_id,
                               "-o", "%i %T")
        return [tuple(line.split()) for line in out.splitlines()]

    def assert_stopped(self, case, server, job_id):
        server.wait_until(lambda: [s for _, s in self.jobs(job_id)] == ["CANCELLED"],
                          "Slurm to cancel it")
        server.wait_until(lambda: server.result_files(job_id) == [] and not os.path.exists(
            os.path.join(server.data_dir, "slurm", job_id)), "its files to go")
        case.assertEqual(server.job(job_id)["status"], "dismissed")
        case.assertEqual(server.request("GET", "/jobs/%s/results" % job_id).status, 404)

    def assert_ran_once(self, case, server, job_id, step_before_stop):
        # The Slurm job went on while the service was down and was followed again: one sbatch.
        case.assertEqual([s for _, s in self.jobs(job_id)], ["COMPLETED"])
        case.assertEqual(len(log_events(server, job_id, "submitted")), 1)
        case.assertEqual(log_events(server, job_id, "adopted"), [])

    def check_sweep(self, case, server, sweep_id, done):
        tasks = self.cluster.run("squeue", "-h", "-r", "-t", "all", "--name",
                                 "slopesph-sweep-" + sweep_id, "-o", "%F %K").split()
        arrays = set(tasks[0::2])
        case.assertEqual(len(arrays), 2, tasks)  # MaxArraySize 2: members 0-1, then 2
        case.assertEqual(sorted(tasks[1::2]), ["0", "0", "1"])
        for member in done["members"]:
            submitted = log_events(server, member["jobID"], "submitted")
            case.assertEqual(len(submitted), 1)
            case.assertIn(submitted[0]["slurm_job_id"].split("_")[0], arrays)

    def queue_capacity(self, workers, max_queued):
        # Every job not ended waits in Slurm's queue or in the store's: all count.
        return max_queued

    def assert_held(self, case, job_id):
        case.assertEqual(self.jobs(job_id), [])  # held in the store, not handed to Slurm


def serve(*extra):
    return service_client.Server([SLOPESPH, "serve"], extra=EXECUTOR.serve_args() + extra)


class ExecutorBehaviour(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.server = serve().start()

    @classmethod
    def tearDownClass(cls):
        cls.server.close()

    def finish(self, server, job_id, limit_s=120):
        server.wait_until(lambda: server.job(job_id)["status"] in ("successful", "failed"),
                          "job %s to end" % job_id, limit_s=limit_s)
        return server.job(job_id)

    def test_a_job_succeeds_with_progress_and_the_answer_of_slopesph_run(self):
        document = scenario(shaking_s=2.0)
        job_id = self.server.request("POST", "/jobs", document).json()["jobID"]
        seen = []
        self.server.wait_until(lambda: seen.append(self.server.job(job_id)) or
                               seen[-1]["status"] in ("successful", "failed"), "the job to end")
        done = seen[-1]
        self.assertEqual(done["status"], "successful", done)
        self.assertEqual(done["progress"], 100)
        running = [s for s in seen if s["status"] == "running" and s["step"] > 0]
        self.assertTrue(running, "no progress seen while the job ran: %s" % seen[-3:])
        stages = {s["stage"] for s in running}
        self.assertTrue(stages <= {"gravity", "shaking", "writing", "done"}, stages)
        self.assertGreater(running[-1]["simulated_time_s"], 0)
        self.assertEqual(running[-1]["total_time_s"], 2.2)  # gravity 0.2 s + shaking 2 s
        self.assertTrue(any(isinstance(s["eta_s"], (int, float)) and s["eta_s"] >= 0
                            for s in running), running[-1])
        links = self.server.request("GET", "/jobs/%s/results" % job_id)
        self.assertEqual(links.status, 200)
        published = os.path.join(self.server.data_dir, "jobs", job_id)
        self.assertEqual(sorted(os.listdir(published)), sorted(service_client.published_files()))
        with open(os.path.join(published, "summary.json")) as stream:
            self.assertEqual(json.load(stream)["job_id"], job_id)

        # The same answer as a `slopesph run` of the scenario with the same thread count.
        local = tempfile.mkdtemp(prefix="slopesph-cli-run-")
        try:
            path = os.path.join(local, "scenario.json")
            with open(path, "w") as stream:
                json.dump(document, stream)
            subprocess.run([SLOPESPH, "run", path, "--out", os.path.join(local, "out"),
                            "--threads", "1"], check=True, capture_output=True)
            differences, datasets = result_compare.compare_results(
                os.path.join(local, "out"), published, ignore_summary_keys=("job_id",))
            self.assertGreater(datasets, 50)
            self.assertEqual(differences, [])
        finally:
            shutil.rmtree(local, ignore_errors=True)

    def test_delete_stops_a_running_job(self):
        job_id = self.server.request("POST", "/jobs", long_scenario(200.0)).json()["jobID"]
        self.server.wait_until(lambda: self.server.job(job_id)["step"] > 0, "the run to start")
        stopped = self.server.request("DELETE", "/jobs/" + job_id)
        self.assertEqual(stopped.status, 200)
        self.assertEqual(stopped.json()["status"], "dismissed")
        EXECUTOR.assert_stopped(self, self.server, job_id)

    def test_soil_that_leaves_the_model_fails_the_job_not_retryable(self):
        job_id = self.server.request("POST", "/jobs", escaping_scenario()).json()["jobID"]
        done = self.finish(self.server, job_id)
        self.assertEqual(done["status"], "failed", done)
        self.assertEqual(done["failure"]["reason"], "numerical_instability", done)
        self.assertFalse(done["failure"]["retryable"])  # the same run fails the same way
        self.assertIn("left the domain", done["failure"]["detail"])
        self.assertEqual(self.server.result_files(job_id), [])
        self.assertEqual(self.server.request("GET", "/jobs/%s/results" % job_id).status, 404)

    def test_a_restart_mid_run_loses_nothing_and_runs_nothing_twice(self):
        server = serve()
        try:
            server.start()
            job_id = server.request("POST", "/jobs", long_scenario(6.0)).json()["jobID"]
            server.wait_until(lambda: server.job(job_id)["simulated_time_s"] > 0.5,
                              "the run to get into shaking")
            before = server.job(job_id)
            self.assertEqual(server.stop(signal.SIGTERM), 0)
            server.start()
            seen = []
            server.wait_until(lambda: seen.append(server.job(job_id)) or
                              seen[-1]["status"] in ("successful", "failed"), "the job to end")
            done = seen[-1]
            self.assertEqual(done["status"], "successful", done)
            self.assertEqual(done["attempt"], 1)
            # Progress goes on from where it was (a job queued again shows none until it reports).
            after = [s["simulated_time_s"] for s in seen if s["status"] == "running" and
                     s["step"] > 0]
            self.assertGreaterEqual(min(after, default=before["simulated_time_s"]),
                                    before["simulated_time_s"])
            self.assertEqual(sorted(os.listdir(os.path.join(server.data_dir, "jobs", job_id))),
                             sorted(service_client.published_files()))
            EXECUTOR.assert_ran_once(self, server, job_id, before["step"])
        finally:
            server.close()

    def test_max_queued_refuses_with_503_and_workers_bounds_what_runs(self):
        server = serve("--workers", "1", "--max-queued", "2")
        try:
            server.start()
            post = lambda: server.request("POST", "/jobs", long_scenario(200.0))  # noqa: E731
            first = post().json()["jobID"]
            server.wait_until(lambda: server.job(first)["step"] > 0, "the first run to start")
            waiting = [post() for _ in range(EXECUTOR.queue_capacity(1, 2) - 1)]
            self.assertEqual([r.status for r in waiting], [201] * len(waiting))
            refused = post()
            self.assertEqual(refused.status, 503, refused.body)
            self.assertEqual(refused.json()["type"], "/problems/queue-full")
            self.assertIsNotNone(refused.header("Retry-After"))
            # --workers 1: the second job waits while the first runs.
            second = waiting[0].json()["jobID"]
            held = server.job(second)
            self.assertEqual((held["status"], held["message"]), ("accepted", "queued"))
            EXECUTOR.assert_held(self, second)

            server.request("DELETE", "/jobs/" + first)
            server.wait_until(lambda: server.job(second)["step"] > 0, "the second to start")
            again = post()
            self.assertEqual(again.status, 201, again.body)  # room again
            for job_id in [r.json()["jobID"] for r in waiting + [again]]:
                server.request("DELETE", "/jobs/" + job_id)
            EXECUTOR.assert_stopped(self, server, second)
        finally:
            server.close()

    def test_a_sweeps_members_all_run(self):
        document = {"scenario": scenario(), "name": "executors",
                    "vary": {"/ground_motion/amplitude_gal": [300, 450, 600]}}
        created = self.server.request("POST", "/sweeps", document)
        self.assertEqual(created.status, 201, created.body)
        sweep_id = created.json()["sweepID"]
        self.server.wait_until(
            lambda: self.server.request("GET", "/sweeps/" + sweep_id).json()["status"]
            not in ("accepted", "running"), "the sweep to end", limit_s=120)
        done = self.server.request("GET", "/sweeps/" + sweep_id).json()
        self.assertEqual(done["counts"]["successful"], 3, done)
        table = self.server.request("GET", "/sweeps/%s/summary" % sweep_id).json()
        self.assertEqual([row["status"] for row in table["members"]], ["successful"] * 3)
        EXECUTOR.check_sweep(self, self.server, sweep_id, done)


def main():
    global SLOPESPH, EXECUTOR
    if len(sys.argv) != 3 or sys.argv[2] not in ("local", "slurm"):
        raise SystemExit("usage: %s SLOPESPH local|slurm" % sys.argv[0])
    SLOPESPH = os.path.abspath(sys.argv[1])
    EXECUTOR = Local() if sys.argv[2] == "local" else Slurm()
    if not EXECUTOR.available():
        return SKIPPED
    try:
        program = unittest.main(argv=sys.argv[:1], verbosity=2, exit=False)
        return 0 if program.result.wasSuccessful() else 1
    finally:
        EXECUTOR.close()


if __name__ == "__main__":
    sys.exit(main())
