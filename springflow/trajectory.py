"""Trajectories through MDAnalysis: the data file as topology, a LAMMPS dump as trajectory.

Notes
-----
MDAnalysis's LAMMPS dump reader needs positions in every dump (the velocity dump carries
them), reads coordinates as float32 and translates each frame's box to the origin (with
shrink-wrapped boundaries a different shift in every frame: false translations between
frames). :func:`open_universe` adds each frame's box corner back (positions as in the dump,
to float32), unless a caller whose analyses are translation invariant asks for the shifted
frames. :func:`read_frames` gives the dump's own numbers exactly (float64), and the
extended-XYZ export is made from them. ``ts.time = step * dt``: pass the timestep in tau0.
No unit conversion is applied to dumps (LAMMPS lj units are read as they are).
"""

from __future__ import annotations

import os
from collections.abc import Iterator

import numpy as np


def open_universe(data: str | os.PathLike, dump: str | os.PathLike, dt: float,
                  verified: bool = False, shifted: bool = False, positions_only: bool = False):
    """MDAnalysis Universe of a springflow ensemble data file and one of its dumps.

    Positions are the dump's (each frame's box corner, which MDAnalysis subtracts, added
    back), in MDAnalysis's float32; ``shifted``: keep MDAnalysis's per-frame translation
    to the origin (for analyses that only use distances). ``verified``: the dump's bytes
    were checked against its NVE job's manifest after LAMMPS finished
    (:meth:`springflow.records.Run.universe`), so it is complete and its last frame is
    not parsed again to prove it (seconds for a 60-replica dump). ``positions_only``: the
    dump's first frame is the topology (atom ids and types, no bonds or masses), for
    analyses of positions alone; the same positions, without parsing the data file's
    sections (about 0.7 s for 57,240 atoms); its header's atom count is still checked.

    Raises
    ------
    ValueError
        If the dump is truncated or corrupt (MDAnalysis fails to index it), or its atom
        count disagrees with the data file.
    """
    import MDAnalysis as mda

    from .lammps.datafile import data_header

    try:
        if positions_only:
            u = mda.Universe(str(dump), topology_format="LAMMPSDUMP", format="LAMMPSDUMP",
                             dt=float(dt))
            n_data = data_header(data)["atoms"]
            if len(u.atoms) != n_data:
                raise ValueError(f"{len(u.atoms)} atoms in the dump, {n_data} in its data "
                                 f"file {data}")
        else:
            u = mda.Universe(str(data), str(dump), format="LAMMPSDUMP",
                             atom_style="id resid type x y z", dt=float(dt))
        n_frames = len(u.trajectory)
        if not verified:
            _check_frame_complete(dump, u.trajectory._offsets[n_frames - 1], len(u.atoms))
            u.trajectory[n_frames - 1]
            u.trajectory[0]
    except (ValueError, IndexError, OSError, EOFError) as exc:
        raise ValueError(f"dump {dump} could not be read (truncated or corrupt?): {exc}") from exc
    if not shifted:
        u.trajectory.add_transformations(_BoxCorner(dump, u.trajectory._offsets))
    return u


class _BoxCorner:
    """MDAnalysis transformation: add back the box corner (xlo, ylo, zlo) of the frame
    that the LAMMPS dump reader subtracted."""

    def __init__(self, dump, offsets):
        self.dump, self.offsets = str(dump), list(offsets)
        self.parallelizable = False

    def __call__(self, ts):
        ts.positions += _box_lo(self.dump, self.offsets[ts.frame]).astype(np.float32)
        return ts


def _box_lo(dump: str, offset: int) -> np.ndarray:
    """The lower box bounds of the frame that starts at byte ``offset`` of a dump."""
    with open(dump, "rb") as fh:
        fh.seek(offset)
        for line in fh:
            if line.startswith(b"ITEM: BOX BOUNDS"):
                return np.array([float(next(fh).split()[0]) for _ in range(3)])
    raise ValueError(f"{dump}: no box bounds after byte {offset}")


