"""The stress-free study's continuation methods at the paper's sizes, run once and recorded.

    python -m springflow.stress_free_scale targets config.continuation.yaml
    python -m springflow.stress_free_scale record RUNDIR --out docs/stress-free-scale.json

``targets`` prints the method files of the continuation methods that the overlay's
``method_sizes`` asks for (so only they run); ``record`` summarises a run of them: per
method and V, the networks tried within the budget, how many reached max strain <= 1e-9
unfolded (R_g/R >= 0.9) with a 95% Wilson interval, the CPU time, and where each path
ended (fraction of the path, why it stopped, singular values vanishing, the seven-fold
count, whether sigma_min^2 fell linearly: a fold). The results page shows the record.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from . import layout
from .cli import UserError, tool  # noqa: I001 - the one error convention

METHODS = ("continuation", "continuation_stars")


def targets(config: dict) -> list[str]:
    """The method files of the continuation methods at the config's ``method_sizes``."""
    sizes = (config.get("stress_free_study") or {}).get("method_sizes") or []
    return [layout.METHOD.format(method=m, size=v) for m in METHODS for v in sizes]


def summary(rec: dict) -> dict:
    """One (method, V) record of a method job: counts, interval, CPU, where paths ended."""
    from .defaults import FOLDED_RG_OVER_R
    from .products.stress_free_study import continuation_ends, method_summary

    rows = rec["rows"]
    s = method_summary(rec["method"], rec["V"], rows, "stress_free", "cpu_seconds")
    ends = continuation_ends(rows)
    stops = [r["stop"] for r in rows]
    return {**{k: s[k] for k in ("method", "V", "tried", "stress_free",
                                 "stress_free_spherical", "spherical_low", "spherical_high",
                                 "cpu_seconds")},
            "cpu_budget_s": rec["cpu_budget_s"], "folded_rg_over_R": FOLDED_RG_OVER_R,
            "stops": {k: stops.count(k) for k in sorted(set(stops))},
            "path_end_median": float(np.median(ends["path_end"])) if rows else None,
            "path_end_range": [float(min(ends["path_end"])), float(max(ends["path_end"]))]
            if rows else None,
            "ended_in_fold": ends.get("ended_in_fold"),
            "n7_range": [min(ends["n7"]), max(ends["n7"])] if rows else None,
            "sigma_vanishing": ends.get("sigma_vanishing"),
            "self_stress_transverse": _transverse(rows, ends),
            "seeds": [r["seed"] for r in rows]}


def _transverse(rows: list[dict], ends: dict) -> dict | None:
    """Of the paths that did not reach t = 1: how many end with the nearest self-stress
    transverse to the path (its overlap with dl more than twice a random one's, a limit
    point), and the overlap over the random one's, median and range."""
    r = [x for x, row in zip(ends.get("self_stress_overlap_over_random") or [], rows,
                             strict=True) if x is not None and not row["stress_free"]]
    if not r:
        return None
    return {"transverse": int(sum(x > 2.0 for x in r)), "of": len(r),
            "median_over_random": float(np.median(r)),
            "range_over_random": [float(min(r)), float(max(r))]}


def record(rundir: Path, config: dict, overlay: str = "config.continuation.yaml") -> dict:
    """Every (method, V) of ``targets(config)`` under ``rundir``, each checked against its
    manifest (the bytes its job wrote, the job the config calls for); ``overlay``: the
    config file that made ``config`` from config.yaml, named in the record."""
    from .integrity import read_json

    out, commits = [], set()
    for rel in targets(config):
        f = Path(rundir) / rel
        if not f.is_file():
            raise FileNotFoundError(f"{f}: not run (run the targets first)")
        rec = read_json(f, config)  # its manifest vouches for the bytes and the job
        commits.add((rec.get("provenance") or {}).get("commit"))
        out.append(summary(rec))
    return {"config": overlay, "methods": out,
            "commit": ", ".join(sorted(c[:12] for c in commits if c)) or None}


def page_lines(doc: dict) -> list[str]:
    """The results page's section for a record."""
    from .products.page import table

    rows = [[m["method"], m["V"], m["tried"], f"{m['stress_free_spherical']}",
             f"[{m['spherical_low']:.2f}, {m['spherical_high']:.2f}]", f"{m['cpu_seconds']:.0f}",
             f"{m['path_end_median']:.3f} ({m['path_end_range'][0]:.3f} to "
             f"{m['path_end_range'][1]:.3f})",
             ", ".join(f"{k} {v}" for k, v in m["stops"].items()),
             f"{m['ended_in_fold']} of {m['tried'] - m['stress_free']}",
             "–" if not m["self_stress_transverse"] else
             f"{m['self_stress_transverse']['transverse']} of {m['self_stress_transverse']['of']}"
             f" ({m['self_stress_transverse']['median_over_random']:.1f})",
             f"{m['n7_range'][0]} to {m['n7_range'][1]}"] for m in doc["methods"]]
    return ["### Stress-free continuation at the paper's sizes", "",
            f"Rest-length continuation (`{doc['config']}`, commit {doc['commit']}), within "
            "each (method, V)'s CPU budget: networks tried, how many reached max strain "
            "≤ 1e-9 unfolded (R_g/R ≥ 0.9) with their 95% Wilson interval, and where the "
            "paths ended (fraction of the path, why; how many ended with σ_min² falling "
            "linearly in t, and with the nearest self-stress w transverse to the path, "
            "|w·dl|/|dl| more than twice the 1/√E of a random direction: both mark a fold, "
            "a limit point, rather than a symmetric bifurcation).", "",
            *table(["method", "V", "tried", "stress-free, unfolded", "95% Wilson", "CPU-s",
                    "path end, median (range)", "stops", "σ_min² linear (fold fit)",
                    "self-stress transverse (overlap / random, median)", "seven-fold"],
                   rows), ""]


@tool("springflow.stress_free_scale")
def main(argv: list[str] | None = None) -> int:
    from .config import merged_config

    ap = argparse.ArgumentParser(prog="springflow.stress_free_scale",
                                 description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    t = sub.add_parser("targets", help="the continuation method files to run")
    t.add_argument("overlay", type=Path)
    r = sub.add_parser("record", help="summarise a run of them")
    r.add_argument("rundir", type=Path)
    r.add_argument("--overlay", type=Path, default=Path("config.continuation.yaml"))
    r.add_argument("--out", type=Path, required=True)
    args = ap.parse_args(argv)
    if args.cmd == "record" and not args.rundir.is_dir():
        raise UserError(f"{args.rundir}: no such run folder (run the targets there first: "
                        "`python -m springflow.stress_free_scale targets OVERLAY`)")
    cfg = merged_config(Path(__file__).resolve().parents[1] / "config.yaml", args.overlay)
    if args.cmd == "targets":
        print(" ".join(targets(cfg)))
        return 0
    from .io import write_json

    write_json(args.out, record(args.rundir, cfg, args.overlay.name))
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
