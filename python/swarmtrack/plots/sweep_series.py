"""Mean time series over the seeds of a sweep (runs still flying at each step)."""
import csv
import glob

import numpy as np


def load_column(path, name):
    with open(path) as handle:
        reader = csv.DictReader(handle)
        # Empty cells (SINR at a step where no link transmits) read as NaN and are left out of means.
        return np.array([float(row[name]) if row[name] != "" else np.nan for row in reader])


def mean_series(run_glob, column, linear_to_db=False):
    """Mean over runs of `column` per step; steps past a run's end are left out.

    With linear_to_db the column is in W and the mean is taken in W, then
    shown in dBm. Returns (time_s, mean, runs_active)."""
    series = [load_column(path, column) for path in sorted(glob.glob(run_glob))]
    if not series:
        return np.array([]), np.array([]), np.array([])
    length = max(len(s) for s in series)
    stacked = np.full((len(series), length), np.nan)
    for k, s in enumerate(series):
        stacked[k, : len(s)] = s
    active = np.sum(~np.isnan(stacked), axis=0)
    with np.errstate(invalid="ignore"):
        mean = np.nanmean(stacked, axis=0)
    if linear_to_db:
        mean = 10 * np.log10(np.maximum(mean, 1e-30)) + 30
    time = load_column(sorted(glob.glob(run_glob))[0], "time_s")
    dt = time[0] if len(time) else 0.1
    return dt * np.arange(1, length + 1), mean, active
