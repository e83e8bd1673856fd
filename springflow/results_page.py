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


def _fmt(x, digits: int = 4) -> str:
    if x is None:
        return "–"
    if isinstance(x, bool):
        return "yes" if x else "no"
    if isinstance(x, float):
        return f"{x:.{digits}g}"
    return str(x)


def _table(head: list[str], rows: list[list]) -> list[str]:
    out = ["| " + " | ".join(head) + " |", "|" + " --- |" * len(head)]
    out += ["| " + " | ".join(_fmt(c).replace("|", "\\|") for c in r) + " |" for r in rows]
    return out + [""]


def _load(root: Path) -> tuple[dict, dict | None]:
    products = {p.stem: json.loads(p.read_text())
                for p in sorted((root / "results" / "figures").glob("*.json"))}
    rep = root / "results" / "report" / "reproduction.json"
    return products, json.loads(rep.read_text()) if rep.is_file() else None


def _label(net: dict) -> str:
    from .networks import label

    return label(net)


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
        "`benchmarks/predict_cost.py` before it finished (provenance.json; "
        "benchmarks/RESULTS.md sections i and j).", ""]
    return ["## This run against the " + ref_label, "",
            f"The reference: `config.paper.yaml` (runs at commit "
            f"{(run or prov).get('commit')}, report at {prov.get('commit')}, config "
            f"{prov.get('config_hash')}), shipped under reference/paper-fidelity/. Replicas: "
            "per product, the fewest and most of its runs (statistical claims only).", "",
            *cost,
            f"This run: {cr['agrees']} agree, {cr['disagrees']} disagree; the reference: "
            f"{cf['agrees']} agree, {cf['disagrees']} disagree.", "",
            *_table(["claim", "paper", "this run", "verdict", "replicas",
                     "reference", "verdict", "replicas"], rows),
            f"Disagreements that survive at the paper's statistics: "
            f"{', '.join(survive) or 'none'}.", "",
            f"Disagreements here that the reference does not share: "
            f"{', '.join(resolved) or 'none'}.", "",
            f"Disagreements only at the paper's statistics: {', '.join(new) or 'none'}.", ""]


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
         reference: Path | None = None, performance: Path | None = None) -> str:
    """The results page of the run in ``root``, as markdown (``reference``: a shipped
    reference directory to set beside it, claim by claim; ``performance``: a benchmarks
    RESULTS.md whose last targets table the page repeats)."""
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
        lines += ["## Provenance", "", *_table(["key", "value"], [
            [k, ", ".join(v) if isinstance(v, list) else v] for k, v in prov.items()])]
    if rep:
        c = rep["counts"]
        lines += ["## Reproduction verdicts", "",
                  f"Agrees: {c['agrees']}, disagrees: {c['disagrees']}, not measured: "
                  f"{c['not measured']}, not comparable: {c.get('not comparable', 0)}.", "",
                  *_table(["claim", "kind", "paper", "measured", "uncertainty", "unit",
                           "verdict", "readings agreeing"],
                          [[f"{x['id']}: {x['claim']}", x.get("kind", "physics"),
                            x["paper_value"], x["measured_value"], x["uncertainty"],
                            x.get("unit", ""), x["verdict"],
                            f"{len(x.get('readings_agreeing') or [])} of "
                            f"{len(x.get('readings') or [])}"]
                           for x in rep["claims"]])]
        more = [x for x in rep["claims"] if len(x.get("readings") or []) > 1]
        if more:
            lines += ["Readings (each claim's definitions and predictions, each judged):", "",
                      *_table(["claim", "reading", "against", "reference", "measured",
                               "uncertainty", "verdict"],
                              [[x["id"], r["definition"], r["reference_is"],
                                r["reference_value"], r["measured_value"], r["uncertainty"],
                                r["verdict"]] for x in more for r in x["readings"]])]
    if rep and reference is not None:
        ref = json.loads((Path(reference) / "reproduction.json").read_text())
        run = Path(reference) / "provenance.json"
        lines += side_by_side(rep, ref, run=json.loads(run.read_text()) if run.is_file()
                              else None)
    if performance is not None:
        lines += performance_targets(Path(performance).read_text())
    lines += _products(products)
    return "\n".join(lines).rstrip() + "\n"


