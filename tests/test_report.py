
import json
import math
from pathlib import Path

import pytest

from springflow.report import CLAIMS, Tolerance, verdict


@pytest.mark.parametrize("m,p,tol,u,expected", [
    (1.05, 1.0, Tolerance("abs", 0.1), None, "agrees"),
    (1.2, 1.0, Tolerance("abs", 0.1), None, "disagrees"),
    # an uncertainty never widens the band: 1.2 +- 0.12 straddles 1.1 (4416eec: agrees)
    (1.2, 1.0, Tolerance("abs", 0.1), 0.06, "inconclusive"),
    (1.05, 1.0, Tolerance("abs", 0.1), 0.02, "agrees"),     # [1.01, 1.09] inside
    (1.05, 1.0, Tolerance("abs", 0.1), 0.03, "inconclusive"),  # [0.99, 1.11]
    (1.3, 1.0, Tolerance("abs", 0.1), 0.05, "disagrees"),   # [1.2, 1.4] outside
    (330.0, 300.0, Tolerance("rel", 0.2), None, "agrees"),
    (0.45, 1.0, Tolerance("log", 0.3), None, "disagrees"),
    (0.6, 1.0, Tolerance("log", 0.3), None, "agrees"),
    (5e-10, 1e-10, Tolerance("max", 9e-10), None, "agrees"),
    (None, 1.0, Tolerance("abs", 0.1), None, "not measured"),
    (float("nan"), 1.0, Tolerance("abs", 0.1), None, "not measured"),
])
def test_verdict_rules(m, p, tol, u, expected):
    v, reason = verdict(m, p, tol, u)
    assert v == expected
    assert (reason == "") == (expected == "agrees")


@pytest.mark.parametrize("tol, paper", [(Tolerance("abs", 0.1), 1.0),
                                        (Tolerance("rel", 0.2), 300.0),
                                        (Tolerance("log", 0.3), 1.0),
                                        (Tolerance("min", 0.0), 2.0),
                                        (Tolerance("max", 0.5), 1.0)])
def test_more_noise_moves_a_verdict_to_inconclusive_never_to_agrees(tol, paper):
    """A synthetic measurement at many values, each with growing noise: once a verdict is
    inconclusive, more noise never makes it agree or disagree again, and noise never turns
    a disagreement into an agreement (the rule of 4416eec did: tolerance + 2 u)."""
    import numpy as np

    rank = {"agrees": 0, "disagrees": 0, "inconclusive": 1}
    lo, hi = tol.band(paper)
    span = (hi if np.isfinite(hi) else paper * 3) - (lo if np.isfinite(lo) else 0.0)
    for m in np.linspace(paper - 2 * span, paper + 2 * span, 41):
        if tol.kind == "log" and m <= 0:
            continue
        verdicts = [verdict(float(m), paper, tol, float(u))[0]
                    for u in np.linspace(0.0, span, 30)]
        base = verdicts[0]
        assert base in ("agrees", "disagrees")
        for a, b in zip(verdicts, verdicts[1:], strict=False):
            assert rank[b] >= rank[a], (m, verdicts)  # never back from inconclusive
            assert b in (base, "inconclusive"), (m, verdicts)  # never to the other side


def test_a_lower_bound_decides_only_where_the_bound_alone_does():
    band = Tolerance("abs", 100.0)
    assert verdict(1000.0, 1000.0, band, 10.0, lower_bound=True)[0] == "inconclusive"
    assert verdict(1200.0, 1000.0, band, 10.0, lower_bound=True)[0] == "disagrees"
    assert verdict(500.0, 1000.0, band, 10.0, lower_bound=True)[0] == "inconclusive"
    assert verdict(5.0, 2.0, Tolerance("min", 0.0), 1.0, lower_bound=True)[0] == "agrees"


def test_an_inconclusive_verdict_says_what_sample_would_decide_it():
    from springflow.report.base import sample_factor

    v, reason = verdict(1.08, 1.0, Tolerance("abs", 0.1), 0.02)  # [1.04, 1.12] vs 1.1
    assert v == "inconclusive" and "about 4 times the present sample" in reason
    assert sample_factor(1.08, (1.04, 1.12), (0.9, 1.1)) == pytest.approx(4.0)


