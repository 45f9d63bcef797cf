"""The service's HTTP behaviour over loopback, with a fast stand-in solver (fake_serve) or the real
one: submission, real progress, cancellation, downloads, every error status, auth, restarts."""
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
import unittest

import service_client

COMMAND = []
QUICK = {"steps": 20, "step_ms": 5}        # finishes in ~0.1 s
LONG = {"steps": 100000, "step_ms": 5}     # runs until stopped
RESTARTABLE = {"steps": 100, "step_ms": 10}  # ~1 s: long enough to interrupt, short to finish
SLOW_TO_STOP = {"steps": 100, "step_ms": 2000}  # sees a cancellation up to 2 s late
WARNINGS = [{"code": "energy_balance", "message": "the energy account closes to 2 %"},
            {"code": "csph_fallbacks", "message": "3 particle-steps used the plain gradient"}]
WARNED = dict(QUICK, warnings=WARNINGS)  # the fake run reports these as its warnings


class ServerTest(unittest.TestCase):
    extra = ()

    @classmethod
    def setUpClass(cls):
        cls.server = service_client.Server(COMMAND, extra=cls.extra).start()

    @classmethod
    def tearDownClass(cls):
        cls.server.close()

    def submit(self, scenario, headers=None, route="/jobs"):
        body = scenario if route == "/jobs" else {"inputs": scenario}
        response = self.server.request("POST", route, body, headers)
        self.assertEqual(response.status, 201, response.body)
        return response.json()["jobID"]

    def assertProblem(self, response, status):
        self.assertEqual(response.status, status, response.body)
        self.assertEqual(response.header("Content-Type"), "application/problem+json")
        problem = response.json()
        self.assertEqual(problem["status"], status)
        for key in ("type", "title", "detail"):
            self.assertIsInstance(problem[key], str)
        self.assertNotIn("exception_what", response.headers)
        return problem


