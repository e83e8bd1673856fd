"""Seconds an NVE job spends outside its integration loops, split into LAMMPS and Python.

    python benchmarks/nve_fixed_cost.py RESULTS

For every finished NVE job under RESULTS: its ``benchmark:`` wall time (the whole job),
the wall time of its LAMMPS runs (``provenance.wall_seconds`` of run.json) and the loop
time of its LAMMPS logs ('Loop time of T'); ``predict_cost.nve_fixed_cost`` prices the
fixed cost from the same :func:`jobs`. Prints the mean (and median) per job of job wall
minus loops, the mean of LAMMPS outside its loops and of the Python job around LAMMPS, for
the crumpling scenes (segmented by retirement) and the others apart, with the atom-steps
per loop-second per core. A second table splits LAMMPS's own start-up from the same logs:
LAMMPS starts, loop segments, the CPU seconds its ``read_data`` reports and, within them,
the seconds its special-neighbour lists took ('special bonds CPU': the build inside
``read_data``, and the rebuilds after it by ``special_bonds`` and ``delete_bonds``).
"""

from __future__ import annotations

import json
import re
import sys
from pathlib import Path

import numpy as np
from workflow_share import LOOP  # benchmarks/: the 'Loop time' reader of the other scripts

READ_DATA = re.compile(r"^\s*read_data CPU = ([\d.eE+-]+) seconds", re.M)
SPECIAL = re.compile(r"^\s*special bonds CPU = ([\d.eE+-]+) seconds", re.M)
SPECIAL_IN_READ = re.compile(
    r"^\s*special bonds CPU = ([\d.eE+-]+) seconds\n\s*read_data CPU", re.M)
START = re.compile(r"^Total wall time:", re.M)


def jobs(results: Path) -> list[dict]:
    out = []
    for tsv in sorted((results / "benchmarks" / "nve").glob("*/*/*.tsv")):
        scene, net, case = tsv.parent.parent.name, tsv.parent.name, tsv.stem
        job = results / scene / net / case
        rows = tsv.read_text().splitlines()
        if len(rows) < 2 or not (job / "run.json").is_file():
            continue
        prov = json.loads((job / "run.json").read_text())["provenance"]
        logs = [lg.read_text(errors="replace") for lg in (job / "lammps").glob("*.log")]
        in_read = _sum(SPECIAL_IN_READ, logs)
        out.append({"scene": scene, "wall": float(rows[-1].split("\t")[0]),
                    "lammps": float(prov["wall_seconds"]), "loops": _sum(LOOP, logs),
                    "atom_steps": float(prov.get("atom_steps") or 0.0),
                    "starts": sum(len(START.findall(t)) for t in logs),
                    "segments": sum(len(LOOP.findall(t)) for t in logs),
                    "read_data": _sum(READ_DATA, logs),
                    "special_in_read": in_read,
                    "special_after": _sum(SPECIAL, logs) - in_read})
    return out


def _sum(pattern: re.Pattern, texts: list[str]) -> float:
    """Sum of the first group of every match of ``pattern`` in ``texts`` (seconds)."""
    return sum(float(m.group(1)) for t in texts for m in pattern.finditer(t))


def main(argv: list[str]) -> None:
    rows = jobs(Path(argv[0]))
    if not rows:
        raise SystemExit(f"{argv[0]}: no finished NVE job with a benchmark file")
    groups = {"all": rows,
              "crumpling scenes": [r for r in rows if r["scene"].startswith("crumpling")],
              "other scenes": [r for r in rows if not r["scene"].startswith("crumpling")]}
    cost, start = [], []
    for name, sel in groups.items():
        if not sel:
            continue
        a = {k: np.array([r[k] for r in sel]) for k in sel[0] if k != "scene"}
        cost.append(f"| {name} | {len(sel)} | {np.mean(a['wall'] - a['loops']):.2f} | "
                    f"{np.median(a['wall'] - a['loops']):.2f} | "
                    f"{np.mean(a['lammps'] - a['loops']):.2f} | "
                    f"{np.mean(a['wall'] - a['lammps']):.2f} | "
                    f"{a['atom_steps'].sum() / a['loops'].sum():.3g} |")
        start.append(f"| {name} | {a['starts'].mean():.2f} | {a['segments'].mean():.0f} | "
                     f"{a['read_data'].mean():.3f} | {a['special_in_read'].mean():.3f} | "
                     f"{a['special_after'].mean():.3f} |")
    print("| jobs | n | outside loops s/job | median | LAMMPS outside loops | Python job | "
          "atom-steps/s per core |\n| --- | --- | --- | --- | --- | --- | --- |")
    print("\n".join(cost))
    print("\n| jobs | LAMMPS starts/job | loop segments/job | read_data CPU s/job | "
          "of it special bonds | special bonds rebuilt after |\n"
          "| --- | --- | --- | --- | --- | --- |")
    print("\n".join(start))


if __name__ == "__main__":
    main(sys.argv[1:])
