#!/usr/bin/env python3
"""Reads a SlopeSPH result folder as a user would (h5py, xml.etree) and checks it.

usage: check_result_files.py DIR [--solver-run] [-- COMMAND ...]
With a COMMAND, runs it first (it must write DIR/result.h5, result.xdmf, summary.json).

Checks: every HDF5 path the XDMF names exists with the stated shape and number type; hyperslabs
fit their dataset; times agree; every dataset has the units attribute its name calls for and is
chunked and compressed; /energy has every series and damped = rayleigh + viscosity; summary.json
starts with its warnings, which equal /summary/warnings, its numbers equal /summary (the
energy balance error agreeing with the budget beside it) and its slip_surface_m the N x 2
/summary/slip_surface to the millimetre; /metadata carries the scenario as JSON.
Without --solver-run the files are write_synthetic_result's, and the values synthetic_run.cc
puts in them are checked too.
With --solver-run (the files came from `slopesph run`) also what any real run satisfies:
displacement is the motion since frame 0, boundary particles stay put, the soil is in
compression under gravity (tension positive), energies are non-negative, and the command printed
every warning of summary.json on stderr.
"""
import json
import math
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np

from published_files import published_files

# The unit each dataset's name calls for (docs/results-format.md).
UNITS = {"position": "m", "vertex_index": "1", "stress_xx": "Pa", "stress_yy": "Pa",
         "stress_zz": "Pa", "stress_xy": "Pa", "displacement": "m", "displacement_xyz": "m", "velocity": "m/s",
         "velocity_xyz": "m/s", "acceleration": "m/s^2", "stress": "Pa", "plastic_strain": "1",
         "failed": "1", "pore_pressure": "Pa", "kind": "1", "material": "1", "time_s": "s", "warnings": "1",
         "slip_surface": "m"}
# The /energy series, in the order of the members of Energies (solver/observer.h), then the sum
# kept from format 1.0.
ENERGY_SERIES = ("kinetic", "strain", "gravity_work", "base_work", "plastic", "rayleigh",
                 "viscosity", "artificial_stress_work", "boundary_work", "pore_pressure_work",
                 "side_dashpot_work", "side_stress_work", "base_dashpot_work")
UNITS.update({name: "J/m" for name in ENERGY_SERIES + ("damped",)})
# summary.json's keys between its warnings and its numbers (server/results/summary_fields.cc).
IDENTITY = ["job_id", "scenario_name", "tags", "code_version", "format_version"]
DOCS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "docs",
                    "results-format.md")


def documented_format_version():
    """The version docs/results-format.md describes: the one the code must write."""
    with open(DOCS) as page:
        return re.search(r"\*\*format version (\d+\.\d+)\*\*", page.read()).group(1)
# summary.json's polylines (server/results/summary_fields.h kSummaryPolylines): key -> dataset of
# /summary, whose points the key gives rounded to the millimetre.
POLYLINES = {"slip_surface_m": "slip_surface"}
BUDGET = ("energy_work_in_j_per_m", "energy_stored_j_per_m", "energy_dissipated_j_per_m",
          "energy_balance_error", "gravity_loading_damping_j_per_m")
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
        check(metadata["format_version"] == documented_format_version(),
              "format_version is the documented " + documented_format_version())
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
        check(set(energy) == set(ENERGY_SERIES) | {"time_s", "damped"},
              f"/energy holds {sorted(energy)}")
        for series in ENERGY_SERIES + ("damped",):
            check(series in energy and energy[series].shape == (t,),
                  f"energy/{series} has one value per sample")
        if not failures:
            check(np.allclose(energy["damped"][:], energy["rayleigh"][:] + energy["viscosity"][:],
                              rtol=1e-15, atol=0.0), "energy/damped = rayleigh + viscosity")
        for name, monitor in f["monitors"].items():
            for series in ("displacement", "velocity", "acceleration"):
                check(monitor[series].shape == (t, 2), f"monitors/{name}/{series} is T x 2")
        check_summary(folder, f["summary"])


def stored_warnings(group):
    """/summary/warnings as summary.json lists them: h5py gives the strings as UTF-8 bytes."""
    records = group["warnings"]
    check(records.dtype.names == ("code", "message"), f"warnings members {records.dtype.names}")
    return [{name: row[name].decode("utf-8") for name in records.dtype.names} for row in records[()]]


