"""The reproduction report: each quantitative claim of the paper beside the measurement.

Every verdict is computed by :func:`verdict` from the product JSONs and the claim's stated
tolerance; nothing is written by hand. The claims are data (:mod:`.claims`); the
rendering to markdown and html is :mod:`.render`.
"""

from __future__ import annotations

import math
from pathlib import Path

from .bands import reasoning
from .base import KINDS, VERDICTS, Claim, Reading, Tolerance, interval, verdict
from .claims import CLAIMS
from .render import to_html, to_markdown


def _band(tol: Tolerance, paper: float) -> list:
    lo, hi = tol.band(paper)
    return [lo if math.isfinite(lo) else None, hi if math.isfinite(hi) else None]


def _interval(m, u, own=None) -> list | None:
    if m is None or not math.isfinite(m):
        return None
    return list(interval(m, u) if own is None else own)


def _reading_row(r: Reading) -> dict:
    v, reason = verdict(r.measured, r.reference, r.tolerance, r.uncertainty, r.lower_bound,
                        r.interval)

    def fin(x):
        return None if x is None or not math.isfinite(x) else float(x)

    return {"definition": r.definition, "measured_value": fin(r.measured),
            "uncertainty": fin(r.uncertainty), "unit": r.unit,
            "reference_value": r.reference, "reference_is": r.reference_is,
            "tolerance": r.tolerance.describe(),
            "band": _band(r.tolerance, r.reference),
            "interval": _interval(r.measured, r.uncertainty, r.interval),
            "own_interval": r.interval is not None,
            "lower_bound": r.lower_bound, "setup": r.setup,
            "verdict": v, "reason": reason}


def _load(product_jsons: dict[str, str], config: dict | None = None) -> dict:
    """The product JSONs that exist, each vouched for by its product's manifest (with
    ``config``: made with the options ``config`` gives its product)."""
    from ..integrity import read_json
    from ..io import CorruptFile

    out = {}
    for k, v in product_jsons.items():
        if Path(v).is_file():
            out[k] = read_json(v, config)
            if config is not None:
                check_options(k, v, config)
            if not isinstance(out[k], dict):
                raise CorruptFile(f"{v}: not a product record (a JSON "
                                  f"{type(out[k]).__name__}, not an object)")
    return out


def check_options(name: str, path: str, config: dict) -> None:
    """A product read by the report was made with the options ``config`` gives it (its
    manifest's params are the hash of them): one made under another config and copied in
    with its manifest is refused, naming the file."""
    from ..integrity import find_manifest, params_hash
    from ..io import CorruptFile
    from ..products import PRODUCTS

    if name not in PRODUCTS:
        return
    m, data, _ = find_manifest(path)
    have = (data.get("identity") or {}).get("params")
    want = params_hash(PRODUCTS[name].options(config))
    if have != want:
        raise CorruptFile(f"{path}: its manifest {m} is of another job (params {have!r}, "
                          f"expected {want!r}): the product was made with other options "
                          "(another config) or copied from elsewhere; delete it and rerun")


def _primary(c: Claim, table: list[dict]) -> dict | None:
    """The table row the claim's primary selects: the first row of the first selector
    that finds one."""
    for sel in c.primaries:
        if (r := next((r for r in table if sel.matches(r, c.product)), None)) is not None:
            return r
    return None


def _further(c: Claim, table: list[dict], primary: dict | None) -> list[Reading]:
    """The readings the claim's selectors find beside its primary, each row once, against
    its own reference where it carries one, else the claim's paper value and band."""
    out, seen = [], {id(primary)}
    for sel in c.readings:
        for r in table:
            if id(r) in seen or not sel.matches(r, c.product):
                continue
            seen.add(id(r))
            ref = r.get("reference")
            tol = c.tolerance if ref is None else Tolerance(*ref["tolerance"])
            out.append(Reading(r["how"], r["value"], r["uncertainty"],
                               c.paper_value if ref is None else ref["value"], tol,
                               r.get("unit") or c.unit,
                               "paper" if ref is None else ref["is"], r["lower_bound"],
                               sel.setup or r["setup"], _own(r)))
    return out


def _own(row: dict) -> tuple[float, float] | None:
    """A table row's own 95% interval (``interval``), where it records one."""
    iv = row.get("interval")
    return None if not iv or row.get("value") is None else (float(iv[0]), float(iv[1]))


def _missing(c: Claim, table: list[dict]) -> str:
    errors = [r["how"] for r in table if r["observable"] == "error"
              and r["product"] in {s.product or c.product for s in c.primaries}]
    return "no reading in the products' tables" + (f" ({'; '.join(errors)})" if errors else "")


