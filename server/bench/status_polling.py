#!/usr/bin/python3
"""Status polling under load, and other clients beside slow-loris connections (docs/service.md).

    server/bench/status_polling.py SERVER_COMMAND...   e.g. build/server/slopesph serve

Starts the server on a free loopback port and submits one job (the 2 m seed example), dismissed at
once so that no solver shares the cores. Then:
1. wrk -t2 -c200 -d20s --latency on GET /jobs/{id} with keep-alive (200 pollers of one status):
   requests/s, latency percentiles, non-2xx answers and socket errors, from wrk's own report;
2. 20 slow-loris connections (one header line a second) held open while one client times 400
   requests alternating GET /livez and GET /jobs: their p50, p99 and worst.
A benchmark, not a test: the figures depend on the machine and on what else it runs (wrk shares
the cores with the server here).
"""
import json
import os
import re
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "tests", "service"))
import service_client  # noqa: E402

EXAMPLE = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "seed-600gal-2m.json")


def percentile(samples, fraction):
    ordered = sorted(samples)
    return ordered[min(len(ordered) - 1, int(fraction * len(ordered)))]


def wrk_status(port, job_id):
    url = "http://127.0.0.1:%d/jobs/%s" % (port, job_id)
    report = subprocess.run(["wrk", "-t2", "-c200", "-d20s", "--latency", url],
                            capture_output=True, text=True, check=True).stdout
    print(report)
    non_2xx = re.search(r"Non-2xx or 3xx responses: (\d+)", report)
    errors = re.search(r"Socket errors: (.*)", report)
    p99 = re.search(r"^\s+99%\s+(\S+)", report, re.MULTILINE)
    print("wrk summary: p99 %s, non-2xx %s, socket errors: %s" % (
        p99.group(1) if p99 else "?", non_2xx.group(1) if non_2xx else "0",
        errors.group(1) if errors else "none"))


def beside_slow_clients(server):
    latencies = []
    with service_client.SlowLoris(server.port):
        for path in ["/livez", "/jobs"] * 200:
            started = time.perf_counter()
            if server.request("GET", path).status != 200:
                raise SystemExit("GET %s was not 200 beside slow clients" % path)
            latencies.append(1000.0 * (time.perf_counter() - started))
    print("beside 20 slow-loris connections: /livez and /jobs p50 %.2f ms, p99 %.2f ms, worst %.2f ms"
          " (%d requests)" % (percentile(latencies, 0.5), percentile(latencies, 0.99), max(latencies),
                              len(latencies)))


def main():
    server = service_client.Server(sys.argv[1:]).start()
    try:
        with open(EXAMPLE) as example:
            created = server.request("POST", "/jobs", example.read())
        if created.status != 201:
            raise SystemExit("submitting %s: %d %s" % (EXAMPLE, created.status, created.body[:300]))
        job_id = json.loads(created.body)["jobID"]
        server.request("DELETE", "/jobs/" + job_id)
        wrk_status(server.port, job_id)
        beside_slow_clients(server)
    finally:
        server.close()


if __name__ == "__main__":
    main()
