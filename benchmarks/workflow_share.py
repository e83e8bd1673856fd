"""Share of the default workflow's CPU time spent inside LAMMPS loops.

    /usr/bin/time -v snakemake --cores 2 2> time.txt   # from an empty results/
    python benchmarks/workflow_share.py results time.txt

Sums the 'Loop time of T on N procs' lines of every LAMMPS log under results/ (T x N
CPU-seconds) and divides by the CPU time (user + system) that /usr/bin/time reports.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path


def lammps_loop_cpu_seconds(results: Path) -> tuple[float, int]:
    total, runs = 0.0, 0
    for log in results.rglob("*.log"):
        for m in re.finditer(r"^Loop time of ([\d.eE+-]+) on (\d+) procs", log.read_text(
                errors="replace"), re.M):
            total += float(m.group(1)) * int(m.group(2))
            runs += 1
    return total, runs


def cpu_seconds(time_file: Path) -> tuple[float, float]:
    text = time_file.read_text()
    user = float(re.search(r"User time \(seconds\): ([\d.]+)", text).group(1))
    system = float(re.search(r"System time \(seconds\): ([\d.]+)", text).group(1))
    wall = re.search(r"Elapsed \(wall clock\) time.*: ([\d:.]+)", text).group(1)
    parts = [float(x) for x in wall.split(":")]
    wall_s = sum(p * 60 ** k for k, p in enumerate(reversed(parts)))
    return user + system, wall_s


if __name__ == "__main__":
    loop, runs = lammps_loop_cpu_seconds(Path(sys.argv[1]))
    cpu, wall = cpu_seconds(Path(sys.argv[2]))
    print(f"wall {wall:.0f} s, CPU {cpu:.0f} s, LAMMPS loops {loop:.0f} CPU-s over {runs} "
          f"runs: {100 * loop / cpu:.1f}% of the CPU time")