class Jobs(ServerTest):
    def test_both_routes_answer_201_with_location_and_status(self):
        for route in ("/jobs", "/processes/slope-sph/execution"):
            body = QUICK if route == "/jobs" else {"inputs": QUICK}
            response = self.server.request("POST", route, body)
            self.assertEqual(response.status, 201, response.body)
            status = response.json()
            self.assertEqual(response.header("Location"), "/jobs/" + status["jobID"])
            self.assertIn(status["status"], ("accepted", "running", "successful"))
            self.assertEqual(status["processID"], "slope-sph")
            self.server.wait_for_status(status["jobID"], ["successful"])

    def test_a_run_with_warnings_is_successful_and_lists_them(self):
        job_id = self.submit(WARNED)
        done = self.server.wait_for_status(job_id, ["successful", "failed"])
        self.assertEqual(done["status"], "successful")
        self.assertEqual(done["message"], "finished with 2 warnings")
        self.assertEqual(done["warnings"], WARNINGS)
        listed = self.server.request("GET", "/jobs?limit=50").json()["jobs"]
        self.assertEqual([j.get("warnings") for j in listed if j["jobID"] == job_id], [WARNINGS])
        quiet = self.server.wait_for_status(self.submit(QUICK), ["successful"])
        self.assertEqual(quiet["message"], "finished")
        self.assertNotIn("warnings", quiet)

    def test_each_job_has_its_log_and_each_request_a_log_line(self):
        job_id = self.submit(QUICK)
        self.server.wait_for_status(job_id, ["successful"])
        response = self.server.request("GET", "/jobs/%s/log" % job_id)
        self.assertEqual(response.status, 200, response.body)
        self.assertEqual(response.header("Content-Type"), "application/x-ndjson")
        lines = [json.loads(line) for line in response.body.decode().splitlines()]
        self.assertEqual({line["job"] for line in lines}, {job_id})
        self.assertEqual([line["event"] for line in lines], ["accepted", "started", "successful"])
        self.assertEqual(lines[1]["attempt"], 1)
        self.assertEqual(lines[2]["warnings"], 0)
        for line in lines:
            self.assertRegex(line["time"], r"^\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}Z$")
        self.assertProblem(self.server.request("GET", "/jobs/nope/log"), 404)
        # The server's stderr: one JSON object per line, the job's id on the lines that concern it.
        logged = [json.loads(line) for line in self.server.log_text().splitlines()]
        requests = [line for line in logged if line["event"] == "request"]
        submitted = [line for line in requests if line["method"] == "POST" and line.get("job") == job_id]
        self.assertEqual(len(submitted), 1, requests[-5:])
        self.assertEqual(submitted[0]["status"], 201)
        self.assertGreaterEqual(submitted[0]["duration_ms"], 0)
        self.assertIn("accepted", [line["event"] for line in logged if line.get("job") == job_id])

    def test_an_idempotency_key_replays_the_original_job(self):
        key = {"Idempotency-Key": "campaign-7/slope-3"}
        first = self.server.request("POST", "/jobs", QUICK, key)
        self.assertEqual(first.status, 201, first.body)
        for route, body in (("/jobs", dict(reversed(list(QUICK.items())))),  # same document, other order
                            ("/processes/slope-sph/execution", {"inputs": QUICK})):
            with self.subTest(route=route):
                again = self.server.request("POST", route, body, key)
                self.assertEqual(again.status, 200, again.body)
                self.assertEqual(again.header("Location"), first.header("Location"))
                self.assertEqual(again.json()["jobID"], first.json()["jobID"])
        problem = self.assertProblem(self.server.request("POST", "/jobs", dict(QUICK, steps=21), key), 422)
        self.assertIn(first.json()["jobID"], problem["detail"])
        for bad in ("with blank", "x" * 256, "caf\u00e9"):
            with self.subTest(key=bad):
                self.assertProblem(self.server.request(
                    "POST", "/jobs", QUICK, {"Idempotency-Key": bad.encode("utf-8").decode("latin-1")}), 400)

    def test_progress_comes_from_the_run(self):
        job_id = self.submit(LONG)
        self.server.wait_until(lambda: self.server.job(job_id)["step"] > 0, "a reported step")
        first = self.server.job(job_id)
        self.server.wait_until(lambda: self.server.job(job_id)["step"] > first["step"], "more steps")
        later = self.server.job(job_id)
        self.assertEqual(later["status"], "running")
        self.assertIn(later["stage"], ("gravity", "shaking"))
        self.assertGreater(later["simulated_time_s"], first["simulated_time_s"])
        self.assertEqual(later["progress"],
                         int(100 * later["simulated_time_s"] / later["total_time_s"]))
        self.server.request("DELETE", "/jobs/" + job_id)

    def test_delete_stops_a_running_job(self):
        job_id = self.submit(LONG)
        self.server.wait_until(lambda: self.server.job(job_id)["step"] > 0, "the run to start")
        response = self.server.request("DELETE", "/jobs/" + job_id)
        self.assertEqual(response.status, 200)
        self.assertEqual(response.json()["status"], "dismissed")
        self.assertEqual(response.json()["failure"]["reason"], "cancelled")
        service_client.assert_stopped_after_dismissal(self, self.server, job_id)
        self.assertEqual(self.server.request("DELETE", "/jobs/" + job_id).status, 200)  # idempotent

    def test_delete_answers_before_the_solver_stops(self):
        job_id = self.submit(SLOW_TO_STOP)
        self.server.wait_for_status(job_id, ["running"])
        started = time.monotonic()
        response = self.server.request("DELETE", "/jobs/" + job_id)
        self.assertLess(time.monotonic() - started, 1.0)  # a behaviour, not a benchmark
        self.assertEqual(response.json()["status"], "dismissed")
        service_client.assert_stopped_after_dismissal(self, self.server, job_id)

    def test_download_with_etag_and_ranges(self):
        job_id = self.submit(QUICK)
        self.server.wait_for_status(job_id, ["successful"])
        links = self.server.request("GET", "/jobs/%s/results" % job_id).json()
        self.assertEqual(set(links), set(service_client.published_files()))
        path = links["result.h5"]["href"]
        whole = self.server.request("GET", path)
        self.assertEqual(whole.status, 200)
        self.assertEqual(whole.header("Content-Type"), "application/x-hdf5")
        self.assertEqual(int(whole.header("Content-Length")), len(whole.body))
        tag = whole.header("ETag")
        self.assertTrue(tag.startswith('"') and tag.endswith('"'))
        self.assertEqual(self.server.request("GET", path, headers={"If-None-Match": tag}).status, 304)
        size = len(whole.body)
        part = self.server.request("GET", path, headers={"Range": "bytes=10-19"})
        self.assertEqual(part.status, 206)
        self.assertEqual(part.body, whole.body[10:20])
        self.assertEqual(part.header("Content-Range"), "bytes 10-19/%d" % size)
        suffix = self.server.request("GET", path, headers={"Range": "bytes=-5"})
        self.assertEqual(suffix.body, whole.body[-5:])
        beyond = self.server.request("GET", path, headers={"Range": "bytes=%d-%d" % (size, size + 100)})
        self.assertProblem(beyond, 416)
        self.assertEqual(beyond.header("Content-Range"), "bytes */%d" % size)
        summary = self.server.request("GET", links["summary.json"]["href"])
        self.assertEqual(summary.header("Content-Type"), "application/json")

    def test_results_of_an_unfinished_job_are_not_ready(self):
        job_id = self.submit(LONG)
        problem = self.assertProblem(self.server.request("GET", "/jobs/%s/results" % job_id), 404)
        self.assertIn("result-not-ready", problem["type"])
        self.server.request("DELETE", "/jobs/" + job_id)

    def test_list_pages_and_filters(self):
        ids = [self.submit(dict(QUICK, tags={"batch": "paging", "n": str(i)})) for i in range(5)]
        for job_id in ids:
            self.server.wait_for_status(job_id, ["successful"])
        seen, path = [], "/jobs?limit=2&tag=batch:paging"
        while path:
            page = self.server.request("GET", path).json()
            seen += [job["jobID"] for job in page["jobs"]]
            path = next((l["href"] for l in page["links"] if l["rel"] == "next"), None)
        self.assertEqual(seen, ids[::-1])
        only = self.server.request("GET", "/jobs?tag=n:3&status=successful").json()["jobs"]
        self.assertEqual([job["jobID"] for job in only], [ids[3]])
        self.assertEqual(self.server.request("GET", "/jobs?tag=n:3&status=failed").json()["jobs"], [])

    def test_ogc_filters_counts_and_the_scenario_name(self):
        tag = "ogc-filters-%d" % os.getpid()
        named = self.submit(dict(QUICK, name="slope A", tags={"batch": tag}))
        long_run = self.submit(dict(LONG, tags={"batch": tag}))
        self.server.wait_for_status(named, ["successful"])
        self.assertEqual(self.server.job(named)["name"], "slope A")
        self.server.wait_until(lambda: self.server.job(long_run)["status"] == "running", "running")

        def listed(query):
            response = self.server.request("GET", "/jobs?tag=batch:%s&%s" % (tag, query))
            self.assertEqual(response.status, 200, response.body)
            page = response.json()
            self.assertEqual(page["numberReturned"], len(page["jobs"]))
            return page["numberMatched"], {job["jobID"] for job in page["jobs"]}

        self.assertEqual(listed("limit=1")[0], 2)  # numberMatched counts every page
        self.assertEqual(listed("status=running,successful")[1], {named, long_run})
        self.assertEqual(listed("processID=slope-sph")[1], {named, long_run})
        self.assertEqual(listed("processID=other"), (0, set()))
        self.assertEqual(listed("datetime=2000-01-01T00:00:00Z/..")[1], {named, long_run})
        self.assertEqual(listed("datetime=../2000-01-01T01:00:00%2B01:00")[1], set())
        self.assertEqual(listed("f=json")[0], 2)
        time.sleep(1.2)  # the long run has now run for more than a second, the quick one did not
        self.assertEqual(listed("minDuration=1")[1], {long_run})
        self.assertEqual(listed("maxDuration=1")[1], {named})
        for bad in ("colour=blue", "datetime=yesterday", "datetime=2026-13-01T00:00:00Z",
                    "minDuration=-1", "status=done", "f=xml"):
            with self.subTest(query=bad):
                self.assertProblem(self.server.request("GET", "/jobs?" + bad), 400)
        self.server.request("DELETE", "/jobs/" + long_run)

    def test_validate_is_a_dry_run(self):
        before = self.server.request("GET", "/jobs").json()["jobs"]
        valid = self.server.request("POST", "/validate", QUICK)
        self.assertEqual(valid.status, 200)
        self.assertTrue(valid.json()["valid"])
        self.assertIn("estimate", valid.json())
        self.assertEqual(valid.json()["warnings"], [])
        self.assertProblem(self.server.request("POST", "/validate", {"steps": "many"}), 422)
        self.assertEqual(self.server.request("GET", "/jobs").json()["jobs"], before)

    def test_health(self):
        self.assertEqual(self.server.request("GET", "/livez").status, 200)
        self.assertEqual(self.server.request("GET", "/readyz").status, 200)
        metrics = self.server.request("GET", "/metrics").body.decode()
        for name in ("slopesph_jobs{status=\"accepted\"}", "slopesph_queue_depth",
                     "slopesph_http_requests_total{code=\"200\"}", "slopesph_solver_steps_per_second"):
            self.assertIn(name, metrics)