def check_summary(folder, group):
    with open(os.path.join(folder, "summary.json"), encoding="utf-8") as handle:
        summary = json.load(handle)
    check(next(iter(summary), None) == "warnings", "summary.json starts with its warnings")
    warnings = summary.pop("warnings", None)
    check(warnings == stored_warnings(group),
          f"warnings: json {warnings}, hdf5 {stored_warnings(group)}")
    summary.pop("sweep", None)  # a sweep member's place (not a number); checked by the sweep tests
    identity = {key: summary.pop(key, "missing") for key in IDENTITY}
    check(list(identity) == IDENTITY and "missing" not in identity.values(),
          f"summary.json says which job, scenario and code made it: {identity}")
    check(identity["format_version"] == documented_format_version()
          and isinstance(identity["tags"], dict),
          f"summary identity: {identity}")
    for key, dataset in POLYLINES.items():
        points = summary.pop(key, None)
        stored = group[dataset][()] if dataset in group else None
        if check(points is not None and stored is not None, f"summary {key} and /summary/{dataset}"):
            check(stored.ndim == 2 and stored.shape[1] == 2, f"/summary/{dataset} is N x 2")
            check(len(points) == len(stored) and all(
                len(p) == 2 and abs(p[0] - x) <= 5e-4 + 1e-9 and abs(p[1] - y) <= 5e-4 + 1e-9
                for p, (x, y) in zip(points, stored)),
                f"summary {key}: json {points}, hdf5 {stored.tolist()} (to the millimetre)")
    attributes = group.attrs
    check(set(summary) == set(attributes), "summary.json and /summary have the same keys")
    check(set(BUDGET) <= set(summary), "the energy budget is in the summary")
    for key, value in summary.items():
        if key not in attributes:
            continue  # reported above
        stored = attributes[key]
        # The JSON keeps 6 significant digits (summary_fields.h): half a unit of the 6th.
        same = (value is None and np.isnan(stored)) or (
            value is not None and abs(stored - value) <= 5e-6 * abs(stored) + 1e-300)
        check(bool(same), f"summary {key}: json {value}, hdf5 {stored} (6 significant digits)")


def check_balance_error(folder):
    """energy_balance_error is the largest miss over the shaking's samples and its end, over the
    largest energy that moved (solver/trust.h): recomputed from /energy and the final budget."""
    # From /summary, every digit: summary.json's 6 would not resolve a small difference of works.
    with h5py.File(os.path.join(folder, "result.h5"), "r") as f:
        e = {name: f["energy"][name][:] for name in f["energy"]}
        budget = {key: float(f["summary"].attrs[key]) for key in BUDGET[:4]}
    work_in, stored, dissipated, error = (budget[key] for key in BUDGET[:4])
    error = None if np.isnan(error) else error
    if len(e["time_s"]) == 0 or error is None:
        return
    inputs = ("gravity_work", "base_work", "artificial_stress_work", "boundary_work",
              "pore_pressure_work", "side_dashpot_work", "side_stress_work", "base_dashpot_work")
    work = sum(e[name] - e[name][0] for name in inputs)
    stock = e["kinetic"] + e["strain"]
    kept = stock - stock[0]
    lost = (e["rayleigh"] + e["viscosity"] + e["plastic"]
            - (e["rayleigh"][0] + e["viscosity"][0] + e["plastic"][0]))
    residual = max(float(np.max(np.abs(work - kept - lost))), abs(work_in - stored - dissipated))
    scale = max(float(np.max(np.maximum(np.abs(work), np.abs(kept) + lost))), abs(work_in),
                abs(stored) + dissipated, 1e-6 * float(stock[0]))
    if scale > 0.0:
        expected = residual / scale
        # The residual is a small difference of large works, here recomputed from the figures as
        # /summary and /energy store them: agreement to 0.1 % of itself (measured 4e-5).
        check(math.isclose(error, expected, rel_tol=1e-3, abs_tol=1e-9),
              f"energy_balance_error {error}, the /energy series and the budget say {expected}")


def check_synthetic_values(folder):
    """What synthetic_run.cc wrote: the k-th energy member is k + t; the summary's budget, slip
    surface and sheared soil, and its two warnings."""
    with h5py.File(os.path.join(folder, "result.h5"), "r") as f:
        t = f["energy/time_s"][:]
        check(len(t) > 1 and t[1] > 0.0, "synthetic samples")
        for k, series in enumerate(ENERGY_SERIES, start=1):
            check(np.allclose(f["energy"][series][:], k + t, rtol=1e-15, atol=1e-15),
                  f"energy/{series} is {k} + t")
        check(np.allclose(f["energy/damped"][:], 13.0 + 2.0 * t), "energy/damped is 13 + 2 t")
    with open(os.path.join(folder, "summary.json"), encoding="utf-8") as handle:
        summary = json.load(handle)
    check([summary[key] for key in BUDGET] == [100.0, 30.0, 68.0, 0.02, 12.5],
          f"budget {[summary.get(key) for key in BUDGET]}")
    check(summary["slip_surface_m"] == [[30.5, 10.0], [55.123, 6.988], [87.25, 50.0]],
          f"slip_surface_m {summary.get('slip_surface_m')}")
    check([summary[key] for key in ("sheared_particles_1pct", "sheared_area_10pct_m2",
                                    "slip_surface_wall_clearance_m")] == [40, 36.0, 12.75],
          "sheared soil and wall clearance")
    warnings = summary["warnings"]
    check([w["code"] for w in warnings] == ["energy_balance", "csph_fallbacks"],
          f"warning codes {warnings}")
    check(warnings[1]["message"].endswith("(det M \u2248 0)"), f"UTF-8 message {warnings[1]}")


