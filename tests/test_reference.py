"""The shipped paper-fidelity reference (reference/paper-fidelity/) against what the current
code and config.paper.yaml give, computed without running anything; and the checker itself
catching each kind of staleness."""

import json
import re
import shutil
from pathlib import Path

import pytest

from springflow.reference import (
    PROVENANCE_KEYS,
    REFERENCE_DIR,
    RESHIP_PENDING,
    expected,
    mesh_linear_algebra,
    paper_config,
    ship,
    shipped,
    staleness,
    time_v,
)


def _pending(problems: list[str]) -> None:
    """While a re-ship is pending, what differs is an expected failure, printed; once it
    is not, the check is strict. Pending with nothing differing fails too: clear
    RESHIP_PENDING (the key sets, which only a run of the current code shows, are where a
    pending re-ship is seen: tests/test_workflow.py)."""
    if RESHIP_PENDING:
        assert problems, "the reference is current: set reference.RESHIP_PENDING = None"
        pytest.xfail(f"{RESHIP_PENDING}; it differs in:\n" + "\n".join(problems))
    assert problems == []


def test_shipped_reference_is_current(root):
    """Fails when a change alters the paper config's hash or the products the paper config
    enables (rerun the paper config and ship it, or decide), or when the report the current
    code gives on the shipped products is not the shipped one (rebuild it: no run). This
    part is strict even while a re-ship is pending: the report is always rebuilt."""
    assert staleness(root=root) == []


def test_shipped_figures_passed_the_review_and_hold_no_machine_path(root):
    """Every shipped product recorded an empty figure review, has its caption file, and no
    shipped file names an absolute machine path."""
    ref = root / REFERENCE_DIR
    problems = []
    for f in sorted((ref / "products").glob("*.json")):
        if f.name.endswith(".sha256"):
            continue
        data = json.loads(f.read_text())
        if data.get("figure_review") != []:
            problems.append(f"{f.name}: figure_review {data.get('figure_review', 'absent')}")
        if not f.with_suffix(".caption.md").is_file():
            problems.append(f"{f.name}: no caption file")
    for f in sorted(ref.rglob("*")):
        if f.is_file() and f.suffix in {".json", ".md", ".html", ".yaml"}:
            text = f.read_text(errors="replace")
            for prefix in ("/work/", "/home/", "/tmp/", "/root/"):
                if f'"{prefix}' in text or f" {prefix}" in text or f"({prefix}" in text:
                    problems.append(f"{f.relative_to(ref)} names a path under {prefix}")
                    break
    assert problems == []


def test_every_statistical_primary_of_the_shipped_report_has_an_uncertainty(root):
    """Each physics claim the shipped report measured carries an uncertainty, or says why
    its primary is not a statistic (``no_uncertainty``), or explains the missing one in its
    definition (a bootstrap whose fits fail)."""
    rep = json.loads((root / REFERENCE_DIR / "reproduction.json").read_text())
    problems = [c["id"] for c in rep["claims"] if c["kind"] == "physics"
                and c["measured_value"] is not None and c["verdict"] != "not comparable"
                and c["uncertainty"] is None and not c.get("no_uncertainty")
                and "no uncertainty" not in c["how"]]
    assert problems == [], f"no uncertainty: {problems}"


def test_shipped_reference_holds_its_contract(root):
    ref = root / REFERENCE_DIR
    prov = json.loads((ref / "provenance.json").read_text())
    assert set(PROVENANCE_KEYS) <= set(prov)
    assert prov["wall_seconds"] > 0 and prov["cpu_seconds"] > 0
    assert prov["predicted_seconds"] > 0
    for name in ("reproduction.md", "reproduction.html", "reproduction.json", "config.yaml"):
        assert (ref / name).is_file(), name
    have = shipped(ref)
    for name in have["products"]:
        assert (ref / "products" / f"{name}.png").is_file(), name
    # only small files: no dumps, logs or intermediate results
    for f in ref.rglob("*"):
        if f.is_file():
            assert f.suffix in {".json", ".md", ".html", ".png", ".yaml"} or \
                f.name == "SHA256SUMS", f
            assert f.stat().st_size < 5_000_000, f  # the crumpling JSON: 2.5 MB
    # the config it ran with is config.paper.yaml merged onto config.yaml
    import yaml

    from springflow.config import config_hash
    assert config_hash(yaml.safe_load((ref / "config.yaml").read_text())) == \
        prov["config_hash"]


