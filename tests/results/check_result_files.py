#!/usr/bin/env python3
"""Reads a SlopeSPH result folder as a user would (h5py, xml.etree) and checks it.

usage: check_result_files.py DIR [--solver-run] [-- COMMAND ...]
With a COMMAND, runs it first (it must write DIR/result.h5, result.xdmf, summary.json).

Checks: every HDF5 path the XDMF names exists with the stated shape and number type; hyperslabs
fit their dataset; times agree; every dataset has the units attribute its name calls for and is
chunked and compressed; summary.json equals /summary; /metadata carries the scenario as JSON.
With --solver-run (the files came from the solver, not a synthetic writer) also what any real run
satisfies: displacement is the motion since frame 0, boundary particles stay put, the soil is in
compression under gravity (tension positive), energies are non-negative.
"""
import json
import math
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np

# The unit each dataset's name calls for (docs/results-format.md).
UNITS = {"position": "m", "vertex_index": "1", "stress_xx": "Pa", "stress_yy": "Pa",
         "stress_zz": "Pa", "stress_xy": "Pa", "displacement": "m", "displacement_xyz": "m", "velocity": "m/s",
         "velocity_xyz": "m/s", "acceleration": "m/s^2", "stress": "Pa", "plastic_strain": "1",
         "failed": "1", "kind": "1", "material": "1", "time_s": "s", "kinetic": "J/m",
         "strain": "J/m", "plastic": "J/m", "damped": "J/m"}
XDMF_TYPES = {("Float", "8"): np.float64, ("Float", "4"): np.float32,
              ("UChar", "1"): np.uint8, ("Int", "4"): np.int32, ("Int", "8"): np.int64}

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
    return condition


def dimensions(item):
    return tuple(int(d) for d in item.get("Dimensions").split())


def check_hdf_item(item, folder, files):
    """A Format="HDF" DataItem: 'file.h5:/path', with Dimensions, NumberType and Precision."""
    name, _, path = item.text.strip().partition(":")
    if not check(not os.path.isabs(name), f"{name}: the XDMF must reference the HDF5 relatively"):
        return None
    h5 = files.setdefault(name, h5py.File(os.path.join(folder, name), "r"))
    if not check(path in h5, f"XDMF names {name}:{path}, missing from the HDF5 file"):
        return None
    dataset = h5[path]
    check(dataset.shape == dimensions(item),
          f"{path}: XDMF says {dimensions(item)}, HDF5 has {dataset.shape}")
    expected = XDMF_TYPES.get((item.get("NumberType", "Float"), item.get("Precision", "4")))
    check(expected is not None and dataset.dtype == expected,
          f"{path}: XDMF type {item.get('NumberType')}/{item.get('Precision')}, HDF5 {dataset.dtype}")
    return dataset


def check_hyperslab(item, folder, files):
    selection, source = list(item)
    start, stride, count = np.array(selection.text.split(), dtype=int).reshape(3, -1)
    dataset = check_hdf_item(source, folder, files)
    check(tuple(count) == dimensions(item), f"hyperslab count {count} != {dimensions(item)}")
    if dataset is not None:
        last = start + stride * (count - 1)
        check(all(last < np.array(dataset.shape)), f"hyperslab {start}/{count} outside {dataset.shape}")


def check_data_item(item, folder, files):
    if item.get("ItemType") == "HyperSlab":
        check_hyperslab(item, folder, files)
    else:
        check(item.get("Format") == "HDF", "heavy data must live in the HDF5 file")
        check_hdf_item(item, folder, files)


def check_xdmf(folder):
    root = ET.parse(os.path.join(folder, "result.xdmf")).getroot()
    check(root.tag == "Xdmf" and root.get("Version") == "3.0", "root must be <Xdmf Version='3.0'>")
    collection = root.find("Domain/Grid")
    check(collection.get("CollectionType") == "Temporal", "frames must form a Temporal collection")
    files = {}
    grids = collection.findall("Grid")
    for grid in grids:
        topology = grid.find("Topology")
        check(topology.get("TopologyType") == "Polyvertex", "particles are a Polyvertex topology")
        connectivity = topology.find("DataItem")
        if check(connectivity is not None, "Polyvertex needs its connectivity (Xdmf3 readers)"):
            check_data_item(connectivity, folder, files)
        geometry = grid.find("Geometry")
        check(geometry.get("GeometryType") == "XY", "2D particles: XY geometry")
        points = dimensions(geometry.find("DataItem"))[0]
        check(int(topology.get("NumberOfElements")) == points, "one vertex per particle")
        for item in geometry.findall("DataItem"):
            check_data_item(item, folder, files)
        for attribute in grid.findall("Attribute"):
            item = attribute.find("DataItem")
            check(dimensions(item)[0] == points, f"{attribute.get('Name')}: one value per particle")
            if attribute.get("AttributeType") == "Vector":
                check(dimensions(item)[1:] == (3,), "XDMF vectors have three components")
            check_data_item(item, folder, files)
    for h5 in files.values():
        h5.close()
    return grids


