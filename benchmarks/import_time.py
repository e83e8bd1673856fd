"""CPU seconds a workflow job's process spends before its stage's first line of work.

    python benchmarks/import_time.py [REPEATS]

A job's process (workflow/scripts/job.py, started by Snakemake's ``script:``) imports
Snakemake's script preamble (``snakemake.script``, which unpickles the job), the job
runner (``springflow.stages.job``) and its own stage's adapter module, then calls it. For
each stage this starts that many fresh interpreters and takes the user + system CPU of
each (``resource.getrusage`` of the child), reporting the median; beside it the bare
interpreter and numpy alone, measured in the same sitting, and the largest imports of the
NVE job by ``python -X importtime`` (cumulative microseconds).
"""

from __future__ import annotations

import re
import resource
import statistics
import subprocess
import sys

STAGES = {
    "nve": "springflow.stages.nve",
    "minimize": "springflow.stages.relaxation",
    "build/plan": "springflow.stages.files",
    "modes": "springflow.stages.modes",
    "work_precision/stability": "springflow.stages.numerics",
    "product": "springflow.products.base",
}


def cpu(code: str) -> float:
    """User + system CPU seconds of one fresh interpreter running ``code``."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run([sys.executable, "-c", code], check=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def median_cpu(code: str, repeats: int) -> float:
    return statistics.median(cpu(code) for _ in range(repeats))


def largest_imports(module: str, n: int = 8) -> list[tuple[str, int]]:
    err = subprocess.run([sys.executable, "-X", "importtime", "-c", f"import {module}"],
                         capture_output=True, text=True, check=True).stderr
    rows = []
    for line in err.splitlines():
        if m := re.match(r"import time:\s+\d+ \|\s+(\d+) \|(\s*)(\S+)", line):
            if len(m.group(2)) <= 3:  # top-level imports and their direct children
                rows.append((m.group(3), int(m.group(1))))
    return sorted(rows, key=lambda r: -r[1])[:n]


def main(argv: list[str]) -> None:
    repeats = int(argv[0]) if argv else 7
    print(f"median CPU of {repeats} fresh interpreters each (user + system, s)")
    print(f"  bare interpreter            {median_cpu('pass', repeats):.3f}")
    print(f"  numpy alone                 {median_cpu('import numpy', repeats):.3f}")
    print(f"  snakemake.script alone      {median_cpu('import snakemake.script', repeats):.3f}")
    for stage, module in STAGES.items():
        code = f"import snakemake.script, springflow.stages.job, {module}"
        print(f"  job of {stage:<22} {median_cpu(code, repeats):.3f}  ({module})")
    print("largest imports of the NVE job (cumulative, ms):")
    for name, us in largest_imports("springflow.stages.job, springflow.stages.nve"):
        print(f"  {name:<32} {us / 1000:.0f}")


if __name__ == "__main__":
    main(sys.argv[1:])
