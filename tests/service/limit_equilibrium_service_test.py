"""POST /analyses/limit-equilibrium on `slopesph serve` over loopback: the default slope's figures
(validation.md 9, the same as `slopesph stability`), a 422 with JSON Pointers for a bad scenario,
400 for a body that is not JSON and 415 for one not sent as JSON, and a 422 at the outline for an
analysis past --max-analysis-slices, the work its searches may do in the request thread."""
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
        # Within the default budget, which admits a surveyed outline of 1000 vertices (12 million).
        self.assertGreater(answer["slices_cut"], answer["trial_circles"])
        self.assertLess(answer["slices_cut"], 20000000)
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

    def test_a_query_parameter_is_refused_not_ignored(self):
        # ?kh=0.3 would otherwise answer at the default coefficients as if it had been read.
        reply = requests.post(self.url + "?kh=0.3", json={"name": "default-slope"}, timeout=30)
        self.assertEqual(reply.status_code, 400, reply.text)
        problem = reply.json()
        self.assertEqual(problem["type"], "/problems/invalid-parameter")
        self.assertIn("unknown parameter 'kh'", problem["detail"])

    def test_every_422_names_its_pointer(self):
        bodies = {
            "[]": "", "null": "",
            '{"geometry": {"type": "polygon", "vertices_m": [[0, 0], [1, 1], [1, 0], [0, 1]]}}':
                "/geometry/vertices_m",
            '{"water_table": {"vertices_m": [[0, 20]]}}': "/water_table/vertices_m",
            '{"name": ""}': "/name",
        }
        for body, pointer in bodies.items():
            with self.subTest(body=body[:40]):
                reply = self.server.request("POST", ROUTE, body, raw=True,
                                            headers={"Content-Type": "application/json"})
                self.assertEqual(reply.status, 422, reply.body)
                self.assertIn(pointer, [e["pointer"] for e in reply.json()["errors"]])

    def test_huge_and_deep_bodies_are_refused_and_the_server_stays(self):
        # 9 MiB chunked past the 8 MiB default limit (cpp-httplib 0.11.4 does not bound chunked
        # bodies itself; the server does, docs/service.md "Errors").
        chunk = b" " * 65536
        reply = self.server.send_chunked(ROUTE, [b'{"name": "'] + [chunk] * 144 + [b'"}'])
        self.assertEqual(reply.status, 413, reply.body)
        deep = '{"geometry": {"vertices_m": ' + "[" * 100000 + "]" * 100000 + "}}"
        reply = self.server.request("POST", ROUTE, deep, raw=True,
                                    headers={"Content-Type": "application/json"})
        self.assertEqual(reply.status, 400, reply.body)
        self.assertIn("nest deeper than 64", reply.json()["detail"])
        self.assertEqual(self.server.request("GET", "/livez").status, 200)

    def test_only_post_is_allowed(self):
        self.assertEqual(requests.get(self.url, timeout=30).status_code, 405)


# The default slope's searches cut about 970,000 slices (tests/stability/work_budget_test.cc).
SMALL_BUDGET = 500000
POLYGON = {"geometry": {"type": "polygon", "vertices_m": [
    [0, 0], [100, 0], [100, 50], [70, 50], [30, 10], [0, 10]]}}


class WorkBudget(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.server = service_client.Server(
            COMMAND, extra=("--workers", "1", "--max-analysis-slices", str(SMALL_BUDGET))).start()
        cls.url = cls.server.url + ROUTE

    @classmethod
    def tearDownClass(cls):
        cls.server.close()

    def refusal(self, scenario):
        reply = requests.post(self.url, json=scenario, timeout=60)
        self.assertEqual(reply.status_code, 422, reply.text)
        self.assertEqual(reply.headers["Content-Type"], "application/problem+json")
        problem = reply.json()
        self.assertEqual(problem["type"], "/problems/invalid-scenario")
        self.assertEqual(len(problem["errors"]), 1, problem)
        return problem["errors"][0]

    def test_a_polygon_past_the_budget_is_422_at_its_vertices_with_the_limit(self):
        error = self.refusal(POLYGON)
        self.assertEqual(error["pointer"], "/geometry/vertices_m")
        self.assertIn("more than %d slices" % SMALL_BUDGET, error["message"])
        self.assertIn("--max-analysis-slices", error["message"])
        self.assertIn("this outline of 6 vertices", error["message"])

    def test_a_parametric_slope_past_the_budget_is_422_at_the_geometry(self):
        error = self.refusal({"name": "default-slope"})
        self.assertEqual(error["pointer"], "/geometry")
        self.assertIn("more than %d slices" % SMALL_BUDGET, error["message"])

    def test_the_server_answers_after_a_refusal(self):
        self.refusal(POLYGON)
        self.assertEqual(requests.get(self.server.url + "/readyz", timeout=30).status_code, 200)


if __name__ == "__main__":
    COMMAND = service_client.command_from_argv(sys.argv)
    unittest.main(argv=sys.argv[:1], verbosity=2)
