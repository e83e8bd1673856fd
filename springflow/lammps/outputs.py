"""Readers of LAMMPS output files other than dumps (dumps go through MDAnalysis)."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np


def read_ave_time_vector(path: str | os.PathLike) -> tuple[np.ndarray, np.ndarray]:
    """Read a ``fix ave/time ... mode vector file`` output.

    Returns
    -------
    steps : (T,) int array
    values : (T, rows, columns) float array (the row-index column dropped)

    Raises
    ------
    ValueError
        If the file is empty, a block is truncated, or values are NaN or inf.
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"LAMMPS output not found: {path}")
    steps, blocks = [], []
    with open(path) as fh:
        lines = [ln for ln in fh if ln.strip() and not ln.startswith("#")]
    i = 0
    ncols = None
    while i < len(lines):
        head = lines[i].split()
        if len(head) != 2:
            raise ValueError(f"{path}: malformed block header {lines[i]!r}")
        step, nrows = int(head[0]), int(head[1])
        rows = lines[i + 1:i + 1 + nrows]
        if len(rows) != nrows:
            raise ValueError(f"{path}: block at step {step} has {len(rows)} of {nrows} rows "
                             "(truncated file)")
        try:
            arr = np.array([[float(t) for t in r.split()[1:]] for r in rows])
        except ValueError as exc:
            raise ValueError(f"{path}: corrupt row in block at step {step} ({exc})") from exc
        if ncols is None:
            ncols = arr.shape[1]
        if arr.ndim != 2 or arr.shape[1] != ncols:
            raise ValueError(f"{path}: block at step {step} has a truncated row")
        steps.append(step)
        blocks.append(arr)
        i += 1 + nrows
    if not blocks:
        raise ValueError(f"{path}: no data (empty or truncated file)")
    values = np.stack(blocks)
    if not np.all(np.isfinite(values)):
        bad = np.argwhere(~np.isfinite(values))[0]
        raise ValueError(f"{path}: non-finite value {values[tuple(bad)]} at step {steps[bad[0]]}")
    return np.array(steps), values
