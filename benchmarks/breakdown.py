"""Where a run's time goes: job wall and CPU seconds by rule, by NVE scene and by product,
from the run's own ``benchmark:`` files, with the NVE atom-steps of each scene from its
run.json.

    python benchmarks/breakdown.py RESULTS [--json OUT] [--time TIME_V ... --rate R]
    python benchmarks/breakdown.py --measure-rate

With the run's ``/usr/bin/time -v`` reports (``--time``, one per invocation) and the bare
LAMMPS rate ``R`` (atom-steps per CPU-s) measured in the same sitting, also its
**efficiency**: the CPU the run's NVE atom-steps need at the bare rate over the two cores'
wall, sum(atom-steps) / R / (cores x wall) (``--cores``, default 2). ``--measure-rate``
measures R: an ensemble of 6 relaxed (7,0) networks (2952 atoms) integrated for 20,000
steps with no observable (``run_nve``), the atom-steps over LAMMPS's loop time, the median
of three runs.

Every rule writes a Snakemake benchmark file under RESULTS/benchmarks/ (springflow.layout
.BENCHMARKS); the first folder below it names the rule (``products/<product>.tsv``: the
product's own job). Prints one row per rule and one per NVE scene: jobs, summed job wall
seconds, CPU seconds, and their share of all jobs' CPU seconds. By product (with the
run's merged config, ``RESULTS/configs/*.yaml``): each product's own job, and each NVE job
split equally among the products that read its run (:func:`springflow.products.PRODUCTS`
``inputs``); the other stages' jobs (builds, relaxations, modes, ...) feed several products
and NVE jobs at once and are counted as ``upstream (shared)``.
"""

from __future__ import annotations

import collections
import csv
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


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
            row["run"] = f"results/{rel[1]}/{rel[2]}/{Path(rel[3]).stem}/run.json"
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

    out = {"jobs": len(rows), "cpu_s": total, "by_rule": group("rule"),
           "by_scene": group("scene")}
    config = run_config(results)
    if config is not None:
        out["by_product"] = by_product(results, rows, config, total)
    return out


def run_config(results: Path) -> dict | None:
    """The merged config the run wrote (``configs/<hash>.yaml``; the newest, if several)."""
    import yaml

    files = sorted((results / "configs").glob("*.yaml"), key=lambda f: f.stat().st_mtime)
    return yaml.safe_load(files[-1].read_text()) if files else None


def by_product(results: Path, rows: list[dict], config: dict, total: float) -> dict:
    """CPU seconds and atom-steps per product: its own job, and its share of each NVE job
    whose run it reads (split equally among the readers); the rest is shared upstream."""
    from springflow.products import PRODUCTS, enabled_products

    readers = collections.defaultdict(list)
    for name in enabled_products(config):
        for paths in PRODUCTS[name].inputs(config).values():
            for path in paths:  # a run read by two of a product's groups is read once
                if name not in readers[Path(path).as_posix()]:
                    readers[Path(path).as_posix()].append(name)
    g = collections.defaultdict(lambda: {"own_cpu_s": 0.0, "nve_jobs": 0, "nve_cpu_s": 0.0,
                                         "atom_steps": 0.0})
    for r in rows:
        if r["rule"].startswith("product "):
            g[r["rule"][len("product "):]]["own_cpu_s"] += r["cpu_s"]
        elif r["rule"] == "nve":
            names = readers.get(r["run"], [])
            for name in names or ["nve read by no product"]:
                g[name]["nve_jobs"] += 1
                g[name]["nve_cpu_s"] += r["cpu_s"] / max(1, len(names))
                g[name]["atom_steps"] += r["atom_steps"] / max(1, len(names))
        else:
            g["upstream (shared)"]["own_cpu_s"] += r["cpu_s"]
    return {k: {**v, "cpu_s": v["own_cpu_s"] + v["nve_cpu_s"],
                "cpu_share": (v["own_cpu_s"] + v["nve_cpu_s"]) / total}
            for k, v in sorted(g.items(), key=lambda kv: -(kv[1]["own_cpu_s"]
                                                         + kv[1]["nve_cpu_s"]))}


def bare_rate(repeats: int = 3) -> float:
    """Atom-steps per CPU-s of a bare LAMMPS NVE loop on this machine now (see above)."""
    import tempfile

    import numpy as np

    from springflow.dynamics import build_ensemble
    from springflow.mesh import regular
    from springflow.relax import relax
    from springflow.simulate import run_nve

    with tempfile.TemporaryDirectory() as tmp:
        m = regular(7, 0)
        x = relax(m, workdir=Path(tmp) / "relax").positions
        ens = build_ensemble(x, m.bonds, {"kind": "uniform", "gamma": 0.1}, 6, seed=1)
        rates = []
        for k in range(repeats):
            res = run_nve(ens, dt=0.01, steps=20000, workdir=Path(tmp) / f"run{k}")
            rates.append(len(ens.positions) * res.steps / res.loop_seconds)
    return float(np.median(rates))


def efficiency(b: dict, times: list[Path], rate: float, cores: int = 2) -> dict:
    """The run's efficiency: its NVE atom-steps at the bare ``rate`` over ``cores`` x its
    wall (the sum of the invocations' ``time -v`` reports)."""
    from springflow.reference import time_v

    wall = sum(time_v(t)["wall_seconds"] for t in times)
    steps = sum(v["atom_steps"] for v in b["by_scene"].values())
    need = steps / rate
    return {"atom_steps": steps, "bare_rate": rate, "bare_cpu_s": need, "wall_s": wall,
            "cores": cores, "efficiency": need / (cores * wall)}


def _values(argv: list[str], flag: str) -> list[str]:
    return [argv[i + 1] for i, a in enumerate(argv[:-1]) if a == flag]


def main(argv: list[str]) -> int:
    if "--measure-rate" in argv:
        print(f"bare LAMMPS rate: {bare_rate():.3g} atom-steps per CPU-s")
        return 0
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
    if "by_product" in b:
        print(f"\n{'product':32s} {'own CPU s':>9s} {'NVE jobs':>8s} {'NVE CPU s':>9s} "
              f"{'share':>6s} {'atom-steps':>11s}")
        for k, v in b["by_product"].items():
            print(f"{k:32s} {v['own_cpu_s']:9.1f} {v['nve_jobs']:8d} {v['nve_cpu_s']:9.1f} "
                  f"{100 * v['cpu_share']:5.1f}% {v['atom_steps']:11.3g}")
    if _values(argv, "--time") and _values(argv, "--rate"):
        e = efficiency(b, [Path(t) for t in _values(argv, "--time")],
                       float(_values(argv, "--rate")[0]),
                       int((_values(argv, "--cores") or [2])[0]))
        b["efficiency"] = e
        print(f"\nefficiency: {e['atom_steps']:.3g} NVE atom-steps at the bare "
              f"{e['bare_rate']:.3g} per CPU-s need {e['bare_cpu_s']:.0f} CPU-s; over "
              f"{e['cores']} x {e['wall_s']:.0f} s of wall: {100 * e['efficiency']:.0f}%")
    if "--json" in argv:
        Path(argv[argv.index("--json") + 1]).write_text(json.dumps(b, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
