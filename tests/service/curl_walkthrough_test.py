"""Runs docs/curl-walkthrough.sh (the README's walkthrough) against a fresh `slopesph serve`."""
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


if __name__ == "__main__":
    COMMAND = service_client.command_from_argv(sys.argv)
    unittest.main(argv=sys.argv[:1], verbosity=2)
