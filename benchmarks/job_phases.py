"""Where one workflow job's wall time goes, phase by phase, measured around the functions
that do its work.

    snakemake --cores 1 TARGET --forcerun RULE --skip-script-cleanup   # keeps the job's script
    python benchmarks/job_phases.py .snakemake/scripts/tmpXXXX.job.py [--repeat 3] [--json PATH]

Runs the job's own script (``workflow/scripts/job.py`` with Snakemake's preamble, as
Snakemake ran it; it rewrites that job's outputs) in this process, ``--repeat`` times,
with a wall-clock timer around each of :data:`PHASES` and around the imports that precede
the stage (the job runner and stage modules); whether the job imported ``scipy.stats``
(about 0.5 to 0.9 s; a sequential design's NVE job no longer does) is reported. Reports,
per phase, the median over repeats of its summed seconds; a phase inside another
(``write_data`` inside ``run_nve``) is counted in both. The LAMMPS loops are the 'Loop
time' lines of the job's logs.
"""

from __future__ import annotations

import argparse
import functools
import importlib
import json
import runpy
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from workflow_share import LOOP  # noqa: E402 - the 'Loop time' reader of the benchmarks

PHASES = [("springflow.stages.nve", "run_scene_files"), ("springflow.simulate", "run_nve"),
          ("springflow.lammps.runner", "run_lammps"), ("springflow.lammps.datafile",
                                                       "write_data"),
          ("springflow.dynamics.ensemble", "build_ensemble"),
          ("springflow.batches", "merge_results"), ("springflow.batches", "collapse_of")]
"""(module, function) timed; every module that imported the function by name sees the
timed one."""


def _timed(acc: dict, key: str, fn):
    @functools.wraps(fn)
    def run(*a, **k):
        t = time.perf_counter()
        try:
            return fn(*a, **k)
        finally:
            acc[key] = acc.get(key, 0.0) + time.perf_counter() - t
    return run


def install(acc: dict) -> None:
    """Replace each phase's function by a timed one, in its module and in every loaded
    springflow module that holds it by name."""
    for mod, name in PHASES:
        fn = getattr(importlib.import_module(mod), name)
        timed = _timed(acc, name, fn)
        for m in [m for k, m in sys.modules.items() if k.startswith("springflow") and m]:
            if m.__dict__.get(name) is fn:
                setattr(m, name, timed)


def once(script: Path) -> dict:
    acc: dict[str, float] = {}
    t0 = time.perf_counter()
    importlib.import_module("springflow.stages.job")
    for mod, _ in PHASES:
        importlib.import_module(mod)
    acc["import stages"] = time.perf_counter() - t0
    install(acc)
    env = runpy.run_path(str(script), run_name="__main__")
    acc["total"] = time.perf_counter() - t0
    acc["scipy.stats imported (1 yes, 0 no)"] = float("scipy.stats" in sys.modules)
    logs = [Path(f) for f in env["snakemake"].output if str(f).endswith(".log")]
    acc["LAMMPS loops"] = sum(float(m[0]) for f in logs if f.is_file()
                              for m in LOOP.findall(f.read_text()))
    acc["outside LAMMPS loops"] = acc["total"] - acc["LAMMPS loops"]
    return acc


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="job_phases.py", description=__doc__.splitlines()[0])
    ap.add_argument("script", type=Path, help="a job script kept by --skip-script-cleanup")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--json", type=Path, default=None)
    a = ap.parse_args(argv)
    if not a.script.is_file():
        ap.error(f"{a.script}: no such job script")
    import subprocess

    runs = []
    for _ in range(a.repeat):  # a fresh interpreter each time: the imports are measured
        out = subprocess.run([sys.executable, __file__, "--one", str(a.script)],
                             capture_output=True, text=True, check=True)
        runs.append(json.loads(out.stdout.strip().splitlines()[-1]))
    keys = list(dict.fromkeys(k for r in runs for k in r))
    med = {k: statistics.median(r.get(k, 0.0) for r in runs) for k in keys}
    print("| phase | median s | runs |\n| --- | --- | --- |")
    for k in keys:
        print(f"| {k} | {med[k]:.3f} | {', '.join(f'{r.get(k, 0.0):.2f}' for r in runs)} |")
    if a.json:
        a.json.write_text(json.dumps({"script": str(a.script), "median": med, "runs": runs},
                                     indent=2) + "\n")
    return 0


if __name__ == "__main__":
    if sys.argv[1:2] == ["--one"]:
        import os

        real = os.dup(1)  # the job's log_to redirects stdout: the timings go to the real one
        acc = once(Path(sys.argv[2]))
        os.write(real, (json.dumps(acc) + "\n").encode())
        sys.exit(0)
    sys.exit(main())