def test_at_least_fifteen_claims_from_all_sections():
    assert len(CLAIMS) >= 15
    assert {"II", "III A", "III B", "III C", "III D", "Appendix"} <= {
        s.strip() for c in CLAIMS for s in c.section.split(",")}


def test_markdown_and_html_carry_units_commands_and_rendered_emphasis():
    from springflow.report import build_report, to_html, to_markdown

    rep = build_report({})
    rep["provenance"] = {"springflow_version": "0.1.0", "commit": "abc", "dirty": False,
                         "config_hash": "h", "config_file": ["config.yaml"],
                         "lammps_version": "22 Jul 2025", "date": "2026-12-14T00:00:00+00:00"}
    md = to_markdown(rep)
    assert "| unit |" in md and "`snakemake --cores 2 results/figures/shapes.json`" in md
    assert "| tau0 |" in md and "Provenance: springflow 0.1.0, commit abc" in md
    html = to_html(md)
    assert "<em>Geometry and dynamics of spring networks of spherical topology</em>" in html
    assert "<strong>not measured</strong>" in html and "**" not in html
    assert "<code>snakemake --cores 2 results/figures/shapes.json</code>" in html


def test_every_claim_is_one_complete_record():
    """Each claim states its unit, product, kind and dependencies itself: ids unique, the
    product registered, dependencies existing claims, the network a buildable spec."""
    from springflow import networks
    from springflow.products import PRODUCTS

    ids = [c.id for c in CLAIMS]
    assert len(ids) == len(set(ids))
    for c in CLAIMS:
        assert c.unit and c.section and c.claim, c.id
        assert c.product in PRODUCTS, c.id
        assert set(c.depends_on) <= set(ids) - {c.id}, c.id
        assert c.kind in ("physics", "identity", "convergence", "bound"), c.id
        for sel in (*c.primaries, *c.readings, *filter(None, [c.identity_when])):
            assert sel.observable and (sel.product or c.product) in PRODUCTS, c.id
            if sel.network is not None:
                assert networks.canonical_name(networks.normalize(sel.network)) == \
                    sel.describe()["network"], c.id


def test_claims_read_their_paper_values_from_their_products():
    """A paper value the product module states is the claim's (written once)."""
    from springflow.products import PRODUCTS

    by_id = {c.id: c for c in CLAIMS}
    crumpling = PRODUCTS["crumpling"].paper
    assert by_id["tau_c_013"].paper_value == crumpling["tau_c_7_0"]["0.13"]
    assert by_id["tau_c_016"].paper_value == crumpling["tau_c_7_0"]["0.16"]
    assert by_id["gamma_c_ratio"].paper_value == crumpling["gamma_c_regular_over_amorphous"]
    assert by_id["max_strain_7_0"].paper_value == PRODUCTS["shapes"].paper["max_strain_7_0"]
    assert by_id["ek_ep_regular"].paper_value == 792 / 790  # V/(V - 2) of (7,3)


def test_every_claim_quotes_the_paper_verbatim(root):
    """Each claim's quote stands in the paper's .tex (line breaks read as spaces), with
    the statistic the paper used; a quote that is not the paper's fails the check."""
    from springflow.report.base import quote_in

    texts = [p.read_text() for p in (root.parent / "shared" / "paper").glob("*.tex")]
    if not texts:
        pytest.skip("the paper's .tex is not beside the project (../shared/paper)")
    for c in CLAIMS:
        assert c.quote and quote_in(c.quote, texts), c.id
        assert c.statistic, c.id
    assert not quote_in("the collapse time is about 1500 for every network", texts)
    assert not quote_in("", texts)


