#!/usr/bin/python3
"""Figures of the seed studies (docs/validation.md): where the soil sheared, the summary's slip
surface, and the Bishop critical circle of the static slope for comparison.

    examples/seed_figures.py OUT/seed-600gal-0.5m OUT/seed-600gal-1m ... --plot PNG [--titles ...]

Each argument is a folder written by `slopesph run SCENARIO.json --out DIR`. One panel per run:
the soil particles at their start-of-shaking positions, coloured by the accumulated plastic shear
strain of the last frame (the colour bar saturates at 20 %); the summary's slip surface
(slip_surface_m, the same start-of-shaking frame); and, as a dashed arc, the Bishop simplified
critical circle of the static default slope at peak strength (validation.md section 9: centre
(45, 50) m, radius 42.5 m, factor of safety 1.57), shifted by the toe platform's width beyond the
default 30 m. It also prints, per run, the crest displacement, the sheared particles and area,
the slip surface's exits and wall clearance, and its mean distance from the circle over the
circle's span (from where it leaves the toe level to where it reaches the crest level). Needs h5py, numpy and matplotlib (Debian's /usr/bin/python3, python3-matplotlib).
"""
import argparse
import json
import os
import sys

import h5py
import numpy as np

BISHOP_CENTRE = np.array([45.0, 50.0])  # m, default slope (toe at x = 30 m)
BISHOP_RADIUS = 42.5  # m
DEFAULT_TOE_WIDTH = 30.0  # m


def read_run(path):
    h5 = os.path.join(path, "result.h5")
    if not os.path.isfile(h5):
        sys.exit(f"{path}: no result.h5 (has the run finished?)")
    with h5py.File(h5, "r") as f:
        scenario = json.loads(f["metadata"].attrs["scenario"])
        frames = f["frames"]
        names = sorted(frames.keys())
        start = frames[names[0]]["position"][:]
        strain = frames[names[-1]]["plastic_strain"][:]
        soil = f["particles/kind"][:] == 0
    with open(os.path.join(path, "summary.json"), encoding="utf-8") as s:
        summary = json.load(s)
    return {"scenario": scenario, "start": start[soil], "strain": strain[soil], "summary": summary}


def bishop_centre(scenario):
    toe_width = scenario["geometry"].get("toe_width_m", DEFAULT_TOE_WIDTH)
    return BISHOP_CENTRE + np.array([toe_width - DEFAULT_TOE_WIDTH, 0.0])


def circle_span(scenario, centre):
    """x where the circle leaves the toe level and the crest level (the static critical circle
    passes through the toe and exits on the crest)."""
    g = scenario["geometry"]
    toe_y = g.get("foundation_depth_m", 10.0)
    crest_y = toe_y + g.get("height_m", 40.0)
    left = centre[0] - np.sqrt(max(BISHOP_RADIUS ** 2 - (centre[1] - toe_y) ** 2, 0.0))
    right = centre[0] + np.sqrt(max(BISHOP_RADIUS ** 2 - (centre[1] - crest_y) ** 2, 0.0))
    return left, right


def distance_from_circle(polyline, scenario):
    """Mean |distance to the centre - R| of the polyline's vertices within the circle's span."""
    centre = bishop_centre(scenario)
    left, right = circle_span(scenario, centre)
    inside = polyline[(polyline[:, 0] >= left) & (polyline[:, 0] <= right)] if len(polyline) else polyline
    if len(inside) == 0:
        return float("nan")
    return float(np.abs(np.linalg.norm(inside - centre, axis=1) - BISHOP_RADIUS).mean())


def describe(path, run):
    s = run["summary"]
    line = np.array(s.get("slip_surface_m", []), dtype=float).reshape(-1, 2)
    mean = distance_from_circle(line, run["scenario"])
    dp = run["scenario"]["discretization"]["particle_spacing_m"]
    print(f"{os.path.basename(path.rstrip('/'))}: dp {dp} m, crest {s['crest_displacement_m']:.2f} m, "
          f"sheared >1 % {s['sheared_particles_1pct']} ({s['sheared_area_1pct_m2']:.0f} m2), "
          f">10 % {s['sheared_particles_10pct']} ({s['sheared_area_10pct_m2']:.0f} m2), "
          f"exits ({s.get('slip_surface_left_exit_x_m', float('nan')):.1f}, "
          f"{s.get('slip_surface_left_exit_y_m', float('nan')):.1f}) and "
          f"({s.get('slip_surface_right_exit_x_m', float('nan')):.1f}, "
          f"{s.get('slip_surface_right_exit_y_m', float('nan')):.1f}) m, "
          f"wall clearance {s.get('slip_surface_wall_clearance_m', float('nan')):.1f} m, "
          f"mean distance from the Bishop circle {mean:.1f} m, "
          f"warnings {[w['code'] for w in s['warnings']]}")


def lattice_image(x, y, value, dp):
    """The particles' values on the lattice cells they started in (empty cells transparent)."""
    column = np.rint((x - x.min()) / dp).astype(int)
    row = np.rint((y - y.min()) / dp).astype(int)
    image = np.full((row.max() + 1, column.max() + 1), np.nan)
    image[row, column] = value
    half = 0.5 * dp
    extent = (x.min() - half, x.min() + column.max() * dp + half, y.min() - half,
              y.min() + row.max() * dp + half)
    return image, extent


def draw(paths, runs, titles, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import Normalize

    fig, axes = plt.subplots(len(runs), 1, figsize=(10, 3.4 * len(runs)), squeeze=False)
    norm = Normalize(0.0, 0.2)
    for ax, path, run, title in zip(axes[:, 0], paths, runs, titles):
        x, y = run["start"][:, 0], run["start"][:, 1]
        dp = run["scenario"]["discretization"]["particle_spacing_m"]
        image, extent = lattice_image(x, y, run["strain"], dp)
        points = ax.imshow(image, origin="lower", extent=extent, cmap="viridis", norm=norm,
                           interpolation="nearest")
        line = np.array(run["summary"].get("slip_surface_m", []), dtype=float).reshape(-1, 2)
        if len(line):
            ax.plot(line[:, 0], line[:, 1], color="red", lw=2, label="slip surface (summary)")
        centre = bishop_centre(run["scenario"])
        angle = np.linspace(np.pi, 2.0 * np.pi, 400)
        arc = centre + BISHOP_RADIUS * np.column_stack([np.cos(angle), np.sin(angle)])
        inside = (arc[:, 1] >= y.min()) & (arc[:, 1] <= y.max())
        ax.plot(arc[inside, 0], arc[inside, 1], "w--", lw=1.5,
                label="Bishop critical circle, static (FS 1.57)")
        ax.set_title(title or os.path.basename(path.rstrip("/")))
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.legend(loc="upper left", fontsize=8, facecolor="0.85")
        fig.colorbar(points, ax=ax, label="accumulated plastic shear strain (-)", shrink=0.9)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("runs", nargs="+", help="folders written by slopesph run")
    parser.add_argument("--plot", help="PNG to write")
    parser.add_argument("--titles", nargs="*", default=[], help="one panel title per run")
    args = parser.parse_args()
    runs = [read_run(p) for p in args.runs]
    for path, run in zip(args.runs, runs):
        describe(path, run)
    if args.plot:
        titles = args.titles + [None] * (len(runs) - len(args.titles))
        draw(args.runs, runs, titles, args.plot)


if __name__ == "__main__":
    main()
