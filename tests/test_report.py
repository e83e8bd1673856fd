
import pytest

from springflow.report import CLAIMS, Tolerance, verdict


@pytest.mark.parametrize("m,p,tol,u,expected", [
    (1.05, 1.0, Tolerance("abs", 0.1), None, "agrees"),
    (1.2, 1.0, Tolerance("abs", 0.1), None, "disagrees"),
    (1.2, 1.0, Tolerance("abs", 0.1), 0.06, "agrees"),  # within tolerance + 2 sigma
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