class Errors(ServerTest):
    extra = ("--max-request-bytes", "4096")

    def test_malformed_json_is_400(self):
        self.assertProblem(self.server.request("POST", "/jobs", "{\"steps\": "), 400)
        self.assertProblem(self.server.request("GET", "/jobs?limit=zero"), 400)

    def test_a_query_parameter_on_a_post_is_refused_not_ignored(self):
        # ?async=false or ?priority=high would otherwise be dropped without a word.
        before = self.server.request("GET", "/jobs").json()["jobs"]
        for path in ("/jobs?async=false", "/processes/slope-sph/execution?response=raw",
                     "/validate?strict=1", "/sweeps?x=1"):
            with self.subTest(path=path):
                body = {"inputs": {"steps": 1}} if "execution" in path else {"steps": 1}
                problem = self.assertProblem(self.server.request("POST", path, body), 400)
                self.assertEqual(problem["type"], "/problems/invalid-parameter")
                self.assertIn("unknown parameter '" + path.split("?")[1].split("=")[0] + "'",
                              problem["detail"])
        self.assertEqual(self.server.request("GET", "/jobs").json()["jobs"], before)

    def test_invalid_scenario_is_422_with_pointers(self):
        problem = self.assertProblem(self.server.request("POST", "/jobs", {"steps": 1, "invalid": ["/a/b"]}), 422)
        self.assertEqual([e["pointer"] for e in problem["errors"]], ["/a/b"])
        problem = self.assertProblem(self.server.request(
            "POST", "/processes/slope-sph/execution", {"inputs": {"steps": 1, "invalid": ["/a"]}}), 422)
        self.assertEqual([e["pointer"] for e in problem["errors"]], ["/inputs/a"])
        self.assertProblem(self.server.request("POST", "/processes/slope-sph/execution", {"x": 1}), 422)

    def test_a_view_not_drawn_is_a_404_that_says_so_and_the_jobs_log_says_why(self):
        job_id = self.submit(dict(QUICK, not_drawn=["report.pdf", "final.png"]))
        self.server.wait_for_status(job_id, ["successful"])
        results = "/jobs/%s/results/" % job_id
        report = self.assertProblem(self.server.request("GET", results + "report.pdf"), 404)
        self.assertIn("the report could not be drawn", report["detail"])
        self.assertIn("/log", report["detail"])
        picture = self.assertProblem(self.server.request("GET", results + "final.png"), 404)
        self.assertIn("a picture that could not be drawn", picture["detail"])
        self.assertEqual(self.server.request("GET", results + "energy.png").status, 200)
        lines = self.server.request("GET", "/jobs/%s/log" % job_id).body.decode().splitlines()
        told = sorted(event["detail"] for event in map(json.loads, lines)
                      if event["event"] == "not drawn")
        self.assertEqual(told, ["final.png not drawn: on request", "report.pdf not drawn: on request"])
        drawn = self.server.request("GET", "/jobs/%s/results/report.pdf" % self.submit_and_finish())
        self.assertEqual(drawn.status, 200)
        self.assertEqual(drawn.header("Content-Type"), "application/pdf")

    def submit_and_finish(self):
        job_id = self.submit(QUICK)
        self.server.wait_for_status(job_id, ["successful"])
        return job_id

    def test_unknown_things_are_404(self):
        self.assertProblem(self.server.request("GET", "/jobs/0123456789abcdef"), 404)
        self.assertProblem(self.server.request("DELETE", "/jobs/0123456789abcdef"), 404)
        self.assertProblem(self.server.request("GET", "/no/such/path"), 404)
        self.assertProblem(self.server.request("POST", "/processes/other/execution", {"inputs": QUICK}), 404)

    def test_wrong_method_is_405_with_allow(self):
        response = self.server.request("PUT", "/jobs", QUICK)
        self.assertProblem(response, 405)
        self.assertIn("POST", response.header("Allow"))
        self.assertProblem(self.server.request("DELETE", "/processes"), 405)

    def test_large_bodies_are_413_however_they_are_sent(self):
        big = json.dumps(dict(QUICK, pad="x" * 10000))
        self.assertProblem(self.server.request("POST", "/jobs", big), 413)
        self.assertProblem(self.server.send_chunked("/jobs", [big[i:i + 1000].encode()
                                                              for i in range(0, len(big), 1000)]), 413)
        bomb = service_client.gzipped(big)
        self.assertLess(len(bomb), 4096)
        self.assertProblem(self.server.request("POST", "/jobs", bomb, {"Content-Encoding": "gzip"}, raw=True), 413)
        self.assertProblem(self.server.send_chunked("/jobs", [bomb], {"Content-Encoding": "gzip"}), 413)
        small = self.server.request("POST", "/jobs", service_client.gzipped(json.dumps(QUICK)),
                                    {"Content-Encoding": "gzip"}, raw=True)
        self.assertEqual(small.status, 201, small.body)