def _kind(c: Claim, table: list[dict]) -> str:
    if c.identity_when is not None:
        r = next((r for r in table if c.identity_when.matches(r, c.product)), None)
        if r is not None and r["value"]:
            return "identity"
    return c.kind


def build_report(product_jsons: dict[str, str], products: dict | None = None,
                 figures: str = "../figures", configfiles: tuple[str, ...] = ()) -> dict:
    """Evaluate every claim against the product JSONs {product name: path} (``products``:
    the same, already read): each claim's selectors pick its readings from the products'
    table (:func:`springflow.products.tables.table`). ``figures``: where the report's
    figure links point (relative to the report); ``configfiles``: the ``--configfile``
    files of the run, written into every claim's command."""
    from ..products.tables import table as readings_table

    if products is None:
        products = _load(product_jsons)
    table = readings_table(products)
    claims = [_claim_record(c, table, configfiles) for c in CLAIMS]
    changed = _changes_from_previous(claims)
    replicas = _replicas(products)
    for c in claims:  # the replicas behind each statistical verdict, beside it
        r = replicas.get(c["product"])
        c["replicas"] = None if r is None else {"min": r["min"], "max": r["max"]}
        c["few_replicas"] = bool(r is not None and r["min"] < FEW_REPLICAS)
    counts = {k: sum(c["verdict"] == k for c in claims) for k in VERDICTS}
    by_kind = {kind: {k: sum(c["verdict"] == k for c in claims if c["kind"] == kind)
                      for k in VERDICTS}
               for kind in KINDS}
    # a claim that reuses another's measurement is not an independent agreement
    by_kind["physics_independent"] = {
        k: sum(c["verdict"] == k for c in claims if c["kind"] == "physics"
               and not c["depends_on"]) for k in VERDICTS}
    return {"claims": claims, "counts": counts, "counts_by_kind": by_kind,
            "figures": figures,
            "changed_from_previous_primary": changed,
            "reconciliation": reconciliation(claims),
            "products": product_jsons, "replicas": replicas, "readings": table}


def _claim_record(c, table: list[dict], configfiles: tuple[str, ...]) -> dict:
    """One claim's record: its primary reading's verdict (an equivalence test against the
    paper's band), its further readings, and what it selects from the readings table."""
    prim = _primary(c, table)
    m, u, how, lower, own = (None, None, _missing(c, table), False, None) \
        if prim is None else (prim["value"], prim["uncertainty"], prim["how"],
                              prim["lower_bound"], _own(prim))
    v, reason = verdict(m, c.paper_value, c.tolerance, u, lower, own)
    if c.not_comparable:
        v, reason = "not comparable", c.not_comparable
    readings = [_reading_row(Reading(f"primary: {how}" if how else "primary", m, u,
                                     c.paper_value, c.tolerance, c.unit,
                                     lower_bound=lower, setup="paper", interval=own))]
    if c.not_comparable:
        readings[0].update(verdict=v, reason=reason)
    readings += [_reading_row(r) for r in _further(c, table, prim)]
    return {"id": c.id, "section": c.section, "claim": c.claim,
            "kind": _kind(c, table),
            "paper_value": c.paper_value,
            "measured_value": m, "uncertainty": u,
            "no_uncertainty": c.exact or None,
            "theorem": c.theorem or None,
            "words": c.words or None,
            "band_reasoning": reasoning(c.words) if c.words else None,
            "band": _band(c.tolerance, c.paper_value),
            "interval": _interval(m, u, own), "own_interval": own is not None,
            "lower_bound": lower,
            "tolerance": {"kind": c.tolerance.kind, "value": c.tolerance.value,
                          "rule": c.tolerance.describe()},
            "unit": c.unit, "product": c.product, "how": how,
            "selects": {"primary": [s.describe() for s in c.primaries],
                        "readings": [s.describe() for s in c.readings]},
            "quote": c.quote, "statistic": c.statistic,
            "depends_on": list(c.depends_on),
            "note": c.note,
            "command": "snakemake --cores 2 " + "".join(
                f"--configfile {f} " for f in configfiles)
            + f"results/figures/{c.product}.json",
            "verdict": v, "reason": reason, "readings": readings,
            "readings_agreeing": [r["definition"] for r in readings
                                  if r["verdict"] == "agrees"]}


