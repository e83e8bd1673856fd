"""Trajectories through MDAnalysis: the data file as topology, a LAMMPS dump as trajectory.

Notes
-----
MDAnalysis's LAMMPS dump reader needs positions in every dump (the velocity dump carries
them), translates each frame's box to the origin (a rigid shift: distances, R_g and
speeds are unchanged), and gives ``ts.time = step * dt``: pass the timestep in tau0.
No unit conversion is applied to dumps (LAMMPS lj units are read as they are).
"""

from __future__ import annotations

import os
from collections.abc import Iterator

import numpy as np


def open_universe(data: str | os.PathLike, dump: str | os.PathLike, dt: float):
    """MDAnalysis Universe of a springflow ensemble data file and one of its dumps.

    Raises
    ------
    ValueError
        If the dump is truncated or corrupt (MDAnalysis fails to index it), or its atom
        count disagrees with the data file.
    """
    import MDAnalysis as mda

    try:
        u = mda.Universe(str(data), str(dump), format="LAMMPSDUMP",
                         atom_style="id resid type x y z", dt=float(dt))
        n_frames = len(u.trajectory)
        _check_frame_complete(dump, u.trajectory._offsets[n_frames - 1], len(u.atoms))
        u.trajectory[n_frames - 1]
        u.trajectory[0]
    except (ValueError, IndexError, OSError, EOFError) as exc:
        raise ValueError(f"dump {dump} could not be read (truncated or corrupt?): {exc}") from exc
    return u


def _check_frame_complete(dump, offset: int, n_atoms: int) -> None:
    """Raise ValueError unless the frame at byte ``offset`` holds ``n_atoms`` full rows
    (MDAnalysis does not notice a last frame cut short)."""
    with open(dump, "rb") as fh:
        fh.seek(offset)
        lines = fh.read().decode(errors="replace").splitlines()
    try:
        start = next(i for i, ln in enumerate(lines) if ln.startswith("ITEM: ATOMS")) + 1
    except StopIteration:
        raise ValueError("last frame has no ATOMS section") from None
    ncols = len(lines[start - 1].split()) - 2
    rows = lines[start:]
    if len(rows) != n_atoms or any(len(r.split()) != ncols for r in rows):
        raise ValueError(f"last frame holds {len(rows)} rows for {n_atoms} atoms, or a short row")


def frames(universe, what: str) -> Iterator[tuple[float, np.ndarray, np.ndarray]]:
    """Stream (time, molecule ids, ``what``) frame by frame from a Universe, ``what`` one of
    ``positions`` or ``velocities`` (float64 copies); memory of one frame."""
    resid = universe.atoms.resids.copy()
    for ts in universe.trajectory:
        if what == "velocities" and not ts.has_velocities:
            raise ValueError(f"trajectory {universe.trajectory.filename} has no velocities")
        yield float(ts.time), resid, getattr(universe.atoms, what).astype(float)


def iter_velocities(data, dump, dt) -> Iterator[tuple[float, np.ndarray, np.ndarray]]:
    """Stream (time, molecule ids, velocities) of a dump frame by frame."""
    return frames(open_universe(data, dump, dt), "velocities")


def iter_positions(data, dump, dt) -> Iterator[tuple[float, np.ndarray, np.ndarray]]:
    """Stream (time, molecule ids, positions) of a dump frame by frame."""
    return frames(open_universe(data, dump, dt), "positions")
