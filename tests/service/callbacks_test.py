"""Callbacks (OGC `subscriber`) over loopback against fake_serve, with real local receivers: one
that answers 200 and checks the HMAC-SHA256 signature, one that fails a few times, one that
accepts and never answers, one that is down across a kill -9 and a restart; and the 422s of bad
subscriber blocks, each at its JSON Pointer."""
import hashlib
import hmac
import http.server
import json
import signal
import socket
import sys
import threading
import time
import unittest

import service_client

COMMAND = []
EXECUTE = "/processes/slope-sph/execution"
QUICK = {"steps": 5, "step_ms": 5}
LONG = {"steps": 100000, "step_ms": 5}  # runs until dismissed
SECRET = "callback-secret-0123456789"
# Short back-off and retry budget so that retries take tenths of a second; the socket timeout
# short too, so that a hanging receiver's attempt ends within the test.
BACKOFF_S = 0.2
FAST = ["--callback-backoff-s", str(BACKOFF_S), "--callback-retry-s", "30",
        "--callback-timeout-s", "2"]
WAIT_S = 30.0  # a hang guard for a loaded 2-core machine, not a timing assertion


class Call:
    def __init__(self, path, headers, body):
        self.arrived = time.monotonic()
        self.path = path
        self.headers = headers  # lower-case names
        self.body = body

    def json(self):
        return json.loads(self.body)


class MappedLoopbackServer(http.server.ThreadingHTTPServer):
    """Listens on ::ffff:127.0.0.1, loopback reached by an IPv6 address with letters in it."""
    address_family = socket.AF_INET6

    def server_bind(self):
        self.socket.setsockopt(socket.IPPROTO_IPV6, socket.IPV6_V6ONLY, 0)
        super().server_bind()


class Receiver:
    """A callback receiver on a loopback port, in threads. `answers` are the statuses it answers
    in turn, the last one repeated; "hang" reads the request and never answers."""

    def __init__(self, answers=(200,), port=0, mapped=False):
        self.answers = list(answers)
        self.calls = []
        self.changed = threading.Condition()
        self.release = threading.Event()  # ends the hanging answers at close()
        receiver = self

        class Handler(http.server.BaseHTTPRequestHandler):
            def do_POST(self):
                body = self.rfile.read(int(self.headers["Content-Length"]))
                with receiver.changed:
                    index = len(receiver.calls)
                    receiver.calls.append(Call(self.path, {k.lower(): v for k, v in self.headers.items()}, body))
                    receiver.changed.notify_all()
                answer = receiver.answers[min(index, len(receiver.answers) - 1)]
                if answer == "hang":
                    receiver.release.wait()
                    return
                self.send_response(answer)
                self.send_header("Content-Length", "0")
                self.end_headers()

            def log_message(self, *args):
                pass

        self.httpd = (MappedLoopbackServer(("::ffff:127.0.0.1", port), Handler) if mapped
                      else http.server.ThreadingHTTPServer(("127.0.0.1", port), Handler))
        self.mapped = mapped
        self.httpd.daemon_threads = True
        self.port = self.httpd.server_address[1]
        self.thread = threading.Thread(target=self.httpd.serve_forever, daemon=True)
        self.thread.start()

    def uri(self, path="/callback"):
        # 127.0.0.1 as an IPv4-mapped IPv6 address with hex digits: [::ffff:7f00:1].
        host = "[::ffff:7f00:1]" if self.mapped else "127.0.0.1"
        return "http://%s:%d%s" % (host, self.port, path)

    def wait_for(self, count):
        with self.changed:
            if not self.changed.wait_for(lambda: len(self.calls) >= count, WAIT_S):
                raise AssertionError("%d callback(s) of %d arrived" % (len(self.calls), count))
            return list(self.calls)

    def close(self):
        self.release.set()
        self.httpd.shutdown()
        self.httpd.server_close()


def signature(body):
    return "sha256=" + hmac.new(SECRET.encode(), body, hashlib.sha256).hexdigest()


def execute(server, subscriber, scenario=QUICK):
    response = server.request("POST", EXECUTE, {"inputs": scenario, "subscriber": subscriber})
    if response.status != 201:
        raise AssertionError(response.body)
    return response


def callback_lines(server, job_id):
    """The job log's callback attempts, oldest first."""
    text = server.request("GET", "/jobs/%s/log" % job_id).body.decode()
    return [line for line in map(json.loads, text.splitlines()) if line["event"] == "callback"]


