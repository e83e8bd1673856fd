"""The reproduction report: each quantitative claim of the paper beside the measurement.

Every verdict is computed by :func:`verdict` from the product JSONs and the claim's stated
tolerance; nothing is written by hand. The claims are data (:mod:`.claims`); the
rendering to markdown and html is :mod:`.render`.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

VERDICTS = ("agrees", "disagrees", "not measured", "not comparable")


@dataclass(frozen=True)
class Tolerance:
    """How close a measurement must be to the paper's value to agree.

    kind: "abs" (|m - p| <= value + 2 u), "rel" (|m - p| <= value |p| + 2 u),
    "log" (|log10(m/p)| <= value), "max" (m <= p + value: the paper gives a bound).
    """

    kind: str
    value: float

    def describe(self) -> str:
        return {"abs": f"|measured - paper| <= {self.value:g} + 2 uncertainty",
                "rel": f"|measured - paper| <= {self.value:g} x |paper| + 2 uncertainty",
                "log": f"|log10(measured / paper)| <= {self.value:g}",
                "max": f"measured <= paper + {self.value:g}"}[self.kind]


def verdict(measured: float | None, paper: float, tol: Tolerance,
            uncertainty: float | None = None) -> tuple[str, str]:
    """(verdict, reason): 'agrees', 'disagrees' or 'not measured'."""
    if measured is None or (isinstance(measured, float) and not math.isfinite(measured)):
        return "not measured", "the workflow's products hold no finite value for it"
    u = 0.0 if uncertainty is None or not math.isfinite(uncertainty) else float(uncertainty)
    m, p = float(measured), float(paper)
    if tol.kind == "abs":
        ok, dev = abs(m - p) <= tol.value + 2 * u, abs(m - p)
    elif tol.kind == "rel":
        ok, dev = abs(m - p) <= tol.value * abs(p) + 2 * u, abs(m - p) / abs(p)
    elif tol.kind == "log":
        ok = m > 0 and p > 0 and abs(math.log10(m / p)) <= tol.value
        dev = abs(math.log10(m / p)) if m > 0 and p > 0 else float("inf")
    elif tol.kind == "max":
        ok, dev = m <= p + tol.value, m - p
    else:
        raise ValueError(f"unknown tolerance kind {tol.kind!r}")
    if ok:
        return "agrees", ""
    return "disagrees", (f"measured {m:.4g} vs paper {p:.4g} (deviation {dev:.3g}) fails "
                         f"{tol.describe()}")


@dataclass(frozen=True)
class Claim:
    id: str
    section: str
    claim: str
    paper_value: float
    tolerance: Tolerance
    product: str
    measure: Callable[[dict], tuple[float | None, float | None, str]]
    note: str = ""
    readings: Callable[[dict], list[Reading]] | None = None
    not_comparable: str = ""
    """Why the paper's value cannot be compared with any measurement (verdict
    ``not comparable``); its readings still compare what can be."""
    kind: str | Callable[[dict], str] = "physics"
    """``identity`` for a claim that holds by construction (V = 10T + 2, f = 0, the
    curvature of a stress-free network); ``physics`` otherwise; or a function of the
    products that decides."""
    """More readings of the claim beside the primary one (``measure`` against
    ``paper_value``): other definitions of the quantity, or the same measurement against
    another prediction (e.g. the equipartition value for the run's protocol)."""


@dataclass(frozen=True)
class Reading:
    """One reading of a claim: a precise definition, its measurement and the value it is
    judged against (``reference``: the paper's value or a prediction for that reading)."""

    definition: str
    measured: float | None
    uncertainty: float | None
    reference: float
    tolerance: Tolerance
    unit: str = ""
    reference_is: str = "paper"


def _reading_row(r: Reading) -> dict:
    v, reason = verdict(r.measured, r.reference, r.tolerance, r.uncertainty)

    def fin(x):
        return None if x is None or not math.isfinite(x) else float(x)

    return {"definition": r.definition, "measured_value": fin(r.measured),
            "uncertainty": fin(r.uncertainty), "unit": r.unit,
            "reference_value": r.reference, "reference_is": r.reference_is,
            "tolerance": r.tolerance.describe(), "verdict": v, "reason": reason}


def _load(product_jsons: dict[str, str]) -> dict:
    return {k: json.loads(Path(v).read_text()) for k, v in product_jsons.items()
            if Path(v).is_file()}


def build_report(product_jsons: dict[str, str], products: dict | None = None) -> dict:
    """Evaluate every claim against the product JSONs {product name: path} (``products``:
    the same, already read)."""
    if products is None:
        products = _load(product_jsons)
    claims = []
    for c in CLAIMS:
        try:
            m, u, how = c.measure(products)
        except (KeyError, IndexError, TypeError, ValueError) as exc:
            m, u, how = None, None, f"not available ({type(exc).__name__}: {exc})"
        v, reason = verdict(m, c.paper_value, c.tolerance, u)
        if c.not_comparable:
            v, reason = "not comparable", c.not_comparable
        readings = [_reading_row(Reading(f"primary: {how}" if how else "primary", m, u,
                                         c.paper_value, c.tolerance, UNITS[c.id]))]
        if c.not_comparable:
            readings[0].update(verdict=v, reason=reason)
        if c.readings is not None:
            try:
                readings += [_reading_row(r) for r in c.readings(products)]
            except (KeyError, IndexError, TypeError, ValueError) as exc:
                readings.append({"definition": "further readings", "measured_value": None,
                                 "uncertainty": None, "unit": UNITS[c.id],
                                 "reference_value": None, "reference_is": "",
                                 "tolerance": "", "verdict": "not measured",
                                 "reason": f"{type(exc).__name__}: {exc}"})
        try:
            kind = c.kind(products) if callable(c.kind) else c.kind
        except (KeyError, IndexError, TypeError, ValueError):
            kind = "physics"
        claims.append({"id": c.id, "section": c.section, "claim": c.claim, "kind": kind,
                       "paper_value": c.paper_value,
                       "measured_value": None if m is None or not math.isfinite(m) else m,
                       "uncertainty": None if u is None or not math.isfinite(u) else u,
                       "tolerance": {"kind": c.tolerance.kind, "value": c.tolerance.value,
                                     "rule": c.tolerance.describe()},
                       "unit": UNITS[c.id], "product": c.product, "how": how,
                       "note": c.note,
                       "command": f"snakemake --cores 2 results/figures/{c.product}.json",
                       "verdict": v, "reason": reason, "readings": readings,
                       "readings_agreeing": [r["definition"] for r in readings
                                             if r["verdict"] == "agrees"]})
    counts = {k: sum(c["verdict"] == k for c in claims) for k in VERDICTS}
    by_kind = {kind: {k: sum(c["verdict"] == k for c in claims if c["kind"] == kind)
                      for k in VERDICTS}
               for kind in ("physics", "identity")}
    return {"claims": claims, "counts": counts, "counts_by_kind": by_kind,
            "products": product_jsons, "replicas": _replicas(products)}


def _replicas(products: dict) -> dict:
    """The replica counts behind the statistical claims, per product (min and max)."""
    out = {}
    for name, key in (("crumpling", "collapse"), ("energy_ratio", "cases"),
                      ("speeds", "cases"), ("speeds_gaussian", "cases")):
        rows = (products.get(name) or {}).get(key) or []
        reps = [r["replicas"] for r in rows if "replicas" in r]
        if reps:
            out[name] = {"min": min(reps), "max": max(reps), "runs": len(reps)}
    return out


from .claims import CLAIMS, UNITS  # noqa: E402
from .render import to_html, to_markdown  # noqa: E402

__all__ = ["CLAIMS", "Claim", "Reading", "Tolerance", "build_report", "to_html", "to_markdown",
           "verdict", "write_report"]


def write_report(product_jsons: dict[str, str], md: str, html: str, out_json: str,
                 config: dict | None = None) -> dict:
    """Build the report from the product JSONs (each read once), add the provenance block
    (the LAMMPS versions behind the products), and write it as md, html and json, each
    atomically."""
    from ..io import atomic_path, write_json
    from ..provenance import provenance

    products = _load(product_jsons)
    rep = build_report(product_jsons, products)
    versions = set()
    for p in products.values():
        v = (p.get("provenance") or {}).get("lammps_version")
        versions.update([v] if isinstance(v, str) else v or [])
    rep["provenance"] = provenance(config, (versions.pop() if len(versions) == 1
                                            else sorted(versions) or None))
    text = to_markdown(rep)
    for path, content in ((md, text), (html, to_html(text))):
        with atomic_path(path) as tmp:
            tmp.write_text(content)
    write_json(out_json, rep)
    return rep