class FullQueue(ServerTest):
    extra = ("--max-queued", "1", "--workers", "1")

    def test_full_queue_is_503_with_retry_after(self):
        running = self.submit(LONG)
        self.server.wait_for_status(running, ["running"])
        waiting = self.submit(LONG)
        problem = self.assertProblem(self.server.request("POST", "/jobs", QUICK), 503)
        self.assertIn("queue", problem["title"].lower())
        self.assertGreater(int(self.server.request("POST", "/jobs", QUICK).header("Retry-After")), 0)
        self.server.request("DELETE", "/jobs/" + waiting)
        self.server.request("DELETE", "/jobs/" + running)
        self.submit(QUICK)  # room again


class Busy(ServerTest):
    extra = ("--http-threads", "2")

    def test_saturated_connection_threads_answer_503_with_retry_after(self):
        holders = []
        for _ in range(2):  # each half-sent request holds one of the two threads
            holder = socket.create_connection(("127.0.0.1", self.server.port))
            holder.sendall(b"GET /jobs HTTP/1.1\r\nHost: x\r\n")
            holders.append(holder)
        try:
            self.server.wait_until(lambda: self.server.request("GET", "/jobs").status == 503,
                                   "the server to report itself busy")
            response = self.server.request("GET", "/jobs")
            self.assertProblem(response, 503)
            self.assertGreater(int(response.header("Retry-After")), 0)
            self.assertEqual(self.server.request("GET", "/livez").status, 200)
        finally:
            for holder in holders:
                holder.close()
        self.server.wait_until(lambda: self.server.request("GET", "/jobs").status == 200,
                               "the threads to be free again")