@pytest.fixture()
def copy_ref(root, tmp_path):
    dest = tmp_path / "ref"
    shutil.copytree(root / REFERENCE_DIR, dest)
    return dest


def test_staleness_catches_a_new_config_hash(copy_ref, root):
    prov = json.loads((copy_ref / "provenance.json").read_text())
    prov["config_hash"] = "0" * 16
    (copy_ref / "provenance.json").write_text(json.dumps(prov))
    assert any("config hash" in p for p in staleness(copy_ref, root))


def test_staleness_catches_changed_claims_and_products(copy_ref, root):
    first = sorted((copy_ref / "products").glob("*.json"))[0]
    first.unlink()
    problems = staleness(copy_ref, root)
    assert any("products differ" in p for p in problems)
    assert "rerun the paper config" in problems[-1]


def test_a_shipped_report_edited_by_hand_is_stale(copy_ref, root):
    rep = json.loads((copy_ref / "reproduction.json").read_text())
    rep["claims"] = rep["claims"][1:]
    rep["claims"][0]["verdict"] = "agrees" if rep["claims"][0]["verdict"] != "agrees" \
        else "disagrees"
    (copy_ref / "reproduction.json").write_text(json.dumps(rep))
    problems = staleness(copy_ref, root)
    assert any("not in the shipped report" in p for p in problems), problems
    assert any(f"claim {rep['claims'][0]['id']}: " in p and "verdict" in p
               for p in problems), problems
    assert "rebuild the shipped report" in problems[-1]


def test_a_shipped_product_changed_after_shipping_is_refused(copy_ref, root):
    from springflow.io import CorruptFile

    p = copy_ref / "products" / "energy_ratio.json"
    p.write_text(p.read_text().replace("1", "2", 1))
    with pytest.raises(CorruptFile, match="energy_ratio.json: its sha256 is not the one"):
        staleness(copy_ref, root)


def test_a_claim_over_a_shipped_reading_needs_a_rebuild_not_a_run(copy_ref, root,
                                                                 monkeypatch):
    """Adding a claim whose reading a shipped product holds: stale until the report is
    rebuilt from the shipped products (0.2 s), then current, with no run of the paper
    config; the rebuilt report links its figures inside the reference and writes its
    commands with the paper config."""
    import dataclasses

    import springflow.report as report
    from springflow.report.rebuild import write

    base = next(c for c in report.CLAIMS if c.id == "omega_M_regularity")
    extra = dataclasses.replace(base, id="omega_M_regularity_copy")
    monkeypatch.setattr(report, "CLAIMS", [*report.CLAIMS, extra])
    problems = staleness(copy_ref, root)
    assert any("claim omega_M_regularity_copy: not in the shipped report" in p
               for p in problems), problems
    assert not any("rerun the paper config" in p for p in problems)
    rep = write(copy_ref)
    assert staleness(copy_ref, root) == []
    row = next(c for c in rep["claims"] if c["id"] == "omega_M_regularity_copy")
    assert row["verdict"] == next(c["verdict"] for c in rep["claims"]
                                  if c["id"] == "omega_M_regularity")
    md = (copy_ref / "reproduction.md").read_text()
    for link in re.findall(r"\]\(([^)]+\.png)\)", md):
        assert (copy_ref / link).is_file(), link
    assert all("--configfile config.paper.yaml" in c["command"] for c in rep["claims"])


