"""POST /analyses/limit-equilibrium on `slopesph serve` over loopback: the default slope's figures
(validation.md 9, the same as `slopesph stability`), a 422 with JSON Pointers for a bad scenario,
400 for a body that is not JSON and 415 for one not sent as JSON."""
import sys
import time
import unittest

import requests

import service_client

COMMAND = []
ROUTE = "/analyses/limit-equilibrium"


class LimitEquilibriumService(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.server = service_client.Server(COMMAND, extra=("--workers", "1")).start()
        cls.url = cls.server.url + ROUTE

    @classmethod
    def tearDownClass(cls):
        cls.server.close()

    def test_the_default_slope_is_answered_with_the_references(self):
        started = time.monotonic()
        reply = requests.post(self.url, json={"name": "default-slope"}, timeout=30)
        waited_s = time.monotonic() - started
        self.assertEqual(reply.status_code, 200, reply.text)
        self.assertEqual(reply.headers["Content-Type"], "application/json")
        answer = reply.json()
        self.assertEqual(answer["method"], "bishop_simplified")
        self.assertTrue(answer["found"])
        # 3 %, 0.02: the tolerances of tests/stability/default_slope_test.cc (1.5655 and 0.334).
        self.assertAlmostEqual(answer["factor_of_safety"], 1.57, delta=0.03 * 1.57)
        self.assertAlmostEqual(answer["yield_coefficient_kh"], 0.33, delta=0.02)
        circle = answer["critical_circle"]
        # The toe circle coming out behind the crest (toe (30, 10), crest edge (70, 50)).
        self.assertAlmostEqual(circle["exit_x_m"], 30.0, delta=1.0)
        self.assertGreater(circle["entry_x_m"], 70.0)
        self.assertLess(circle["entry_x_m"], 100.0)
        self.assertAlmostEqual(circle["centre_x_m"], 45.0, delta=5.0)
        self.assertGreater(circle["radius_m"], 0.0)
        self.assertEqual([p["kh"] for p in answer["pseudo_static"]],
                         [0.1, 0.2, 0.3, 0.4, 0.5, 0.6])
        # Spencer's block (tests/stability/spencer_test.cc: 1.6136 and 0.3296 on this slope).
        spencer = answer["spencer"]
        self.assertAlmostEqual(spencer["factor_of_safety"], answer["factor_of_safety"],
                               delta=0.04 * 1.57)
        self.assertAlmostEqual(spencer["yield_coefficient_kh"], answer["yield_coefficient_kh"],
                               delta=0.02 * 0.33)
        # The seismic circles of the default slope reach the wall at x = 100 m: said, not silent.
        codes = [w["code"] for w in answer["warnings"]]
        self.assertIn("critical_circle_at_domain_edge", codes, answer["warnings"])
        # "Well under a second" is a speed figure, measured outside the tests (docs/validation.md):
        # a loaded test machine stretches both clocks, so they are only reported here.
        self.assertGreater(answer["elapsed_ms"], 0.0, answer["elapsed_ms"])
        print("default slope answered in %.0f ms (analysis %.0f ms)"
              % (1000 * waited_s, answer["elapsed_ms"]))

    def test_a_bad_scenario_is_a_422_with_pointers(self):
        reply = requests.post(self.url, json={"material": {"poisson_ratio": 0.7}, "colour": "red"},
                              timeout=30)
        self.assertEqual(reply.status_code, 422, reply.text)
        self.assertEqual(reply.headers["Content-Type"], "application/problem+json")
        pointers = {e["pointer"] for e in reply.json()["errors"]}
        self.assertEqual(pointers, {"/material/poisson_ratio", "/colour"})

    def test_a_body_that_is_not_json_is_refused(self):
        reply = requests.post(self.url, data="{not json", timeout=30,
                              headers={"Content-Type": "application/json"})
        self.assertEqual(reply.status_code, 400, reply.text)
        reply = requests.post(self.url, data="name=default", timeout=30,
                              headers={"Content-Type": "application/x-www-form-urlencoded"})
        self.assertEqual(reply.status_code, 415, reply.text)

    def test_only_post_is_allowed(self):
        self.assertEqual(requests.get(self.url, timeout=30).status_code, 405)


if __name__ == "__main__":
    COMMAND = service_client.command_from_argv(sys.argv)
    unittest.main(argv=sys.argv[:1], verbosity=2)