class BusyAnalyses(ServerTest):
    """--max-concurrent-analyses: the fake analysis of "analysis-ms-N" takes N ms (fake_contract)."""
    extra = ("--max-concurrent-analyses", "1")
    ROUTE = "/analyses/limit-equilibrium"

    def analyses_running(self):
        metrics = self.server.request("GET", "/metrics").body.decode()
        return int(next(line.split()[1] for line in metrics.splitlines()
                        if line.startswith("slopesph_analyses_running ")))

    def test_an_analysis_past_the_limit_is_503_busy_and_the_place_frees(self):
        first = {}
        slow = threading.Thread(target=lambda: first.update(reply=self.server.request(
            "POST", self.ROUTE, {"steps": 1, "name": "analysis-ms-4000"})))
        slow.start()
        try:
            self.server.wait_until(lambda: self.analyses_running() == 1, "the first analysis")
            refused = self.server.request("POST", self.ROUTE, {"steps": 1, "name": "quick"})
            problem = self.assertProblem(refused, 503)
            self.assertEqual(problem["type"], "/problems/busy")
            self.assertIn("--max-concurrent-analyses", problem["detail"])
            self.assertGreater(int(refused.header("Retry-After")), 0)
        finally:
            slow.join(timeout=60)
        self.assertEqual(first["reply"].status, 200, first["reply"].body)
        self.assertEqual(self.analyses_running(), 0)
        self.assertEqual(self.server.request("POST", self.ROUTE, {"steps": 1}).status, 200)


