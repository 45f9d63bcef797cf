#!/usr/bin/env python3
"""Puts an acceleration record from a CSV file into a scenario, inline, as a "record" ground motion.

usage: record_to_scenario.py RECORD.csv --column N --time-step-s DT --unit gal|g|m_s2
                             [--start-s T0] [--duration-s T] [--scale-to-pga-gal A]
                             [--into SCENARIO.json] [--name NAME] > OUT.json

RECORD.csv: one row per time step, comma-separated columns, no header, no time column (the layout of
the JMA and PEER-style files in ../shared/data/ground-motions/). Column N (from 0) is kept, from
--start-s for --duration-s seconds, in the unit given; --into takes every other key from a scenario
(otherwise the seed defaults apply). Standard library only. See README.md for the Kobe example.
"""
import argparse
import csv
import json
import sys


def read_column(path, column):
    with open(path, newline="") as f:
        return [float(row[column]) for row in csv.reader(f) if row]


def window(values, time_step_s, start_s, duration_s):
    first = round(start_s / time_step_s)
    if duration_s is None:
        return values[first:]
    return values[first:first + round(duration_s / time_step_s) + 1]


def ground_motion(values, args):
    motion = {"type": "record", "time_step_s": args.time_step_s, f"acceleration_{args.unit}": values}
    if args.scale_to_pga_gal is not None:
        motion["scale_to_pga_gal"] = args.scale_to_pga_gal
    return motion


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("record")
    parser.add_argument("--column", type=int, required=True)
    parser.add_argument("--time-step-s", type=float, required=True)
    parser.add_argument("--unit", choices=("gal", "g", "m_s2"), required=True)
    parser.add_argument("--start-s", type=float, default=0.0)
    parser.add_argument("--duration-s", type=float)
    parser.add_argument("--scale-to-pga-gal", type=float)
    parser.add_argument("--into", help="scenario whose other keys to keep")
    parser.add_argument("--name", help="scenario name")
    args = parser.parse_args()

    scenario = {}
    if args.into:
        with open(args.into) as f:
            scenario = json.load(f)
    if args.name:
        scenario["name"] = args.name
    values = window(read_column(args.record, args.column), args.time_step_s, args.start_s,
                    args.duration_s)
    scenario["ground_motion"] = ground_motion(values, args)
    json.dump(scenario, sys.stdout, indent=1)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
