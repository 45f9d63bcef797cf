"""Runs the README's curl walkthrough (the shell block after "<!-- walkthrough -->") and
docs/curl-walkthrough.sh against a fresh `slopesph serve`."""
import os
import subprocess
import sys
import tempfile
import unittest

import h5py

import service_client

COMMAND = []
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


class CurlWalkthrough(unittest.TestCase):
    def test_walkthrough_submits_watches_downloads_and_opens(self):
        server = service_client.Server(COMMAND).start()
        try:
            with tempfile.TemporaryDirectory() as out:
                scenario = os.path.join(ROOT, "tests", "service", "scenarios", "tiny-2m.json")
                environment = dict(os.environ, SLOPESPH_URL="http://127.0.0.1:%d" % server.port,
                                   SLOPESPH_OUT=out, PYTHON=sys.executable)
                result = subprocess.run([os.path.join(ROOT, "docs", "curl-walkthrough.sh"), scenario],
                                        cwd=ROOT, env=environment, capture_output=True, text=True,
                                        timeout=300)
                self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
                self.assertIn("successful 100%", result.stdout)
                with h5py.File(os.path.join(out, "result.h5"), "r") as written:
                    self.assertGreater(len(written.keys()), 0)
                self.assertTrue(os.path.getsize(os.path.join(out, "summary.json")) > 0)
        finally:
            server.close()

    def test_readme_block_runs_as_written(self):
        block = readme_walkthrough()
        self.assertIn("curl", block)
        server = service_client.Server(COMMAND).start()
        try:
            with tempfile.TemporaryDirectory() as out:
                scenario = os.path.join(ROOT, "tests", "service", "scenarios", "tiny-2m.json")
                # python3 first on PATH must be one with h5py for step 5's neighbours; the block
                # itself names /usr/bin/python3 for h5py, as on Debian.
                path = os.path.dirname(sys.executable) + os.pathsep + os.environ.get("PATH", "")
                environment = dict(os.environ, URL="http://127.0.0.1:%d" % server.port,
                                   SCENARIO=scenario, PATH=path)
                result = subprocess.run(["bash", "-e", "-c", block], cwd=out, env=environment,
                                        capture_output=True, text=True, timeout=300)
                self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
                self.assertIn('"status": "successful"', result.stdout)
                self.assertIn("frames", result.stdout)
                self.assertIn("crest_displacement_m", result.stdout)  # summary.json was shown
                with h5py.File(os.path.join(out, "result.h5"), "r") as written:
                    self.assertIn("frames", written)
                with open(os.path.join(out, "result.xdmf")) as xdmf:
                    self.assertIn("<Xdmf", xdmf.read())
        finally:
            server.close()


def readme_walkthrough():
    """The first ```sh block after the walkthrough marker in README.md."""
    with open(os.path.join(ROOT, "README.md")) as readme:
        text = readme.read()
    after = text.split("<!-- walkthrough -->", 1)[1]
    return after.split("```sh\n", 1)[1].split("```", 1)[0]


if __name__ == "__main__":
    COMMAND = service_client.command_from_argv(sys.argv)
    unittest.main(argv=sys.argv[:1], verbosity=2)