class Auth(ServerTest):
    tokens = {"alice": "alice-token-0123456789", "bob": "bob-token-9876543210"}

    @classmethod
    def setUpClass(cls):
        handle, cls.token_file = tempfile.mkstemp()
        with os.fdopen(handle, "w") as stream:
            stream.write("".join("%s %s\n" % item for item in cls.tokens.items()))
        cls.extra = ("--token-file", cls.token_file)
        super().setUpClass()

    @classmethod
    def tearDownClass(cls):
        super().tearDownClass()
        os.remove(cls.token_file)

    def as_user(self, name):
        return {"Authorization": "Bearer " + self.tokens[name]}

    def test_jobs_need_a_valid_token(self):
        response = self.server.request("POST", "/jobs", QUICK)
        self.assertProblem(response, 401)
        self.assertTrue(response.header("WWW-Authenticate").startswith("Bearer"))
        self.assertProblem(self.server.request("GET", "/jobs", headers={"Authorization": "Bearer nope"}), 401)
        self.assertEqual(self.server.request("GET", "/processes").status, 200)  # descriptions are public

    def test_a_token_sees_only_its_own_jobs(self):
        job_id = self.submit(QUICK, self.as_user("alice"))
        self.server.wait_for_status(job_id, ["successful"], self.as_user("alice"))
        for method, path in [("GET", "/jobs/" + job_id), ("GET", "/jobs/%s/results" % job_id),
                             ("GET", "/jobs/%s/results/summary.json" % job_id),
                             ("DELETE", "/jobs/" + job_id)]:
            self.assertProblem(self.server.request(method, path, headers=self.as_user("bob")), 404)
        bobs = self.server.request("GET", "/jobs", headers=self.as_user("bob")).json()["jobs"]
        self.assertNotIn(job_id, [job["jobID"] for job in bobs])
        alices = self.server.request("GET", "/jobs", headers=self.as_user("alice")).json()["jobs"]
        self.assertIn(job_id, [job["jobID"] for job in alices])
        self.assertEqual(self.server.job(job_id, self.as_user("alice"))["status"], "successful")

    def test_metrics_need_a_token_and_health_does_not(self):
        self.assertProblem(self.server.request("GET", "/metrics"), 401)  # every tenant's job counts
        metrics = self.server.request("GET", "/metrics", headers=self.as_user("bob"))
        self.assertEqual(metrics.status, 200, metrics.body)
        self.assertIn(b"slopesph_jobs", metrics.body)
        for path in ("/livez", "/readyz"):
            self.assertEqual(self.server.request("GET", path).status, 200)


