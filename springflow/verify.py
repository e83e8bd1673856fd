"""Check every file of a results tree against the manifest of the job that wrote it.

    python -m springflow.verify [results]

Every stage job, product and the report write a manifest beside their record
(``<record>.sha256``, :mod:`springflow.integrity`) with the SHA-256 of every file they
wrote and the job's identity. This walks the whole tree given, resolving every path
against that tree only (never the current directory): each file a manifest lists must
match it, each manifest's identity must be that of its place in the tree (stage and
wildcards from the path), and each file no manifest lists is unverifiable. Snakemake's own
files (``benchmarks/``) and the kept configs (``configs/``, named by their hash) are not
springflow's records. Exit status 1 if any file differs, is missing, is of another job or
is unverifiable.
"""

from __future__ import annotations

import sys
from pathlib import Path

from .integrity import SUFFIX, check_bytes, read_manifest, stage_of
from .io import CorruptFile

NOT_RECORDS = ("benchmarks", "configs")
"""Directories of a results tree that hold no job outputs of springflow's."""


def verify_tree(root: str | Path) -> tuple[int, list[str]]:
    """(files checked, problems) over every file under ``root`` (a ``results`` folder)."""
    root = Path(root)
    checked, problems, covered = 0, [], set()
    for m in sorted(root.rglob("*" + SUFFIX)):
        covered.add(m.resolve())
        try:
            data = read_manifest(m)
        except CorruptFile as exc:
            problems.append(str(exc))
            continue
        record = m.parent / data.get("record", "")
        found = stage_of(record)
        if found is not None:
            stage, w = found
            have = data.get("identity") or {}
            bad = [f"{k} {have.get(k)!r}, expected {v!r}" for k, v in
                   {"stage": stage, **w}.items() if have.get(k) != v]
            if bad:
                problems.append(f"{m}: the manifest of another job ({'; '.join(bad)})")
        for rel, entry in data["files"].items():
            path = m.parent / rel
            covered.add(path.resolve())
            checked += 1
            try:
                check_bytes(path, m, entry)
            except CorruptFile as exc:
                problems.append(str(exc))
    skip = [(root / d).resolve() for d in NOT_RECORDS]
    for f in sorted(p for p in root.rglob("*") if p.is_file()):
        r = f.resolve()
        if r in covered or any(s in r.parents for s in skip):
            continue
        problems.append(f"{f}: no manifest lists it (unverifiable: not written by a "
                        "springflow job, or written by an older springflow)")
    return checked, problems


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    root = Path(args[0] if args else "results")
    if not root.is_dir():
        print(f"springflow.verify: {root}: no such results folder", file=sys.stderr)
        return 2
    checked, problems = verify_tree(root)
    print("\n".join(problems) if problems else f"{checked} files match their manifests")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
