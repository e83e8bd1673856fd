"""The reproduction report rebuilt from a tree's product JSONs alone, no run.

    python -m springflow.report.rebuild reference/paper-fidelity

Reads ``DIR/products/*.json``, each checked against ``DIR/products/SHA256SUMS`` (the
checksums the ship wrote; ``sha256sum -c`` reads the same file), evaluates every claim of
the current code on them and writes ``DIR/reproduction.{md,html,json}``, its figure links
pointing at ``products/`` and its commands carrying the run's ``--configfile`` files. The
provenance of the report it replaces is kept, with the commit that rebuilt it. A new claim
over a reading a shipped product holds needs this, not a run of the paper config.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from ..cli import UserError, tool

SUMS = "SHA256SUMS"
"""The checksum file beside a shipped tree's products (``sha256sum`` format)."""


def write_sums(products: Path) -> Path:
    """Write ``products/SHA256SUMS`` for every file in ``products`` (sorted, relative)."""
    from ..io import atomic_path, sha256

    products = Path(products)
    lines = [f"{sha256(p)}  {p.name}" for p in sorted(products.iterdir())
             if p.is_file() and p.name != SUMS]
    out = products / SUMS
    with atomic_path(out) as tmp:
        tmp.write_text("\n".join(lines) + "\n")
    return out


def checked_products(products: Path) -> dict[str, dict]:
    """{product: parsed JSON} of ``products/*.json``, each file's SHA-256 matched against
    ``SHA256SUMS`` first (a file is trusted because its checksum matched, not because it
    parsed)."""
    from ..io import CorruptFile, sha256

    products = Path(products)
    sums = products / SUMS
    if not sums.is_file():
        raise UserError(f"{sums}: no checksums of the shipped products (ship writes them)")
    want = {}
    for line in sums.read_text().splitlines():
        digest, _, name = line.partition("  ")
        want[name] = digest
    out = {}
    for p in sorted(products.glob("*.json")):
        if want.get(p.name) != sha256(p):
            raise CorruptFile(f"{p}: its sha256 is not the one in {sums} (changed after it "
                              "was shipped, or not shipped)")
        out[p.stem] = json.loads(p.read_text())
    return out


def rebuild(ref: Path) -> dict:
    """The report of the current code on the products of ``ref`` (nothing written)."""
    from . import build_report

    ref = Path(ref)
    products = checked_products(ref / "products")
    prov = json.loads((ref / "provenance.json").read_text()) if (
        ref / "provenance.json").is_file() else {}
    files = tuple(Path(f).name for f in prov.get("config_files", [])
                  if Path(f).name != "config.yaml")
    rep = build_report({k: f"products/{k}.json" for k in products}, products,
                       figures="products", configfiles=files)
    return rep


def write(ref: Path, why: str | None = None) -> dict:
    """Rebuild the report of ``ref`` and write it (md, html, json) in place. With ``why``
    (what changed in the code), ``provenance.json`` gains a ``rebuilds`` entry: the commit,
    the counts before and after, and every verdict that changed, with ``why`` as the reason
    where the measured value is the same."""
    from ..io import atomic_path, write_json
    from ..provenance import source_state
    from . import SUMMARY, to_html, to_markdown, write_summary

    ref = Path(ref)
    rep = rebuild(ref)
    old = json.loads((ref / "reproduction.json").read_text()) if (
        ref / "reproduction.json").is_file() else {}
    rep["provenance"] = {**(old.get("provenance") or {}),
                         "rebuilt_from_products_by": source_state()[0]}
    rep["summary_figure"] = SUMMARY
    rep["summary_figure_review"] = write_summary(rep, ref / SUMMARY)
    text = to_markdown(rep)
    for name, content in (("reproduction.md", text), ("reproduction.html", to_html(text))):
        with atomic_path(ref / name) as tmp:
            tmp.write_text(content)
    write_json(ref / "reproduction.json", rep)
    if why and (ref / "provenance.json").is_file():
        from .changes import verdict_changes

        changes = verdict_changes(old, json.loads(json.dumps(rep)))
        for ch in changes:
            if ch["previous"] is not None and ch["previous_measured"] == ch["measured"]:
                ch["why"] = why
        prov = json.loads((ref / "provenance.json").read_text())
        prov.setdefault("rebuilds", []).append({
            "commit": rep["provenance"]["rebuilt_from_products_by"], "why": why,
            "counts_before": old.get("counts"), "counts": rep["counts"],
            "changes": changes})
        prov["counts"] = rep["counts"]
        write_json(ref / "provenance.json", prov)
    return rep


def differences(ref: Path) -> list[str]:
    """The claims whose shipped row differs from the one the current code gives on the
    shipped products (empty: the shipped report is current)."""
    ref = Path(ref)
    have = json.loads((ref / "reproduction.json").read_text())
    want = json.loads(json.dumps(rebuild(ref)))  # as written: JSON types
    out = []
    old = {c["id"]: c for c in have.get("claims", [])}
    for c in want["claims"]:
        if c["id"] not in old:
            out.append(f"claim {c['id']}: not in the shipped report")
        elif old[c["id"]] != c:
            keys = sorted(k for k in set(c) | set(old[c["id"]])
                          if c.get(k) != old[c["id"]].get(k))
            out.append(f"claim {c['id']}: {', '.join(keys)} differ")
    for k in ("counts", "counts_by_kind", "reconciliation", "readings"):
        if have.get(k) != want.get(k):
            out.append(f"the report's {k} differ")
    return out


@tool("springflow.report.rebuild")
def main(argv: list[str] | None = None) -> int:
    import argparse

    ap = argparse.ArgumentParser(prog="springflow.report.rebuild",
                                 description=__doc__.splitlines()[0])
    ap.add_argument("dir", type=Path, help="a shipped tree (reference/paper-fidelity)")
    ap.add_argument("--check", action="store_true",
                    help="only say whether the shipped report is current")
    ap.add_argument("--why", default=None,
                    help="what changed in the code: recorded with the changed verdicts in "
                         "provenance.json (rebuilds)")
    args = ap.parse_args(argv)
    if not (args.dir / "products").is_dir():
        raise UserError(f"{args.dir}: no products/ folder (give a shipped tree such as "
                        "reference/paper-fidelity)")
    if args.check:
        diff = differences(args.dir)
        print("\n".join(diff) if diff else "the shipped report is current")
        return 1 if diff else 0
    rep = write(args.dir, args.why)
    c = rep["counts"]
    print(f"rebuilt {args.dir}/reproduction.*: {c['agrees']} agree, {c['disagrees']} "
          f"disagree, {c['inconclusive']} inconclusive, {c['not comparable']} not comparable")
    return 0


if __name__ == "__main__":
    sys.exit(main())
