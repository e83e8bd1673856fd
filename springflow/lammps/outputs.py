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
    with open(path) as fh:
        lines = [ln for ln in fh if ln.strip() and not ln.startswith("#")]
    regular = _regular_blocks(lines)
    steps, values = regular if regular is not None else _blocks(path, lines)
    if not np.all(np.isfinite(values)):
        bad = np.argwhere(~np.isfinite(values))[0]
        raise ValueError(f"{path}: non-finite value {values[tuple(bad)]} at step {steps[bad[0]]}")
    return steps, values


def _regular_blocks(lines: list[str]) -> tuple[np.ndarray, np.ndarray] | None:
    """(steps, values) of a file whose every block has the first block's rows, each row
    its index and the first row's columns (what ``fix ave/time`` writes): all tokens at
    once, each value by ``float`` as :func:`_blocks` reads it. None for anything else,
    which :func:`_blocks` reads line by line and names the fault of."""
    try:
        nrows, ncols = int(lines[0].split()[1]), len(lines[1].split())
    except (IndexError, ValueError):
        return None
    width = 2 + nrows * ncols
    tokens = "".join(lines).split()
    blocks = len(tokens) // width
    if nrows < 1 or ncols < 2 or len(tokens) % width or len(lines) != blocks * (nrows + 1):
        return None
    if set(tokens[1::width]) != {str(nrows)} or any(
            set(tokens[2 + j * ncols::width]) != {str(j + 1)} for j in range(nrows)):
        return None
    try:
        steps = np.fromiter(map(int, tokens[::width]), dtype=int, count=blocks)
        values = np.empty((blocks, nrows, ncols - 1))
        for j in range(nrows):
            for c in range(ncols - 1):
                values[:, j, c] = np.fromiter(map(float, tokens[3 + j * ncols + c::width]),
                                              dtype=float, count=blocks)
    except ValueError:
        return None
    return steps, values


def _blocks(path: Path, lines: list[str]) -> tuple[np.ndarray, np.ndarray]:
    """(steps, values) read block by block, raising on the first malformed one."""
    steps, blocks = [], []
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
    return np.array(steps), np.stack(blocks)
