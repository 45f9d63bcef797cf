#!/usr/bin/env python3
"""`slopesph run` killed twice and resumed is the uninterrupted run, bit for bit (issue 14 item 6):
an uninterrupted run against one killed with SIGKILL once a checkpoint exists, resumed with
--resume, stopped again with SIGTERM (exit 75, a message naming --resume) and resumed to the end.
Every dataset and attribute of result.h5 (but /metadata@created_utc, a wall-clock fact), every
summary.json value and result.xdmf must be the same (result_compare.py); no checkpoint or segment
file may be left. A tiny checkpoint interval makes it take seconds.

usage: check_resume.py SLOPESPH SCENARIO.json WORKDIR
"""
import json
import os
import shutil
import signal
import subprocess
import sys
import time

import h5py

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import result_compare  # noqa: E402

failures = []
INTERVAL = ["--checkpoint-interval-s", "0.1"]


def check(condition, message):
    if not condition:
        failures.append(message)
    return condition


def checkpoint_step(out):
    """The step of DIR's checkpoint, or -1 while there is none."""
    path = os.path.join(out, "checkpoint.h5")
    try:
        with h5py.File(path, "r") as f:
            return int(f.attrs["step"])
    except (OSError, KeyError):
        return -1


def run_until_checkpoint_after(command, out, step, stop_signal):
    """Starts `command`, waits for a checkpoint past `step`, sends `stop_signal`; returns the
    exit code, stderr and the checkpoint's step before the signal."""
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                               text=True)
    deadline = time.monotonic() + 60
    while checkpoint_step(out) <= step and process.poll() is None and time.monotonic() < deadline:
        time.sleep(0.02)
    reached = checkpoint_step(out)
    process.send_signal(stop_signal)
    stderr = process.communicate(timeout=60)[1]
    return process.returncode, stderr, reached


def resumed_step(stderr):
    """The step the run said it resumed from ("resuming from DIR/checkpoint.h5 at step N, ...")."""
    for line in stderr.splitlines():
        if "resuming from" in line and " at step " in line:
            return int(line.split(" at step ")[1].split(",")[0])
    return None


def main():
    slopesph, scenario, work = sys.argv[1:4]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    longer = json.load(open(scenario))
    longer["ground_motion"]["duration_s"] = 3.0  # a few seconds of wall time, a dozen frames
    longer["output"]["frame_interval_s"] = 0.1
    path = os.path.join(work, "scenario.json")
    json.dump(longer, open(path, "w"))
    whole, cut = os.path.join(work, "whole"), os.path.join(work, "cut")

    done = subprocess.run([slopesph, "run", path, "--out", whole, "--threads", "2"],
                          capture_output=True, text=True, timeout=300)
    check(done.returncode == 0, f"uninterrupted run: exit {done.returncode}: {done.stderr[-300:]}")

    code, _, first = run_until_checkpoint_after(
        [slopesph, "run", path, "--out", cut, "--threads", "2", *INTERVAL], cut, 0, signal.SIGKILL)
    check(code == -signal.SIGKILL, f"first run: exit {code}, expected SIGKILL")
    check(not os.path.exists(os.path.join(cut, "summary.json")), "killed run finished anyway")

    code, stderr, second = run_until_checkpoint_after(
        [slopesph, "run", "--resume", cut, "--threads", "1", *INTERVAL], cut, first + 200,
        signal.SIGTERM)
    from_step = resumed_step(stderr)
    check(from_step is not None and from_step >= first > 0,
          f"first resume: from step {from_step}, the checkpoint was at {first}: {stderr[-400:]}")
    check(code == 75, f"SIGTERM: exit {code}, expected 75: {stderr[-300:]}")
    check(f"`slopesph run --resume {cut}` continues the run" in stderr, f"SIGTERM: {stderr[-300:]}")

    done = subprocess.run([slopesph, "run", "--resume", cut, "--threads", "2"],
                          capture_output=True, text=True, timeout=300)
    check(done.returncode == 0, f"last resume: exit {done.returncode}: {done.stderr[-300:]}")
    from_step = resumed_step(done.stderr)
    check(from_step is not None and from_step > second,
          f"last resume: from step {from_step}, the checkpoint before SIGTERM was {second}")

    if os.path.exists(os.path.join(cut, "summary.json")):
        differences, datasets = result_compare.compare_results(whole, cut)
        check(datasets > 100, f"only {datasets} datasets compared")
        check(differences == [], f"resumed result differs: {differences[:10]}")
        left = sorted(set(os.listdir(cut)) - {"result.h5", "result.xdmf", "summary.json",
                                               "final.png", "displacement.png", "monitors.png",
                                               "energy.png"})
        check(left == [], f"left in the folder: {left}")

    nothing = subprocess.run([slopesph, "run", "--resume", whole], capture_output=True, text=True)
    check(nothing.returncode == 2 and "nothing to resume" in nothing.stderr,
          f"--resume without a checkpoint: exit {nothing.returncode}: {nothing.stderr!r}")

    for failure in failures:
        print("FAIL:", failure)
    print(f"resume: {len(failures)} failures (checkpoints at steps {first}, {second})")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