def read_frames(dump: str | os.PathLike) -> Iterator[dict]:
    """The frames of a LAMMPS custom dump exactly as written (float64, rows sorted by
    ``id``): dicts with ``step``, ``box_lo``, ``box_hi`` (3,) and one array per column
    (``id``, ``mol``, ``type`` as int; ``x``, ``y``, ``z``, ``vx``, ... as float64).

    Raises
    ------
    ValueError
        A frame cut short or a malformed header, naming the dump.
    """
    with open(dump) as fh:
        while True:
            line = fh.readline()
            if not line:
                return
            try:
                if not line.startswith("ITEM: TIMESTEP"):
                    raise ValueError(f"expected ITEM: TIMESTEP, got {line.strip()!r}")
                step = int(fh.readline())
                fh.readline()  # ITEM: NUMBER OF ATOMS
                n = int(fh.readline())
                fh.readline()  # ITEM: BOX BOUNDS
                bounds = np.array([[float(v) for v in fh.readline().split()[:2]]
                                   for _ in range(3)])
                cols = fh.readline().split()[2:]
                rows = [fh.readline().split() for _ in range(n)]
                if any(len(r) != len(cols) for r in rows):
                    raise ValueError(f"the frame of step {step} is cut short")
                table = np.array(rows, dtype=float).reshape(n, len(cols))
            except (ValueError, IndexError) as exc:
                raise ValueError(f"{dump}: {exc}") from None
            order = np.argsort(table[:, cols.index("id")]) if "id" in cols else slice(None)
            frame = {"step": step, "box_lo": bounds[:, 0], "box_hi": bounds[:, 1]}
            for k, c in enumerate(cols):
                v = table[order, k]
                frame[c] = v.astype(int) if c in ("id", "mol", "type") else v
            yield frame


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


def export_extxyz(data: str | os.PathLike, dump: str | os.PathLike, dt: float,
                  out: str | os.PathLike, replica: int | None = None) -> int:
    """Write the frames of a dump as extended XYZ (ASE), one replica or all of them.

    Positions as in the dump (l0; exact to extended XYZ's 8 decimals, no frame shifted),
    each frame's box as its cell (corner ``celldisp``), ``time`` (tau0) and ``replica`` in
    its info, velocities (l0/tau0) where the dump has them, the molecule id (replica + 1)
    as the ``molecule`` array.
    Opens in OVITO, VMD, ASE and most viewers. Returns the number of frames written.
    """
    from ase import Atoms
    from ase.io import write

    open_universe(data, dump, dt)  # the data file and dump agree, the dump is complete
    frames_out = []
    for f in read_frames(dump):
        sel = slice(None) if replica is None else f["mol"] == int(replica) + 1
        if replica is not None and not sel.any():
            raise ValueError(f"replica {replica} is not in {dump} "
                             f"(replicas 0..{int(f['mol'].max()) - 1})")
        x = np.column_stack([f["x"], f["y"], f["z"]])[sel]
        atoms = Atoms(symbols=["X"] * len(x), positions=x, pbc=False,
                      cell=np.diag(f["box_hi"] - f["box_lo"]), celldisp=f["box_lo"])
        atoms.info["time"] = f["step"] * float(dt)
        if replica is not None:
            atoms.info["replica"] = int(replica)
        atoms.arrays["molecule"] = f["mol"][sel]
        if "vx" in f:
            atoms.set_velocities(np.column_stack([f["vx"], f["vy"], f["vz"]])[sel])
        frames_out.append(atoms)
    from .io import atomic_path

    with atomic_path(out) as tmp:
        write(str(tmp), frames_out, format="extxyz")
    return len(frames_out)


def ovito_pipeline(data: str | os.PathLike, dump: str | os.PathLike,
                   replica: int | None = None):
    """An OVITO pipeline that shows a network over time: the data file (particles,
    molecules = replica + 1, bonds) with the dump as its trajectory (OVITO's Load
    trajectory modifier; positions are the dump's own x y z), optionally one replica
    alone. For a workflow run, ``ovito_pipeline(*springflow.export.run_files("results/.../run.json",
    "frames")[:2])`` (files vouched for by the run's manifest).

    Needs OVITO's Python module (``pip install -e ".[ovito]"``); the same recipe in OVITO's
    desktop program is in docs/outputs.md ("Following a run, opening its trajectories")."""
    from ovito.io import import_file
    from ovito.modifiers import (
        DeleteSelectedModifier,
        ExpressionSelectionModifier,
        LoadTrajectoryModifier,
    )

    pipeline = import_file(str(data), atom_style="molecular")
    traj = LoadTrajectoryModifier()
    traj.source.load(str(dump))
    pipeline.modifiers.append(traj)
    if replica is not None:
        pipeline.modifiers.append(ExpressionSelectionModifier(
            expression=f"MoleculeIdentifier != {int(replica) + 1}"))
        pipeline.modifiers.append(DeleteSelectedModifier())
    return pipeline
