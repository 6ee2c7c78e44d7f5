"""read_progress(): a run's progress.csv (one line per iteration) as numpy columns."""
import csv
import os

import numpy as np

from ._core import InputError


def read_progress(run_dir):
    """{column: array} from run_dir/progress.csv (or a path to a .csv), in header order.
    Numeric columns are float64 arrays; any other column stays an array of str."""
    path = os.fspath(run_dir)
    if os.path.isdir(path):
        path = os.path.join(path, "progress.csv")
    if not os.path.isfile(path):
        raise FileNotFoundError(f"{path}: no progress file (has the run finished an iteration?)")
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows or not rows[0]:
        raise InputError(f"{path}: empty (no header line)")
    header = rows[0]
    columns = {name: [] for name in header}
    if len(columns) != len(header):
        raise InputError(f"{path}:1: duplicate column names")
    for line, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise InputError(f"{path}:{line}: {len(row)} fields, header has {len(header)}")
        for name, value in zip(header, row):
            columns[name].append(value)
    out = {}
    for name, values in columns.items():
        try:
            out[name] = np.array([float(v) for v in values], dtype=np.float64)
        except ValueError:
            out[name] = np.array(values, dtype=str)
    return out
