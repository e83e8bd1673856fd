"""Which verdicts of the reproduction report depend on the seeds: two runs of one
configuration with different seed sets (config.yaml and the overlay config.seeds.yaml),
claim by claim, a flip marking the claim seed-sensitive.

    python -m springflow.seedcheck RUN_A RUN_B [--out docs/seed-robustness.json]

Each run's report is read through its manifest (``results/report/reproduction.json``).
"""

from __future__ import annotations

import sys
from pathlib import Path

from .layout import REPORT


def compare(a: dict, b: dict) -> dict:
    """Claim by claim: both verdicts and measured values, and ``flips``."""
    ib = {c["id"]: c for c in b["claims"]}
    rows = []
    for c in a["claims"]:
        d = ib.get(c["id"])
        if d is None:
            continue
        rows.append({"id": c["id"], "verdict_a": c["verdict"], "verdict_b": d["verdict"],
                     "measured_a": c["measured_value"], "measured_b": d["measured_value"],
                     "seed_sensitive": c["verdict"] != d["verdict"]})
    return {"claims": rows, "seed_sensitive": [r["id"] for r in rows if r["seed_sensitive"]],
            "compared": len(rows)}


def check(run_a: str | Path, run_b: str | Path) -> dict:
    """:func:`compare` of two workflow directories' reports, with their provenance."""
    from .integrity import read_json

    reps = [read_json(Path(r) / REPORT.format(ext="json")) for r in (run_a, run_b)]
    out = compare(*reps)
    out["runs"] = [{"config_hash": (r.get("provenance") or {}).get("config_hash"),
                    "commit": (r.get("provenance") or {}).get("commit")} for r in reps]
    return out


def main(argv: list[str] | None = None) -> int:
    import argparse

    from .io import write_json

    ap = argparse.ArgumentParser(prog="python -m springflow.seedcheck", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_a")
    ap.add_argument("run_b")
    ap.add_argument("--out", type=Path)
    args = ap.parse_args(argv)
    for run in (args.run_a, args.run_b):
        if not Path(run, "results").is_dir():
            print(f"springflow.seedcheck: {run}: not a workflow directory (no results/ "
                  "in it): give the folders two runs were made in", file=sys.stderr)
            return 2
    try:
        out = check(args.run_a, args.run_b)
        if args.out:
            write_json(args.out, out)
    except (OSError, ValueError) as exc:
        print(f"springflow.seedcheck: {exc}", file=sys.stderr)
        return 2
    print(f"{len(out['seed_sensitive'])} of {out['compared']} verdicts flip with the seeds: "
          f"{', '.join(out['seed_sensitive']) or 'none'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
