"""Where a run's time goes: job wall and CPU seconds by rule and by NVE scene, from the
run's own ``benchmark:`` files, with the NVE atom-steps of each scene from its run.json.

    python benchmarks/breakdown.py RESULTS [--json OUT]

Every rule writes a Snakemake benchmark file under RESULTS/benchmarks/ (springflow.layout
.BENCHMARKS); the first folder below it names the rule (``products/<product>.tsv``: the
product's own job). Prints one row per rule and one per NVE scene: jobs, summed job wall
seconds, CPU seconds, and their share of all jobs' CPU seconds.
"""

from __future__ import annotations

import collections
import csv
import json
import sys
from pathlib import Path


def rows_of(results: Path) -> list[dict]:
    """One row per benchmark file: rule, scene (NVE jobs), wall s, CPU s, atom-steps."""
    out = []
    for tsv in sorted((results / "benchmarks").rglob("*.tsv")):
        rel = tsv.relative_to(results / "benchmarks").parts
        with open(tsv) as fh:
            recs = list(csv.DictReader(fh, delimiter="\t"))
        if not recs:
            continue
        r = recs[-1]
        row = {"rule": rel[0] if len(rel) > 1 else tsv.stem, "scene": None,
               "wall_s": float(r["s"]), "cpu_s": float(r.get("cpu_time") or 0.0),
               "atom_steps": 0}
        if row["rule"] == "nve":
            row["scene"] = rel[1]
            run = results / rel[1] / rel[2] / Path(rel[3]).stem / "run.json"
            if run.is_file():
                row["atom_steps"] = int((json.loads(run.read_text()).get("provenance") or {})
                                        .get("atom_steps") or 0)
        if row["rule"] == "products":
            row["rule"] = f"product {tsv.stem}"
        out.append(row)
    return out


def breakdown(results: Path) -> dict:
    rows = rows_of(results)
    total = sum(r["cpu_s"] for r in rows) or 1.0

    def group(key):
        g = collections.defaultdict(lambda: {"jobs": 0, "wall_s": 0.0, "cpu_s": 0.0,
                                             "atom_steps": 0})
        for r in rows:
            if r[key] is None:
                continue
            d = g[r[key]]
            d["jobs"] += 1
            for k in ("wall_s", "cpu_s", "atom_steps"):
                d[k] += r[k]
        return {k: {**v, "cpu_share": v["cpu_s"] / total}
                for k, v in sorted(g.items(), key=lambda kv: -kv[1]["cpu_s"])}

    return {"jobs": len(rows), "cpu_s": total, "by_rule": group("rule"),
            "by_scene": group("scene")}


def main(argv: list[str]) -> int:
    if len(argv) < 2 or not (Path(argv[1]) / "benchmarks").is_dir():
        print("breakdown.py: give the results/ folder of a finished run (it holds "
              "benchmarks/)", file=sys.stderr)
        return 2
    b = breakdown(Path(argv[1]))
    print(f"{b['jobs']} jobs, {b['cpu_s']:.0f} CPU-s of jobs")
    for title, key in (("rule", "by_rule"), ("NVE scene", "by_scene")):
        print(f"\n{title:32s} {'jobs':>5s} {'wall s':>9s} {'CPU s':>9s} {'share':>6s} "
              f"{'atom-steps':>11s}")
        for k, v in b[key].items():
            print(f"{k:32s} {v['jobs']:5d} {v['wall_s']:9.1f} {v['cpu_s']:9.1f} "
                  f"{100 * v['cpu_share']:5.1f}% {v['atom_steps']:11.3g}")
    if "--json" in argv:
        Path(argv[argv.index("--json") + 1]).write_text(json.dumps(b, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
