#!/usr/bin/env python3
"""The pictures of a run (server/plots): `slopesph run` writes final.png, displacement.png,
monitors.png and energy.png beside result.h5, each a PNG of its documented size that shows
something (many colours, not a white page); `slopesph plot` draws a frame again from result.h5,
draws the critical circle when /summary has one (every run's, from limit equilibrium) and not otherwise, and refuses bad input with
exit 2 and one line.

usage: check_pictures.py SLOPESPH SCENARIO.json WORKDIR
"""
import math
import os
import shutil
import subprocess
import sys

import h5py

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from png_pixels import read_png  # noqa: E402

failures = []
PICTURES = {"final.png": (1200, 600), "displacement.png": (1200, 600),
            "monitors.png": (1200, 720), "energy.png": (1200, 600)}  # 2 monitors: 3 rows
CIRCLE_RED = bytes((214, 39, 40))  # canvas.cc's second line colour, the critical circle's


def check(condition, message):
    if not condition:
        failures.append(message)
    return condition


def check_picture(path, size, least_colours):
    if not check(os.path.isfile(path), f"{path} missing"):
        return None
    try:
        png = read_png(path)
    except ValueError as error:
        check(False, str(error))
        return None
    check((png.width, png.height) == size, f"{path}: {png.width} x {png.height}, expected {size}")
    colours = png.colours(step=3)
    check(len(colours) >= least_colours, f"{path}: {len(colours)} colours, expected {least_colours}+")
    drawn = png.fraction_not_white()
    check(0.02 < drawn < 0.9, f"{path}: {drawn:.3f} of it not white: blank or a filled page")
    return png


def plot(slopesph, *args):
    return subprocess.run([slopesph, "plot", *args], capture_output=True, text=True, timeout=60)


def check_run_pictures(slopesph, scenario, out):
    run = subprocess.run([slopesph, "run", scenario, "--out", out, "--threads", "1"],
                         capture_output=True, text=True, timeout=120)
    check(run.returncode == 0, f"run: exit {run.returncode}: {run.stderr}")
    check("not drawn" not in run.stderr, f"run: a picture failed: {run.stderr}")
    for name, size in PICTURES.items():
        # A field over a colour map has dozens of colours; series pictures a handful of lines.
        check_picture(os.path.join(out, name), size, 30 if name in ("final.png", "displacement.png") else 6)
    check(not any(name.endswith(".tmp") for name in os.listdir(out)), f"temporaries left: {os.listdir(out)}")


def check_redraw_and_circle(slopesph, out, work):
    result = os.path.join(out, "result.h5")
    redrawn = os.path.join(work, "frame0.png")
    drawn = plot(slopesph, result, "--frame", "0", "--field", "displacement", "--out", redrawn)
    check(drawn.returncode == 0, f"plot: exit {drawn.returncode}: {drawn.stderr}")
    check_picture(redrawn, (1200, 600), 5)
    # Every run has the limit-equilibrium circle in /summary, and its final.png draws it.
    run_picture = read_png(os.path.join(out, "final.png"))
    check(CIRCLE_RED in run_picture.colours(), "the run's final.png draws its critical circle")
    with h5py.File(result, "r") as f:
        radius = f["summary"].attrs["critical_circle_radius_m"]
    check(math.isfinite(radius) and radius > 0, "the run's /summary has its critical circle")
    # Without one (NaN: no admissible circle), nothing is drawn in its colour.
    uncircled = os.path.join(work, "uncircled.h5")
    shutil.copy(result, uncircled)
    with h5py.File(uncircled, "r+") as f:
        f["summary"].attrs["critical_circle_radius_m"] = float("nan")
    without_circle = os.path.join(work, "uncircled.png")
    drawn = plot(slopesph, uncircled, "--out", without_circle)
    check(drawn.returncode == 0, f"plot without a circle: exit {drawn.returncode}: {drawn.stderr}")
    png = check_picture(without_circle, (1200, 600), 30)
    check(png is not None and CIRCLE_RED not in png.colours(),
          "no circle's colour without a circle")


def check_bad_input(slopesph, out, work):
    result = os.path.join(out, "result.h5")
    target = os.path.join(work, "bad.png")
    cases = {
        "missing file": ([os.path.join(work, "missing.h5"), "--out", target], "no such file"),
        "unknown field": ([result, "--field", "stress", "--out", target], "unknown --field"),
        "frame after the run": ([result, "--frame", "99", "--out", target], "outside the run"),
        "frame before the run": ([result, "--frame", "-5", "--out", target], "outside the run"),
        "not HDF5": ([os.path.join(out, "summary.json"), "--out", target], "not a readable"),
        "no --out": ([result], "--out"),
    }
    unwritable = plot(slopesph, result, "--out", os.path.join(work, "gone", "x.png"))
    check(unwritable.returncode == 1 and "cannot write" in unwritable.stderr
          and len(unwritable.stderr.strip().splitlines()) == 1,
          f"unwritable --out: exit {unwritable.returncode}: {unwritable.stderr!r}")
    for name, (args, expected) in cases.items():
        done = plot(slopesph, *args)
        lines = done.stderr.strip().splitlines()
        check(done.returncode == 2, f"{name}: exit {done.returncode}, expected 2")
        check(len(lines) <= 2 and expected in done.stderr, f"{name}: {done.stderr!r}")
        check(not os.path.exists(target), f"{name}: wrote {target}")


def main():
    slopesph, scenario, work = sys.argv[1:4]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    out = os.path.join(work, "run")
    check_run_pictures(slopesph, scenario, out)
    check_redraw_and_circle(slopesph, out, work)
    check_bad_input(slopesph, out, work)
    for failure in failures:
        print("FAIL:", failure)
    print("check_pictures:", "FAILED" if failures else "ok")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
