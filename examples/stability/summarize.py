#!/usr/bin/python3
"""Table of the undamped stability runs (docs/validation.md, "Stability with no damping").

    examples/stability/summarize.py OUT/seed-elastic-2m OUT/seed-soil-2m ... [--plot PNG]

Each argument is a folder written by `slopesph run SCENARIO.json --out DIR` (or its result.h5).
For each run it prints: the kinetic energy at the end of gravity loading (K_load, before the
reset of the velocities); the largest kinetic energy over the shaking stage, its ratio to K_load
(the criterion: at most 10) and when it peaked; "last / first third", the largest K over the last
third of the stage over the largest in the first (about 1 when nothing grows, below 1 when
something dissipates); the largest |u| of any soil particle over every frame (the criterion:
below 1 cm); summary.json's energy_balance_error; and the soil particles that yielded (plastic
strain above zero in any frame, or on residual strength in the last frame): how many were on
residual strength at the end of loading already, how many got there at rest, where they lie, and
the farthest one's distance from the toe corner (30, 10) m, which every geometry here shares.
--plot draws the kinetic energy (its largest value over each 0.25 s) against time on a log scale,
all runs in one figure. Needs h5py and numpy (Debian's /usr/bin/python3) and, for --plot,
matplotlib (apt-get install python3-matplotlib).
"""
import argparse
import json
import os
import sys

import h5py
import numpy as np

TOE = np.array([30.0, 10.0])  # m, the toe corner of every geometry in examples/stability/


def read_run(path):
    h5 = os.path.join(path, "result.h5") if os.path.isdir(path) else path
    if not os.path.isfile(h5):
        sys.exit(f"{path}: no result.h5 (has the run finished?)")
    with h5py.File(h5, "r") as f:
        scenario = json.loads(f["metadata"].attrs["scenario"])
        summary = f["summary"].attrs
        soil = f["particles/kind"][:] == 0
        e = f["energy"]
        time, kinetic = e["time_s"][:], e["kinetic"][:]
        frames = [f["frames"][name] for name in sorted(f["frames"])]
        max_u = 0.0
        yielded = np.zeros(soil.sum(), dtype=bool)
        for frame in frames:
            u = np.linalg.norm(frame["displacement"][:][soil], axis=1)
            max_u = max(max_u, float(u.max()))
            yielded |= frame["plastic_strain"][:][soil] > 0.0
        last = frames[-1]
        failed_in_loading = frames[0]["failed"][:][soil] != 0  # frame 0: the end of loading
        failed = last["failed"][:][soil] != 0
        yielded |= failed
        where = last["position"][:][soil][yielded]
        return {
            "name": scenario["name"].removeprefix("stability-"),
            "spacing": scenario["discretization"]["particle_spacing_m"],
            "particles": int(soil.sum()),
            "k_load": float(summary["gravity_kinetic_energy_j_per_m"]),
            "time": time,
            "kinetic": kinetic,
            "max_u": max_u,
            "yielded": where,
            "failed_in_loading": int(failed_in_loading.sum()),
            "failed_at_rest": int((failed & ~failed_in_loading).sum()),
            "balance": float(summary["energy_balance_error"]),
            "warnings": [w["code"].decode() for w in f["summary/warnings"][()]],
        }


def describe_yield(r):
    where = r["yielded"]
    if len(where) == 0:
        return "none", "-"
    far = float(np.linalg.norm(where - TOE, axis=1).max())
    x, y = where[:, 0], where[:, 1]
    text = (f"{len(where)} ({r['failed_in_loading']} failed in loading, {r['failed_at_rest']} "
            f"at rest): x {x.min():.1f} to {x.max():.1f} m, y {y.min():.1f} to {y.max():.1f} m")
    return text, f"{far:.1f}"


def print_table(runs):
    header = ("case", "soil particles", "K_load J/m", "max K J/m", "max K / K_load", "at t s",
              "last / first third", "max abs(u) m", "balance error", "yielded",
              "farthest from the toe m")
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    for r in runs:
        k = int(np.argmax(r["kinetic"]))
        ratio = r["kinetic"][k] / r["k_load"] if r["k_load"] > 0 else float("inf")
        third = r["time"][-1] / 3.0
        growth = (r["kinetic"][r["time"] >= 2.0 * third].max() /
                  r["kinetic"][r["time"] <= third].max())
        print(f"| {r['name']} | {r['particles']} | {r['k_load']:.3g} | {r['kinetic'][k]:.3g} | "
              f"{ratio:.2f} | {r['time'][k]:.2f} | {growth:.2f} | {r['max_u']:.2e} | "
              f"{100 * r['balance']:.2f} % | {' | '.join(describe_yield(r))} |")
    for r in runs:
        if r["warnings"]:
            print(f"{r['name']}: warnings {', '.join(r['warnings'])}", file=sys.stderr)


def plot(runs, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    colours = {"seed": "C0", "slope30": "C1", "slope60": "C2", "polygon": "C3"}
    styles = {2.0: "-", 1.0: "--", 0.5: ":"}
    soils = [("elastic", "elastic soil, no viscosity"), ("soil", "seed soil, default viscosity")]
    fig, axes = plt.subplots(1, 2, figsize=(12, 5), sharey=True)
    for ax, (soil, title) in zip(axes, soils):
        for r in runs:
            geometry, kind = r["name"].split("-")[:2]
            if kind != soil:
                continue
            # The envelope: the largest K over each 0.25 s (the ringing's period is 0.3-1 s),
            # normalised by the kinetic energy at the end of loading, the criterion being
            # K <= 10 K_load. The first sample is 0 (velocities reset after loading).
            t, k = r["time"][1:], r["kinetic"][1:] / r["k_load"]
            edges = np.arange(0.0, t[-1] + 0.25, 0.25)
            which = np.digitize(t, edges)
            bins = [b for b in np.unique(which)]
            ax.semilogy([t[which == b].max() for b in bins], [k[which == b].max() for b in bins],
                        styles.get(r["spacing"], "-."), color=colours.get(geometry, "k"),
                        lw=1.6 if r["spacing"] < 1.0 else 1.0,
                        label=f"{geometry}, {r['spacing']:g} m")
        ax.axhline(10.0, color="k", lw=1.5, label="criterion: 10 K_load")
        ax.set_ylim(1e-4, 1e2)
        ax.set_title(title)
        ax.set_xlabel("time since the end of gravity loading (s)")
        ax.grid(True, which="major", alpha=0.3)
        ax.legend(fontsize=7, ncol=2, loc="lower left")
    axes[0].set_ylabel("largest K over 0.25 s / K at the end of loading")
    fig.suptitle("No Rayleigh damping, 0 gal for 30 s: kinetic energy of the soil")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("runs", nargs="+", help="run folders (or result.h5 files)")
    parser.add_argument("--plot", help="write the kinetic-energy figure to this PNG")
    args = parser.parse_args()
    runs = [read_run(path) for path in args.runs]
    print_table(runs)
    if args.plot:
        plot(runs, args.plot)


if __name__ == "__main__":
    main()
