"""A table of every NVE run of a results tree, to query rather than open JSON files.

    springflow runs [WORKDIR] [--where 'gamma == 0.1'] [--sort=-max_rel_energy_error]
                    [--format table|csv|json] [--csv runs.csv]

One row per run (``results/<scene>/<network>/<case>/run.json``, each vouched for by its
manifest): scene, network, case, V, replicas, dt, steps, energy error against its
tolerance, halt, stress, LAMMPS and job timings (the job's Snakemake benchmark, where it
has one), and the run's path. :func:`runs` returns a pandas DataFrame where pandas is
installed (it comes with the SLURM executor plugin), else the rows as a list of dicts.
"""

from __future__ import annotations

import csv
import sys
from pathlib import Path

from .cli import tool

COLUMNS = ("scene", "network", "case", "disturbance", "gamma", "V", "replicas", "dt",
           "dt_from_budget", "steps",
           "steps_run", "halted", "max_rel_energy_error", "energy_tolerance", "status",
           "stress_free", "max_strain", "loop_seconds", "lammps_wall_seconds",
           "atom_steps_per_second", "job_seconds", "job_cpu_seconds", "job_max_rss_mb",
           "run")


def _benchmark(path: Path) -> dict:
    """The job's Snakemake benchmark (seconds, CPU time, peak memory), if any."""
    if not path.is_file():
        return {}
    with open(path) as fh:
        rows = list(csv.DictReader(fh, delimiter="\t"))
    if not rows:
        return {}
    r = rows[-1]

    def num(k):
        try:
            return float(r[k])
        except (KeyError, ValueError):
            return None
    return {"job_seconds": num("s"), "job_cpu_seconds": num("cpu_time"),
            "job_max_rss_mb": num("max_rss")}


def run_rows(workdir: str | Path = ".") -> list[dict]:
    """The rows of every run under ``workdir/results``, sorted by scene, network, case."""
    from . import layout
    from .integrity import read_json

    root = Path(workdir)
    rows = []
    for p in sorted((root / "results").glob("*/*/*/run.json")):
        rec = read_json(p)
        scene, network, case = p.parts[-4], p.parts[-3], p.parts[-2]
        prov = rec.get("provenance") or {}
        err, tol = rec.get("max_rel_energy_error"), rec.get("energy_tolerance")
        bench = root / layout.BENCHMARKS["nve"].format(scene=scene, network=network,
                                                       case=case)
        dist = rec.get("disturbance") or {}
        rows.append({
            "scene": scene, "network": network, "case": case,
            "disturbance": dist.get("kind"),
            # the case's strength as a number: Gamma, mu or the radial amplitude
            "gamma": next((dist[k] for k in ("gamma", "mu", "amplitude") if k in dist), None),
            "V": rec.get("V"),
            "replicas": rec.get("replicas"), "dt": rec.get("dt"),
            "dt_from_budget": rec.get("dt_from_budget"), "steps": rec.get("steps"),
            "steps_run": rec.get("steps_run"), "halted": rec.get("halted"),
            "max_rel_energy_error": err, "energy_tolerance": tol,
            "status": "ok" if err is not None and tol is not None and err <= tol
            else "over tolerance",
            "stress_free": rec.get("stress_free"), "max_strain": rec.get("max_strain"),
            "loop_seconds": prov.get("loop_seconds"),
            "lammps_wall_seconds": prov.get("wall_seconds"),
            "atom_steps_per_second": prov.get("atom_steps_per_second"),
            **{k: None for k in ("job_seconds", "job_cpu_seconds", "job_max_rss_mb")},
            **_benchmark(bench), "run": str(p.relative_to(root))})
    return rows


def runs(workdir: str | Path = "."):
    """Every run of a results tree as a pandas DataFrame (columns :data:`COLUMNS`), or as
    a list of dicts where pandas is not installed."""
    rows = run_rows(workdir)
    try:
        import pandas as pd
    except ImportError:
        return rows
    return pd.DataFrame(rows, columns=list(COLUMNS))


def write_csv(rows: list[dict], out: str | Path) -> None:
    from .io import atomic_path

    with atomic_path(out) as tmp, open(tmp, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(COLUMNS))
        w.writeheader()
        w.writerows(rows)


SHORT = ("scene", "network", "case", "gamma", "replicas", "dt", "steps_run",
         "max_rel_energy_error", "status", "job_seconds")
