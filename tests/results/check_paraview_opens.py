"""Opens result.xdmf with each of ParaView's XDMF readers, as the GUI would, and compares what
they show with result.h5 (read with h5py): every frame's time, one vertex cell per particle,
every field, and the values of the last frame.

usage: pvbatch check_paraview_opens.py DIR [-- COMMAND ...]
With a COMMAND, runs it first (it must write DIR/result.h5 and DIR/result.xdmf).
"""
import os
import subprocess
import sys

import h5py
import numpy as np
from paraview import servermanager
from paraview.simple import Delete, XDMFReader, Xdmf3ReaderS, Xdmf3ReaderT
from vtk.numpy_interface import dataset_adapter

VERTEX_CELLS = {1, 2}  # VTK_VERTEX, VTK_POLY_VERTEX
FIELDS = {"velocity": 3, "displacement": 3, "stress_xx": 1, "stress_yy": 1, "stress_zz": 1,
          "stress_xy": 1, "plastic_strain": 1, "failed": 1, "pore_pressure": 1, "kind": 1,
          "material": 1}

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
    return condition


def frame_data(reader, time):
    reader.UpdatePipeline(time)
    data = servermanager.Fetch(reader)
    if data.IsA("vtkMultiBlockDataSet"):
        data = data.GetBlock(0)
    return dataset_adapter.WrapDataObject(data)


def check_reader(name, reader, h5):
    frames = [h5["frames"][key] for key in sorted(h5["frames"])]
    n = h5["particles/position"].shape[0]
    reader.UpdatePipelineInformation()
    times = reader.TimestepValues
    times = [times] if isinstance(times, float) else list(times)
    check(np.allclose(times, [f.attrs["time_s"] for f in frames], rtol=0, atol=1e-12),
          f"{name}: times {times}")
    last = frames[-1]
    data = frame_data(reader, times[-1])
    check(data.GetNumberOfPoints() == n, f"{name}: {data.GetNumberOfPoints()} points, {n} particles")
    check(data.GetNumberOfCells() == n, f"{name}: {data.GetNumberOfCells()} cells, {n} particles")
    cells = range(data.GetNumberOfCells())
    check(all(data.GetCellType(i) in VERTEX_CELLS and data.GetCell(i).GetNumberOfPoints() == 1
              for i in cells), f"{name}: one single-point vertex cell per particle")
    for field, components in FIELDS.items():
        if not check(field in data.PointData.keys(), f"{name}: no {field}"):
            continue
        array = data.PointData[field]
        check(array.shape == ((n, components) if components > 1 else (n,)),
              f"{name}: {field} shape {array.shape}")
    check(np.array_equal(data.Points[:, :2], last["position"][:]), f"{name}: positions differ")
    check(np.all(data.Points[:, 2] == 0.0), f"{name}: z = 0")
    check(np.array_equal(data.PointData["stress_yy"], last["stress"][:, 1]), f"{name}: stress_yy")
    check(np.array_equal(data.PointData["displacement"][:, :2], last["displacement"][:]),
          f"{name}: displacement")
    check(np.array_equal(data.PointData["kind"], h5["particles/kind"][:]), f"{name}: kind")


def main():
    args = sys.argv[1:]
    folder = os.path.abspath(args[0])  # Xdmf3 resolves result.h5 against an absolute path
    if "--" in args:
        command = args[args.index("--") + 1:]
        if subprocess.run(command).returncode != 0:
            sys.exit(f"{command[0]} failed")
    xdmf = os.path.join(folder, "result.xdmf")
    readers = {"XDMF Reader": lambda: XDMFReader(FileNames=[xdmf]),
               "Xdmf3ReaderS": lambda: Xdmf3ReaderS(FileName=[xdmf]),
               "Xdmf3ReaderT": lambda: Xdmf3ReaderT(FileName=[xdmf])}
    with h5py.File(os.path.join(folder, "result.h5"), "r") as h5:
        for name, make in readers.items():
            reader = make()
            check_reader(name, reader, h5)
            Delete(reader)
    for failure in failures:
        print("FAIL:", failure)
    print(f"{len(readers)} ParaView readers checked, {len(failures)} failures")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
