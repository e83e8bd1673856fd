"""Seconds an NVE job spends outside its integration loops, split into LAMMPS and Python.

    python benchmarks/nve_fixed_cost.py RESULTS

For every finished NVE job under RESULTS: its ``benchmark:`` wall time (the whole job),
the wall time of its LAMMPS runs (``provenance.wall_seconds`` of run.json) and the loop
time of its LAMMPS logs ('Loop time of T'); ``predict_cost.nve_fixed_cost`` prices the
fixed cost from the same :func:`jobs`. Prints the mean (and median) per job of job wall
minus loops, the mean of LAMMPS outside its loops and of the Python job around LAMMPS, for
the crumpling scenes (segmented by retirement) and the others apart, with the atom-steps
per loop-second per core.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
from workflow_share import LOOP  # benchmarks/: the 'Loop time' reader of the other scripts


def jobs(results: Path) -> list[dict]:
    out = []
    for tsv in sorted((results / "benchmarks" / "nve").glob("*/*/*.tsv")):
        scene, net, case = tsv.parent.parent.name, tsv.parent.name, tsv.stem
        job = results / scene / net / case
        rows = tsv.read_text().splitlines()
        if len(rows) < 2 or not (job / "run.json").is_file():
            continue
        prov = json.loads((job / "run.json").read_text())["provenance"]
        loops = sum(float(m.group(1)) for lg in (job / "lammps").glob("*.log")
                    for m in LOOP.finditer(lg.read_text(errors="replace")))
        out.append({"scene": scene, "wall": float(rows[-1].split("\t")[0]),
                    "lammps": float(prov["wall_seconds"]), "loops": loops,
                    "atom_steps": float(prov.get("atom_steps") or 0.0)})
    return out


def main(argv: list[str]) -> None:
    rows = jobs(Path(argv[0]))
    if not rows:
        raise SystemExit(f"{argv[0]}: no finished NVE job with a benchmark file")
    groups = {"all": rows,
              "crumpling scenes": [r for r in rows if r["scene"].startswith("crumpling")],
              "other scenes": [r for r in rows if not r["scene"].startswith("crumpling")]}
    print("| jobs | n | outside loops s/job | median | LAMMPS outside loops | Python job | "
          "atom-steps/s per core |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for name, sel in groups.items():
        if not sel:
            continue
        a = {k: np.array([r[k] for r in sel]) for k in sel[0] if k != "scene"}
        print(f"| {name} | {len(sel)} | {np.mean(a['wall'] - a['loops']):.2f} | "
              f"{np.median(a['wall'] - a['loops']):.2f} | "
              f"{np.mean(a['lammps'] - a['loops']):.2f} | {np.mean(a['wall'] - a['lammps']):.2f} "
              f"| {a['atom_steps'].sum() / a['loops'].sum():.3g} |")


if __name__ == "__main__":
    main(sys.argv[1:])
