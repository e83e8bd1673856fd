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
from pathlib import Path

import numpy as np


def open_universe(data: str | os.PathLike, dump: str | os.PathLike, dt: float,
                  verified: bool = False):
    """MDAnalysis Universe of a springflow ensemble data file and one of its dumps.

    ``verified``: the dump's bytes were checked against the checksum its NVE job recorded
    after LAMMPS finished (:meth:`springflow.records.Run.universe`), so it is complete and
    its last frame is not parsed again to prove it (seconds for a 60-replica dump).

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
        if not verified:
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


def export_extxyz(data: str | os.PathLike, dump: str | os.PathLike, dt: float,
                  out: str | os.PathLike, replica: int | None = None) -> int:
    """Write the frames of a dump as extended XYZ (ASE), one replica or all of them.

    Positions as in the dump (l0), each frame's ``time`` (tau0) and ``replica`` in its info,
    velocities (l0/tau0) where the dump has them, the molecule id (replica + 1) as an array.
    Opens in OVITO, VMD, ASE and most viewers. Returns the number of frames written.
    """
    from ase import Atoms
    from ase.io import write

    u = open_universe(data, dump, dt)
    sel = u.atoms if replica is None else u.select_atoms(f"resid {int(replica) + 1}")
    if len(sel) == 0:
        raise ValueError(f"replica {replica} is not in {dump} "
                         f"(replicas 0..{int(u.atoms.resids.max()) - 1})")
    frames_out = []
    for ts in u.trajectory:
        atoms = Atoms(symbols=["X"] * len(sel), positions=sel.positions.astype(float),
                      cell=ts.dimensions[:3], pbc=False)
        atoms.info["time"] = float(ts.time)
        if replica is not None:
            atoms.info["replica"] = int(replica)
        atoms.arrays["molecule"] = sel.resids.astype(int)
        if ts.has_velocities:
            atoms.set_velocities(sel.velocities.astype(float))
        frames_out.append(atoms)
    from .io import atomic_path

    with atomic_path(out) as tmp:
        write(str(tmp), frames_out, format="extxyz")
    return len(frames_out)


def main(argv: list[str] | None = None) -> int:
    """``python -m springflow.trajectory RUN_JSON DUMP OUT.xyz [--replica R]``: export a run's
    ``frames`` or ``velocities`` dump as extended XYZ."""
    import argparse
    import sys

    ap = argparse.ArgumentParser(description=export_extxyz.__doc__.splitlines()[0])
    ap.add_argument("run", help="the run's run.json")
    ap.add_argument("dump", choices=["frames", "velocities"])
    ap.add_argument("out")
    ap.add_argument("--replica", type=int, default=None, help="one replica (0-based) alone")
    args = ap.parse_args(argv)
    try:
        data, dump, dt = run_files(args.run, args.dump)
        n = export_extxyz(data, dump, dt, args.out, args.replica)
    except (OSError, ValueError) as exc:
        print(f"springflow.trajectory: {exc}", file=sys.stderr)
        return 2
    print(f"wrote {n} frames to {args.out}")
    return 0


def run_files(run_json: str | os.PathLike, kind: str) -> tuple[Path, Path, float]:
    """(data file, dump, dt) of a run's ``kind`` dump, paths resolved against the run's own
    results tree (not the current directory), each vouched for by the run's manifest.

    Raises
    ------
    ValueError
        Naming the run: no such dump, or a file its manifest does not vouch for."""
    from .integrity import checked, read_json

    run = Path(run_json)
    rec = read_json(run)
    if kind not in (rec.get("files") or {}):
        raise ValueError(f"{run}: the run recorded no {kind} dump (its observables: "
                         f"{sorted(rec.get('files') or {})}); add {kind} to the scene's "
                         "observables and rerun it")
    # the run names its files relative to the workflow's working directory: the directory
    # above the run that holds them
    base = next((d for d in [run.parent, *run.parents] if (d / rec["data"]).is_file()), None)
    if base is None:
        raise ValueError(f"{run}: its data file {rec['data']} is not in its results tree")
    data, dump = checked(base / rec["data"]), checked(base / rec["files"][kind])
    return data, dump, float(rec["dt"])


if __name__ == "__main__":
    raise SystemExit(main())
