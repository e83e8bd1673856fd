"""What the virial observables cost: the same NVE ensemble with and without obs.virial.

    python benchmarks/virial_cost.py [V] [replicas] [steps] [energies_every]

Relaxes nothing: a built regular network (the (7,3), V = 792, by default; any (p, q) of
that V order behaves alike), uniform Gamma = 0.01, the energies every 5 steps (the default
run's 0.1 tau0 at dt 0.02). Runs with and without the virial observables alternate, three
of each, in one sitting; prints the LAMMPS loop times and their ratio (median over pairs).
"""

from __future__ import annotations

import statistics
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from springflow.dynamics import build_ensemble  # noqa: E402
from springflow.mesh import regular  # noqa: E402
from springflow.simulate import run_nve  # noqa: E402


def loop_seconds(mesh, replicas: int, steps: int, every: int, virial: bool,
                 workdir: Path) -> float:
    ens = build_ensemble(mesh.positions, mesh.bonds, {"kind": "uniform", "gamma": 0.01},
                         replicas=replicas, seed=1)
    res = run_nve(ens, dt=0.02, steps=steps, workdir=workdir, observables={"energies": every},
                  virial=virial, progress_s=None)
    return res.loop_seconds


def main(argv: list[str]) -> int:
    p, q = 7, 3
    replicas = int(argv[1]) if len(argv) > 1 else 4
    steps = int(argv[2]) if len(argv) > 2 else 20000
    every = int(argv[3]) if len(argv) > 3 else 5
    mesh = regular(p, q)
    pairs = []
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(3):
            on = loop_seconds(mesh, replicas, steps, every, True, Path(tmp) / f"on{k}")
            off = loop_seconds(mesh, replicas, steps, every, False, Path(tmp) / f"off{k}")
            pairs.append((on, off))
            print(f"pair {k}: with virial {on:.3f} s, without {off:.3f} s, ratio {on / off:.3f}")
    ratio = statistics.median(on / off for on, off in pairs)
    print(f"(7,3) V = {mesh.V}, {replicas} replicas, {steps} steps, energies every {every}: "
          f"loop time with the virial observables / without = {ratio:.3f} (median of 3)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
