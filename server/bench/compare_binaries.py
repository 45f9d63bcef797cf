"""Interleaved A/B timing of `slopesph bench` builds on a shared, noisy machine.

usage: compare_binaries.py [--cpu] ROUNDS NAME=BINARY [NAME=BINARY ...] -- [bench options]

Runs every binary once per round, in turn, so that the load drifts over all of them alike, and
prints per binary the median over rounds of ms_per_step_median, the spread (min-max of the
rounds' medians) and the 1-minute load average seen at each run. Only runs whose validation
passes count.
"""
import json
import statistics
import subprocess
import sys


METRIC = "ms_per_step_median"


def main():
    global METRIC
    if sys.argv[1] == "--cpu":  # compare process CPU time per step instead of wall time
        METRIC = "cpu_ms_per_step_median"
        sys.argv.pop(1)
    rounds = int(sys.argv[1])
    split = sys.argv.index("--") if "--" in sys.argv else len(sys.argv)
    builds = [a.split("=", 1) for a in sys.argv[2:split]]
    options = sys.argv[split + 1:]
    results = {name: [] for name, _ in builds}
    loads = {name: [] for name, _ in builds}
    for _ in range(rounds):
        for name, binary in builds:
            done = subprocess.run([binary, "bench", *options], capture_output=True, text=True)
            report = json.loads(done.stdout)
            if not report["validation"]["pass"]:
                print(f"{name}: validation failed: {report['validation']}", file=sys.stderr)
                continue
            results[name].append(report[METRIC])
            loads[name].append(report["load_average_1min"])
            last = report
    base = statistics.median(results[builds[0][0]])
    for name, _ in builds:
        ms = results[name]
        med = statistics.median(ms)
        print(f"{name}: median {med:.3f} {METRIC} (rounds {min(ms):.3f}-{max(ms):.3f}), "
              f"x{base / med:.2f} vs {builds[0][0]}, load {min(loads[name]):.1f}-"
              f"{max(loads[name]):.1f}")
    print(json.dumps(last))


if __name__ == "__main__":
    main()