def _prestress(pre: dict | None) -> list[str]:
    """Lines of one prestress comparison (stress-free against strained, one V)."""
    if not pre:
        return []
    if pre.get("V") is None:
        return [f"Prestress: {pre.get('note')}.", ""]
    keys = [k for k in pre["comparisons"][0] if k not in ("stress_free", "strained",
                                                           "difference", "relative", "err",
                                                           "sigmas")] \
        if pre["comparisons"] else []
    return [f"Prestress at V = {pre['V']}: {pre['stress_free_network']} (stress-free) against "
            f"{pre['strained_network']} (max strain {_fmt(pre['strained_max_strain'])}); "
            f"{pre['effect']}.", "",
            *_table([*keys, f"{pre['observable']} stress-free", "strained", "relative"],
                    [[*(c[k] for k in keys), c["stress_free"], c["strained"], c["relative"]]
                     for c in pre["comparisons"]])]


def _products(p: dict) -> list[str]:
    out = []
    if "shapes" in p:
        out += ["## Relaxed shapes (`shapes`)", "", *_table(
            ["network", "V", "max strain", "stress-free", "out of plane max (l0)",
             "sum of deficits / 4 pi"],
            [[_label(r["network"]), r["V"], r["max_strain"], r["stress_free"],
              r["out_of_plane_max"], r["total_curvature_over_4pi"]]
             for r in p["shapes"]["networks"]])]
    if "stress_free_study" in p:
        out += ["## Stress-free amorphous networks (`stress_free_study`)", "", *_table(
            ["V", "networks", "stress-free", "fraction", "95% interval"],
            [[b["V"], b["networks"], b["stress_free"], b["fraction"],
              f"{b['ci95_low']:.2f}–{b['ci95_high']:.2f}"]
             for b in p["stress_free_study"]["by_V"]]),
            "By method (each within its CPU budget per V):", "", *_table(
            ["method", "V", "tried", "stress-free", "95% interval", "of them folded",
             "CPU s"],
            [[m["method"], m["V"], m["tried"], m["stress_free"],
              f"{m['low']:.2f}–{m['high']:.2f}" if m["tried"] else "–", m.get("folded"),
              m["cpu_seconds"]]
             for m in p["stress_free_study"].get("methods", [])]),
            f"Folded: R_g below {p['stress_free_study'].get('folded_rg_over_R')} of the built "
            "sphere's (a crumpled state, not a polyhedron near the sphere).", ""]
    if "energy_ratio" in p:
        er = p["energy_ratio"]
        out += ["## E_K/E_P and the bond-strain law (`energy_ratio`)", "",
                "E_P is measured above the relaxed minimum (E_P - E_min); `raw` keeps E_min. "
                "Predictions: the paper's V/(V-2); equipartition for the run's protocol "
                "((V+2)/(V-2) with no momentum removed, 1 with linear and angular momentum "
                "removed); the harmonic prediction from each replica's measured rigid-body "
                "kinetic energy; the soft-mode crossover model (docs/methods.md).", "",
                *_table(["network", "stress-free", "momentum removed", "Gamma",
                         "late E_K/(E_P-E_min)", "error", "raw", "V/(V-2)", "equipartition",
                         "rigid-body (measured K_rb)", "soft-mode crossover", "left basin"],
                        [[_label(c["network"]), c["stress_free"], c["remove_momentum"],
                          c["gamma"], c["late_ratio"], c["late_ratio_err"],
                          c["late_ratio_raw"], c["paper_prediction"],
                          c["predicted_equipartition"], c["predicted_from_rigid_body"],
                          c["predicted_soft_modes_crossover"], c["left_basin"]]
                         for c in er["cases"]]),
                "Late ratio against the averaging window (from t = late_time):", "",
                *_table(["network", "Gamma", "window (tau0)", "late ratio", "error"],
                        [[w["name"], w["gamma"], w["window"], w["late_ratio"],
                          w["late_ratio_err"]] for w in er.get("window_scan", [])]),
                "What the data support, per network:", "",
                *[f"- **{e['name']}** ({'stress-free' if e['stress_free'] else 'strained'}): "
                  f"{e['summary']}." for e in er.get("explanation_summary", [])], "",
                *_prestress(er.get("prestress")),
                *_table(["network", "Gamma", "<dl^2>/l0^2 (above E_min)", "raw",
                         "(V/2E) Gamma^2", "ratio"],
                        [[_label(s["network"]), s["gamma"], s["mean_sq_strain"],
                          s.get("mean_sq_strain_raw"), s["predicted"], s["ratio_to_predicted"]]
                         for s in er["strain_law"]])]
    if "spectra" in p:
        out += ["## Spectra (`spectra`)", "", *_table(
            ["network", "Gamma", "omega_M (1/tau0)", "period (tau0)"],
            [[_label(r["network"]), r["gamma"], r["omega_M"], r["period_M"]]
             for r in p["spectra"]["table"]]), *_table(
            ["network", "amplitude", "omega_g (1/tau0)", "Rayleigh quotient of the breathing mode"],
            [[_label(b["network"]), b["amplitude"], b["omega_g"],
              b["hessian_breathing_rayleigh"]] for b in p["spectra"]["breathing"]]),
            *_prestress(p["spectra"].get("prestress"))]
    if "crumpling" in p:
        cr = p["crumpling"]
        out += ["## Crumpling (`crumpling`)", "", *_table(
            ["network", "Gamma", "replicas", "collapsed", "KM median tau_c (tau0)", "window"],
            [[_label(c["network"]), c["gamma"], c["replicas"], c["collapsed"],
              c["median_tau_c"], c["window"]] for c in cr["collapse"]]), *_table(
            ["family", "Gamma_c", "upper bound"],
            [[f, g["gamma_c"], g["upper_bound"]] for f, g in cr["gamma_c"].items()]),
            *[ln for v in (cr.get("prestress") or {}).values() for ln in _prestress(v)]]
    for name in ("speeds", "speeds_gaussian"):
        if name in p:
            out += [f"## Speed relaxation (`{name}`)", "", *_table(
                ["network", "disturbance", "v_p (v0)", "v_p from <v^2> (v0)",
                 "relaxation time (tau0)"],
                [[_label(c["network"]),
                  f"Gamma = {c['gamma']:g}" if "gamma" in c else
                  f"mu = {c['mu']:g}, sigma = {c['sigma']:g}",
                  c["v_p"], c["v_p_equipartition"], c["relaxation_time"]]
                 for c in p[name]["cases"]]),
                *[ln for v in (p[name].get("prestress") or {}).values()
                  for ln in _prestress(v)]]
    if "work_precision" in p:
        fit = p["work_precision"]["fit"]
        out += ["## Error against timestep (`work_precision`)", "",
                f"Exponent of the energy error in dt: {_fmt(fit['slope'])} (median over "
                f"networks and Gamma; range {_fmt((fit.get('slope_range') or [None])[0])}–"
                f"{_fmt((fit.get('slope_range') or [None, None])[-1])}); error / dt^2: "
                f"{_fmt(fit.get('error_over_dt2_median'))}.", ""]
    if "stability" in p:
        out += ["## Stiff and extreme cases (`stability`)", "", *_table(
            ["case", "dt (tau0)", "dt limit (tau0)", "outcome", "energy error"],
            [[r["case"], r["dt"], r["dt_limit"], r["outcome"], r["max_rel_energy_error"]]
             for r in p["stability"]["rows"]])]
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("workdir", nargs="?", default=".", type=Path)
    ap.add_argument("--out", type=Path, default=None, help="default: print to stdout")
    ap.add_argument("--title", default="Results of the default workflow")
    ap.add_argument("--reference", type=Path, default=None,
                    help="a shipped reference (reference/paper-fidelity) to set beside it")
    ap.add_argument("--performance", type=Path, default=None,
                    help="benchmarks/RESULTS.md: repeat its last targets table")
    args = ap.parse_args(argv)
    text = page(args.workdir, args.title, args.reference, args.performance)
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
