"""Atom-steps spent on crumpling replicas after their own collapse, from a run's files.

    python benchmarks/after_collapse.py RESULTS [--json=PATH]

For every NVE job that halts (``halt_below``), each replica is integrated until its
retirement (``retired_at_step`` in run.json; the run's last step without retirement) and
collapses at the first row of its own ``rg.txt`` with R_g^2/R^2 below ``halt_below``. The
atom-steps between the two, over all the crumpling atom-steps, is what retirement is meant
to bring down (issue: at most 5%; 27% in the run before retirement). Beside it, what the
same jobs would have integrated without retirement (every replica until the job's last
step: the trajectories are the same up to each replica's retirement, so this is exact).
Everything is read from the run's own R_g files and run records.
"""

from __future__ import annotations

import json
import sys
from collections import defaultdict
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from springflow.lammps.outputs import read_ave_time_vector  # noqa: E402


def job_share(run: dict, results: Path) -> dict:
    """Integrated and after-collapse atom-steps of one halting job."""
    steps, v = read_ave_time_vector(results.parent / run["files"]["rg"])
    rg = v[:, :, 0]
    y = (rg / run["R"]) ** 2
    V, halt = run["V"], run["halt_below_rg2_over_R2"]
    end = run.get("retired_at_step") or [None] * rg.shape[1]
    total = after = 0
    # without retirement every replica runs to the job's last step (the halt, when the last
    # replica crosses, or the window): the same trajectories, so this is exact
    without = V * rg.shape[1] * run["steps_run"]
    after_without = 0
    for r in range(rg.shape[1]):
        stop = run["steps_run"] if end[r] is None else end[r]
        below = np.flatnonzero(y[:, r] < halt)
        total += V * stop
        if len(below):
            after += V * max(0, stop - int(steps[below[0]]))
            after_without += V * max(0, run["steps_run"] - int(steps[below[0]]))
    return {"integrated": total, "after_collapse": after, "without_retirement": without,
            "after_collapse_without_retirement": after_without}


def main(results: Path) -> dict:
    keys = ("integrated", "after_collapse", "without_retirement",
            "after_collapse_without_retirement")
    by_scene = defaultdict(lambda: dict.fromkeys(keys, 0) | {"jobs": 0})
    for f in sorted(results.glob("*/*/*/run.json")):
        run = json.loads(f.read_text())
        if not run.get("halt_below_rg2_over_R2") or "rg" not in run.get("files", {}):
            continue
        s = job_share(run, results)
        row = by_scene[run["scene"]]
        for k in keys:
            row[k] += s[k]
        row["jobs"] += 1
    tot = {k: sum(r[k] for r in by_scene.values()) for k in keys}
    out = {"scenes": dict(by_scene), **tot,
           "after_collapse_fraction": tot["after_collapse"] / max(tot["integrated"], 1),
           "after_collapse_fraction_without_retirement":
               tot["after_collapse_without_retirement"] / max(tot["without_retirement"], 1)}
    for name, r in sorted(by_scene.items()):
        print(f"{name:28s} {r['jobs']:4d} jobs {r['integrated']:.3g} atom-steps, "
              f"{r['after_collapse'] / max(r['integrated'], 1):.1%} after collapse")
    print(f"all halting jobs: {tot['integrated']:.3g} atom-steps, "
          f"{out['after_collapse_fraction']:.1%} after each replica's own collapse; without "
          f"retirement {tot['without_retirement']:.3g}, "
          f"{out['after_collapse_fraction_without_retirement']:.1%} after")
    return out


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if not a.startswith("--json=")]
    res = main(Path(args[0]))
    for a in sys.argv[1:]:
        if a.startswith("--json="):
            Path(a.split("=", 1)[1]).write_text(json.dumps(res, indent=2) + "\n")
