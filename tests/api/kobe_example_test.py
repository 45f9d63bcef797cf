#!/usr/bin/env python3
"""examples/kobe-1995.json is what its documented conversion makes of the JMA record (see
examples/ground-motions/README.md). Exit 77 (skipped) where the shared data is not checked out.

usage: kobe_example_test.py SOURCE_DIR RECORD.csv
"""
import json
import os
import subprocess
import sys

SKIPPED = 77


def main():
    source, record = sys.argv[1], sys.argv[2]
    if not os.path.exists(record):
        print(f"skipped: {record} is not here")
        sys.exit(SKIPPED)
    folder = os.path.join(source, "examples", "ground-motions")
    made = subprocess.run(
        [sys.executable, os.path.join(folder, "record_to_scenario.py"), record, "--column", "0",
         "--time-step-s", "0.02", "--unit", "gal", "--start-s", "28", "--duration-s", "30",
         "--into", os.path.join(folder, "kobe-1995-template.json")],
        capture_output=True, text=True, check=True)
    with open(os.path.join(source, "examples", "kobe-1995.json")) as f:
        committed = json.load(f)
    regenerated = json.loads(made.stdout)
    assert regenerated == committed, "examples/kobe-1995.json differs from its conversion"
    values = committed["ground_motion"]["acceleration_gal"]
    assert len(values) == 1501, len(values)
    peak = max(values, key=abs)
    assert peak == -818.016, peak  # the record's NS peak (README of the shared data: -818.0 gal)
    print("kobe-1995.json matches its conversion")


if __name__ == "__main__":
    main()
