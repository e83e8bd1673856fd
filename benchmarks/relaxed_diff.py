"""Two finished runs' relaxations of the same networks, side by side, from their files.

    python benchmarks/relaxed_diff.py OLD NEW [NAME ...] [--json PATH]

OLD and NEW are workflow directories (each holding ``results/relaxed/NAME/relax.json``,
``minimized.data`` and ``results/benchmarks/minimize/NAME.tsv``). Without NAMEs, every
network relaxed in both. For each: whether the classification (reached dl_c, force-free,
stress-free) and the kept attempt of the multi-start are the same, the largest
displacement of a particle between the two relaxed data files (l0, read from the files),
the change of the largest spring deformation max|l - l0|/l0, whether NEW ran with a
force-free stop, and each job's wall seconds from its benchmark file. Then per network
size: the counts, the largest displacement and strain change, the summed job wall.
Unlike ``minimize_stop.py``, which relaxes a run's meshes again both ways in one sitting,
this reads what two runs wrote, so it checks the files a run's later jobs read.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))  # predict_cost

import numpy as np  # noqa: E402
from predict_cost import calibration  # noqa: E402

from springflow.lammps.datafile import read_data  # noqa: E402
from springflow.layout import RELAXED  # noqa: E402

CLASSIFICATION = ("reached_dl_c", "force_free", "stress_free", "best_attempt")


def one(old: Path, new: Path, name: str, seconds: tuple[dict, dict] = ({}, {})) -> dict:
    """The two relaxations of network ``name``: classification, displacement, and the job
    wall from ``seconds`` ({network: s} of each run, :func:`predict_cost.calibration`)."""
    recs, pos = [], []
    for run in (old, new):
        d = run / RELAXED.format(network=name)
        recs.append(json.loads((d / "relax.json").read_text()))
        pos.append(read_data(d / "minimized.data").positions)
    if pos[0].shape != pos[1].shape:
        raise ValueError(f"{name}: {len(pos[0])} particles in {old}, {len(pos[1])} in {new}")
    a, b = recs
    return {"name": name, "V": b["V"],
            "same": all(a[k] == b[k] for k in CLASSIFICATION),
            "changed": {k: [a[k], b[k]] for k in CLASSIFICATION if a[k] != b[k]},
            "max_displacement": float(np.max(np.linalg.norm(pos[0] - pos[1], axis=1))),
            "max_strain_change": abs(a["max_strain"] - b["max_strain"]),
            "stop_new": "force_free_below" in b["strategy"],
            "job_seconds": [seconds[0].get(name), seconds[1].get(name)]}


def by_size(rows: list[dict]) -> list[dict]:
    """Rows grouped by V: networks, how many kept classification and attempt, the largest
    displacement and strain change, the summed job wall of each run."""
    groups = defaultdict(list)
    for r in rows:
        groups[r["V"]].append(r)
    return [{"V": V, "networks": len(g), "same": sum(r["same"] for r in g),
             "max_displacement": max(r["max_displacement"] for r in g),
             "max_strain_change": max(r["max_strain_change"] for r in g),
             "job_seconds": [sum(r["job_seconds"][i] or 0.0 for r in g) for i in (0, 1)]}
            for V, g in sorted(groups.items())]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("old", type=Path)
    ap.add_argument("new", type=Path)
    ap.add_argument("names", nargs="*")
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args(argv)
    names = args.names or sorted(
        p.name for p in (args.old / Path(RELAXED).parent).iterdir()
        if (p / "relax.json").is_file()
        and (args.new / RELAXED.format(network=p.name) / "relax.json").is_file())
    seconds = (calibration(args.old / "results"), calibration(args.new / "results"))
    rows = [one(args.old, args.new, n, seconds) for n in names]
    sizes = by_size(rows)
    print("| V | networks | classification and kept attempt the same | largest displacement, "
          "l0 | largest change of max strain | job wall s, old | new |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for g in sizes:
        print(f"| {g['V']} | {g['networks']} | {g['same']} | {g['max_displacement']:.2g} | "
              f"{g['max_strain_change']:.2g} | {g['job_seconds'][0]:.1f} | "
              f"{g['job_seconds'][1]:.1f} |")
    for r in rows:
        if not r["same"]:
            print(f"{r['name']}: changed {r['changed']}")
    if args.json:
        args.json.write_text(json.dumps({"networks": rows, "by_size": sizes},
                                        indent=1) + "\n")
    return 0 if all(r["same"] for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
