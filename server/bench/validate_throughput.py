#!/usr/bin/python3
"""Requests per second of POST /validate from several keep-alive clients (docs/service.md).

    server/bench/validate_throughput.py [--clients 8] [--seconds 10] SERVER_COMMAND...
    e.g. server/bench/validate_throughput.py build/server/slopesph serve

Starts the server on a free loopback port; each client thread keeps one connection and posts
examples/seed-600gal-2m.json as fast as the answers come for the given time. Prints the answers
per second, how many were not 200, and the median and 99th percentile latency. The clients share
the machine with the server, as the service issue's target says. A benchmark, not a test.
"""
import argparse
import http.client
import os
import statistics
import sys
import threading
import time

ROOT = os.path.join(os.path.dirname(__file__), "..", "..")
sys.path.insert(0, os.path.join(ROOT, "tests", "service"))
import service_client  # noqa: E402


def client(port, body, stop_at, latencies, failures):
    connection = http.client.HTTPConnection("127.0.0.1", port, timeout=30)
    while time.monotonic() < stop_at:
        start = time.perf_counter()
        connection.request("POST", "/validate", body, {"Content-Type": "application/json"})
        reply = connection.getresponse()
        reply.read()
        latencies.append(1000.0 * (time.perf_counter() - start))
        if reply.status != 200:
            failures.append(reply.status)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--clients", type=int, default=8)
    parser.add_argument("--seconds", type=float, default=10.0)
    parser.add_argument("server", nargs=argparse.REMAINDER)
    args = parser.parse_args()
    with open(os.path.join(ROOT, "examples", "seed-600gal-2m.json"), "rb") as example:
        body = example.read()
    server = service_client.Server(args.server).start()
    try:
        latencies, failures = [], []
        stop_at = time.monotonic() + args.seconds
        threads = [threading.Thread(target=client, args=(server.port, body, stop_at, latencies, failures))
                   for _ in range(args.clients)]
        started = time.monotonic()
        for thread in threads:
            thread.start()
        for thread in threads:
            thread.join()
        elapsed = time.monotonic() - started
        latencies.sort()
        print(f"{args.clients} clients, {elapsed:.1f} s: {len(latencies) / elapsed:.0f} requests/s, "
              f"{len(failures)} not 200, median {statistics.median(latencies):.2f} ms, "
              f"p99 {latencies[int(0.99 * (len(latencies) - 1))]:.2f} ms")
    finally:
        server.close()


if __name__ == "__main__":
    main()