class CallbackCase(unittest.TestCase):
    extra = FAST

    def setUp(self):
        self.server = service_client.Server(COMMAND, extra=self.extra).start()
        self.addCleanup(self.server.close)

    def receiver(self, answers=(200,), port=0, mapped=False):
        receiver = Receiver(answers, port, mapped)
        self.addCleanup(receiver.close)
        return receiver


class Delivery(CallbackCase):
    def test_progress_and_success_arrive_signed_in_order_and_the_secret_stays_hidden(self):
        receiver = self.receiver()
        hook = receiver.uri("/hook?from=slopesph")
        submitted = execute(self.server, {"inProgressUri": hook, "successUri": hook, "secret": SECRET})
        job_id = submitted.json()["jobID"]
        calls = receiver.wait_for(2)
        # One URI: the job's events arrive in their order.
        self.assertEqual([c.headers["x-slopesph-event"] for c in calls], ["inProgress", "success"])
        self.assertEqual([c.json()["status"] for c in calls], ["running", "successful"])
        for call in calls:
            self.assertEqual(call.path, "/hook?from=slopesph")
            self.assertEqual(call.headers["x-slopesph-signature"], signature(call.body))
            self.assertEqual(call.headers["content-type"], "application/json")
            self.assertEqual(call.headers["x-slopesph-job"], job_id)
            self.assertEqual(call.json()["jobID"], job_id)
        self.assertNotEqual(calls[0].headers["x-slopesph-delivery"], calls[1].headers["x-slopesph-delivery"])
        self.assertIn("/jobs/%s/results" % job_id, json.dumps(calls[1].json()["links"]))
        self.server.wait_until(lambda: len(callback_lines(self.server, job_id)) == 2, "the attempts' log lines")
        lines = callback_lines(self.server, job_id)
        self.assertEqual([(l["callback"], l["http_status"], l["outcome"]) for l in lines],
                         [("inProgress", 200, "delivered"), ("success", 200, "delivered")])
        self.assertEqual(lines[0]["uri"], hook)
        seen = [submitted.body, self.server.request("GET", "/jobs/" + job_id).body,
                self.server.request("GET", "/jobs/%s/log" % job_id).body, self.server.log_text().encode()]
        for text in seen:
            self.assertNotIn(SECRET.encode(), text)

    def test_a_receiver_at_an_ipv6_address_with_letters_is_reached(self):
        # cpp-httplib 0.11.4's Client("http://[...]:PORT") took digits and colons only: every
        # delivery to such an address failed without connecting.
        try:
            receiver = self.receiver(mapped=True)
        except OSError:
            self.skipTest("no IPv4-mapped IPv6 loopback here")
        hook = receiver.uri("/hook")
        execute(self.server, {"successUri": hook, "secret": SECRET})
        call = receiver.wait_for(1)[0]
        self.assertEqual(call.headers["x-slopesph-event"], "success")
        self.assertEqual(call.headers["host"], "[::ffff:7f00:1]:%d" % receiver.port)

    def test_every_member_of_a_sweep_reports_to_the_sweeps_subscriber(self):
        receiver = self.receiver()
        response = self.server.request("POST", "/sweeps", {
            "scenario": QUICK, "vary": {"/steps": [3, 4, 5]},
            "subscriber": {"successUri": receiver.uri(), "secret": SECRET}})
        self.assertEqual(response.status, 201, response.body)
        calls = receiver.wait_for(3)
        self.assertEqual(sorted(c.json()["sweep"]["member"] for c in calls), [0, 1, 2])
        for call in calls:
            self.assertEqual(call.headers["x-slopesph-signature"], signature(call.body))
            self.assertEqual(call.json()["sweep"]["sweepID"], response.json()["sweepID"])
        bad = self.server.request("POST", "/sweeps", {
            "scenario": QUICK, "vary": {"/steps": [3]},
            "subscriber": {"successUri": "https://receiver/", "secret": SECRET}})
        self.assertEqual(bad.status, 422, bad.body)
        self.assertEqual([e["pointer"] for e in bad.json()["errors"]], ["/subscriber/successUri"])

    def test_a_failing_receiver_is_retried_with_a_growing_back_off(self):
        receiver = self.receiver([500, 500, 503, 200])
        job_id = execute(self.server, {"successUri": receiver.uri(), "secret": SECRET}).json()["jobID"]
        calls = receiver.wait_for(4)
        self.server.wait_until(lambda: len(callback_lines(self.server, job_id)) == 4, "four attempts logged")
        lines = callback_lines(self.server, job_id)
        self.assertEqual([l["attempt"] for l in lines], [1, 2, 3, 4])
        self.assertEqual([l["http_status"] for l in lines], [500, 500, 503, 200])
        self.assertEqual([l["outcome"] for l in lines], ["retrying"] * 3 + ["delivered"])
        waits = [l["retry_in_s"] for l in lines[:3]]
        self.assertEqual(waits, [BACKOFF_S, 2 * BACKOFF_S, 4 * BACKOFF_S])
        # No retry before its back-off (20 ms for the clocks' and the timers' granularity).
        gaps = [later.arrived - earlier.arrived for earlier, later in zip(calls, calls[1:])]
        for gap, wait in zip(gaps, waits):
            self.assertGreater(gap, wait - 0.02, (gaps, waits))
        self.assertEqual({c.body for c in calls}, {calls[0].body}, "every attempt sends the same document")
        self.assertEqual({c.headers["x-slopesph-delivery"] for c in calls}, {calls[0].headers["x-slopesph-delivery"]})
        self.assertEqual(len(receiver.wait_for(4)), 4, "nothing after the delivery")

    def test_a_failed_job_and_a_dismissed_one_reach_the_failed_uri(self):
        receiver = self.receiver()
        subscriber = {"successUri": receiver.uri("/success"), "failedUri": receiver.uri("/failed"),
                      "secret": SECRET}
        failing = execute(self.server, subscriber, dict(QUICK, fail="numerical_instability")).json()["jobID"]
        first = receiver.wait_for(1)[0]
        self.assertEqual((first.path, first.headers["x-slopesph-event"]), ("/failed", "failed"))
        self.assertEqual(first.json()["status"], "failed")
        self.assertEqual(first.json()["failure"]["reason"], "numerical_instability")
        dismissed = execute(self.server, subscriber, LONG).json()["jobID"]
        self.server.wait_for_status(dismissed, ("running",))
        self.assertEqual(self.server.request("DELETE", "/jobs/" + dismissed).status, 200)
        second = receiver.wait_for(2)[1]
        self.assertEqual(second.path, "/failed")
        self.assertEqual((second.headers["x-slopesph-job"], second.json()["status"]), (dismissed, "dismissed"))
        # Dismissing a finished job sends nothing more: it had its callback.
        self.assertEqual(self.server.request("DELETE", "/jobs/" + failing).status, 200)
        self.server.wait_until(lambda: len(callback_lines(self.server, dismissed)) == 1, "the attempt logged")
        time.sleep(0.5)  # two of the sender's 0.25 s polls: a wrong callback would have been sent
        self.assertEqual(len(receiver.calls), 2, [c.path for c in receiver.calls])


