"""One ensemble's LAMMPS outputs from the runs of its batches (a sequential design).

Batch b integrated replicas ``first_b .. first_b + R_b - 1`` of the ensemble in a run of
its own (molecules and atom ids from 1). The merged files are what one run of every
replica writes: the same steps, each batch's replicas renumbered after the earlier
batches', every number copied verbatim from the batch's file. A batch whose run ended
earlier (every replica retired, or the halt) contributes its last block to the later
steps: after its end nothing of it moves (a retired replica has no bonds and no velocity),
and the records mask a retired replica's series after its retirement
(:func:`springflow.dynamics.retirement.mask_retired`).
"""

from __future__ import annotations

import os
from pathlib import Path

from ..io import write_text


def _ave_time_blocks(path) -> tuple[list[str], list[tuple[int, list[str]]]]:
    """(comment lines, [(step, value rows)]) of a ``fix ave/time mode vector`` file."""
    head, blocks = [], []
    lines = Path(path).read_text().splitlines()
    i = 0
    while i < len(lines):
        ln = lines[i]
        if ln.startswith("#") or not ln.strip():
            if not blocks:
                head.append(ln)
            i += 1
            continue
        step, nrows = (int(x) for x in ln.split())
        rows = [r.split(None, 1)[1] for r in lines[i + 1:i + 1 + nrows]]
        if len(rows) != nrows:
            raise ValueError(f"{path}: block at step {step} is truncated")
        blocks.append((step, rows))
        i += 1 + nrows
    if not blocks:
        raise ValueError(f"{path}: no data")
    return head, blocks


def _padded(per_batch: list[list], key) -> tuple[list, list[list]]:
    """The steps of the longest batch, and each batch's entries on them (its last one
    after its end). Every batch's steps must be the start of the longest's."""
    longest = max(per_batch, key=len)
    steps = [key(e) for e in longest]
    out = []
    for entries in per_batch:
        own = [key(e) for e in entries]
        if own != steps[:len(own)]:
            raise ValueError("batches were written on different steps: "
                             f"{own[:3]}... against {steps[:3]}...")
        out.append(entries + [entries[-1]] * (len(steps) - len(entries)))
    return steps, out


def merge_ave_time(paths: list[str | os.PathLike], out: str | os.PathLike) -> str:
    """Merge per-replica ``fix ave/time mode vector`` files (one row per replica) of the
    batches, in order, into ``out``."""
    parsed = [_ave_time_blocks(p) for p in paths]
    steps, blocks = _padded([b for _, b in parsed], key=lambda e: e[0])
    lines = list(parsed[0][0])
    for j, step in enumerate(steps):
        rows = [r for b in blocks for r in b[j][1]]
        lines.append(f"{step} {len(rows)}")
        lines += [f"{i} {r}" for i, r in enumerate(rows, start=1)]
    write_text(out, "\n".join(lines) + "\n")
    return str(out)


def _dump_frames(path) -> list[dict]:
    """The frames of a ``dump custom`` text file with ``id mol`` as its first columns."""
    lines = Path(path).read_text().splitlines()
    frames, i = [], 0
    while i < len(lines):
        if lines[i] != "ITEM: TIMESTEP":
            raise ValueError(f"{path}: line {i + 1} is not a frame's start: {lines[i]!r}")
        n = int(lines[i + 3])
        box = [tuple(float(x) for x in lines[i + 5 + k].split()) for k in range(3)]
        frame = {"step": int(lines[i + 1]), "bounds": lines[i + 4], "box": box,
                 "columns": lines[i + 8], "atoms": lines[i + 9:i + 9 + n]}
        if len(frame["atoms"]) != n or not frame["columns"].startswith("ITEM: ATOMS id mol"):
            raise ValueError(f"{path}: frame at step {frame['step']} is truncated or has "
                             "no id mol columns")
        frames.append(frame)
        i += 9 + n
    return frames


def _renumbered(rows: list[str], atoms: int, molecules: int) -> list[str]:
    """Dump rows ``id mol ...`` with id shifted by ``atoms`` and mol by ``molecules``; the
    first batch's rows (no shift) as they are: LAMMPS writes its integers plainly."""
    if atoms == 0 and molecules == 0:
        return rows
    out = []
    for r in rows:
        a, m, rest = r.split(None, 2)
        out.append(f"{int(a) + atoms} {int(m) + molecules} {rest}")
    return out


def merge_dump(paths: list[str | os.PathLike], atoms: list[int], replicas: list[int],
               out: str | os.PathLike) -> str:
    """Merge the batches' ``dump custom id mol ...`` files into ``out``: batch b's atom
    ids shifted by the atoms of the batches before it (``atoms``), its molecules by their
    replicas (``replicas``); each frame's box the union of the batches' boxes."""
    steps, frames = _padded([_dump_frames(p) for p in paths], key=lambda f: f["step"])
    shift_a = [sum(atoms[:b]) for b in range(len(atoms))]
    shift_m = [sum(replicas[:b]) for b in range(len(replicas))]
    lines = []
    for j, step in enumerate(steps):
        fs = [f[j] for f in frames]
        rows = []
        for b, f in enumerate(fs):
            rows += _renumbered(f["atoms"], shift_a[b], shift_m[b])
        box = [(min(f["box"][k][0] for f in fs), max(f["box"][k][1] for f in fs))
               for k in range(3)]
        lines += ["ITEM: TIMESTEP", str(step), "ITEM: NUMBER OF ATOMS", str(len(rows)),
                  fs[0]["bounds"], *(f"{lo:.16e} {hi:.16e}" for lo, hi in box),
                  fs[0]["columns"], *rows]
    write_text(out, "\n".join(lines) + "\n")
    return str(out)


def merge_logs(paths: list[str | os.PathLike], out: str | os.PathLike) -> str:
    """The batches' LAMMPS logs, one after the other, each after a line naming it."""
    text = "".join(f"# springflow: LAMMPS log of batch {b + 1} of {len(paths)}\n"
                   + Path(p).read_text() for b, p in enumerate(paths))
    write_text(out, text)
    return str(out)