def test_the_shipped_report_links_resolve_and_commands_carry_its_config(root):
    ref = root / REFERENCE_DIR
    md = (ref / "reproduction.md").read_text()
    links = re.findall(r"\]\(([^)]+\.png)\)", md)
    assert links and all((ref / link).is_file() for link in links), links
    rep = json.loads((ref / "reproduction.json").read_text())
    assert all("--configfile config.paper.yaml" in c["command"] for c in rep["claims"])


def test_staleness_catches_changed_key_sets(copy_ref, root):
    have = shipped(copy_ref)["products"]
    name = sorted(have)[0]
    current = {name: sorted(set(have[name]) - {have[name][0]}) + ["new_key"]}
    problems = staleness(copy_ref, root, current_keys=current)
    assert any(f"product {name}: keys ['new_key'] new, ['{have[name][0]}'] gone" in p
               for p in problems)


def test_the_paper_config_hash_needs_no_run(root):
    """The hash is the one every job of a paper run records: the merged config with the
    schema's defaults, as the Snakefile validates it."""
    from springflow.config import config_hash

    cfg = paper_config(root)
    assert cfg["scenes"]["crumpling"]["replicas"] == 60
    assert expected(root)["config_hash"] == config_hash(cfg)


TIME_V = """\
\tCommand being timed: "snakemake --cores 2 --configfile config.paper.yaml"
\tUser time (seconds): 6000.50
\tSystem time (seconds): 120.25
\tElapsed (wall clock) time (h:mm:ss or m:ss): 1:02:03
\tMaximum resident set size (kbytes): 812345
\tExit status: 0
"""


def test_time_v_report_is_read(tmp_path):
    f = tmp_path / "time.txt"
    f.write_text(TIME_V)
    t = time_v(f)
    assert t["wall_seconds"] == 3723.0 and t["cpu_seconds"] == pytest.approx(6120.75)
    assert t["max_rss_kb"] == 812345 and t["exit_status"] == 0
    f.write_text("not a report")
    with pytest.raises(ValueError, match="Elapsed"):
        time_v(f)


def test_ship_refuses_a_run_of_another_config_and_writes_nothing(tmp_path):
    work = tmp_path / "run"
    (work / "results" / "report").mkdir(parents=True)
    (work / "results" / "report" / "reproduction.json").write_text(
        json.dumps({"claims": [], "provenance": {"config_hash": "deadbeefdeadbeef"}}))
    dest = tmp_path / "out"
    with pytest.raises(ValueError, match="is not config.paper.yaml's"):
        ship(work, dest, tmp_path / "time.txt", tmp_path / "pred.json")
    assert not dest.exists() and not list(tmp_path.glob(".out*"))


def _finished_run(run: Path, root: Path) -> Path:
    """A paper run's directory as ship reads it: its report (no claims) under the paper
    config's hash, and that config."""
    want = expected(root)["config_hash"]
    res = run / "results"
    (res / "report").mkdir(parents=True)
    (res / "configs").mkdir()
    (res / "configs" / f"{want}.yaml").write_text("scenes: {}\n")
    (res / "report" / "reproduction.json").write_text(
        json.dumps({"claims": [], "counts": {}, "provenance": {"config_hash": want}}))
    for name in ("reproduction.md", "reproduction.html"):
        (res / "report" / name).write_text(name)
    return run


