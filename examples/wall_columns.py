#!/usr/bin/env python3
"""How far each side's wall column slipped against its neighbour during the shaking.

`wall_columns.py OUT/RUN ...` reads each run's result.h5 and prints, for the left and the right
wall, the largest difference of vertical displacement between the wall's lattice column and the
next one inward at the same starting height, the same between the next two columns inward (the
soil's own shear there), and the wall column's largest settlement, all between the first frame
(the start of shaking) and the last (docs/validation.md, "Walls and the mechanism").
"""
import sys

import h5py
import numpy as np


def columns(x, spacing):
    """Lattice column number of each soil particle, counted from the left wall's column."""
    return np.rint((x - x.min()) / spacing).astype(int)


def slip(start, end, column, pair):
    """Largest |dy_a - dy_b| between columns pair = (a, b) at equal starting heights, m."""
    a, b = pair
    settle = end[:, 1] - start[:, 1]
    by_height = {}
    for i in np.flatnonzero(column == b):
        by_height[round(start[i, 1], 3)] = settle[i]
    worst = 0.0
    for i in np.flatnonzero(column == a):
        other = by_height.get(round(start[i, 1], 3))
        if other is not None:
            worst = max(worst, abs(settle[i] - other))
    return worst


def measure(path):
    with h5py.File(path + "/result.h5", "r") as f:
        soil = f["particles/kind"][:] == 0
        frames = sorted(f["frames"].keys())
        start = f["frames"][frames[0]]["position"][:][soil]
        end = f["frames"][frames[-1]]["position"][:][soil]
        x0 = f["particles/position"][:][soil][:, 0]
    spacing = np.min(np.diff(np.unique(np.round(x0, 6))))
    column = columns(x0, spacing)
    last = column.max()
    out = {}
    for side, (wall, step) in {"left": (0, 1), "right": (last, -1)}.items():
        settle = start[column == wall, 1] - end[column == wall, 1]
        out[side] = (slip(start, end, column, (wall, wall + step)),
                     slip(start, end, column, (wall + step, wall + 2 * step)),
                     max(0.0, settle.max()))
    return out


def main(runs):
    print("run | side | wall column against its neighbour (m) | next two columns (m) | wall column settles (m)")
    for run in runs:
        for side, (wall, inner, settles) in measure(run).items():
            print(f"{run} | {side} | {wall:.3f} | {inner:.3f} | {settles:.2f}")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