def test_kinds_and_dependencies_are_counted_apart():
    from springflow.report import build_report

    by_id = {c.id: c for c in CLAIMS}
    assert by_id["max_strain_7_0"].kind == "convergence"
    assert by_id["max_strain_10_0"].kind == "convergence"
    assert set(by_id["strain_law"].depends_on) == {"ek_ep_regular", "ek_ep_amorphous"}
    assert by_id["critical_strain_regular"].depends_on == ("gamma_c_ratio",)
    rep = build_report({})
    assert set(rep["counts_by_kind"]) == {"physics", "identity", "convergence", "bound",
                                          "physics_independent"}
    # the two claims a theorem guarantees are bounds, each with its theorem in one line
    for cid in ("omega_M_above_two_body", "omega_M_above_omega_g"):
        assert by_id[cid].kind == "bound" and "Rayleigh quotient" in by_id[cid].theorem
    c = next(x for x in rep["claims"] if x["id"] == "strain_law")
    assert c["depends_on"] and c["quote"] and c["statistic"]


def test_the_report_opens_with_a_summary_in_words():
    """Disagreements named with their reasons in words and the readings under which they
    agree; replica counts beside each statistical verdict; few replicas flagged."""
    from springflow.report import build_report, to_markdown, verdict

    v, reason = verdict(149.0, 300.0, Tolerance("rel", 0.3), 10.0)
    assert v == "disagrees" and reason == ("measured 149, paper 300: outside the band "
                                           "[210, 390] (95% interval [129, 169])")
    products = {"speeds": {"cases": [{"replicas": 4, "completion_time": 0.45,
                                      "relaxation_time": 0.3,
                                      "gof_time": 1.0, "noise_floor_time": 1.1,
                                      "network": {"kind": "regular", "p": 10, "q": 0},
                                      "name": "regular_p10_q0", "gamma": 0.1, "v_p": 0.06}]}}
    rep = build_report({}, products)
    md = to_markdown(rep)
    head = md[:md.index("## Claim by claim")]
    assert "## Summary" in head
    assert "- **relaxation_uniform** (the speed distribution relaxes to Maxwell-Boltzmann " \
           "in about one tau0): measured 0.45, paper 1: a factor 2.22 apart" in head
    assert "Agrees under 2 other reading(s)" in head
    assert "Its product's runs have as few as 4 replicas." in head
    row = next(ln for ln in md.splitlines() if ln.startswith("| relaxation_uniform |"))
    assert "| 4 (few) |" in row


def test_tau_c_primary_is_the_papers_mean_duration_with_censoring_said():
    """tau_c = "the duration of the collapse process" with the paper's statistic: the
    mean over replicas of the time to the deepest threshold; censored replicas give the
    restricted mean and are counted, never dropped."""
    from springflow.report import build_report

    def row(gamma, times, censored, window=2000.0):
        rd = {"times": times, "censored": censored, "window": window}
        return {"name": "regular_p7_q0", "gamma": gamma, "family": "regular",
                "network": {"kind": "regular", "p": 7, "q": 0}, "replicas": len(times),
                "collapsed": sum(not x for x in censored), "window": window,
                "median_tau_c": 1.0, "ci_low": None, "ci_high": None,
                "tau_c_by_reading": {"0.5": rd, "0.25": rd, "onset_to_end": rd}}
    products = {"crumpling": {"collapse": [
        row(0.16, [280.0, 300.0, 320.0], [False, False, False]),
        row(0.13, [1000.0, 1500.0, 2000.0], [False, False, True])], "gamma_c": {}}}
    rep = build_report({}, products)
    by = {c["id"]: c for c in rep["claims"]}
    assert by["tau_c_016"]["measured_value"] == pytest.approx(300.0)
    assert by["tau_c_016"]["uncertainty"] == pytest.approx(20.0 / 3 ** 0.5)
    assert by["tau_c_016"]["verdict"] == "agrees"
    assert by["tau_c_013"]["measured_value"] == pytest.approx(1500.0)  # 2000 for the censored
    assert "1 of 3 censored at the window: a lower bound" in by["tau_c_013"]["how"]


DERIVED_BANDS = {"strain_law": "the E_K/E_P claims' band halved (the shared measurement)",
                 "tau_c_size": "the words' band on a ratio as a slope over a factor 3 in V"}