def test_ship_takes_interrupted_invocations_but_not_an_unfinished_run(tmp_path, root):
    """A run completed by a later invocation ships with every invocation's times summed and
    each exit status kept; a run whose last invocation failed does not ship."""
    _finished_run(tmp_path / "run", root)
    pred = tmp_path / "pred.json"
    pred.write_text(json.dumps({"total_seconds_2cores": 4000.0,
                                "calibration": "/somewhere/fresh/results"}))
    first, last = tmp_path / "time1.txt", tmp_path / "time2.txt"
    first.write_text(TIME_V.replace("Exit status: 0", "Exit status: 1"))
    last.write_text(TIME_V)
    dest = tmp_path / "ref"
    with pytest.raises(ValueError, match="last invocation exited with 1"):
        ship(tmp_path / "run", dest, [last, first], pred)
    assert not dest.exists()
    out = ship(tmp_path / "run", dest, [first, last], pred)
    assert [i["exit_status"] for i in out["invocations"]] == [1, 0]
    assert out["wall_seconds"] == 2 * 3723.0 and out["target_met"] is False
    prov = json.loads((dest / "provenance.json").read_text())
    assert prov["prediction"]["calibration"] == "results"   # no machine path shipped
    assert "history" not in prov
    # its report rebuilt from its products (no run): the rebuild is the reference's record
    rebuilt = [{"commit": "abc", "why": "a reading's sums", "counts": {}, "changes": []}]
    (dest / "provenance.json").write_text(json.dumps({**prov, "rebuilds": rebuilt}))
    # shipped again over it: the reference it replaces is kept in its history, rebuilds too
    again = ship(tmp_path / "run", dest, [last], pred)
    assert "previous" in again and again["changes_from_previous"] == []
    assert [h["date"] for h in again["history"]] == [prov["date"]]
    assert again["history"][0]["changes_from_previous"] == prov.get("changes_from_previous")
    assert again["history"][0]["rebuilds"] == rebuilt and "rebuilds" not in again
    third = ship(tmp_path / "run", dest, [last], pred)
    assert len(third["history"]) == 2


def test_ship_records_the_blas_kernels_the_networks_were_built_on(tmp_path, root):
    """provenance.json names each BLAS kernel the run's mesh records name, once, with the
    networks built on it, read from the records their manifests vouch for; a record
    changed after its job refuses the ship; a run whose records name none ships None."""
    from springflow.integrity import stage_of, write_manifest
    from springflow.io import CorruptFile

    run = _finished_run(tmp_path / "run", root)
    pred = tmp_path / "pred.json"
    pred.write_text(json.dumps({"total_seconds_2cores": 4000.0}))
    (tmp_path / "time.txt").write_text(TIME_V)
    meshes = run / "results" / "meshes"
    haswell = {"api": "openblas", "version": "0.3.31", "architecture": "Haswell",
               "library": "libscipy_openblas64_.so"}
    for name, libs in (("a", [haswell]), ("b", [haswell, {**haswell, "architecture": "Zen"}]),
                       ("c", None)):
        (meshes / name).mkdir(parents=True)
        record = meshes / name / "topology.json"
        record.write_text(json.dumps({"linear_algebra": libs}))
        stage, w = stage_of(record)
        write_manifest(record, [], {"stage": stage, **w})
    good = (meshes / "c" / "topology.json").read_text()
    (meshes / "c" / "topology.json").write_text(json.dumps({"linear_algebra": [haswell]}))
    with pytest.raises(CorruptFile):
        ship(run, tmp_path / "ref", tmp_path / "time.txt", pred)
    assert not (tmp_path / "ref").exists() and not list(tmp_path.glob(".ref*"))
    (meshes / "c" / "topology.json").write_text(good)
    out = ship(run, tmp_path / "ref", tmp_path / "time.txt", pred)
    assert out["mesh_linear_algebra"] == [{**haswell, "networks": ["a", "b"]},
                                          {**haswell, "architecture": "Zen", "networks": ["b"]}]
    assert json.loads((tmp_path / "ref" / "provenance.json").read_text())[
        "mesh_linear_algebra"] == out["mesh_linear_algebra"]
    shutil.rmtree(meshes)
    assert mesh_linear_algebra(run / "results") is None


def test_results_page_repeats_the_last_performance_targets_table(root):
    """The results page's performance section is the last targets table of
    benchmarks/RESULTS.md, row for row, and nothing after it."""
    from springflow.results_page import performance_targets

    md = ("# b\n\n### Targets (old)\n\n| a | b |\n| --- | --- |\n| x | missed |\n\n"
          "## later\n\n### Targets (new)\n\n| a | b |\n| --- | --- |\n| y | met |\n\n"
          "## after\n\ntext\n")
    sec = performance_targets(md)
    assert sec[0] == "## Performance: Targets (new)"
    assert "| y | met |" in sec and "| x | missed |" not in sec and "text" not in sec
    assert performance_targets("# nothing\n") == []
    real = performance_targets((root / "benchmarks" / "RESULTS.md").read_text())
    assert real and sum(ln.startswith("| ") for ln in real) >= 4