def check_warnings_printed(folder, stderr):
    """`slopesph run` ends with one stderr line per warning of summary.json."""
    with open(os.path.join(folder, "summary.json"), encoding="utf-8") as handle:
        warnings = json.load(handle)["warnings"]
    lines = stderr.splitlines()
    printed = [line for line in lines if line.startswith("slopesph run: warning [")]
    expected = [f"slopesph run: warning [{w['code']}]: {w['message']}" for w in warnings]
    check(printed == expected, f"stderr warnings {printed}, summary.json {expected}")
    check(lines[len(lines) - len(expected):] == expected, "the warnings are the last lines")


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
            check(np.all(frame["pore_pressure"][:] >= 0.0), f"{name}: pore pressure >= 0")
        times = f["energy/time_s"][:]
        check(np.all(np.diff(times) > 0), "samples in time order")
        check(np.array_equal(times, f["input_motion/time_s"][:]), "one sample clock")
        for monitor in f["monitors"].values():
            check(np.array_equal(times, monitor["time_s"][:]), f"{monitor.name}: one sample clock")
        for series in ("kinetic", "strain"):
            check(np.all(f["energy"][series][:] >= 0.0), f"energy/{series} >= 0")


def read_csv_table(folder, name):
    """The table's header and its rows as floats: csv as a spreadsheet user reads it."""
    import csv
    with open(os.path.join(folder, name), newline="", encoding="utf-8") as handle:
        rows = list(csv.reader(handle))
    return rows[0], [[float(value) for value in row] for row in rows[1:]]


def check_csv_tables(folder):
    """monitors.csv, energy.csv, input_motion.csv hold /monitors, /energy and /input_motion: every
    value equal to the float64 in result.h5 (17 significant digits read back exactly)."""
    with h5py.File(os.path.join(folder, "result.h5"), "r") as f:
        header, rows = read_csv_table(folder, "input_motion.csv")
        check(header == ["time_s", "acceleration_m_s2"], f"input_motion.csv header {header}")
        columns = list(zip(*rows))
        check(list(columns[0]) == list(f["input_motion/time_s"][()]), "input_motion.csv time_s")
        check(list(columns[1]) == list(f["input_motion/acceleration"][()]),
              "input_motion.csv acceleration_m_s2")
        header, rows = read_csv_table(folder, "energy.csv")
        names = [*ENERGY_SERIES, "damped"]
        check(header == ["time_s", *[n + "_J_per_m" for n in names]], f"energy.csv header {header}")
        columns = list(zip(*rows))
        for k, name in enumerate(["time_s", *names]):
            check(list(columns[k]) == list(f["energy/" + name][()]), f"energy.csv {name}")
        header, rows = read_csv_table(folder, "monitors.csv")
        columns = dict(zip(header, zip(*rows)))
        check(list(columns.get("time_s", [])) == list(f["energy/time_s"][()]), "monitors.csv time_s")
        check(len(header) == 1 + 6 * len(f["monitors"]), f"monitors.csv header {header}")
        for group in f["monitors"]:
            for dataset, prefix, unit in (("displacement", "u", "m"), ("velocity", "v", "m_s"),
                                          ("acceleration", "a", "m_s2")):
                stored = f["monitors"][group][dataset][()]
                for axis, component in enumerate("xy"):
                    column = f"{group}_{prefix}{component}_{unit}"
                    check(list(columns.get(column, [])) == list(stored[:, axis]),
                          f"monitors.csv {column}")


def main():
    args = sys.argv[1:]
    folder = args[0]
    solver_run = "--solver-run" in args[:args.index("--") if "--" in args else len(args)]
    stderr = ""
    if "--" in args:
        command = args[args.index("--") + 1:]
        result = subprocess.run(command, stderr=subprocess.PIPE, text=True, errors="replace")
        sys.stderr.write(result.stderr)
        stderr = result.stderr
        if result.returncode != 0:
            sys.exit(f"{command[0]} exited with {result.returncode}")
    for name in published_files():
        check(os.path.isfile(os.path.join(folder, name)), f"{name} missing")
        check(not os.path.exists(os.path.join(folder, name + ".tmp")), f"{name}.tmp left behind")
    if not failures:
        check_hdf5_as_a_user(folder, check_xdmf(folder))
    if not failures and solver_run:
        check_solver_physics(folder)
        check_balance_error(folder)
        check_warnings_printed(folder, stderr)
        check_csv_tables(folder)
    elif not failures:
        check_synthetic_values(folder)
    for failure in failures:
        print("FAIL:", failure)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