class GivingUp(CallbackCase):
    # Retries after 0.2, 0.4, 0.8 s...: within a 1 s budget two or three attempts (the sender's
    # 0.25 s poll decides), then the one whose retry would start past the budget gives up.
    extra = ["--callback-backoff-s", str(BACKOFF_S), "--callback-retry-s", "1"]

    def test_a_receiver_that_always_fails_is_given_up_after_the_retry_budget(self):
        receiver = self.receiver([500])
        job_id = execute(self.server, {"successUri": receiver.uri(), "secret": SECRET}).json()["jobID"]
        self.server.wait_until(lambda: any(l["outcome"] == "given up" for l in callback_lines(self.server, job_id)),
                               "the delivery to be given up")
        lines = callback_lines(self.server, job_id)
        self.assertGreaterEqual(len(lines), 2)
        self.assertEqual([l["outcome"] for l in lines], ["retrying"] * (len(lines) - 1) + ["given up"])
        next_wait = BACKOFF_S * 2 ** (len(lines) - 1)
        self.assertGreater(lines[-1]["pending_s"] + next_wait, 1.0, "given up only past the budget")
        time.sleep(2 * next_wait)  # past the retry it would have made: nothing more is attempted
        self.assertEqual(len(receiver.calls), len(lines))


class HangingReceiver(CallbackCase):
    extra = FAST[:-1] + ["4"]  # a 4 s socket timeout: what the hanging receiver costs

    def test_a_hanging_receiver_delays_only_its_own_delivery(self):
        hanging, answering = self.receiver(["hang"]), self.receiver()
        stuck = execute(self.server, {"successUri": hanging.uri(), "secret": SECRET}).json()["jobID"]
        hanging.wait_for(1)  # the sender is in its attempt, which cannot end before the timeout
        other = execute(self.server, {"successUri": answering.uri(), "secret": SECRET}).json()["jobID"]
        self.assertEqual(answering.wait_for(1)[0].headers["x-slopesph-job"], other)
        # Both jobs ran to their end and the other callback came while the hung attempt went on.
        self.assertEqual(self.server.job(stuck)["status"], "successful")
        self.assertEqual(callback_lines(self.server, stuck), [])
        self.server.wait_until(lambda: callback_lines(self.server, stuck), "the hung attempt to time out")
        line = callback_lines(self.server, stuck)[0]
        self.assertEqual(line["outcome"], "retrying")
        self.assertIn("error", line)
        self.assertGreater(line["duration_ms"], 3900, "it ended at the 4 s read timeout")


