"""Runs `slopesph bench` on a small slope with 1 and 2 threads and checks the report."""
import json
import subprocess
import sys

REQUIRED = [
    "N", "h_over_dp", "mean_neighbours", "precision", "threads", "cpu", "compiler", "git_commit",
    "ms_per_step_best", "ms_per_step_median", "phases", "particle_steps_per_s", "seed_ratio",
    "neighbour_rebuilds", "validation",
]


def bench(binary, threads):
    args = [binary, "bench", "--particles", "3000", "--steps", "20", "--repeat", "5",
            "--threads", str(threads)]
    done = subprocess.run(args, capture_output=True, text=True, check=False)
    lines = done.stdout.strip().splitlines()
    assert len(lines) == 1, f"expected one JSON line, got {done.stdout!r} / {done.stderr!r}"
    report = json.loads(lines[0])
    assert done.returncode == 0, f"exit {done.returncode}: {report['validation']}"
    return report


def check(report, threads):
    missing = [k for k in REQUIRED if k not in report]
    assert not missing, f"missing fields {missing}"
    assert report["threads"] == threads
    assert 2500 <= report["N"] <= 3500, report["N"]
    assert report["precision"] == "double"
    assert 10.0 < report["mean_neighbours"] < 30.0, report["mean_neighbours"]
    validation = report["validation"]
    assert validation["pass"] is True, validation
    assert validation["max_relative_difference"] <= validation["tolerance"], validation
    assert report["ms_per_step_best"] <= report["ms_per_step_median"]


def main():
    binary = sys.argv[1]
    one, two = bench(binary, 1), bench(binary, 2)
    check(one, 1)
    check(two, 2)
    assert one["state_checksum"] == two["state_checksum"], "1 and 2 threads differ bitwise"
    # A bad option is refused, naming it and pointing to --help, not ignored.
    refused = subprocess.run([binary, "bench", "--precision", "half"], capture_output=True,
                             text=True, check=False)
    assert refused.returncode == 2 and "--precision" in refused.stderr, refused
    assert "slopesph bench --help" in refused.stderr, refused
    print("bench smoke passed")


if __name__ == "__main__":
    main()
