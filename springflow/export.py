"""Export a workflow run's trajectory: the run's data file and dump, each vouched for by
its job's manifest, as extended XYZ (:func:`springflow.trajectory.export_extxyz`).

    springflow export results/<scene>/<network>/<case>/run.json frames out.xyz [--replica R]
    python -m springflow.export ...
"""

from __future__ import annotations

import os
from pathlib import Path

from .trajectory import export_extxyz


def main(argv: list[str] | None = None) -> int:
    """``springflow export RUN_JSON DUMP OUT.xyz [--replica R]``: export a run's ``frames``
    or ``velocities`` dump as extended XYZ."""
    import argparse
    import sys

    ap = argparse.ArgumentParser(description=export_extxyz.__doc__.splitlines()[0])
    ap.add_argument("run", help="the run's run.json")
    ap.add_argument("dump", choices=["frames", "velocities"])
    ap.add_argument("out")
    ap.add_argument("--replica", type=int, default=None, help="one replica (0-based) alone")
    args = ap.parse_args(argv)
    try:
        data, dump, dt = run_files(args.run, args.dump)
        n = export_extxyz(data, dump, dt, args.out, args.replica)
    except (OSError, ValueError) as exc:
        print(f"springflow.export: {exc}", file=sys.stderr)
        return 2
    print(f"wrote {n} frames to {args.out}")
    return 0


def run_files(run_json: str | os.PathLike, kind: str) -> tuple[Path, Path, float]:
    """(data file, dump, dt) of a run's ``kind`` dump, paths resolved against the run's own
    results tree (not the current directory), each vouched for by the run's manifest.

    Raises
    ------
    ValueError
        Naming the run: no such dump, or a file its manifest does not vouch for."""
    from .integrity import checked, read_json

    run = Path(run_json)
    rec = read_json(run)
    if kind not in (rec.get("files") or {}):
        raise ValueError(f"{run}: the run recorded no {kind} dump (its observables: "
                         f"{sorted(rec.get('files') or {})}); add {kind} to the scene's "
                         "observables and rerun it")
    # the run names its files relative to the workflow's working directory: the directory
    # above the run that holds them
    base = next((d for d in [run.parent, *run.parents] if (d / rec["data"]).is_file()), None)
    if base is None:
        raise ValueError(f"{run}: its data file {rec['data']} is not in its results tree")
    data, dump = checked(base / rec["data"]), checked(base / rec["files"][kind])
    return data, dump, float(rec["dt"])


if __name__ == "__main__":
    raise SystemExit(main())