"""Claims whose band is derived from their words' band, with how."""


def test_every_band_comes_from_the_papers_words_through_one_table():
    """Each claim names the words its band comes from; the band is the table's for them
    (or derived from it, for the claims listed with how); the words stand in the quote
    where they are words, not a count of figures; every phrase has its reasoning."""
    from springflow.report.bands import BANDS, SYNONYMS, band, reasoning

    for c in CLAIMS:
        assert c.words, c.id
        assert reasoning(c.words), c.id
        if c.id in DERIVED_BANDS:
            continue
        key = SYNONYMS.get(c.words, c.words)
        want = band(c.words, c.paper_value,
                    0.1 if key == "+-" else None)
        assert c.tolerance == want, (c.id, c.tolerance, want)
        if not c.words.startswith("=") and c.words not in ("exact", "all",
                                                           "read off a figure"):
            assert c.words.lower() in " ".join(c.quote.lower().split()), (c.id, c.words)
    assert all(b.reasoning for b in BANDS.values())


def test_the_out_of_plane_claim_says_the_shape_is_path_dependent():
    """A synthetic shapes product with a degenerate (7,0): the primary states its zero and
    ultrasoft modes and the span the relaxation paths reach; the steepest-descent paths are
    the paper's setup, the cg path a sensitivity reading (#39 part 7)."""
    from springflow.report import build_report

    net = {"kind": "regular", "p": 7, "q": 0}
    shapes = {"networks": [{"network": net, "name": "regular_p7_q0", "out_of_plane_max": 0.1724,
                            "zero_modes": 3, "max_strain": 1e-10, "stress_free": True,
                            "ultrasoft_modes": [{"window": 1000.0, "count": 60,
                                                 "omega_below": 0.006, "omega2_below": 4e-5}],
                            "disclination_curvature": [1.047] * 12}],
              "relaxation_paths": [
                  {"network": "regular_p7_q0", "minimizer": m, "dl_c": 1e-7, "iterations": 10,
                   "soft_modes": {"1e-06": 0}, "out_of_plane_max": v, "max_strain": 1e-7}
                  for m, v in (("sd", 0.1786), ("cg", 0.1724))]}
    rep = build_report({}, {"shapes": shapes})
    c = next(x for x in rep["claims"] if x["id"] == "out_of_plane_7_0")
    assert "degenerate along 3 modes with omega^2 < 1e-10 (60 too slow for 1000 tau0)" in c["how"]
    assert "the relaxation paths reach 0.1724 to 0.1786" in c["how"]
    setups = {r["definition"].split(" ")[0]: r["setup"] for r in c["readings"][1:]}
    assert setups == {"sd": "paper", "cg": "sensitivity"}
    assert c["verdict"] == "disagrees"  # 0.1724 outside 0.10 +- 30%


def test_claims_are_data_with_no_measuring_code():
    """A claim is a record of selectors into the products' table: no module of
    report/claims reads a product (no function takes products or a product's JSON),
    or imports numpy or scipy; the numbers are the products' own."""
    import ast

    import springflow.report.claims as pkg

    for path in Path(pkg.__file__).parent.glob("*.py"):
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if isinstance(node, ast.Import | ast.ImportFrom):
                names = [a.name for a in node.names] + [getattr(node, "module", "") or ""]
                assert not any(n.split(".")[0] in ("numpy", "scipy") for n in names), path
            if isinstance(node, ast.FunctionDef):
                args = {a.arg for a in node.args.args}
                assert not args & {"p", "products", "data", "claim", "c"}, (path, node.name)


def _table_case():
    """A synthetic products tree: one energy_ratio case, the same reading under two
    claims' selectors."""
    case = {"name": "regular_p7_q3", "network": {"kind": "regular", "p": 7, "q": 3},
            "gamma": 0.01, "V": 792, "stress_free": True, "max_strain": 0.0,
            "late_ratio": 1.02, "late_ratio_err": 0.001, "late_ratio_raw": 1.02,
            "predicted_equipartition": 794 / 790, "predicted_from_rigid_body": 1.0,
            "paper_prediction": 792 / 790}
    return {"energy_ratio": {"cases": [case], "strain_law": []}}


