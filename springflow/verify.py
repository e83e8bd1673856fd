"""Check every file of a results tree against the checksum its writer recorded.

    python -m springflow.verify [results]

The build, relaxation and NVE jobs record the SHA-256 of the files they write that other
jobs read (``topology.json``, ``relax.json``, ``run.json``: ``checksums``); the readers
check them. This walks a whole tree, so a damaged file that no job would read again (a
build's ``network.data``) is found too. Exit status 1 if any file differs or is missing.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from .io import sha256

RECORDS = ("topology.json", "relax.json", "run.json")


def verify_tree(root: str | Path) -> tuple[int, list[str]]:
    """(files checked, problems) over every record under ``root``."""
    checked, problems = 0, []
    for name in RECORDS:
        for rec_path in sorted(Path(root).rglob(name)):
            try:
                rec = json.loads(rec_path.read_text())
            except ValueError as exc:
                problems.append(f"{rec_path}: not valid JSON ({exc})")
                continue
            base = rec_path.parent
            files = {Path(p).name: p for p in [*(rec.get("files") or {}).values(),
                                               rec.get("data") or ""] if p}
            for fname, digest in (rec.get("checksums") or {}).items():
                # run records name their files relative to the working directory
                path = Path(files[fname]) if fname in files else base / fname
                if not path.is_absolute() and not path.exists():
                    path = Path(root).parent / path
                checked += 1
                if not path.is_file():
                    problems.append(f"{path}: missing (recorded in {rec_path})")
                elif sha256(path) != digest:
                    problems.append(f"{path}: changed after it was written (recorded in "
                                    f"{rec_path})")
    return checked, problems


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    root = Path(args[0] if args else "results")
    checked, problems = verify_tree(root)
    print("\n".join(problems) if problems else f"{checked} files match their checksums")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
