#!/usr/bin/python3
"""The pressure checkerboard of a run: how far each soil particle's pressure sits from the mean of
its neighbours', against the pressure itself (docs/validation.md).

    examples/pressure_checkerboard.py OUT/RUN [--time T]

For the frame nearest T (default: the last), with p = -(sxx + syy + szz) / 3 and the neighbours of
a particle the soil particles within 1.5 dp of its current position (its lattice ring):
rms(p - mean of neighbours' p) over rms(p), and the same restricted to particles at least 2 h
from the free surface and the walls, where the kernel support is full. A smooth field gives a
ratio of order dp^2 |laplacian p| / p (well under 1 %); an odd-even mode gives one of order 1.
Also counts the particles in isotropic tension (p < 0) and the most tensile mean stress.
Needs h5py, numpy and scipy (Debian's /usr/bin/python3).
"""
import argparse
import json
import os

import h5py
import numpy as np
from scipy.spatial import cKDTree


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("run", help="folder written by slopesph run")
    parser.add_argument("--time", type=float, default=None, help="s of shaking (default: last)")
    args = parser.parse_args()
    with h5py.File(os.path.join(args.run, "result.h5"), "r") as f:
        scenario = json.loads(f["metadata"].attrs["scenario"])
        frames = f["frames"]
        names = sorted(frames.keys())
        times = np.array([frames[n].attrs["time_s"] for n in names])
        pick = names[-1] if args.time is None else names[int(np.argmin(np.abs(times - args.time)))]
        frame = frames[pick]
        soil = f["particles/kind"][:] == 0
        position = frame["position"][:][soil]
        stress = frame["stress"][:][soil]  # xx, yy, zz, xy (Pa)
        time = frame.attrs["time_s"]
    dp = scenario["discretization"]["particle_spacing_m"]
    h = dp * scenario["discretization"].get("smoothing_length_ratio", 1.2)
    pressure = -(stress[:, 0] + stress[:, 1] + stress[:, 2]) / 3.0
    tree = cKDTree(position)
    rings = tree.query_ball_point(position, 1.5 * dp)
    full_rings = tree.query_ball_point(position, 2.0 * h)
    offset = np.empty(len(position))
    interior = np.zeros(len(position), dtype=bool)
    lattice_full = len(max(full_rings, key=len))
    for i, ring in enumerate(rings):
        others = [j for j in ring if j != i]
        offset[i] = pressure[i] - pressure[others].mean() if others else 0.0
        interior[i] = len(full_rings[i]) >= 0.9 * lattice_full
    rms = lambda v: float(np.sqrt(np.mean(v * v)))
    print(f"{args.run}: frame t = {time:.2f} s, {len(position)} soil particles, dp {dp} m")
    print(f"  all: rms(p - neighbours' mean) {rms(offset) / 1e3:.1f} kPa, rms p {rms(pressure) / 1e3:.1f} kPa, "
          f"ratio {rms(offset) / rms(pressure):.3f}")
    print(f"  full support ({interior.sum()}): rms offset {rms(offset[interior]) / 1e3:.1f} kPa, "
          f"rms p {rms(pressure[interior]) / 1e3:.1f} kPa, ratio {rms(offset[interior]) / rms(pressure[interior]):.3f}")
    print(f"  in isotropic tension (p < 0): {(pressure < 0).sum()}, most tensile p {pressure.min() / 1e3:.1f} kPa")


if __name__ == "__main__":
    main()
