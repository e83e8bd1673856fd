"""Which LAMMPS jobs cost more as separate processes than their work: the case for grouping.

    python benchmarks/grouping.py RESULTS [--start S]

For every job of a rule that runs LAMMPS (its ``benchmark:`` file under
RESULTS/benchmarks/ paired with its LAMMPS working directory by the patterns of
:mod:`springflow.layout`): the job's wall time, the loop time of its LAMMPS logs ('Loop
time of T', the work) and the rest (job wall minus loops: the process's start, LAMMPS's
set-up, the job's reading and analysis and writing). Grouping jobs of one rule into one
process saves at most the per-process start, ``S`` CPU-s a job (default 0.64: an NVE
job's start measured by ``benchmarks/start_cost.py`` with omega_max given, 0.44, and
Snakemake's script preamble, 0.2, issue #41); what a job reads, analyses and writes it
does whether grouped or not. Prints per rule: jobs, summed job wall, loops and the rest,
the jobs whose rest exceeds their loops and whose start exceeds their loops, and the
bound on what grouping the whole rule would save as a share of the rule's job wall.
"""

from __future__ import annotations

import argparse
import statistics
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from workflow_share import LOOP  # noqa: E402

from springflow import layout  # noqa: E402
from springflow.integrity import path_pattern  # noqa: E402
from springflow.pipeline import STAGES  # noqa: E402

STAGE_RULE = {"search": "stress_free_search", "method": "stress_free_method"}
"""The rules (their ``benchmark:`` keys in layout.BENCHMARKS) not named as their stage."""
WORKDIR = {STAGE_RULE.get(name, name): st.workdir for name, st in STAGES.items()
           if st.workdir}
"""The LAMMPS working directory of each rule that runs LAMMPS (the stage registry's)."""


def jobs(results: Path) -> list[dict]:
    """One row per finished LAMMPS job: rule, wall s, loop s (LAMMPS logs; None where the
    stage does not keep its working directory: search, method, relax_path), name."""
    root = results.parent
    rules = [(rule, path_pattern(layout.BENCHMARKS[rule]), wd) for rule, wd in WORKDIR.items()]
    out = []
    for tsv in sorted(results.glob("benchmarks/**/*.tsv")):
        path = tsv.relative_to(root).as_posix()
        rule, m, workdir = next(((r, m, wd) for r, rx, wd in rules if (m := rx.match(path))),
                                (None, None, None))
        rows = tsv.read_text().splitlines() if m else []
        if len(rows) < 2:
            continue
        lammps = root / workdir.format(**m.groupdict())
        loops = (sum(float(t.group(1)) for lg in sorted(lammps.rglob("*.log"))
                     for t in LOOP.finditer(lg.read_text(errors="replace")))
                 if lammps.is_dir() else None)
        out.append({"rule": rule, "name": tsv.relative_to(results / "benchmarks").as_posix(),
                    "wall": float(rows[-1].split("\t")[0]), "loops": loops})
    return out


def table(rows: list[dict], start: float) -> list[str]:
    lines = ["| rule | jobs | job wall s | loops s | rest s | median rest s | "
             "rest > loops | start > loops | grouping saves at most |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for rule in WORKDIR:
        rs = [r for r in rows if r["rule"] == rule]
        if not rs:
            continue
        wall = sum(r["wall"] for r in rs)
        saves = f"{start * (len(rs) - 1):.1f} s ({100 * start * (len(rs) - 1) / wall:.1f}%)"
        if any(r["loops"] is None for r in rs):  # logs not kept: the job wall is the bound
            lines.append(f"| {rule} | {len(rs)} | {wall:.1f} | logs not kept | – | – | – | "
                         f"{sum(start > r['wall'] for r in rs)} (of job wall) | {saves} |")
            continue
        rest = [r["wall"] - r["loops"] for r in rs]
        lines.append(
            f"| {rule} | {len(rs)} | {wall:.1f} | {sum(r['loops'] for r in rs):.1f} | "
            f"{sum(rest):.1f} | {statistics.median(rest):.2f} | "
            f"{sum(x > r['loops'] for x, r in zip(rest, rs, strict=True))} | "
            f"{sum(start > r['loops'] for r in rs)} | {saves} |")
    return lines


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results", type=Path, help="a run's results/ folder")
    ap.add_argument("--start", type=float, default=0.64,
                    help="CPU-s a job's process costs before its work (default 0.64)")
    args = ap.parse_args(argv[1:])
    start = args.start
    rows = jobs(args.results)
    if not rows:
        print(f"no finished LAMMPS job under {args.results}", file=sys.stderr)
        return 1
    print("\n".join(table(rows, start)))
    small = sorted((r for r in rows if r["loops"] is not None
                    and r["wall"] - r["loops"] > r["loops"]),
                   key=lambda r: r["loops"])
    for r in small[:10]:
        print(f"  {r['name']}: wall {r['wall']:.2f} s, loops {r['loops']:.3f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
