"""Compare the products of two result trees field by field: numbers bitwise, strings and
structure exactly, provenance and timing fields excepted.

Usage::

    python -m springflow.compare OLD_DIR NEW_DIR [--config config.yaml]

``OLD_DIR`` and ``NEW_DIR`` are workflow directories (each holding ``results/``) or results
folders. Every ``results/figures/*.json`` and ``results/report/reproduction.json`` is
compared, each first checked against its manifest (a hand-edited product is refused); a
folder that does not exist or holds no products is an error, never "identical". With
``--config``, network aliases of that config (``regular_7_0``) are read as their canonical
names (``regular_p7_q0``) in both trees, in strings and in keys, so a tree written before
results were keyed by canonical names compares with one written after. Absolute paths
into a tree (in messages) are read relative to it. Exit status 1 if anything differs.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
from pathlib import Path

from .cli import tool

IGNORED = frozenset({"provenance", "config_hash", "lammps_version", "lammps_command",
                     "wall_seconds", "loop_seconds", "atom_steps_per_second",
                     "build_seconds", "workdir", "products", "linear_algebra"})
"""Keys whose values are provenance or timing (``products`` of the report: its input
paths; ``linear_algebra``: the machine's BLAS kernels); every ``*_seconds`` key is a
timing too (:func:`ignored`)."""


def ignored(key) -> bool:
    """Whether a key holds provenance or a measured time (of the machine, not the run)."""
    return key in IGNORED or (isinstance(key, str) and key.endswith("_seconds"))


def _renamer(aliases: dict[str, str]):
    if not aliases:
        return lambda s: s
    pattern = re.compile(r"(?<![\w])(" + "|".join(map(re.escape, sorted(aliases, key=len,
                                                                      reverse=True)))
                         + r")(?![\w])")
    return lambda s: pattern.sub(lambda m: aliases[m.group(1)], s)


def diff(old, new, rename=lambda s: s, where: str = "") -> tuple[list[str], int]:
    """(differences, numbers compared) between two parsed JSON values."""
    if isinstance(old, dict) and isinstance(new, dict):
        o = {rename(k): v for k, v in old.items() if not ignored(k)}
        n = {rename(k): v for k, v in new.items() if not ignored(k)}
        out, count = [], 0
        for k in sorted(set(o) - set(n)):
            out.append(f"{where}/{k}: removed")
        for k in sorted(set(n) - set(o)):
            out.append(f"{where}/{k}: added")
        for k in sorted(set(o) & set(n)):
            d, c = diff(o[k], n[k], rename, f"{where}/{k}")
            out += d
            count += c
        return out, count
    if isinstance(old, list) and isinstance(new, list):
        if len(old) != len(new):
            return [f"{where}: length {len(old)} -> {len(new)}"], 0
        out, count = [], 0
        for i, (a, b) in enumerate(zip(old, new, strict=True)):
            d, c = diff(a, b, rename, f"{where}[{i}]")
            out += d
            count += c
        return out, count
    if isinstance(old, bool) or isinstance(new, bool) or old is None or new is None:
        return ([] if old is new or old == new else [f"{where}: {old!r} -> {new!r}"]), 0
    if isinstance(old, (int, float)) and isinstance(new, (int, float)):
        same = (type(old) is type(new) and old == new) or (
            isinstance(old, float) and isinstance(new, float) and math.isnan(old)
            and math.isnan(new))
        return ([] if same else [f"{where}: {old!r} -> {new!r}"]), 1
    if isinstance(old, str) and isinstance(new, str):
        return ([] if rename(old) == rename(new) else [f"{where}: {old!r} -> {new!r}"]), 0
    return [f"{where}: {type(old).__name__} {old!r} -> {type(new).__name__} {new!r}"], 0


def results_of(root: Path) -> Path:
    """The ``results`` folder of ``root``: a workflow directory (holding ``results/``) or
    a results folder itself. UserError for a folder that is neither."""
    from .cli import UserError

    root = Path(root)
    if not root.is_dir():
        raise UserError(f"{root}: no such folder (give a workflow directory holding "
                        "results/, or a results folder)")
    if (root / "figures").is_dir() or (root / "report").is_dir():
        return root
    if (root / "results").is_dir():
        return root / "results"
    raise UserError(f"{root}: neither a workflow directory (no results/) nor a results "
                    "folder (no figures/ or report/)")


def product_files(root: Path) -> dict[str, Path]:
    """{name: path} of the products and the report of a tree, each checked against its
    manifest (a hand-edited product is refused, not compared). UserError for a tree with
    none."""
    from .cli import UserError
    from .integrity import checked

    res = results_of(root)
    files = {p.name: p for p in sorted((res / "figures").glob("*.json"))}
    report = res / "report" / "reproduction.json"
    if report.is_file():
        files["report/reproduction.json"] = report
    if not files:
        raise UserError(f"{root}: no products (no {res}/figures/*.json and no report): "
                        "nothing to compare")
    for p in files.values():
        checked(p)
    return files


def normalize(data, root: Path, rename=lambda s: s):
    """``data`` with absolute paths into ``root`` made relative and names renamed."""
    prefix = f"{Path(root).resolve()}/"

    def fix(s: str) -> str:
        return rename(s.replace(prefix, ""))

    if isinstance(data, dict):
        return {fix(k): normalize(v, root, rename) for k, v in data.items()}
    if isinstance(data, list):
        return [normalize(v, root, rename) for v in data]
    return fix(data) if isinstance(data, str) else data


def compare(old_root: Path, new_root: Path, aliases: dict[str, str] | None = None
            ) -> tuple[list[str], bool]:
    """Lines of a comparison report and whether the trees agree."""
    rename = _renamer(aliases or {})
    old, new = product_files(old_root), product_files(new_root)
    lines, ok = [], True
    for name in sorted(set(old) | set(new)):
        if name not in new or name not in old:
            lines.append(f"{name}: only in {'old' if name in old else 'new'}")
            ok = False
            continue
        d, count = diff(normalize(json.loads(old[name].read_text()), old_root, rename),
                        normalize(json.loads(new[name].read_text()), new_root, rename))
        if d:
            ok = False
            lines.append(f"{name}: {len(d)} differences ({count} numbers compared)")
            lines += [f"  {x}" for x in d[:50]]
        else:
            lines.append(f"{name}: identical ({count} numbers compared bitwise)")
    return lines, ok


@tool("springflow.compare")
def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="springflow.compare",
                                 description=__doc__.splitlines()[0])
    ap.add_argument("old", type=Path, help="workflow directory (or its results/ folder)")
    ap.add_argument("new", type=Path, help="workflow directory (or its results/ folder)")
    ap.add_argument("--config", type=Path, help="config whose network aliases to normalize")
    args = ap.parse_args(argv)
    aliases = {}
    if args.config:
        from .configfiles import load_config_file
        from .networks import aliases as config_aliases

        aliases = config_aliases(load_config_file(args.config))
    lines, ok = compare(args.old, args.new, aliases)
    print("\n".join(lines))
    print("all products identical" if ok else "products differ")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