class Restart(CallbackCase):
    def test_a_pending_delivery_survives_kill_9_and_arrives_after_the_restart(self):
        down = Receiver()
        port = down.port
        down.close()  # nothing listens there until after the restart
        uri = "http://127.0.0.1:%d/late" % port
        job_id = execute(self.server, {"successUri": uri, "secret": SECRET}).json()["jobID"]
        self.server.wait_until(lambda: callback_lines(self.server, job_id), "a refused attempt")
        refused = callback_lines(self.server, job_id)[0]
        self.assertEqual((refused["outcome"], "http_status" in refused), ("retrying", False))
        self.assertEqual(self.server.stop(signal.SIGKILL), -signal.SIGKILL)
        self.server.start()
        receiver = self.receiver(port=port)
        call = receiver.wait_for(1)[0]
        self.assertEqual(call.path, "/late")
        self.assertEqual(call.json()["status"], "successful")
        self.assertEqual(call.headers["x-slopesph-signature"], signature(call.body))
        self.server.wait_until(lambda: callback_lines(self.server, job_id)[-1]["outcome"] == "delivered",
                               "the delivery logged")


class Validation(CallbackCase):
    extra = ()

    def assertErrorsAt(self, body, pointers):
        response = self.server.request("POST", EXECUTE, body)
        self.assertEqual(response.status, 422, response.body)
        self.assertEqual(response.header("Content-Type"), "application/problem+json")
        self.assertEqual([e["pointer"] for e in response.json()["errors"]], pointers)
        self.assertNotIn(SECRET.encode(), response.body)
        return response.json()

    def test_each_bad_subscriber_block_is_422_at_its_pointer(self):
        uri = "http://127.0.0.1:9/callback"
        cases = [({"successUri": "https://example.org/cb", "secret": SECRET}, ["/subscriber/successUri"]),
                 ({"failedUri": "/relative/cb", "secret": SECRET}, ["/subscriber/failedUri"]),
                 ({"successUri": uri, "secret": SECRET, "callbackUri": uri}, ["/subscriber/callbackUri"]),
                 ({"inProgressUri": uri}, ["/subscriber/secret"]),
                 ({"successUri": uri, "secret": "short"}, ["/subscriber/secret"]),
                 ({"secret": SECRET}, ["/subscriber"]),
                 ("http://127.0.0.1:9/", ["/subscriber"])]
        for subscriber, pointers in cases:
            with self.subTest(subscriber=subscriber):
                problem = self.assertErrorsAt({"inputs": QUICK, "subscriber": subscriber}, pointers)
        self.assertIn("https is not supported", json.dumps(
            self.assertErrorsAt({"inputs": QUICK, "subscriber": cases[0][0]}, cases[0][1])))
        # Reported with the scenario's own errors, in one answer.
        problem = self.assertErrorsAt({"inputs": {"steps": 1, "invalid": ["/a"]}, "subscriber": cases[1][0]},
                                      ["/inputs/a", "/subscriber/failedUri"])
        self.assertEqual(problem["type"], "/problems/invalid-scenario")
        accepted = self.server.request("POST", EXECUTE, {"inputs": QUICK,
                                                         "subscriber": {"successUri": uri, "secret": SECRET}})
        self.assertEqual(accepted.status, 201, accepted.body)
        self.assertNotIn(SECRET.encode(), accepted.body)


if __name__ == "__main__":
    COMMAND[:] = service_client.command_from_argv(sys.argv)
    unittest.main(argv=sys.argv[:1])
