#!/usr/bin/python3
"""Latency of requests on one keep-alive connection to a `serve` process (docs/service.md).

    server/bench/keepalive_latency.py SERVER_COMMAND...   e.g. build/server/slopesph serve

Starts the server on a free loopback port, then on a single connection sends 60 GET /jobs?limit=1
and 30 POST /validate of a tiny document, and prints the median and 90th percentile of each after
the first few (warm-up). A benchmark, not a test: the figures depend on the machine.
"""
import http.client
import json
import os
import statistics
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "tests", "service"))
import service_client  # noqa: E402


def timed(connection, method, path, body=None, headers=None):
    start = time.perf_counter()
    connection.request(method, path, body, headers or {})
    connection.getresponse().read()
    return 1000.0 * (time.perf_counter() - start)


def report(name, samples):
    samples = sorted(samples)
    p90 = samples[int(0.9 * (len(samples) - 1))]
    print(f"{name}: median {statistics.median(samples):.2f} ms, p90 {p90:.2f} ms ({len(samples)} requests)")


def main():
    server = service_client.Server(sys.argv[1:]).start()
    try:
        connection = http.client.HTTPConnection("127.0.0.1", server.port)
        gets = [timed(connection, "GET", "/jobs?limit=1") for _ in range(60)][10:]
        body = json.dumps({"name": "latency"})
        posts = [timed(connection, "POST", "/validate", body, {"Content-Type": "application/json"})
                 for _ in range(30)][5:]
        report("keep-alive GET /jobs?limit=1", gets)
        report("keep-alive POST /validate", posts)
    finally:
        server.close()


if __name__ == "__main__":
    main()
