"""Runs the README's sweep walkthrough as written (the sh block after "<!-- sweep-walkthrough -->"
and the python block after "<!-- sweep-walkthrough-python -->") against a fresh `slopesph serve`,
with a two-member sweep of the tiny 2 m slope instead of the README's 2 m seed grid."""
import os
import subprocess
import sys
import tempfile
import unittest

import service_client

COMMAND = []
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SWEEP = os.path.join(ROOT, "tests", "service", "scenarios", "tiny-sweep.json")


def readme_block(marker, language):
    """The first ```LANGUAGE block after `marker` in README.md."""
    with open(os.path.join(ROOT, "README.md")) as readme:
        after = readme.read().split(marker + "\n", 1)[1]
    return after.split("```%s\n" % language, 1)[1].split("```", 1)[0]


class SweepWalkthrough(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.server = service_client.Server(COMMAND, extra=["--workers", "2"]).start()

    @classmethod
    def tearDownClass(cls):
        cls.server.close()

    def environment(self):
        # The blocks call python3: the one running this test (it has the Debian modules).
        path = os.path.dirname(sys.executable) + os.pathsep + os.environ.get("PATH", "")
        return dict(os.environ, URL=self.server.url, SWEEP=SWEEP, PATH=path)

    def test_curl_block_submits_watches_and_tabulates(self):
        block = readme_block("<!-- sweep-walkthrough -->", "sh")
        with tempfile.TemporaryDirectory() as out:
            result = subprocess.run(["bash", "-e", "-c", block], cwd=out, env=self.environment(),
                                    capture_output=True, text=True, timeout=300)
            self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
            self.assertIn("successful 100", result.stdout)
            with open(os.path.join(out, "sweep-summary.csv")) as table:
                rows = table.read().splitlines()
        self.assertEqual(len(rows), 3)  # the header and the two members
        self.assertTrue(rows[0].startswith("member,job_id,status,/ground_motion/amplitude_gal,"))
        self.assertIn("crest_displacement_m", rows[0])

    def test_python_block_runs_as_written(self):
        block = readme_block("<!-- sweep-walkthrough-python -->", "python")
        self.assertIn("requests.post", block)
        before = self.server.request("GET", "/sweeps").json()["numberMatched"]
        for attempt in range(2):  # the second run replays the first sweep (its Idempotency-Key)
            result = subprocess.run([sys.executable, "-c", block], cwd=ROOT, env=self.environment(),
                                    capture_output=True, text=True, timeout=300)
            self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
            self.assertIn("successful", result.stdout)
            self.assertIn("{'/ground_motion/amplitude_gal': 600} crest displacement", result.stdout)
        after = self.server.request("GET", "/sweeps").json()["numberMatched"]
        self.assertEqual(after - before, 1)  # two runs, one sweep


if __name__ == "__main__":
    COMMAND[:] = service_client.command_from_argv(sys.argv)
    unittest.main(argv=sys.argv[:1], verbosity=2)
