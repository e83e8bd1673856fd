"""Share of the default workflow's CPU time spent inside LAMMPS loops, and where the rest goes.

    /usr/bin/time -v snakemake --cores 2 2> time.txt   # from an empty results/
    python benchmarks/workflow_share.py results time.txt [.snakemake/log/<run>.snakemake.log]

Sums the 'Loop time of T on N procs' lines of every LAMMPS log under results/ (T x N
CPU-seconds) and divides by the CPU time (user + system, children included) that
/usr/bin/time reports. With the Snakemake log of the run (default: the newest under
.snakemake/log/), also prints each rule's jobs and summed job wall time beside the LAMMPS
runs and loop time under that rule's output directories.
"""

from __future__ import annotations

import collections
import datetime
import re
import sys
from pathlib import Path

LOOP = re.compile(r"^Loop time of ([\d.eE+-]+) on (\d+) procs", re.M)

# output directory (first component under results/) -> rule that ran LAMMPS there
RULE_OF_DIR = {"relaxed": "minimize", "work_precision": "work_precision_network",
               "stability": "stability_cases"}


def lammps_loops(results: Path) -> dict[str, tuple[float, int]]:
    """{rule: (loop CPU-seconds, runs)} over the LAMMPS logs under ``results``."""
    out: dict[str, list] = collections.defaultdict(lambda: [0.0, 0])
    for log in results.rglob("*.log"):
        top = log.relative_to(results).parts[0]
        rule = RULE_OF_DIR.get(top, "nve")
        for m in LOOP.finditer(log.read_text(errors="replace")):
            out[rule][0] += float(m.group(1)) * int(m.group(2))
            out[rule][1] += 1
    return {k: (v[0], v[1]) for k, v in out.items()}


def cpu_seconds(time_file: Path) -> tuple[float, float]:
    text = time_file.read_text()
    user = float(re.search(r"User time \(seconds\): ([\d.]+)", text).group(1))
    system = float(re.search(r"System time \(seconds\): ([\d.]+)", text).group(1))
    wall = re.search(r"Elapsed \(wall clock\) time.*: ([\d:.]+)", text).group(1)
    parts = [float(x) for x in wall.split(":")]
    wall_s = sum(p * 60 ** k for k, p in enumerate(reversed(parts)))
    return user + system, wall_s


def rule_wall(snakemake_log: Path) -> dict[str, tuple[int, float]]:
    """{rule: (jobs, summed wall seconds)} from a Snakemake log (1 s time stamps); the NVE
    rules of every scene (``nve_<scene>``) as one, ``nve``."""
    stamp = re.compile(r"^\[(\w{3} \w{3}\s+\d+ [\d:]+ \d{4})\]")
    start, rule_of = {}, {}
    jobs: dict[str, list] = collections.defaultdict(lambda: [0, 0.0])
    ts, rule = None, None
    for line in snakemake_log.read_text(errors="replace").splitlines():
        if m := stamp.match(line):
            ts = datetime.datetime.strptime(m.group(1), "%a %b %d %H:%M:%S %Y")
        elif m := re.match(r"(?:local)?(?:rule|checkpoint) (\S+):", line):
            rule = "nve" if m.group(1).startswith("nve_") else m.group(1)  # one per scene
        elif (m := re.match(r"\s+jobid: (\d+)", line)) and rule:
            start[m.group(1)], rule_of[m.group(1)], rule = ts, rule, None
        elif (m := re.match(r"Finished jobid: (\d+)", line)) and m.group(1) in start:
            r = rule_of[m.group(1)]
            jobs[r][0] += 1
            jobs[r][1] += (ts - start[m.group(1)]).total_seconds()
    return {k: (v[0], v[1]) for k, v in jobs.items()}


def main(argv: list[str]) -> None:
    results, time_file = Path(argv[0]), Path(argv[1])
    loops = lammps_loops(results)
    loop = sum(v[0] for v in loops.values())
    runs = sum(v[1] for v in loops.values())
    cpu, wall = cpu_seconds(time_file)
    print(f"wall {wall:.0f} s, CPU {cpu:.0f} s, LAMMPS loops {loop:.0f} CPU-s over {runs} "
          f"runs: {100 * loop / cpu:.1f}% of the CPU time")
    if len(argv) > 2:
        log = Path(argv[2])
    else:
        logs = sorted((results.parent / ".snakemake" / "log").glob("*.snakemake.log"))
        log = logs[-1] if logs else None
    if log is None:
        return
    walls = rule_wall(log)
    print(f"\nper rule ({log.name}): jobs, summed job wall time, LAMMPS runs and loop time\n")
    print("| rule | jobs | job wall s | LAMMPS runs | LAMMPS loop s | outside loops s |")
    print("| --- | --- | --- | --- | --- | --- |")
    for r in sorted(walls, key=lambda k: -walls[k][1]):
        n, w = walls[r]
        lp, lr = loops.get(r, (0.0, 0))
        print(f"| {r} | {n} | {w:.0f} | {lr} | {lp:.0f} | {w - lp:.0f} |")
    print(f"| **total** | {sum(v[0] for v in walls.values())} | "
          f"{sum(v[1] for v in walls.values()):.0f} | {runs} | {loop:.0f} | "
          f"{sum(v[1] for v in walls.values()) - loop:.0f} |")


if __name__ == "__main__":
    main(sys.argv[1:])
