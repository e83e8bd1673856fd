"""Check every file of a results tree against the manifest of the job that wrote it.

    python -m springflow.verify [results]

Every stage job, product and the report write a manifest beside their record
(``<record>.sha256``, :mod:`springflow.integrity`) with the SHA-256 of every file they
wrote and the job's identity. This walks the whole tree given, resolving every path
against that tree only (never the current directory): each file a manifest lists must
match it, each manifest's identity must be that of its place in the tree (stage and
wildcards from the path), and each file no manifest lists is unverifiable. Snakemake's own
files (``benchmarks/``) and the kept configs (``configs/``, named by their hash) are not
springflow's records. A manifest entry that leaves the tree (an absolute path, ``..`` past
the root, a link out) is refused, never followed; a manifest made from inputs that are no
longer those of this tree (its ``inputs`` digests, :mod:`springflow.integrity`) is named.
Exit status 1 if any file differs, is missing, is of another job, was made from other
inputs or is unverifiable; 2 for a folder that is not a results tree.
"""

from __future__ import annotations

import sys
from pathlib import Path

from .cli import tool
from .integrity import SUFFIX, check_bytes, input_problems, inside, read_manifest, stage_of
from .io import CorruptFile

NOT_RECORDS = ("benchmarks", "configs")
"""Directories of a results tree that hold no job outputs of springflow's."""
SNAKEMAKE_MARKER = ".snakemake_timestamp"
"""The file Snakemake leaves in a job's directory output once the job has finished."""


def _entry_problem(m: Path, rel, entry, root: Path) -> str | None:
    """What is wrong with one file entry of the manifest ``m`` as written (not its bytes),
    or None: an entry is a relative path inside the tree with a sha256 and a size."""
    if not isinstance(rel, str) or not isinstance(entry, dict) or not isinstance(
            entry.get("sha256"), str) or not isinstance(entry.get("bytes"), int):
        return (f"{m}: entry {rel!r} is not a file entry (sha256 and bytes): not a manifest "
                "springflow wrote")
    path = Path(rel)
    if path.is_absolute() or not inside(m.parent / path, root):
        return (f"{m}: entry {rel!r} points outside the tree {root}: refused (a manifest "
                "vouches only for files of its own tree)")
    return None


def _identity_problem(m: Path, data: dict) -> str | None:
    record = data.get("record")
    have = data.get("identity") or {}
    if not isinstance(record, str) or not isinstance(have, dict):
        return f"{m}: its record or identity is malformed: not a manifest springflow wrote"
    found = stage_of(m.parent / record)
    if found is None:
        return None
    stage, w = found
    bad = [f"{k} {have.get(k)!r}, expected {v!r}" for k, v in
           {"stage": stage, **w}.items() if have.get(k) != v]
    return f"{m}: the manifest of another job ({'; '.join(bad)})" if bad else None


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
        if problem := _identity_problem(m, data):
            problems.append(problem)
        for problem in input_problems(m, data, root):
            problems.append(problem)
        for rel, entry in data["files"].items():
            if problem := _entry_problem(m, rel, entry, root):
                problems.append(problem)
                continue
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
        if r in covered or f.name == SNAKEMAKE_MARKER or any(s in r.parents for s in skip):
            continue
        problems.append(f"{f}: no manifest lists it (unverifiable: not written by a "
                        "springflow job, or written by an older springflow)")
    return checked, problems


def results_root(arg: Path) -> Path:
    """The results folder to verify: ``arg`` itself, or ``arg/results`` for a workflow
    directory. UserError when it is neither or holds no manifest."""
    from .cli import UserError

    if not arg.is_dir():
        raise UserError(f"{arg}: no such results folder")
    inner = arg / "results"
    if inner.is_dir() and not any(inner not in m.parents for m in arg.rglob("*" + SUFFIX)):
        arg = inner  # a workflow directory: every manifest lies in its results/
    if not any(arg.rglob("*" + SUFFIX)):
        raise UserError(f"{arg}: no manifest (*{SUFFIX}) in this folder: not a springflow "
                        "results tree, or its jobs have not run; give the results/ folder "
                        "of a run")
    return arg


@tool("springflow.verify")
def main(argv: list[str] | None = None) -> int:
    import argparse

    ap = argparse.ArgumentParser(prog="springflow.verify", description=__doc__.splitlines()[0])
    ap.add_argument("results", nargs="?", default="results", type=Path,
                    help="a results folder (or the workflow directory holding it)")
    root = results_root(ap.parse_args(argv).results)
    checked, problems = verify_tree(root)
    print("\n".join(problems) if problems else f"{checked} files match their manifests")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
