"""Two result folders compared bit for bit: every dataset of result.h5 (dtype, shape and bytes),
every attribute but the wall-clock ones, every summary.json value and result.xdmf's text. Used by
the resume tests (check_resume.py, tests/service/resume_service_test.py): a resumed run must be
the uninterrupted one.
"""
import json
import os

import h5py
import numpy

# Facts about when a file was written, not about the run: they differ between any two runs.
WALL_CLOCK_ATTRIBUTES = {("/metadata", "created_utc")}
WALL_CLOCK_SUMMARY_KEYS = set()  # summary.json holds none (job_id differs between jobs: see below)


def _same_value(a, b):
    if isinstance(a, numpy.ndarray) or isinstance(b, numpy.ndarray):
        a, b = numpy.asarray(a), numpy.asarray(b)
        if a.dtype != b.dtype or a.shape != b.shape:
            return False
        # Variable-length strings are pointers in memory: compare what they point to.
        return a.tolist() == b.tolist() if a.dtype.hasobject else a.tobytes() == b.tobytes()
    return type(a) is type(b) and (a == b or (a != a and b != b))  # NaN equals NaN here


def _objects(h5file):
    found = {"/": h5file}
    h5file.visititems(lambda name, obj: found.__setitem__("/" + name, obj))
    return found


def compare_hdf5(path_a, path_b):
    differences = []
    with h5py.File(path_a, "r") as a, h5py.File(path_b, "r") as b:
        objects_a, objects_b = _objects(a), _objects(b)
        if set(objects_a) != set(objects_b):
            differences.append(f"objects differ: {sorted(set(objects_a) ^ set(objects_b))[:10]}")
        for name in sorted(set(objects_a) & set(objects_b)):
            oa, ob = objects_a[name], objects_b[name]
            if isinstance(oa, h5py.Dataset):
                if not isinstance(ob, h5py.Dataset) or not _same_value(oa[()], ob[()]):
                    differences.append(f"dataset {name} differs")
            attrs = set(oa.attrs) | set(ob.attrs)
            for attr in sorted(attrs):
                if (name, attr) in WALL_CLOCK_ATTRIBUTES:
                    continue
                if attr not in oa.attrs or attr not in ob.attrs:
                    differences.append(f"attribute {name}@{attr} only in one file")
                elif not _same_value(oa.attrs[attr], ob.attrs[attr]):
                    differences.append(f"attribute {name}@{attr} differs")
        datasets = sum(isinstance(o, h5py.Dataset) for o in objects_a.values())
    return differences, datasets


def same_bytes(path_a, path_b):
    if not os.path.exists(path_b):
        return False
    with open(path_a, "rb") as a, open(path_b, "rb") as b:
        return a.read() == b.read()


def compare_results(dir_a, dir_b, ignore_summary_keys=()):
    """The differences between two result folders (empty: bitwise the same) and the number of
    datasets compared."""
    differences, datasets = compare_hdf5(os.path.join(dir_a, "result.h5"),
                                         os.path.join(dir_b, "result.h5"))
    skip = WALL_CLOCK_SUMMARY_KEYS | set(ignore_summary_keys)
    summary_a = json.load(open(os.path.join(dir_a, "summary.json")))
    summary_b = json.load(open(os.path.join(dir_b, "summary.json")))
    for key in sorted(set(summary_a) | set(summary_b)):
        if key not in skip and summary_a.get(key, KeyError) != summary_b.get(key, KeyError):
            differences.append(f"summary.json {key}: {summary_a.get(key)!r} != {summary_b.get(key)!r}")
    for name in sorted(os.listdir(dir_a)):
        if name == "result.xdmf" or name.endswith(".csv"):  # text written from the same numbers
            if not same_bytes(os.path.join(dir_a, name), os.path.join(dir_b, name)):
                differences.append(name + " differs")
    return differences, datasets
