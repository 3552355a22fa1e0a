#!/usr/bin/python3
"""Compares the HDF5 files of two folders dataset by dataset, bit for bit.

Usage: bit_for_bit.py DIR_A DIR_B [ATTR ...]. Every dataset of every *.h5 file in DIR_A
must exist in DIR_B's file of the same name with the same shape, type and
bytes (NaNs included, as bytes). Attributes are compared too, except those
that name when, how long or by which build a file was made (IGNORED_ATTRS)
and the ATTRs named on the command line (a refactoring that moves a file
changes the descriptions that cite it).
Exit 0 when all agree; 1 and one line per difference otherwise.
"""
import pathlib
import sys

import h5py
import numpy as np

IGNORED_ATTRS = {"rlvsim_version", "version", "created", "wall_time_s", "command_line", "date", "git_describe"}
IGNORED_DATASETS = {"wall_time_s"}


def same(a, b):
    a = np.asarray(a)
    b = np.asarray(b)
    if a.shape != b.shape or a.dtype != b.dtype:
        return False
    if a.dtype.kind in "fiucb":
        return a.tobytes() == b.tobytes()
    return np.array_equal(a, b)


def compare(path_a, path_b, problems):
    with h5py.File(path_a, "r") as fa, h5py.File(path_b, "r") as fb:
        def visit(name, obj):
            if name.split("/")[-1] in IGNORED_DATASETS:
                return
            if name not in fb:
                problems.append(f"{path_a.name}: /{name} missing in {path_b}")
                return
            other = fb[name]
            if isinstance(obj, h5py.Dataset) and not same(obj[()], other[()]):
                problems.append(f"{path_a.name}: /{name} differs")
            for key, value in obj.attrs.items():
                if key in IGNORED_ATTRS:
                    continue
                if key not in other.attrs:
                    problems.append(f"{path_a.name}: /{name} attribute {key} missing")
                elif not same(value, other.attrs[key]):
                    problems.append(f"{path_a.name}: /{name} attribute {key} differs")
        fa.visititems(visit)
        for key, value in fa.attrs.items():
            if key not in IGNORED_ATTRS and (key not in fb.attrs or not same(value, fb.attrs[key])):
                problems.append(f"{path_a.name}: root attribute {key} differs")


def main():
    dir_a, dir_b = (pathlib.Path(p) for p in sys.argv[1:3])
    IGNORED_ATTRS.update(sys.argv[3:])
    problems = []
    files = sorted(dir_a.glob("*.h5"))
    for path_a in files:
        path_b = dir_b / path_a.name
        if not path_b.exists():
            problems.append(f"{path_a.name}: missing in {dir_b}")
            continue
        compare(path_a, path_b, problems)
    for p in problems:
        print(p)
    print(f"bit_for_bit: {len(files)} files, {len(problems)} difference(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