def test_a_claim_selects_its_reading_from_the_products_table(monkeypatch):
    """The primary is the table's row, value and uncertainty unchanged; a reading with its
    own reference is judged against that reference; a selector that finds no row leaves
    the claim not measured, naming why; the whole table is published in the report."""
    import dataclasses

    import springflow.report as report
    from springflow.products.tables import table
    from springflow.report.base import select

    products = _table_case()
    rows = table(products)
    late = next(r for r in rows if r["statistic"] == "late")
    assert (late["value"], late["uncertainty"]) == (1.02, 0.001)
    assert late["network"] == "regular_p7_q3" and late["case"]["gamma"] == 0.01
    rep = report.build_report({}, products)
    row = next(c for c in rep["claims"] if c["id"] == "ek_ep_regular")
    assert (row["measured_value"], row["uncertainty"]) == (1.02, 0.001)
    eq = next(r for r in row["readings"] if r["definition"].startswith("same runs, against "
                                                                       "the equipartition"))
    assert eq["reference_value"] == pytest.approx(794 / 790)
    assert eq["reference_is"] == "equipartition, protocol"
    assert rep["readings"] == rows
    base = next(c for c in report.CLAIMS if c.id == "ek_ep_regular")
    monkeypatch.setattr(report, "CLAIMS", [dataclasses.replace(
        base, primary=select("late_ratio", "late", gamma=0.5))])
    lost = report.build_report({}, products)["claims"][0]
    assert lost["verdict"] == "not measured"
    assert "no reading in the products' tables" in lost["how"]


def test_every_table_row_is_complete(root):
    """Every row of the shipped reference's table names its observable, statistic and
    setup, carries a finite value or None, and a reference where it has one with a band
    the verdict rule reads."""
    from springflow.products.tables import table
    from springflow.report.base import Tolerance
    from springflow.report.rebuild import checked_products

    rows = table(checked_products(root / "reference/paper-fidelity/products"))
    assert rows and not [r for r in rows if r["observable"] == "error"]
    for r in rows:
        assert r["observable"] and r["statistic"] and r["how"], r
        assert r["setup"] in ("paper", "sensitivity"), r
        assert r["value"] is None or math.isfinite(r["value"]), r
        if r["reference"] is not None:
            Tolerance(*r["reference"]["tolerance"]).band(r["reference"]["value"])


def test_gamma_c_ratio_reads_its_window_dependence():
    """The half-collapsed Gamma_c ratio with each run's window cut to a fraction of itself
    is a sensitivity reading of gamma_c_ratio, one per fraction, from the product's own
    window-cut Gamma_c."""
    from springflow.report import build_report

    gc = {"regular": {"gamma_c": 0.12, "by_window_fraction": {"0.25": 0.14, "0.5": 0.13,
                                                              "1": 0.12}},
          "amorphous": {"gamma_c": 0.1, "by_window_fraction": {"0.25": 0.125, "0.5": 0.11,
                                                               "1": 0.1}}}
    rep = build_report({}, {"crumpling": {"collapse": [], "gamma_c": gc}})
    c = next(c for c in rep["claims"] if c["id"] == "gamma_c_ratio")
    assert c["measured_value"] == pytest.approx(1.2)  # no divergence fit: half collapsed
    windows = {r["definition"].split(" of each")[0][-4:]: r for r in c["readings"]
               if "of each run's window" in r["definition"]}
    assert set(windows) == {"0.25", " 0.5"}
    assert windows["0.25"]["measured_value"] == pytest.approx(0.14 / 0.125)
    assert windows[" 0.5"]["measured_value"] == pytest.approx(0.13 / 0.11)
    assert all(r["setup"] == "sensitivity" for r in windows.values())