def check_hdf5_as_a_user(folder, grids):
    with h5py.File(os.path.join(folder, "result.h5"), "r") as f:
        metadata = f["metadata"].attrs
        check(metadata["format_version"] == "1.0", "format_version 1.0")
        check(isinstance(json.loads(metadata["scenario"]), dict), "/metadata scenario is JSON")
        datasets = []
        f.visititems(lambda name, obj: datasets.append(name) if isinstance(obj, h5py.Dataset) else None)
        for name in datasets:
            expected = UNITS.get(name.rsplit("/", 1)[-1])
            check(f[name].attrs.get("units") == expected,
                  f"{name}: units {f[name].attrs.get('units')!r}, expected {expected!r}")
            check(f[name].chunks is not None and f[name].compression == "gzip",
                  f"{name}: not chunked and compressed")
        n = f["particles/position"].shape[0]
        check(np.array_equal(f["particles/vertex_index"][:], np.arange(n)), "vertex_index is 0..N-1")
        frames = sorted(f["frames"])
        check(len(frames) == len(grids) and len(frames) > 0, f"{len(frames)} frames, {len(grids)} grids")
        for frame, grid in zip(frames, grids):
            group = f["frames"][frame]
            check(math.isclose(group.attrs["time_s"], float(grid.find("Time").get("Value"))),
                  f"{frame}: time differs between XDMF and HDF5")
            check(group["stress"].shape == (n, 4), f"{frame}: stress is N x 4")
            for column, component in enumerate(("xx", "yy", "zz", "xy")):
                check(np.array_equal(group["stress_" + component][:], group["stress"][:, column]),
                      f"{frame}: stress_{component} is column {column} of stress")
            check(np.array_equal(group["velocity_xyz"][:, :2], group["velocity"][:]),
                  f"{frame}: velocity_xyz is the velocity with z = 0")
            check(np.all(group["displacement_xyz"][:, 2] == 0.0), f"{frame}: z component is 0")
        times = [f["frames"][frame].attrs["time_s"] for frame in frames]
        check(times == sorted(times), "frames in time order")
        energy = f["energy"]
        t = energy["time_s"].shape[0]
        for series in ("kinetic", "strain", "plastic", "damped"):
            check(energy[series].shape == (t,), f"energy/{series} has one value per sample")
        for name, monitor in f["monitors"].items():
            for series in ("displacement", "velocity", "acceleration"):
                check(monitor[series].shape == (t, 2), f"monitors/{name}/{series} is T x 2")
        with open(os.path.join(folder, "summary.json")) as handle:
            summary = json.load(handle)
        attributes = f["summary"].attrs
        check(set(summary) == set(attributes), "summary.json and /summary have the same keys")
        for key, value in summary.items():
            stored = attributes[key]
            same = (value is None and np.isnan(stored)) or (value is not None and stored == value)
            check(bool(same), f"summary {key}: json {value}, hdf5 {stored}")


def check_solver_physics(folder):
    with h5py.File(os.path.join(folder, "result.h5"), "r") as f:
        kind = f["particles/kind"][:]
        soil, boundary = kind == 0, kind == 1
        check(soil.any() and boundary.any() and np.all(soil | boundary), "kind is 0 soil or 1 boundary")
        frames = [f["frames"][name] for name in sorted(f["frames"])]
        check(frames[0].attrs["time_s"] == 0.0, "frame 0 is the start of shaking")
        start = frames[0]["position"][:]
        scale = np.abs(start).max()
        for frame in frames:
            name = frame.name
            moved = frame["position"][:] - start
            displacement = frame["displacement"][:]
            check(np.allclose(moved[soil], displacement[soil], rtol=0, atol=1e-12 * scale),
                  f"{name}: displacement is the motion since frame 0")
            check(np.all(displacement[boundary] == 0.0) and np.all(moved[boundary] == 0.0),
                  f"{name}: boundary particles stay put in the frame of the base")
            stress = frame["stress"][:]
            check(np.all(np.isfinite(stress)), f"{name}: finite stress")
            check(stress[soil, 1].mean() < 0.0, f"{name}: soil in vertical compression (tension +)")
            check(np.all(frame["plastic_strain"][:] >= 0.0), f"{name}: plastic strain >= 0")
            check(set(np.unique(frame["failed"][:])) <= {0, 1}, f"{name}: failed is 0 or 1")
        times = f["energy/time_s"][:]
        check(np.all(np.diff(times) > 0), "samples in time order")
        check(np.array_equal(times, f["input_motion/time_s"][:]), "one sample clock")
        for monitor in f["monitors"].values():
            check(np.array_equal(times, monitor["time_s"][:]), f"{monitor.name}: one sample clock")
        for series in ("kinetic", "strain"):
            check(np.all(f["energy"][series][:] >= 0.0), f"energy/{series} >= 0")


def main():
    args = sys.argv[1:]
    folder = args[0]
    solver_run = "--solver-run" in args[:args.index("--") if "--" in args else len(args)]
    if "--" in args:
        command = args[args.index("--") + 1:]
        result = subprocess.run(command)
        if result.returncode != 0:
            sys.exit(f"{command[0]} exited with {result.returncode}")
    for name in ("result.h5", "result.xdmf", "summary.json"):
        check(os.path.isfile(os.path.join(folder, name)), f"{name} missing")
        check(not os.path.exists(os.path.join(folder, name + ".tmp")), f"{name}.tmp left behind")
    if not failures:
        check_hdf5_as_a_user(folder, check_xdmf(folder))
    if not failures and solver_run:
        check_solver_physics(folder)
    for failure in failures:
        print("FAIL:", failure)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