class PublicMetrics(ServerTest):
    """--public-metrics: a scraper without a token reads /metrics; the jobs stay behind tokens."""

    @classmethod
    def setUpClass(cls):
        handle, cls.token_file = tempfile.mkstemp()
        with os.fdopen(handle, "w") as stream:
            stream.write("scraper scraper-token-0123456789\n")
        cls.extra = ("--token-file", cls.token_file, "--public-metrics")
        super().setUpClass()

    @classmethod
    def tearDownClass(cls):
        super().tearDownClass()
        os.remove(cls.token_file)

    def test_metrics_are_public_and_jobs_are_not(self):
        self.assertEqual(self.server.request("GET", "/metrics").status, 200)
        self.assertProblem(self.server.request("GET", "/jobs"), 401)


class Lifecycle(unittest.TestCase):
    def test_open_address_without_tokens_is_refused(self):
        result = subprocess.run(COMMAND + ["--listen", "0.0.0.0:0", "--data", tempfile.gettempdir()],
                                capture_output=True, text=True, timeout=30)
        self.assertEqual(result.returncode, 2)
        self.assertIn("--token-file", result.stderr)

    def test_an_ipv6_address_is_printed_and_linked_in_brackets(self):
        try:
            with socket.socket(socket.AF_INET6) as probe:
                probe.bind(("::1", 0))
        except OSError:
            self.skipTest("no IPv6 loopback here")
        with server_closing(service_client.Server(COMMAND, host="::1").start()) as server:
            # RFC 3986 3.2.2: http://::1:PORT is no URL; the address goes in brackets.
            self.assertRegex(server.start_line, r"^listening on http://\[::1\]:[0-9]+$")
            self.assertEqual(server.start_line, "listening on " + server.url)
            landing = server.request("GET", "/", headers={"Host": "[::1]:%d" % server.port})
            self.assertEqual(landing.status, 200, landing.body)
            hrefs = [link["href"] for link in landing.json()["links"]]
            self.assertTrue(hrefs, landing.body)
            for href in hrefs:
                self.assertTrue(href.startswith(server.url + "/"), href)

    def test_an_ipv6_address_without_brackets_is_refused(self):
        # "::1:8080" is an IPv6 address itself as well as ::1 with a port.
        result = subprocess.run(COMMAND + ["--listen", "::1:0", "--data", tempfile.gettempdir()],
                                capture_output=True, text=True, timeout=30)
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertIn("an IPv6 address goes in brackets: [::1]:0", result.stderr)

    def test_a_second_service_on_the_same_data_folder_is_refused(self):
        # It would recover the first one's running jobs as interrupted and run them again.
        with server_closing(service_client.Server(COMMAND).start()) as first:
            result = subprocess.run(COMMAND + ["--listen", "127.0.0.1:0", "--data", first.data_dir],
                                    capture_output=True, text=True, timeout=30)
            self.assertNotEqual(result.returncode, 0)
            self.assertIn("another slopesph serve (process %d) is using --data" % first.process.pid,
                          result.stderr)
            self.assertEqual(first.request("GET", "/livez").status, 200)

    def test_a_port_in_use_is_refused(self):
        # cpp-httplib's SO_REUSEPORT let a second service share the port (and its connections).
        with server_closing(service_client.Server(COMMAND).start()) as first:
            other = tempfile.mkdtemp(prefix="slopesph-service-test-")
            try:
                result = subprocess.run(
                    COMMAND + ["--listen", "127.0.0.1:%d" % first.port, "--data", other],
                    capture_output=True, text=True, timeout=30)
            finally:
                shutil.rmtree(other, ignore_errors=True)
            self.assertNotEqual(result.returncode, 0)
            self.assertIn("cannot listen on 127.0.0.1:%d" % first.port, result.stderr)

    def restart_after(self, sig, extra=()):
        server = service_client.Server(COMMAND, extra=extra).start()
        try:
            job_id = server.request("POST", "/jobs", RESTARTABLE).json()["jobID"]
            server.wait_until(lambda: server.job(job_id)["step"] > 0, "the run to start")
            code = server.stop(sig)
            server.start()
            return server, job_id, code
        except BaseException:
            server.close()
            raise

    def test_sigterm_exits_0_and_the_job_runs_again(self):
        server, job_id, code = self.restart_after(signal.SIGTERM)
        with server_closing(server):
            self.assertEqual(code, 0)
            done = server.wait_for_status(job_id, ["successful"])
            self.assertEqual(done["attempt"], 1)  # a deliberate stop uses no attempt

    def test_kill_9_mid_run_requeues_and_finishes(self):
        server, job_id, code = self.restart_after(signal.SIGKILL)
        with server_closing(server):
            self.assertEqual(code, -signal.SIGKILL)
            done = server.wait_for_status(job_id, ["successful", "failed"])
            self.assertEqual(done["status"], "successful")
            self.assertEqual(done["attempt"], 2)

    def test_an_idempotency_key_survives_a_restart(self):
        server = service_client.Server(COMMAND).start()
        with server_closing(server):
            key = {"Idempotency-Key": "restart-1"}
            created = server.request("POST", "/jobs", QUICK, key)
            self.assertEqual(created.status, 201)
            self.assertEqual(server.stop(signal.SIGTERM), 0)
            server.start()
            again = server.request("POST", "/jobs", QUICK, key)
            self.assertEqual(again.status, 200, again.body)
            self.assertEqual(again.json()["jobID"], created.json()["jobID"])

    def test_warnings_of_a_finished_job_survive_a_restart(self):
        server = service_client.Server(COMMAND).start()
        with server_closing(server):
            job_id = server.request("POST", "/jobs", WARNED).json()["jobID"]
            before = server.wait_for_status(job_id, ["successful"])
            self.assertEqual(server.stop(signal.SIGTERM), 0)
            server.start()
            after = server.job(job_id)
            self.assertEqual(after["warnings"], WARNINGS)
            self.assertEqual(after["message"], "finished with 2 warnings")
            self.assertEqual(after["finished"], before["finished"])

    def test_kill_9_between_a_dismissal_and_the_solver_stopping_leaves_it_dismissed(self):
        server = service_client.Server(COMMAND).start()
        with server_closing(server):
            kept = server.request("POST", "/jobs", QUICK).json()["jobID"]
            server.wait_for_status(kept, ["successful"])
            job_id = server.request("POST", "/jobs", SLOW_TO_STOP).json()["jobID"]
            server.wait_until(lambda: server.result_files(job_id), "the run to start writing")
            server.request("DELETE", "/jobs/" + job_id)
            self.assertEqual(server.result_files(job_id), [job_id + ".partial"])  # still running
            self.assertEqual(server.stop(signal.SIGKILL), -signal.SIGKILL)
            # As if the run had also published its files before the kill.
            os.mkdir(os.path.join(server.data_dir, "jobs", job_id))
            server.start()
            self.assertEqual(server.job(job_id)["status"], "dismissed")
            self.assertEqual(server.result_files(job_id), [])
            self.assertEqual(server.result_files(kept), [kept])

    def test_attempt_limit_fails_an_interrupted_job(self):
        server, job_id, _ = self.restart_after(signal.SIGKILL, ("--max-attempts", "1"))
        with server_closing(server):
            failed = server.job(job_id)
            self.assertEqual(failed["status"], "failed")
            self.assertEqual(failed["failure"]["reason"], "interrupted")
            self.assertTrue(failed["failure"]["retryable"])


class server_closing:
    def __init__(self, server):
        self.server = server

    def __enter__(self):
        return self.server

    def __exit__(self, *exc):
        self.server.close()


if __name__ == "__main__":
    COMMAND = service_client.command_from_argv(sys.argv)
    unittest.main(argv=sys.argv[:1], verbosity=2)
