"""Hostile and unusual connections over loopback (guarded_server.h): a header flood, clients that
send their headers slowly, a client that half-closes after its request, pipelined requests, and
idle keep-alive connections that must not starve new ones. Each case asserts the answer and that
the server still answers others. Runs against fake_serve or the real server."""
import http.client
import re
import socket
import sys
import time
import unittest

import service_client

GET_LIVEZ = b"GET /livez HTTP/1.1\r\nHost: x\r\n\r\n"


read_all = service_client.read_until_closed
resident_kib = service_client.resident_kib


class Connections(service_client.ServerCase):
    def assertAlive(self):
        self.assertEqual(self.server.request("GET", "/livez").status, 200)

    def test_a_header_flood_is_431_and_costs_no_memory(self):
        before = resident_kib(self.server.process.pid)
        for size_mb in (1, 50):
            with self.subTest(size_mb=size_mb), socket.create_connection(("127.0.0.1", self.server.port)) as s:
                line = b"X-Padding: " + b"a" * 80 + b"\r\n"
                s.sendall(b"GET /jobs HTTP/1.1\r\nHost: x\r\n")
                try:
                    for _ in range(size_mb * (1 << 20) // len(line)):
                        s.sendall(line)
                except (BrokenPipeError, ConnectionResetError):
                    pass  # the server answered and stopped reading, as it should
                answer = read_all(s, 3.0)
                if answer:  # lost to a reset when the client was still sending; the server's log says
                    self.assertTrue(answer.startswith(b"HTTP/1.1 431 "), answer[:200])
                    self.assertIn(b"application/problem+json", answer)
        # A flood that stops just past the limit always gets its 431.
        with socket.create_connection(("127.0.0.1", self.server.port)) as s:
            s.sendall(b"GET /jobs HTTP/1.1\r\nHost: x\r\n" + b"X-Padding: " + b"a" * 40 * 1024 + b"\r\n")
            self.assertTrue(read_all(s).startswith(b"HTTP/1.1 431 "))
        self.assertAlive()
        # 50 MB of headers went through; the limit is 32 KiB, so the process may grow by buffers only.
        self.assertLess(resident_kib(self.server.process.pid) - before, 20 * 1024)

    def test_slow_headers_do_not_delay_other_clients_and_end_in_408(self):
        with service_client.SlowLoris(self.server.port) as slow:
            latencies = []
            for path in ["/livez", "/jobs"] * 25:
                started = time.monotonic()
                self.assertEqual(self.server.request("GET", path).status, 200)
                latencies.append(time.monotonic() - started)
            # Behaviour, not a benchmark (server/bench/status_polling.py measures it): a request
            # queued behind a thread that a slow client holds would wait for its 10 s deadline.
            self.assertLess(max(latencies), 5.0, latencies)
            # The whole header block must arrive within the read timeout (10 s): then 408.
            for answer in [read_all(s, 15.0) for s in slow.sockets]:
                self.assertTrue(answer.startswith(b"HTTP/1.1 408 "), answer[:200])
        self.assertAlive()

    def test_a_half_closed_client_gets_its_answer(self):
        for attempt in range(20):
            with self.subTest(attempt=attempt), socket.create_connection(("127.0.0.1", self.server.port)) as s:
                s.sendall(GET_LIVEZ)
                s.shutdown(socket.SHUT_WR)  # done sending; HTTP allows it, the answer must still come
                self.assertTrue(read_all(s).startswith(b"HTTP/1.1 200 "))
        self.assertAlive()

    def test_pipelined_requests_are_all_answered_in_order(self):
        with socket.create_connection(("127.0.0.1", self.server.port)) as s:
            s.sendall(GET_LIVEZ + b"GET /nope HTTP/1.1\r\nHost: x\r\n\r\n" +
                      b"GET /livez HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n")
            answer = read_all(s)
        statuses = re.findall(rb"HTTP/1\.1 (\d{3}) ", answer)
        self.assertEqual(statuses, [b"200", b"404", b"200"], answer[:600])
        self.assertAlive()



    def exchange(self, raw, limit_s=3.0):
        with socket.create_connection(("127.0.0.1", self.server.port)) as s:
            s.sendall(raw)
            return read_all(s, limit_s)

    def test_a_body_on_a_request_that_takes_none_is_not_answered_as_a_request(self):
        inner = b"GET /jobs?limit=1 HTTP/1.1\r\nHost: x\r\n\r\n"
        for method in (b"DELETE /jobs/nope", b"GET /livez", b"PUT /jobs"):
            with self.subTest(method=method):
                answer = self.exchange(method + b" HTTP/1.1\r\nHost: x\r\nContent-Length: %d\r\n\r\n"
                                       % len(inner) + inner)
                self.assertEqual(len(re.findall(rb"HTTP/1\.1 \d{3} ", answer)), 1, answer[:400])
                self.assertNotIn(b'"jobs"', answer)

    def test_a_header_block_with_bare_line_feeds_is_400(self):
        answer = self.exchange(b"GET /livez HTTP/1.1\r\nHost: x\nX-Other: y\r\n\r\n")
        self.assertTrue(answer.startswith(b"HTTP/1.1 400 "), answer[:200])
        self.assertAlive()

    def test_one_header_line_over_8_kib_is_431(self):
        answer = self.exchange(b"GET /livez HTTP/1.1\r\nHost: x\r\nX-Long: " + b"a" * 9000 + b"\r\n\r\n")
        self.assertTrue(answer.startswith(b"HTTP/1.1 431 "), answer[:200])

    def test_a_post_without_a_length_is_411_at_once(self):
        started = time.monotonic()
        answer = self.exchange(b"POST /validate HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n\r\n")
        self.assertTrue(answer.startswith(b"HTTP/1.1 411 "), answer[:200])
        self.assertLess(time.monotonic() - started, 2.0)  # not after the 10 s read timeout

    def test_expect_100_continue_gets_the_refusal_instead_of_continue(self):
        with socket.create_connection(("127.0.0.1", self.server.port)) as s:
            s.sendall(b"POST /jobs HTTP/1.1\r\nHost: x\r\nContent-Type: text/plain\r\n"
                      b"Content-Length: 5000000\r\nExpect: 100-continue\r\n\r\n")
            answer = read_all(s, 3.0)
        self.assertTrue(answer.startswith(b"HTTP/1.1 415 "), answer[:200])
        self.assertNotIn(b"100 Continue", answer)
        with socket.create_connection(("127.0.0.1", self.server.port)) as s:
            s.sendall(b"POST /validate HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                      b"Content-Length: 2\r\nExpect: 100-continue\r\n\r\n")
            self.assertTrue(read_all(s, 1.0).startswith(b"HTTP/1.1 100 Continue"))
            s.sendall(b"{x")  # not JSON: the route answered, after the body
            self.assertIn(b"HTTP/1.1 400 ", read_all(s, 2.0))

class FewThreads(service_client.ServerCase):
    extra = ("--http-threads", "4")

    def test_idle_keep_alive_connections_give_way_to_new_ones(self):
        # More idle keep-alive connections than HTTP threads: a new client is still answered,
        # because an idle connection gives its thread up when another waits for one.
        idle = []
        for _ in range(8):
            c = http.client.HTTPConnection("127.0.0.1", self.server.port, timeout=5)
            c.request("GET", "/livez")
            c.getresponse().read()
            idle.append(c)
        try:
            deadline = time.monotonic() + 5
            while self.server.request("GET", "/jobs").status != 200:
                self.assertLess(time.monotonic(), deadline, "a new client was refused for 5 s")
                time.sleep(0.1)
        finally:
            for c in idle:
                c.close()


if __name__ == "__main__":
    service_client.ServerCase.command = service_client.command_from_argv(sys.argv)
    unittest.main(argv=sys.argv[:1])