def _changes_from_previous(claims: list[dict]) -> list[dict]:
    """Set each claim's ``previous_primary`` (its previous primary definition's reading,
    when the claim names one) and list the claims whose verdict that change moved."""
    changed = []
    for c, rec in zip(CLAIMS, claims, strict=True):
        old = next((r for r in rec["readings"][1:] if c.previous
                    and r["definition"].startswith(c.previous)), None)
        rec["previous_primary"] = None if old is None else {
            "definition": old["definition"], "verdict": old["verdict"],
            "measured_value": old["measured_value"]}
        if old is not None and old["verdict"] != rec["verdict"]:
            changed.append({"id": c.id, "from": old["verdict"], "to": rec["verdict"],
                            "previous": old["definition"], "primary": rec["how"]})
    return changed


def reconciliation(claims: list[dict]) -> list[dict]:
    """One row per disagreement: the readings under which the paper's number reproduces
    (agree with it), or none, with the claim's note (its one line of physics)."""
    out = []
    for c in claims:
        if c["verdict"] != "disagrees":
            continue
        fits = [r["definition"] for r in c["readings"][1:] if r["verdict"] == "agrees"
                and r.get("reference_value") == c["paper_value"]
                and r.get("setup") == "paper"]
        sensitivity = [r["definition"] for r in c["readings"][1:] if r["verdict"] == "agrees"
                       and r.get("reference_value") == c["paper_value"]
                       and r.get("setup") != "paper"]
        out.append({"id": c["id"], "claim": c["claim"], "measured": c["measured_value"],
                    "paper": c["paper_value"], "reproduces_under": fits,
                    "agrees_under_sensitivity_readings": sensitivity,
                    "why": c["note"] or c["reason"]})
    return out


FEW_REPLICAS = 10
"""A statistical verdict resting on fewer replicas per run than this is flagged beside it."""


def _replicas(products: dict) -> dict:
    """The replica counts behind the statistical claims, per product (min and max)."""
    from ..products import PRODUCTS
    from ..products.base import replica_counts

    out = {}
    for name, product in PRODUCTS.items():
        if (counts := replica_counts(product, products.get(name))) is not None:
            out[name] = counts
    return out


__all__ = ["CLAIMS", "Claim", "Reading", "Tolerance", "build_report", "to_html", "to_markdown",
           "verdict", "write_report"]


SUMMARY = "reproduction.summary.png"
"""The report's summary figure, beside it (every claim against its band)."""


def write_summary(rep: dict, png: str) -> list[str]:
    """Draw the report's summary figure (:func:`springflow.plotting.claims.plot_claims`)
    to ``png`` (atomically); returns what the figure review finds in it."""
    import matplotlib.pyplot as plt

    from ..io import atomic_path
    from ..plotting.claims import plot_claims
    from ..plotting.review import review

    fig = plot_claims(rep)
    found = review(fig)
    with atomic_path(png) as tmp:
        fig.savefig(tmp, format="png", dpi=150, bbox_inches="tight")
    plt.close(fig)
    return found


def write_report(product_jsons: dict[str, str], md: str, html: str, out_json: str,
                 config: dict | None = None, summary_png: str | None = None) -> dict:
    """Build the report from the product JSONs (each read once), add the provenance block
    (the LAMMPS versions behind the products), and write it as md, html and json, each
    atomically, with its summary figure (``summary_png``; default :data:`SUMMARY` beside
    ``md``)."""
    from ..io import atomic_path, write_json
    from ..provenance import provenance

    products = _load(product_jsons, config)
    rep = build_report(product_jsons, products)
    versions = set()
    for p in products.values():
        v = (p.get("provenance") or {}).get("lammps_version")
        versions.update([v] if isinstance(v, str) else v or [])
    rep["provenance"] = provenance(config, (versions.pop() if len(versions) == 1
                                            else sorted(versions) or None))
    summary_png = summary_png or str(Path(md).with_name(SUMMARY))
    rep["summary_figure"] = Path(summary_png).name
    rep["summary_figure_review"] = write_summary(rep, summary_png)
    text = to_markdown(rep)
    for path, content in ((md, text), (html, to_html(text))):
        with atomic_path(path) as tmp:
            tmp.write_text(content)
    write_json(out_json, rep)
    return rep


def report_job(job) -> dict:
    """The workflow job of the report (:mod:`springflow.stages.job`): every product's JSON
    among its inputs."""
    out, products = job.output, job.input["products"]
    products = [products] if isinstance(products, str) else products
    return write_report({Path(p).stem: p for p in products}, out["md"], out["html"],
                        out["json"], config=job.config, summary_png=out["summary"])