def test_verdict_changes_name_why_each_changed():
    from springflow.report.changes import verdict_changes

    prev = {"claims": [{"id": "a", "verdict": "agrees", "kind": "physics"},
                       {"id": "gamma_c_ratio", "verdict": "agrees", "kind": "physics"},
                       {"id": "m", "verdict": "agrees", "kind": "physics"},
                       {"id": "same", "verdict": "agrees", "kind": "physics"}]}
    now = {"claims": [
        {"id": "a", "verdict": "disagrees", "kind": "physics", "how": "new primary",
         "previous_primary": {"verdict": "agrees"}, "measured_value": 1.0},
        {"id": "gamma_c_ratio", "verdict": "disagrees", "kind": "physics", "how": "x"},
        {"id": "m", "verdict": "agrees", "kind": "convergence", "how": "y"},
        {"id": "same", "verdict": "agrees", "kind": "physics", "how": "z"},
        {"id": "new", "verdict": "agrees", "kind": "physics", "how": "w"}]}
    rows = {r["id"]: r for r in verdict_changes(prev, now)}
    assert set(rows) == {"a", "gamma_c_ratio", "m", "new"}
    assert rows["a"]["why"].startswith("primary reading")
    assert rows["gamma_c_ratio"]["why"].startswith("size-matched")
    assert rows["m"]["why"] == "kind physics -> convergence"
    assert rows["new"]["previous"] is None and rows["new"]["why"].startswith("a claim added")


def test_the_jobs_each_invocation_ran_are_read_from_its_snakemake_log(tmp_path):
    """ship's ``jobs_run``: the "Job stats" table of each Snakemake log, oldest first."""
    from springflow.reference import jobs_run

    logs = tmp_path / ".snakemake" / "log"
    logs.mkdir(parents=True)
    (logs / "2026-12-21T010000.000000.snakemake.log").write_text(
        "Building DAG of jobs...\nJob stats:\njob            count\n-----------  -------\n"
        "build_mesh         3\nnve_crumpling      2\ntotal              5\n\nSelect jobs\n")
    (logs / "2026-12-21T020000.000000.snakemake.log").write_text(
        "Job stats:\njob       count\n------  -------\nshapes        1\ntotal         1\n")
    (logs / "2026-12-21T030000.000000.snakemake.log").write_text("Nothing to be done.\n")
    got = jobs_run(tmp_path)
    assert [g["jobs"] for g in got] == [5, 1]
    assert got[0]["by_rule"] == {"build_mesh": 3, "nve_crumpling": 2}
    assert got[1]["log"].startswith("2026-12-21T02")


def test_ship_refuses_time_files_that_do_not_match_the_invocations(tmp_path, root):
    """The results page shows each --time file beside the jobs of one Snakemake log: ship
    refuses a count of time files that is not the count of invocations that ran jobs, and
    writes nothing."""
    run = _finished_run(tmp_path / "run", root)
    logs = run / ".snakemake" / "log"
    logs.mkdir(parents=True)
    for hour, n in (("01", 5), ("02", 3)):
        (logs / f"2026-12-21T{hour}0000.000000.snakemake.log").write_text(
            f"Job stats:\njob       count\n------  -------\nshapes        {n}\n"
            f"total         {n}\n")
    (logs / "2026-12-21T030000.000000.snakemake.log").write_text("Nothing to be done.\n")
    pred = tmp_path / "pred.json"
    pred.write_text(json.dumps({"total_seconds_2cores": 4000.0}))
    t1, t2 = tmp_path / "t1.txt", tmp_path / "t2.txt"
    t1.write_text(TIME_V)
    t2.write_text(TIME_V)
    dest = tmp_path / "ref"
    with pytest.raises(ValueError, match=r"1 --time file\(s\) for the 2 invocation\(s\)"):
        ship(run, dest, [t2], pred)
    assert not dest.exists()
    out = ship(run, dest, [t1, t2], pred)
    assert [j["jobs"] for j in out["jobs_run"]] == [5, 3] and len(out["invocations"]) == 2


