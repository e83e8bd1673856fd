"""What ``relaxation.force_free_below`` saves and moves, network by network, in one sitting.

    python benchmarks/minimize_stop.py RUN NAME [NAME ...] [--force-free 1e-13]
        [--config config.yaml --config config.paper.yaml] [--json PATH]

For each network NAME built in the finished run RUN (``RUN/results/meshes/NAME/mesh.npz``),
relaxes it twice with the relaxation the configs give (as the workflow's minimize job does,
:func:`springflow.stages.relaxation.relax_strategy`): as configured but without any
force-free stop (the "as configured" column), and with ``force_free_below`` set on every
network. The two alternate in order from network to network, so that a
drift of the machine's speed falls on both. Reports each one's wall seconds and iterations
(attempts, polish and probe), whether it reached dl_c, whether it is force-free and which
attempt it kept, and between the two the largest displacement of a particle, the relative
difference of the spring energy and the difference of the largest spring deformation.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402

from springflow.analysis.shape import bond_strain, spring_energy  # noqa: E402
from springflow.config import merged_config  # noqa: E402
from springflow.defaults import FORCE_FREE_SCOPE  # noqa: E402
from springflow.mesh.io import load_mesh  # noqa: E402
from springflow.relax import relax  # noqa: E402
from springflow.stages.relaxation import relax_strategy  # noqa: E402


def one(mesh, strategy) -> tuple[dict, np.ndarray]:
    with tempfile.TemporaryDirectory(prefix="minimize-stop-") as tmp:
        t = time.perf_counter()
        res = relax(mesh, strategy, tmp, on_unreached="ignore")
        wall = time.perf_counter() - t
    x = res.positions
    iters = res.iterations + (res.probe or {}).get("iterations", 0)
    return {"wall_seconds": wall, "iterations": iters, "reached": bool(res.reached),
            "force_free": bool(res.force_free), "best_attempt": res.best_attempt,
            "energy": spring_energy(x, mesh.bonds),
            "max_strain": float(np.abs(bond_strain(x, mesh.bonds)).max())}, x


def compare(mesh, strategy, force_free: float, flip: bool) -> dict:
    fast = replace(strategy, force_free_below=force_free)
    order = [("fast", fast), ("as configured", strategy)] if flip else \
        [("as configured", strategy), ("fast", fast)]
    out, pos = {}, {}
    for label, s in order:
        out[label], pos[label] = one(mesh, s)
    a, b = out["as configured"], out["fast"]
    out["max_displacement"] = float(np.abs(pos["fast"] - pos["as configured"]).max())
    out["energy_relative_difference"] = abs(b["energy"] - a["energy"]) / a["energy"] \
        if a["energy"] else abs(b["energy"])
    out["max_strain_difference"] = abs(b["max_strain"] - a["max_strain"])
    out["wall_ratio"] = b["wall_seconds"] / a["wall_seconds"]
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="minimize_stop.py", description=__doc__.splitlines()[0])
    ap.add_argument("run", type=Path)
    ap.add_argument("names", nargs="+")
    ap.add_argument("--force-free", type=float, default=1e-13)
    ap.add_argument("--config", type=Path, action="append", default=None)
    ap.add_argument("--json", type=Path, default=None)
    a = ap.parse_args(argv)
    cfg = merged_config(*(a.config or [ROOT / "config.yaml", ROOT / "config.paper.yaml"]))
    # the configured strategy without any force-free stop (nor its scope): the baseline
    strategy, _, _ = relax_strategy({k: v for k, v in (cfg.get("relaxation") or {}).items()
                                     if k not in ("force_free_below", *FORCE_FREE_SCOPE)})
    rows = {}
    print("| network | V | wall as configured, s | with the stop, s | ratio | iterations | "
          "kept attempt | max displacement, l0 | energy rel. diff. | max strain diff. |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for i, name in enumerate(a.names):
        npz = a.run / "results" / "meshes" / name / "mesh.npz"
        if not npz.is_file():
            ap.error(f"{npz}: no such built network")
        mesh = load_mesh(npz)
        r = compare(mesh, strategy, a.force_free, flip=bool(i % 2))
        rows[name] = {"V": mesh.V, **r}
        c, f = r["as configured"], r["fast"]
        print(f"| {name} | {mesh.V} | {c['wall_seconds']:.2f} | {f['wall_seconds']:.2f} | "
              f"{r['wall_ratio']:.3f} | {c['iterations']} / {f['iterations']} | "
              f"{c['best_attempt']} / {f['best_attempt']} | {r['max_displacement']:.1e} | "
              f"{r['energy_relative_difference']:.1e} | {r['max_strain_difference']:.1e} |",
              flush=True)
        if (c["reached"], c["force_free"]) != (f["reached"], f["force_free"]):
            print(f"  {name}: reached/force-free {c['reached']}/{c['force_free']} as "
                  f"configured, {f['reached']}/{f['force_free']} with the stop")
    tot = {k: sum(r[k]["wall_seconds"] for r in rows.values())
           for k in ("as configured", "fast")}
    print(f"\nall: {tot['as configured']:.1f} s as configured, {tot['fast']:.1f} s with "
          f"force_free_below = {a.force_free:g} ({tot['fast'] / tot['as configured']:.3f})")
    if a.json:
        a.json.write_text(json.dumps({"force_free_below": a.force_free, "networks": rows,
                                      "total_seconds": tot}, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
