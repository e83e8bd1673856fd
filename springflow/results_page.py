"""The results page: what a run measured, written from its product JSONs and report.

    python -m springflow.results_page [WORKDIR] [--out docs/results.md] [--title TEXT]
        [--reference reference/paper-fidelity]

Reads ``WORKDIR/results/figures/*.json`` and ``WORKDIR/results/report/reproduction.json``
(a run of the default workflow, or of ``config.paper.yaml``) and writes one markdown page:
the run's provenance, the reproduction verdicts claim by claim, and the headline numbers
of every product. The README links the page instead of carrying numbers that go stale.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from .products.page import table
from .report.render import kinds_line


def _load(root: Path) -> tuple[dict, dict | None]:
    """(product JSONs, report) of a finished run, each vouched for by its manifest. A run
    without its report, or missing a product its report lists, is refused: the page would
    be incomplete without saying so."""
    from .integrity import read_json

    rep_path = root / "results" / "report" / "reproduction.json"
    if not rep_path.is_file():
        raise ValueError(f"{rep_path}: no reproduction report; run the workflow "
                         "(snakemake --cores 2) to the end first")
    rep = read_json(rep_path)
    missing = [name for name in rep.get("products") or {}
               if not (root / "results" / "figures" / f"{name}.json").is_file()]
    if missing:
        raise ValueError(f"{root / 'results' / 'figures'}: the products {missing} of the "
                         "report are missing; run the workflow to the end first")
    products = {p.stem: read_json(p)
                for p in sorted((root / "results" / "figures").glob("*.json"))}
    return products, rep


def side_by_side(rep: dict, ref: dict, ref_label: str = "paper-fidelity reference",
                 run: dict | None = None) -> list[str]:
    """Lines comparing two reproduction reports claim by claim (this run's and the shipped
    reference's), with the replica counts behind each and which disagreements survive."""
    def reps(r, product):
        x = (r.get("replicas") or {}).get(product)
        return None if not x else (f"{x['min']}" if x["min"] == x["max"]
                                   else f"{x['min']}-{x['max']}")

    theirs = {c["id"]: c for c in ref["claims"]}
    rows, survive, resolved, new = [], [], [], []
    for c in rep["claims"]:
        o = theirs.get(c["id"])
        if o is None:
            rows.append([c["id"], c["paper_value"], c["measured_value"], c["verdict"],
                         reps(rep, c["product"]), "–", "not in the reference", "–"])
            continue
        rows.append([c["id"], c["paper_value"], c["measured_value"], c["verdict"],
                     reps(rep, c["product"]), o["measured_value"], o["verdict"],
                     reps(ref, o["product"])])
        if o["verdict"] == "disagrees":
            (survive if c["verdict"] == "disagrees" else new).append(c["id"])
        elif c["verdict"] == "disagrees":
            resolved.append(c["id"])
    cr, cf = rep["counts"], ref["counts"]
    prov = ref.get("provenance") or {}
    cost = [] if not run else [
        f"It ran {run['wall_seconds']:.0f} s wall ({run['wall_seconds'] / 3600:.2f} h), "
        f"{run['cpu_seconds']:.0f} CPU-s on {run['machine'].get('cores')} cores "
        f"({run['machine'].get('cpu')}), predicted {run['predicted_seconds']:.0f} s by "
        f"`benchmarks/predict_cost.py` before it finished; {_invocations(run)}, each one's "
        "rerun jobs in provenance.json's `jobs_run` (benchmarks/RESULTS.md).", "",
        *([f"Its note: {run['note']}", ""] if run.get("note") else [])]
    return ["## This run against the " + ref_label, "",
            f"The reference: `config.paper.yaml` (runs at commit "
            f"{(run or prov).get('commit')}, report at {prov.get('commit')}, config "
            f"{prov.get('config_hash')}), shipped under reference/paper-fidelity/. Replicas: "
            "per product, the fewest and most of its runs (statistical claims only).", "",
            *cost,
            f"This run: {cr['agrees']} agree, {cr['disagrees']} disagree, "
            f"{cr.get('inconclusive', 0)} inconclusive; the reference: {cf['agrees']} agree, "
            f"{cf['disagrees']} disagree, {cf.get('inconclusive', 0)} inconclusive.", "",
            *table(["claim", "paper", "this run", "verdict", "replicas",
                     "reference", "verdict", "replicas"], rows),
            f"Disagreements that survive at the paper's statistics: "
            f"{', '.join(survive) or 'none'}.", "",
            f"Disagreements here that the reference does not share: "
            f"{', '.join(resolved) or 'none'}.", "",
            f"Disagreements only at the paper's statistics: {', '.join(new) or 'none'}.", ""]


def _invocations(run: dict) -> str:
    """'1 invocation', or each invocation's wall seconds and jobs run."""
    inv, jobs = run.get("invocations") or [], run.get("jobs_run") or []
    if len(inv) <= 1:
        return "1 invocation"
    each = [f"{i['wall_seconds']:.0f} s" + (f" for {jobs[n]['jobs']} jobs"
                                             if n < len(jobs) and jobs[n] else "")
            for n, i in enumerate(inv)]
    return f"{len(inv)} invocations ({', '.join(each)})"


def reference_changes(prov: dict | None) -> list[str]:
    """The verdicts of the shipped reference that changed from the one it replaced, and
    why (its provenance's ``changes_from_previous``), then those of each earlier
    reference it keeps in its ``history``."""
    prov = prov or {}
    prev = prov.get("previous") or {}
    rows = prov.get("changes_from_previous")
    out = []
    if rows:
        out += ["### Verdicts changed from the previous reference", "",
                f"The reference before this one (runs at {prev.get('commit')}): "
                f"{prev.get('counts')}; now: {prov.get('counts')}.", "", *_changes(rows)]
    elif prev:
        out += [f"No verdict changed from the reference before this one (runs at "
                f"{prev.get('commit')}; counts {prov.get('counts')}).", ""]
    for h in prov.get("history") or []:
        if h.get("changes_from_previous"):
            out += [f"### Verdicts changed at {_earlier(h)} from the one before it", "",
                    f"Its counts: {h.get('counts')}.", "", *_changes(h["changes_from_previous"])]
    return out


def _changes(rows: list[dict]) -> list[str]:
    return table(["claim", "previous", "measured then", "now", "measured", "why"],
                 [[r["id"], r["previous"] or "–", r["previous_measured"], r["now"],
                   r["measured"], r["why"]] for r in rows])


def reference_rebuilds(prov: dict | None) -> list[str]:
    """The verdicts of the shipped reference that changed when its report was rebuilt from
    its products by newer code (its provenance's ``rebuilds``), and why; then those of each
    earlier reference it keeps in its ``history``."""
    prov = prov or {}
    out = _rebuilds(prov.get("rebuilds"), "the reference's report")
    for h in prov.get("history") or []:
        out += _rebuilds(h.get("rebuilds"), f"the report of {_earlier(h)}")
    return out


def _earlier(h: dict) -> str:
    """An earlier reference kept in ``history``, named as both headings name it."""
    return f"the reference of {h.get('date')} (runs at {h.get('commit')})"


def _rebuilds(rebuilds: list[dict] | None, whose: str) -> list[str]:
    out = []
    for rb in rebuilds or []:
        out += [f"### Verdicts changed by rebuilding {whose} at "
                f"{(rb.get('commit') or 'unknown')[:12]} (no run: the shipped products)", "",
                f"Why: {rb['why']}. Counts before: {rb.get('counts_before')}; after: "
                f"{rb.get('counts')}.", "", *_changes(rb.get("changes") or [])]
    return out


def performance_targets(results_md: str, source: str = "benchmarks/RESULTS.md") -> list[str]:
    """The last ``### Targets`` section of a benchmarks RESULTS.md (heading, table, each
    target met or missed with its measurement) as a section of the results page; [] when
    it has none."""
    lines = results_md.splitlines()
    starts = [i for i, ln in enumerate(lines) if ln.startswith("### Targets")]
    if not starts:
        return []
    i = starts[-1]
    body = []
    for ln in lines[i + 1:]:
        if ln.startswith("#"):
            break
        body.append(ln)
    while body and not body[-1].strip():
        body.pop()
    while body and not body[0].strip():
        body.pop(0)
    return [f"## Performance: {lines[i][4:].strip()}", "",
            f"Copied from `{source}` (the sections named are its own), where each "
            "measurement, its command and its machine are recorded.", "", *body, ""]


def page(root: Path, title: str = "Results of the default workflow",
         reference: Path | None = None, performance: Path | None = None,
         seeds: Path | None = None, stress_free_scale: Path | None = None) -> str:
    """The results page of the run in ``root``, as markdown (``reference``: a shipped
    reference directory to set beside it, claim by claim; ``performance``: a benchmarks
    RESULTS.md whose last targets table the page repeats; ``seeds``: a
    :mod:`springflow.seedcheck` record, whose seed-sensitive verdicts the page marks;
    ``stress_free_scale``: a :mod:`springflow.stress_free_scale` record, shown)."""
    products, rep = _load(Path(root))
    lines = [f"# {title}", "",
             "Generated by `python -m springflow.results_page` from the product JSONs and the "
             "reproduction report of one run; every number below is in those files, with the "
             "provenance of its runs. Do not edit by hand. Made by `snakemake --cores 2` "
             "with the config files below, then `python -m springflow.results_page <workdir> "
             "--out docs/results.md`.", ""]
    prov = (rep or {}).get("provenance") or next(
        (p.get("provenance") for p in products.values() if p.get("provenance")), None)
    if prov:
        lines += ["## Provenance", "", *table(["key", "value"], [
            [k, ", ".join(v) if isinstance(v, list) else v] for k, v in prov.items()])]
    if rep:
        lines += _verdict_lines(rep, seeds)
    if rep and reference is not None:
        ref = json.loads((Path(reference) / "reproduction.json").read_text())
        run = Path(reference) / "provenance.json"
        prov = json.loads(run.read_text()) if run.is_file() else None
        lines += side_by_side(rep, ref, run=prov) + reference_changes(prov) + \
            reference_rebuilds(prov)
    if stress_free_scale is not None:
        from .stress_free_scale import page_lines

        lines += page_lines(json.loads(Path(stress_free_scale).read_text()))
    if performance is not None:
        lines += performance_targets(Path(performance).read_text())
    lines += _products(products)
    return "\n".join(lines).rstrip() + "\n"


def _verdict_lines(rep: dict, seeds: Path | None) -> list[str]:
    """The report's verdicts, claim by claim (seed-sensitive ones marked from the
    ``seeds`` record), its changes and reconciliation, and every claim's readings."""
    from .report.render import changed_lines, reconciliation_lines

    flips = set(json.loads(Path(seeds).read_text())["seed_sensitive"]) if seeds else set()
    c = rep["counts"]
    lines = ["## Reproduction verdicts", "",
             f"Agrees: {c['agrees']}, disagrees: {c['disagrees']}, inconclusive: "
             f"{c.get('inconclusive', 0)}, not measured: {c['not measured']}, not "
             f"comparable: {c.get('not comparable', 0)}.", "",
             *kinds_line(rep),
             *table(["claim", "kind", "paper", "measured", "uncertainty",
                      "95% interval judged", "unit", "verdict", "readings agreeing"],
                     [[f"{x['id']}: {x['claim']}", x.get("kind", "physics"),
                       x["paper_value"], x["measured_value"], x["uncertainty"],
                       _interval_cell(x), x.get("unit", ""),
                       x["verdict"] + (" (seed-sensitive)" if x["id"] in flips else ""),
                       f"{len(x.get('readings_agreeing') or [])} of "
                       f"{len(x.get('readings') or [])}"]
                      for x in rep["claims"]])]
    lines += [ln.replace("## ", "### ") for ln in changed_lines(rep)
              + reconciliation_lines(rep)] + [""]
    if seeds:
        sc = json.loads(Path(seeds).read_text())
        lines += ["### Seed robustness", "",
                  f"The default configuration rerun once with a second seed set "
                  f"(config.seeds.yaml; `{Path(seeds).as_posix()}`): "
                  f"{len(sc['seed_sensitive'])} of {sc['compared']} verdicts flip "
                  f"({', '.join(sc['seed_sensitive']) or 'none'}), marked "
                  "seed-sensitive above.", ""]
    more = [x for x in rep["claims"] if len(x.get("readings") or []) > 1]
    if more:
        lines += ["Readings (each claim's definitions and predictions, each judged):", "",
                  *table(["claim", "reading", "against", "reference", "measured",
                           "uncertainty", "verdict"],
                          [[x["id"], r["definition"], r["reference_is"],
                            r["reference_value"], r["measured_value"], r["uncertainty"],
                            r["verdict"]] for x in more for r in x["readings"]])]
    return lines


def _products(p: dict) -> list[str]:
    """Every product's own section of the page (its ``page(data)``), in the registry's
    order."""
    from .products import PRODUCTS
    from .products.base import page_section

    return [ln for name, product in PRODUCTS.items() if name in p
            for ln in page_section(product, p[name])]


def _interval_cell(claim: dict) -> str:
    """A claim's 95% interval as its verdict judged it (its own, a percentile bootstrap's
    at its Monte Carlo extent, marked so; else the value +- 2 uncertainties)."""
    iv = claim.get("interval")
    if not iv:
        return "–"
    return f"[{iv[0]:.4g}, {iv[1]:.4g}]" + (" (bootstrap)" if claim.get("own_interval") else "")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("workdir", nargs="?", default=".", type=Path)
    ap.add_argument("--out", type=Path, default=None, help="default: print to stdout")
    ap.add_argument("--title", default="Results of the default workflow")
    ap.add_argument("--reference", type=Path, default=None,
                    help="a shipped reference (reference/paper-fidelity) to set beside it")
    ap.add_argument("--performance", type=Path, default=None,
                    help="benchmarks/RESULTS.md: repeat its last targets table")
    ap.add_argument("--seeds", type=Path, default=None,
                    help="docs/seed-robustness.json (springflow.seedcheck): mark the "
                         "seed-sensitive verdicts")
    ap.add_argument("--stress-free-scale", type=Path, default=None,
                    help="docs/stress-free-scale.json (springflow.stress_free_scale): the "
                         "continuation methods at the paper's sizes")
    args = ap.parse_args(argv)
    try:
        text = page(args.workdir, args.title, args.reference, args.performance, args.seeds,
                    args.stress_free_scale)
    except (OSError, ValueError) as exc:
        print(f"results_page: {exc}", file=sys.stderr)
        return 2
    except (KeyError, TypeError) as exc:
        print(f"results_page: a product JSON or report under {args.workdir / 'results'} "
              f"lacks {exc} (made by another springflow version? rerun the workflow)",
              file=sys.stderr)
        return 2
    if args.out is None:
        sys.stdout.write(text)
    else:
        from .io import atomic_path

        with atomic_path(args.out) as tmp:
            tmp.write_text(text)
        print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