"""The columns of the table printed on a terminal (every column in CSV and JSON)."""
_OPS = {"==": lambda a, b: a == b, "!=": lambda a, b: a != b, "<": lambda a, b: a < b,
        "<=": lambda a, b: a <= b, ">": lambda a, b: a > b, ">=": lambda a, b: a >= b}


def _value(text: str):
    try:
        return float(text)
    except ValueError:
        return text.strip("'\"")


def where(rows: list[dict], expr: str) -> list[dict]:
    """The rows for which ``expr`` holds: ``column op value`` clauses joined by ``and``
    (op one of == != < <= > >=; a number compares as a number)."""
    import re

    from .cli import UserError

    clauses = []
    for part in re.split(r"\s+and\s+", expr.strip()):
        m = re.fullmatch(r"\s*(\w+)\s*(==|!=|<=|>=|<|>)\s*(.+?)\s*", part)
        if not m or m.group(1) not in COLUMNS:
            raise UserError(f"--where {expr!r}: each clause is 'column op value' with a "
                            f"column of {', '.join(COLUMNS)} and op one of ==, !=, <, <=, "
                            ">, >= (clauses joined by 'and')")
        clauses.append((m.group(1), _OPS[m.group(2)], _value(m.group(3))))

    def keep(r):
        for col, op, v in clauses:
            x = r.get(col)
            if x is None:
                return False
            try:
                if not op(float(x) if isinstance(v, float) else str(x), v):
                    return False
            except (TypeError, ValueError):
                return False
        return True
    return [r for r in rows if keep(r)]


def _cell(v) -> str:
    if isinstance(v, float):
        return f"{v:.4g}"
    return "" if v is None else str(v)


def print_table(rows: list[dict], columns=SHORT) -> None:
    """A readable fixed-width table of ``rows`` on stdout."""
    cells = [[_cell(r.get(c)) for c in columns] for r in rows]
    width = [max([len(c)] + [len(x[i]) for x in cells]) for i, c in enumerate(columns)]
    print("  ".join(c.ljust(w) for c, w in zip(columns, width, strict=True)))
    for x in cells:
        print("  ".join(v.ljust(w) for v, w in zip(x, width, strict=True)))


@tool("springflow.runtable")
def main(argv: list[str] | None = None) -> int:
    import argparse
    import json

    from .cli import UserError

    ap = argparse.ArgumentParser(prog="springflow.runtable",
                                 description=__doc__.splitlines()[0])
    ap.add_argument("workdir", nargs="?", default=".", type=Path)
    ap.add_argument("--csv", type=Path, default=None, help="write the table as CSV here")
    ap.add_argument("--format", choices=("table", "csv", "json"), default=None,
                    help="stdout format (default: a table on a terminal, CSV when piped)")
    ap.add_argument("--where", default=None,
                    help="keep the rows where this holds, e.g. 'gamma == 0.1 and scene == "
                         "ratio'")
    ap.add_argument("--sort", default=None, help="sort by this column (descending with a "
                                                 "leading '-': --sort=-max_rel_energy_error)")
    args = ap.parse_args(argv)
    if not (args.workdir / "results").is_dir():
        raise UserError(f"{args.workdir}: no results/ folder here (give the workflow "
                        "directory of a run)")
    rows = run_rows(args.workdir)
    if not rows:
        raise UserError(f"{args.workdir}/results: no NVE runs (no results/<scene>/<network>/"
                        "<case>/run.json): the workflow has not run its scenes yet")
    if args.where:
        rows = where(rows, args.where)
    if args.sort:
        key = args.sort.lstrip("-")
        if key not in COLUMNS:
            raise UserError(f"--sort {args.sort!r}: not a column ({', '.join(COLUMNS)})")
        have = sorted((r for r in rows if r.get(key) is not None), key=lambda r: r[key],
                      reverse=args.sort.startswith("-"))
        rows = have + [r for r in rows if r.get(key) is None]  # missing values last
    if args.csv:
        write_csv(rows, args.csv)
        print(f"wrote {len(rows)} runs to {args.csv}")
        return 0
    fmt = args.format or ("table" if sys.stdout.isatty() else "csv")
    if fmt == "json":
        print(json.dumps(rows, indent=1))
    elif fmt == "table":
        print_table(rows)
    else:
        w = csv.DictWriter(sys.stdout, fieldnames=list(COLUMNS))
        w.writeheader()
        w.writerows(rows)
    sys.stdout.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main())
