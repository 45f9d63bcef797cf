#!/usr/bin/env python3
"""Builds examples/kobe-1995.json from the JMA Kobe 1995 record (three columns NS, EW, UD in gal).

usage: jma_kobe_1995.py RECORD.csv OUT.json

Keeps the NS component from START_S for WINDOW_S seconds (the strong shaking; see README.md in this
folder) and inlines it as acceleration_gal, so the scenario needs no other file.
"""
import csv
import json
import sys

TIME_STEP_S = 0.02  # of the source record
START_S = 28.0      # before the first arrival: |a| < 0.1 gal here
WINDOW_S = 30.0     # covers 5-95 % of the Arias intensity of the NS component with margin


def ns_component(path):
    with open(path, newline="") as f:
        return [float(row[0]) for row in csv.reader(f) if row]


def scenario(acceleration_gal):
    return {
        "name": "kobe-1995",
        "tags": {"source": "JMA Kobe Marine Observatory 1995-01-17", "component": "NS"},
        "geometry": {"type": "slope", "height_m": 40, "angle_deg": 45, "crest_width_m": 30,
                     "toe_width_m": 30, "foundation_depth_m": 10},
        "discretization": {"particle_spacing_m": 1.0},
        "ground_motion": {"type": "record", "time_step_s": TIME_STEP_S,
                          "acceleration_gal": acceleration_gal},
        "output": {"frame_interval_s": 0.5,
                   "monitors": [{"name": "crest", "x_m": 72, "y_m": 50},
                                {"name": "toe", "x_m": 30, "y_m": 10}]},
    }


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    record = ns_component(sys.argv[1])
    first = round(START_S / TIME_STEP_S)
    count = round(WINDOW_S / TIME_STEP_S) + 1
    window = record[first:first + count]
    with open(sys.argv[2], "w") as f:
        json.dump(scenario(window), f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
