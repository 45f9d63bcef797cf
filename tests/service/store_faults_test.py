"""The job store under faults, over loopback against fake_serve: another process holding SQLite's
write lock past the busy timeout (3 s), and a stored row whose JSON was damaged. The server must
stay up, answer 503 with Retry-After while it cannot write, keep its workers, and fail an
unreadable job with a reason instead of crash-looping."""
import json
import os
import signal
import sqlite3
import sys
import unittest

import service_client

COMMAND = []
QUICK = {"steps": 20, "step_ms": 5}
LONG = {"steps": 100000, "step_ms": 5}


def database(server):
    return os.path.join(server.data_dir, "jobs.sqlite3")


class LockedStore(unittest.TestCase):
    def test_a_held_write_lock_is_503_and_the_workers_survive_it(self):
        server = service_client.Server(COMMAND, extra=["--workers", "1"]).start()
        try:
            holder = sqlite3.connect(database(server), isolation_level=None, timeout=30)
            holder.execute("BEGIN IMMEDIATE")  # the operator's `sqlite3 jobs.sqlite3` shell
            try:  # held until the answer came: the server must give up, not wait for the lock
                refused = server.request("POST", "/jobs", QUICK)
                self.assertEqual(refused.status, 503, refused.body)
                self.assertEqual(refused.header("Content-Type"), "application/problem+json")
                self.assertTrue(refused.header("Retry-After"))
                self.assertEqual(json.loads(refused.body)["type"], "/problems/store-busy")
                self.assertEqual(server.request("GET", "/livez").status, 200)
                self.assertIsNone(server.process.poll(), "the server died while the store was locked")
            finally:
                holder.execute("ROLLBACK")
                holder.close()
            # After the lock: submissions work, and a worker (which failed its claims meanwhile)
            # runs them.
            response = server.request("POST", "/jobs", QUICK)
            self.assertEqual(response.status, 201, response.body)
            done = server.wait_for_status(response.json()["jobID"], ("successful", "failed"))
            self.assertEqual(done["status"], "successful", done)
            self.assertIsNone(server.process.poll())
        finally:
            server.close()


class DamagedRow(unittest.TestCase):
    def test_an_unreadable_queued_job_fails_with_a_reason_and_the_rest_runs(self):
        server = service_client.Server(COMMAND, extra=["--workers", "1"]).start()
        try:
            running = server.request("POST", "/jobs", LONG).json()["jobID"]
            server.wait_for_status(running, ("running",))
            queued = server.request("POST", "/jobs", QUICK).json()["jobID"]
            self.assertEqual(server.stop(signal.SIGKILL), -signal.SIGKILL)
            with sqlite3.connect(database(server)) as edit:  # damaged: tags that are not JSON
                edit.execute("UPDATE jobs SET tags = '{not json' WHERE id IN (?, ?)", (running, queued))
            server.start()
            for job in (running, queued):
                status = server.wait_for_status(job, ("failed", "successful"))
                self.assertEqual(status["status"], "failed", status)
                self.assertIn("unreadable", json.dumps(status))
            listing = server.request("GET", "/jobs")
            self.assertEqual(listing.status, 200, listing.body)
            fresh = server.request("POST", "/jobs", QUICK).json()["jobID"]
            self.assertEqual(server.wait_for_status(fresh, ("successful", "failed"))["status"], "successful")
            self.assertIsNone(server.process.poll())
        finally:
            server.close()


if __name__ == "__main__":
    COMMAND[:] = service_client.command_from_argv(sys.argv)
    unittest.main(argv=sys.argv[:1])
