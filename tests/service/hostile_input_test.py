"""Hostile request bodies and headers over loopback: every one is the client's mistake, so every
answer is a 4xx problem document in valid UTF-8 JSON, never a 5xx, and the server stays alive.
Runs against fake_serve (the serving code of `slopesph serve` with a stand-in solver) or the real
server."""
import json
import socket
import sys
import time
import unittest

import service_client

QUICK = {"steps": 20, "step_ms": 5}


class Hostile(service_client.ServerCase):
    def assertRefused(self, response, status):
        """A problem document with `status`, decodable as UTF-8 JSON; the server still answers."""
        self.assertEqual(response.status, status, response.body[:300])
        self.assertEqual(response.header("Content-Type"), "application/problem+json")
        problem = json.loads(response.body.decode("utf-8"))  # strict: raises on ill-formed UTF-8
        self.assertEqual(problem["status"], status)
        self.assertEqual(self.server.request("GET", "/livez").status, 200)
        return problem

    def post(self, body, **options):
        return self.server.request("POST", "/jobs", body, **options)

    def test_numbers_beyond_a_double_are_400(self):
        for text in ('{"steps": 1e999}', '{"steps": -1e999}', '{"steps": ' + "9" * 400 + "}",
                     '{"geometry": {"type": "slope", "height_m": 1e999}}'):
            with self.subTest(body=text[:40]):
                problem = self.assertRefused(self.post(text), 400)
                self.assertIn("overflow", problem["detail"])

    def test_deep_nesting_is_400(self):
        # 70,000 levels once overflowed the stack in the scenario walker (a crash of the service);
        # 65 is the first depth refused (api/json_text.h).
        for depth in (65, 70000):
            for where in ('{"tags": %s}', '{"geometry": {"type": "polygon", "vertices_m": %s}}'):
                body = where % ("[" * depth + "]" * depth)
                with self.subTest(depth=depth, where=where[:12]):
                    problem = self.assertRefused(self.post(body), 400)
                    self.assertIn("nest deeper than 64", problem["detail"])

    def test_ill_formed_utf8_is_400(self):
        bodies = {
            "lone continuation byte": b'{"name": "\xff"}',
            "overlong slash": b'{"name": "\xc0\xaf"}',
            "surrogate half": b'{"name": "\xed\xa0\x80"}',
            "utf-16 with a byte-order mark": '{"steps": 20}'.encode("utf-16"),
            "byte-order mark mid-body": b'{"steps": \xef\xbb\xbf20}',
            "truncated sequence at the end": b'{"name": "\xe2\x82',
        }
        for what, body in bodies.items():
            with self.subTest(what):
                self.assertRefused(self.post(body), 400)

    def test_a_body_that_is_not_json_is_415_before_it_is_read(self):
        multipart = (b"--XyZ\r\nContent-Disposition: form-data; name=\"scenario\"\r\n\r\n"
                     + json.dumps(QUICK).encode() + b"\r\n--XyZ--\r\n")
        cases = {
            "multipart form": (multipart, "multipart/form-data; boundary=XyZ"),
            "plain text": (json.dumps(QUICK), "text/plain"),
            "form encoded": ("steps=20", "application/x-www-form-urlencoded"),
            "no content type": (json.dumps(QUICK), None),
        }
        for what, (body, content_type) in cases.items():
            with self.subTest(what):
                problem = self.assertRefused(self.post(body, content_type=content_type), 415)
                self.assertIn("application/json", problem["detail"])
        for route in ("/validate", "/processes/slope-sph/execution"):
            with self.subTest(route):
                self.assertRefused(self.server.request("POST", route, "{}", content_type="text/plain"), 415)

    def test_an_unknown_content_encoding_is_415(self):
        problem = self.assertRefused(self.post(json.dumps(QUICK), headers={"Content-Encoding": "x-foo"}), 415)
        self.assertIn("x-foo", problem["detail"])

    def test_json_with_parameters_and_suffixes_is_accepted(self):
        for content_type in ("application/json; charset=utf-8", "Application/JSON", "application/scenario+json"):
            with self.subTest(content_type):
                response = self.post(json.dumps(QUICK), content_type=content_type)
                self.assertEqual(response.status, 201, response.body)

    def test_an_unread_body_after_a_refusal_is_not_answered_as_a_request(self):
        """Request smuggling: a refused POST whose body is itself a request must get one answer."""
        inner = b"GET /jobs?limit=1 HTTP/1.1\r\nHost: x\r\n\r\n"
        for path, content_type in (("/nope", "application/json"), ("/jobs", "text/plain")):
            with self.subTest(path=path), socket.create_connection(("127.0.0.1", self.server.port)) as s:
                s.sendall(("POST %s HTTP/1.1\r\nHost: x\r\nContent-Type: %s\r\nContent-Length: %d\r\n\r\n"
                           % (path, content_type, len(inner))).encode() + inner)
                received = service_client.read_until_closed(s, 3.0)
                self.assertEqual(received.count(b"HTTP/1.1 "), 1, received[:500])
                self.assertNotIn(b'"jobs"', received)

    def test_a_large_document_gives_its_memory_back(self):
        """A 5 MB body of a million values parses to ~130 MB of JSON nodes; soon after the
        answer, the process is back near where it was (the server trims the allocator after a
        large body)."""
        def resident_kib():
            return service_client.resident_kib(self.server.process.pid)
        body = json.dumps({"steps": 20, "values": ["x"] * 1000000})
        before = resident_kib()
        for _ in range(3):
            self.assertLess(self.server.request("POST", "/validate", body).status, 500)
        # The server trims after it has sent the answer, so the client may look first: poll.
        deadline = time.monotonic() + 3.0
        while resident_kib() - before >= 64 * 1024 and time.monotonic() < deadline:
            time.sleep(0.05)
        self.assertLess(resident_kib() - before, 64 * 1024)  # KiB; without the trim: +180 MB

    def test_a_refusal_quoting_hostile_header_bytes_is_still_utf8(self):
        response = self.post(json.dumps(QUICK), content_type="text/\xff\xfe")
        self.assertRefused(response, 415)


if __name__ == "__main__":
    service_client.ServerCase.command = service_client.command_from_argv(sys.argv)
    unittest.main(argv=sys.argv[:1])