def test_results_page_shows_the_verdict_changes_of_every_shipped_reference():
    """A re-ship that changed no verdict says so, and the changes of the references it
    replaced (its history) still show, claim by claim."""
    from springflow.results_page import reference_changes

    row = {"id": "gamma_c_ratio", "previous": "inconclusive", "previous_measured": 1.146,
           "now": "agrees", "measured": 1.153, "why": "the same reading on new replicas"}
    prov = {"previous": {"commit": "b43", "counts": {"agrees": 16}}, "counts": {"agrees": 16},
            "changes_from_previous": [],
            "history": [{"commit": "b43", "date": "2026-12-21", "counts": {"agrees": 16},
                         "changes_from_previous": [row]}]}
    text = "\n".join(reference_changes(prov))
    assert "No verdict changed from the reference before this one (runs at b43" in text
    assert "### Verdicts changed at the reference of 2026-12-21 (runs at b43)" in text
    assert "| gamma_c_ratio | inconclusive | 1.146 | agrees | 1.153 |" in text
    now = reference_changes({**prov, "changes_from_previous": [row], "history": []})
    assert now[0] == "### Verdicts changed from the previous reference"
    assert reference_changes(None) == []


def test_results_page_shows_the_rebuilds_of_the_references_a_reship_replaced():
    """A report rebuilt from its products (no run) stays on the results page after the
    reference is re-shipped: the rebuild moves into the history with its reference."""
    from springflow.results_page import reference_rebuilds

    rb = {"commit": "436e359ba600e76", "why": "the slope's sums", "counts_before": {"a": 1},
          "counts": {"a": 1}, "changes": []}
    now = "\n".join(reference_rebuilds({"rebuilds": [rb]}))
    assert "### Verdicts changed by rebuilding the reference's report at 436e359ba600" in now
    later = "\n".join(reference_rebuilds(
        {"history": [{"commit": "f2f", "date": "2026-12-21", "rebuilds": [rb]}]}))
    assert ("rebuilding the report of the reference of 2026-12-21 (runs at f2f) at "
            "436e359ba600") in later and "Why: the slope's sums." in later
    assert reference_rebuilds({"history": [{"commit": "f2f"}]}) == []


def test_results_page_names_each_invocation_of_a_reference_run_and_its_note():
    """A reference made in two invocations (a run, then a product and the report rerun
    after the config changed) is not one run of their summed wall: the page gives each
    invocation's wall and jobs, and the note its shipper wrote."""
    from springflow.results_page import side_by_side

    claim = {"id": "c", "paper_value": 1.0, "measured_value": 1.0, "verdict": "agrees",
             "product": "p"}
    rep = {"claims": [claim], "counts": {"agrees": 1, "disagrees": 0}}
    run = {"wall_seconds": 4868.0, "cpu_seconds": 9222.0, "predicted_seconds": 4987.0,
           "machine": {"cores": 2, "cpu": "x"}, "note": "the second reran the product",
           "invocations": [{"wall_seconds": 4683.0}, {"wall_seconds": 185.0}],
           "jobs_run": [{"jobs": 645}, {"jobs": 3}]}
    text = "\n".join(side_by_side(rep, rep, run=run))
    assert "2 invocations (4683 s for 645 jobs, 185 s for 3 jobs)" in text
    assert "Its note: the second reran the product" in text
    one = {**run, "invocations": run["invocations"][:1], "jobs_run": run["jobs_run"][:1]}
    one.pop("note")
    text = "\n".join(side_by_side(rep, rep, run=one))
    assert "; 1 invocation, each" in text and "Its note" not in text
