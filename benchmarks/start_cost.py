"""What an NVE job's start costs with omega_max measured in the job or taken from its relax
record: fresh interpreters, alternating, one sitting.

    python benchmarks/start_cost.py RESULTS [NETWORK ...] [--pairs N]

For each relaxed network under RESULTS/relaxed/ (default: every one whose relax.json
records omega_max), N pairs (default 7) of fresh ``python`` processes each import what an
NVE job imports for its start, read the relaxed data file and call
:func:`springflow.dynamics.scene.scene_start`: one measuring omega_max (ARPACK: scipy's
import and the solve, as every NVE job did before), one given the relax record's value
(what an NVE job does now). Prints each network's median user + system CPU of both, their
difference, and whether the two omega_max agree to the bit.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

CHILD = """
import sys
from springflow.dynamics.scene import scene_start
from springflow.lammps.datafile import read_data
d = read_data(sys.argv[1])
omega = None if sys.argv[2] == "measure" else float(sys.argv[2])
s = scene_start(d, {"kind": "uniform", "gamma": 0.01}, 4, 1, True, 0.01, 1e-3, 0.08, "x",
                omega)
print(repr(s.start.omega_max))
"""


def child_cpu(data: Path, omega: str) -> tuple[float, str]:
    """(user + system CPU-s, repr of omega_max) of one fresh process."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    out = subprocess.run([sys.executable, "-c", CHILD, str(data), omega], check=True,
                         capture_output=True, text=True,
                         env={**os.environ, "PYTHONPATH": str(ROOT)}).stdout.strip()
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime), out


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results", type=Path, help="a run's results/ folder")
    ap.add_argument("networks", nargs="*", help="relaxed networks (default: every one)")
    ap.add_argument("--pairs", type=int, default=7, help="alternating pairs (default 7)")
    args = ap.parse_args(argv[1:])
    pairs = args.pairs
    relaxed = args.results / "relaxed"
    names = args.networks or sorted(p.parent.name for p in relaxed.glob("*/relax.json"))
    print("| network | V | measured CPU-s | given CPU-s | saved | omega_max bitwise |")
    print("| --- | --- | --- | --- | --- | --- |")
    for name in names:
        if not (relaxed / name / "relax.json").is_file():
            print(f"start_cost.py: {relaxed / name}/relax.json: no such relaxed network",
                  file=sys.stderr)
            return 2
        rec = json.loads((relaxed / name / "relax.json").read_text())
        if rec.get("omega_max") is None:
            continue
        data = relaxed / name / "minimized.data"
        runs = [(child_cpu(data, "measure"), child_cpu(data, repr(rec["omega_max"])))
                for _ in range(pairs)]
        m = statistics.median(a[0] for a, _ in runs)
        g = statistics.median(b[0] for _, b in runs)
        same = all(a[1] == b[1] == repr(rec["omega_max"]) for a, b in runs)
        print(f"| {name} | {rec['V']} | {m:.3f} | {g:.3f} | {m - g:.3f} | {same} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
