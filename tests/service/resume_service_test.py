"""Resumable jobs over the real `slopesph serve` (issue 14 item 6): a job stopped by SIGTERM leaves
a checkpoint and goes back to the queue; the restarted server resumes it (its log says from which
step, its progress does not start again from 0); killed with SIGKILL after a periodic checkpoint,
the next start resumes it again; and its result is bitwise that of a job nobody interrupted
(tests/results/result_compare.py; summary.json's job_id differs by design)."""
import json
import os
import signal
import sys
import unittest

import h5py

import service_client

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "results"))
import result_compare  # noqa: E402

COMMAND = []
HERE = os.path.dirname(os.path.abspath(__file__))


def scenario():
    with open(os.path.join(HERE, "scenarios", "tiny-2m.json")) as stream:
        document = json.load(stream)
    document["ground_motion"]["duration_s"] = 3.0  # seconds of wall time, a dozen frames
    document["output"]["frame_interval_s"] = 0.1
    return document


def checkpoint_step(server, job_id):
    try:
        with h5py.File(os.path.join(server.data_dir, "jobs", job_id + ".partial",
                                    "checkpoint.h5"), "r") as f:
            return int(f.attrs["step"])
    except (OSError, KeyError):
        return -1


def log_events(server, job_id, event):
    with open(os.path.join(server.data_dir, "logs", job_id + ".jsonl")) as stream:
        return [line for line in map(json.loads, stream) if line["event"] == event]


class ResumedJob(unittest.TestCase):
    def test_sigterm_then_kill_9_and_the_result_is_the_uninterrupted_one(self):
        server = service_client.Server(COMMAND, extra=("--checkpoint-interval-s", "0"))
        try:
            server.start()
            job_id = server.request("POST", "/jobs", scenario()).json()["jobID"]
            server.wait_until(lambda: server.job(job_id)["simulated_time_s"] > 0.5,
                              "the run to get into shaking")
            before_stop = server.job(job_id)["simulated_time_s"]
            self.assertEqual(server.stop(signal.SIGTERM), 0)
            # Interval 0: the shutdown wrote this one.
            stopped_at = checkpoint_step(server, job_id)
            self.assertGreater(stopped_at, 0)

            server.extra = ["--checkpoint-interval-s", "0.1"]
            server.start()
            seen = []
            server.wait_until(lambda: seen.append(server.job(job_id)) or
                              checkpoint_step(server, job_id) > stopped_at + 200,
                              "a periodic checkpoint after the resumed one")
            resumed = log_events(server, job_id, "resumed")
            self.assertEqual([e["step"] for e in resumed], [stopped_at])
            # Until the resumed run reports (milliseconds), the requeued job shows no progress.
            running = [s["simulated_time_s"] for s in seen
                       if s["status"] == "running" and s["step"] > 0]
            self.assertTrue(running)
            self.assertGreaterEqual(min(running), before_stop)  # not from 0 again
            self.assertEqual(server.stop(signal.SIGKILL), -signal.SIGKILL)

            server.start()
            done = server.wait_for_status(job_id, ["successful", "failed"])
            self.assertEqual(done["status"], "successful", done)
            self.assertEqual(done["attempt"], 2)  # the crash, not the shutdown, counts
            resumed = log_events(server, job_id, "resumed")
            self.assertEqual(len(resumed), 2)
            self.assertGreater(resumed[1]["step"], stopped_at)

            whole_id = server.request("POST", "/jobs", scenario()).json()["jobID"]
            whole = server.wait_for_status(whole_id, ["successful", "failed"])
            self.assertEqual(whole["status"], "successful", whole)
            self.assertEqual(log_events(server, whole_id, "resumed"), [])
            jobs = os.path.join(server.data_dir, "jobs")
            differences, datasets = result_compare.compare_results(
                os.path.join(jobs, whole_id), os.path.join(jobs, job_id),
                ignore_summary_keys=("job_id",))
            self.assertGreater(datasets, 100)
            self.assertEqual(differences, [])
            self.assertEqual(sorted(os.listdir(os.path.join(jobs, job_id))),
                             ["displacement.png", "energy.png", "final.png", "monitors.png",
                              "result.h5", "result.xdmf", "summary.json"])
        finally:
            server.close()


if __name__ == "__main__":
    COMMAND = service_client.command_from_argv(sys.argv)
    unittest.main(argv=sys.argv[:1], verbosity=2)
