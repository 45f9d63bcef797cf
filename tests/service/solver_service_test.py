"""`slopesph serve` with the real solver over loopback: submit -> poll -> download -> read the HDF5
with h5py, on both submit routes; real progress; validation errors with pointers; kill -9 mid-run,
restart, the job re-queued and finished. (DELETE of a running job, a graceful restart and a
failing run are executor_behaviour_test.py's, for both executors.)"""
import json
import os
import signal
import sys
import tempfile
import unittest

import h5py

import service_client

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "results"))
from check_result_files import documented_format_version  # noqa: E402

COMMAND = []
HERE = os.path.dirname(os.path.abspath(__file__))


def scenario(name):
    with open(os.path.join(HERE, "scenarios", name + ".json")) as stream:
        return json.load(stream)


class SolverService(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.server = service_client.Server(COMMAND, extra=("--workers", "1")).start()

    @classmethod
    def tearDownClass(cls):
        cls.server.close()

    def run_to_files(self, route, body):
        created = self.server.request("POST", route, body)
        self.assertEqual(created.status, 201, created.body)
        job_id = created.json()["jobID"]
        done = self.server.wait_for_status(job_id, ["successful", "failed"])
        self.assertEqual(done["status"], "successful", done)
        self.assertEqual(done["progress"], 100)
        return job_id

    def test_submit_poll_download_and_read_the_hdf5(self):
        for route, body in [("/jobs", scenario("tiny-2m")),
                            ("/processes/slope-sph/execution", {"inputs": scenario("tiny-2m")})]:
            job_id = self.run_to_files(route, body)
            links = self.server.request("GET", "/jobs/%s/results" % job_id).json()
            download = self.server.request("GET", links["result.h5"]["href"])
            self.assertEqual(download.status, 200)
            self.assertEqual(download.header("Content-Type"), "application/x-hdf5")
            with tempfile.NamedTemporaryFile(suffix=".h5") as file:
                file.write(download.body)
                file.flush()
                with h5py.File(file.name, "r") as result:
                    self.assertGreater(len(result.keys()), 0)
                    datasets = []
                    result.visititems(lambda name, item: datasets.append(name)
                                      if isinstance(item, h5py.Dataset) else None)
                    self.assertTrue(datasets)
            summary = self.server.request("GET", links["summary.json"]["href"]).json()
            self.assertIsInstance(summary, dict)
            self.assertEqual(next(iter(summary)), "warnings")
            # Who made it, for a pipeline that holds only this file.
            self.assertEqual(summary["job_id"], job_id)
            self.assertEqual(summary["format_version"], documented_format_version())
            self.assertTrue(summary["code_version"])
            self.assertIsInstance(summary["tags"], dict)
            self.assertIn("scenario_name", summary)
            # The status carries the run's warnings as summary.json lists them, when there are any.
            status = self.server.job(job_id)
            self.assertEqual(status.get("warnings", []), summary["warnings"])
            count = len(summary["warnings"])
            self.assertEqual(status["message"], "finished with %d warning%s"
                             % (count, "" if count == 1 else "s") if count else "finished")
            xdmf = self.server.request("GET", links["result.xdmf"]["href"])
            self.assertIn(b"Xdmf", xdmf.body)

    def test_progress_is_simulated_time_over_total(self):
        job_id = self.server.request("POST", "/jobs", scenario("long-2m")).json()["jobID"]
        self.server.wait_until(lambda: self.server.job(job_id)["step"] > 0, "a reported step")
        status = self.server.job(job_id)
        self.assertEqual(status["status"], "running")
        self.assertIn(status["stage"], ("gravity", "shaking"))
        self.assertEqual(status["total_time_s"], 65.0)
        self.assertEqual(status["progress"], int(100 * status["simulated_time_s"] / 65.0))
        self.server.request("DELETE", "/jobs/" + job_id)

    def test_invalid_scenario_is_422_with_pointers(self):
        bad = scenario("tiny-2m")
        bad["material"]["poisson_ratio"] = 0.7
        bad["material"]["unknown_key"] = 1
        problem = self.server.request("POST", "/processes/slope-sph/execution", {"inputs": bad})
        self.assertEqual(problem.status, 422)
        pointers = [error["pointer"] for error in problem.json()["errors"]]
        self.assertIn("/inputs/material/poisson_ratio", pointers)
        self.assertIn("/inputs/material/unknown_key", pointers)
        self.assertEqual(self.server.request("POST", "/validate", bad).status, 422)
        valid = self.server.request("POST", "/validate", scenario("tiny-2m"))
        self.assertEqual(valid.status, 200, valid.body)
        self.assertIn("estimate", valid.json())
        self.assertEqual(valid.json()["warnings"], [])
        # A toe platform of 3 m at dp = 2 m is one particle across: valid, and the dry run says
        # what the run's summary would warn of.
        thin = scenario("tiny-2m")
        thin["geometry"]["toe_width_m"] = 3
        warned = self.server.request("POST", "/validate", thin)
        self.assertEqual(warned.status, 200, warned.body)
        codes = [w["code"] for w in warned.json()["warnings"]]
        self.assertEqual(codes, ["geometry_under_resolved"], warned.body)
        self.assertIn("toe", warned.json()["warnings"][0]["message"])


class Restart(unittest.TestCase):
    def test_kill_9_mid_run_then_the_job_is_requeued_and_finishes(self):
        server = service_client.Server(COMMAND)
        try:
            server.start()
            job_id = server.request("POST", "/jobs", scenario("medium-2m")).json()["jobID"]
            server.wait_until(lambda: server.job(job_id)["step"] > 0, "the run to start")
            self.assertEqual(server.stop(signal.SIGKILL), -signal.SIGKILL)
            server.start()
            done = server.wait_for_status(job_id, ["successful", "failed"])
            self.assertEqual(done["status"], "successful", done)
            self.assertEqual(done["attempt"], 2)
            self.assertEqual(server.request("GET", "/jobs/%s/results/result.h5" % job_id).status, 200)
        finally:
            server.close()


if __name__ == "__main__":
    COMMAND = service_client.command_from_argv(sys.argv)
    unittest.main(argv=sys.argv[:1], verbosity=2)