def test_the_tables_bands_on_predictions_are_the_claims_own():
    """A table row judged against a prediction carries its claim's band from the paper's
    words (the late ratio's predictions 'approaches unity', tau_c's max/min ratio 'almost
    unaffected'), so a reading and its claim never judge one number by two bands."""
    from springflow.products.tables import crumpling, energy_ratio
    from springflow.report.bands import band

    assert energy_ratio.RATIO_BAND == band("approaches unity").value
    assert crumpling.SIZE_RATIO_BAND == band("almost unaffected").value


def test_the_summary_figure_places_each_measurement_on_its_band():
    """band_position maps a band's edges to -1 and +1 (a log band in log space, a one-sided
    band's open side beyond its edge, an exact band's misses beyond the axis), so a marker
    inside the grey span is inside the band; the shipped reference's summary figure passes
    the figure review."""
    from springflow.plotting.claims import CLIP, band_position

    assert band_position(1.1, [1.1, 1.3], "abs", 1.2) == pytest.approx(-1)
    assert band_position(1.3, [1.1, 1.3], "abs", 1.2) == pytest.approx(1)
    assert band_position(1.2, [1.1, 1.3], "abs", 1.2) == pytest.approx(0)
    assert band_position(10.0, [1.0, 100.0], "log", 10.0) == pytest.approx(0)
    assert band_position(100.0, [1.0, 100.0], "log", 10.0) == pytest.approx(1)
    assert band_position(2.0, [2.0, None], "min", 2.0) == pytest.approx(-1)
    assert band_position(5.0, [2.0, None], "min", 2.0) > -1
    assert band_position(1.0, [2.0, None], "min", 2.0) < -1
    assert band_position(1e-9, [None, 1e-9], "max", 1e-10) == pytest.approx(1)
    assert band_position(1e-10, [None, 1e-9], "max", 1e-10) == pytest.approx(0)
    assert band_position(0.5, [1.0, 1.0], "abs", 1.0) < -CLIP
    assert band_position(1.0, [1.0, 1.0], "abs", 1.0) == 0
    assert band_position(None, [1.0, 2.0], "abs", 1.5) is None


def test_the_shipped_report_has_its_summary_figure(root):
    from springflow.reference import REFERENCE_DIR

    ref = root / REFERENCE_DIR
    rep = json.loads((ref / "reproduction.json").read_text())
    assert (ref / rep["summary_figure"]).is_file() and rep["summary_figure_review"] == []
    assert f"]({rep['summary_figure']})" in (ref / "reproduction.md").read_text()


def test_the_size_slope_is_the_same_on_every_host():
    """tau_c_size's weighted least squares adds in a fixed order (numpy's sums of a few
    values: one after the other), so it is the same to the bit as plain Python floats,
    whatever BLAS kernel the CPU selects (its ddot moved the shipped report's slopes at
    1e-13 between two hosts)."""
    import math

    from springflow.products.tables.crumpling import _slope

    pts = [(math.log(200), math.log(812.3), 0.071), (math.log(400), math.log(901.7), 0.052),
           (math.log(492), math.log(1003.9), 0.049)]
    w = [1 / s ** 2 for _, _, s in pts]
    x, y = [p[0] for p in pts], [p[1] for p in pts]

    def total(v):
        out = 0.0
        for a in v:
            out += a
        return out

    S = total(w)
    Sx = total(a * b for a, b in zip(w, x, strict=True))
    Sy = total(a * b for a, b in zip(w, y, strict=True))
    Sxx = total(a * (b * b) for a, b in zip(w, x, strict=True))
    Sxy = total(a * (b * c) for a, b, c in zip(w, x, y, strict=True))
    det = S * Sxx - Sx * Sx
    slope = (S * Sxy - Sx * Sy) / det
    resid = [b - (Sy - slope * Sx) / S - slope * a for a, b in zip(x, y, strict=True)]
    chi2 = total(a * (r * r) for a, r in zip(w, resid, strict=True)) / 1
    got = _slope(pts)
    assert got["slope"] == slope and got["reduced_chi2"] == chi2
    assert got["slope_err"] == math.sqrt(S / det * max(1.0, chi2))
