"""Real Snakemake, real LAMMPS, end to end on a small configuration."""

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from conftest import snakemake

from springflow import networks
from springflow.lammps.process import INPUTS_DIR
from springflow.report import CLAIMS, Tolerance, verdict

pytestmark = [pytest.mark.workflow, pytest.mark.lammps]

SMALL = yaml.safe_load((Path(__file__).parents[1] / ".test" / "config.yaml").read_text())
"""The quick configuration (.test/config.yaml), the one every workflow test starts from."""


def canon(name: str) -> str:
    """The canonical name under which the workflow keeps a network of SMALL."""
    return networks.canonical(name, SMALL)


SHAPES_KEYS = {"network", "V", "E", "F", "max_strain", "residual_energy", "out_of_plane_max",
               "out_of_plane_mean", "disclination_curvature", "total_curvature", "stress_free",
               "minimizer", "iterations", "minimized_data"}


@pytest.fixture(scope="module")
def small_run(tmp_path_factory, root):
    work = tmp_path_factory.mktemp("wf")
    (work / "config.yaml").write_text(yaml.safe_dump(SMALL))
    proc = snakemake(work, root)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return work


def test_products_and_contract(small_run):
    fig = small_run / "results" / "figures"
    from springflow.products import PRODUCTS, enabled_products

    assert enabled_products(SMALL) == list(PRODUCTS)  # the quick run makes every product
    for product in PRODUCTS:
        for ext in ("png", "pdf", "json"):
            assert (fig / f"{product}.{ext}").stat().st_size > 0
    data = json.loads((fig / "shapes.json").read_text())
    rows = {r["name"]: r for r in data["networks"]}
    assert set(rows) == {canon(n) for n in SMALL["shapes"]["networks"]}
    for name, row in rows.items():
        assert SHAPES_KEYS <= set(row), name
        assert (small_run / row["minimized_data"]).is_file()
        assert row["total_curvature"] == pytest.approx(4 * 3.141592653589793, abs=1e-8)
        assert row["stress_free"] == (row["max_strain"] <= 1e-9)
    assert rows[canon("chiral")]["V"] == 72 and rows[canon("chiral")]["network"] == {
        "kind": "regular", "p": 2, "q": 1}
    assert len(rows[canon("r20")]["disclination_curvature"]) == 12
    assert rows[canon("amorphous_small")]["out_of_plane_max"] is None
    # logs and benchmarks exist for the LAMMPS rules
    assert (small_run / "logs" / "minimize" / f"{canon('chiral')}.log").is_file()
    assert (small_run / "results" / "benchmarks" / "minimize" / f"{canon('chiral')}.tsv"
            ).is_file()
    paths = {(p["minimizer"], p["dl_c"]): p for p in data["relaxation_paths"]}
    assert set(paths) == {("sd", 1e-5), ("cg", 1e-7), ("sd", 1e-6)}
    for p in paths.values():
        assert {"max_strain", "max_net_force", "criterion", "out_of_plane_max", "soft_modes",
                "iterations"} <= set(p)
    assert paths[("cg", 1e-7)]["max_strain"] < 1e-6
    force = paths[("sd", 1e-6)]  # stopped on the net force: that, not the strain, is bounded
    assert force["criterion"] == "net_force"
    assert not force["reached_dl_c"] or force["max_net_force"] < 1e-6
    study = json.loads((fig / "stress_free_study.json").read_text())
    assert sum(g["networks"] for g in study["by_V"]) == 4
    methods = {(m["method"], m["V"]): m for m in study["methods"]}
    assert {("direct", 20), ("multistart", 30), ("defect_selected", 30)} <= set(methods)
    for m in methods.values():
        assert {"method", "V", "tried", "stress_free", "low", "high", "cpu_seconds"} <= set(m)
    assert methods[("defect_selected", 30)]["tried"] >= 1
    search = json.loads((small_run / f"results/search/{canon('sf')}/search.json").read_text())
    assert search["tried"][-1]["stress_free"] and search["seed"] == search["tried"][-1]["seed"]
    topo = json.loads((small_run / f"results/meshes/{canon('sf')}/topology.json").read_text())
    assert topo["meta"]["search"]["seed"] == search["seed"]


def test_energy_ratio_contract(small_run):
    data = json.loads((small_run / "results" / "figures" / "energy_ratio.json").read_text())
    assert len(data["cases"]) == 6 and len(data["strain_law"]) == 4
    for c in data["cases"]:
        assert {"network", "V", "E", "gamma", "replicas", "late_ratio", "late_ratio_err",
                "late_ratio_raw", "paper_prediction", "predicted_equipartition",
                "predicted_per_replica", "remove_momentum", "stress_free", "max_strain",
                "left_basin", "max_rel_energy_error"} <= set(c)
        assert c["paper_prediction"] == pytest.approx(c["V"] / (c["V"] - 2))
        assert len(c["predicted_per_replica"]) == c["replicas"]
        assert 0 < c["max_rel_energy_error"] < 1e-3
        assert c["late_ratio_err"] > 0
    removed = [c for c in data["cases"] if c["remove_momentum"] == "linear+angular"]
    assert len(removed) == 2 and all(c["predicted_equipartition"] == 1.0 for c in removed)
    for row in data["gamma_scan"]:
        assert {"name", "gamma", "remove_momentum", "late_ratio", "late_ratio_err",
                "window"} <= set(row)
    assert [w["window"] for w in data["window_scan"]] == [10.0, 30.0]
    assert {"name", "gamma", "window", "late_ratio"} <= set(data["window_scan"][0])
    hyps = {e["hypothesis"] for e in data["explanation"]}
    assert hyps == {"rigid_body_share", "zero_modes_quartic", "soft_modes_crossover",
                    "incomplete_equilibration"}
    for e in data["explanation"]:
        assert {"hypothesis", "predicts", "measured", "supported"} <= set(e)
    for key in ("residual_force_max", "releasable_energy", "residual_check",
                "min_ep_above_minimum"):
        assert key in json.loads((small_run / f"results/ratio/{canon('r20')}/gamma0.1/"
                                  "run.json").read_text())
    for s in data["strain_law"]:
        assert s["predicted"] == pytest.approx(s["V"] / (2 * s["E"]) * s["gamma"] ** 2)
    run = json.loads((small_run / f"results/ratio/{canon('r20')}/gamma0.1/run.json"
                      ).read_text())
    for key in ("config_hash", "lammps_version", "lammps_command", "wall_seconds"):
        assert run["provenance"][key]
    from springflow.scenes import case_seed

    own = case_seed(1, canon("r20"), "gamma0.1")  # the scene's seed 1, this case's own draw
    assert run["scene_seed"] == 1 and run["seeds"] == [[own, 0], [own, 1]]
    assert run["dt"] == 0.02
    # the virial identity closes on every energy case (residual: integration error)
    vi = data["virial_identity"]
    assert len(vi["cases"]) == len(data["cases"]) + len(data["window_cases"])
    assert vi["max_abs_residual"] < 1e-3, vi["max_abs_residual"]
    for c in data["cases"]:
        v = c["virial_identity"]
        assert v["ratio"] - 1 == pytest.approx(v["extension"] + v["boundary"] + v["force"]
                                               + v["residual"], abs=1e-12)
    assert run["residual_check"] == "ok" and len(run["min_ep_above_minimum"]) == 2
    assert run["releasable_energy"] is not None and not run["left_basin"]
    # the virial observables where the identity reads them, and nowhere else (a spectra
    # run writes its energies alone)
    assert "virial" in run["files"] and (small_run / run["files"]["virial"]).is_file()
    spec = sorted((small_run / "results" / "spec").glob("*/*/run.json"))
    assert spec
    for path in spec:
        files = json.loads(path.read_text())["files"]
        assert "energies" in files and "virial" not in files, (path, files)
        assert not (path.parent / "lammps" / "virial.txt").exists()


def test_dynamics_products_contract(small_run):
    fig = small_run / "results" / "figures"
    sp = json.loads((fig / "spectra.json").read_text())
    assert len(sp["cases"]) == 2 and len(sp["table"]) == 2
    for c in sp["cases"]:
        assert {"network", "gamma", "omega_M", "period_M"} <= set(c)
        assert c["period_M"] == pytest.approx(2 * 3.141592653589793 / c["omega_M"])
    for c in sp["cases"] + sp["table"]:
        assert set(c["omega_M_by_cut"]) == {"0.01", "0.05", "0.1"}
        # a larger cut keeps fewer peaks: omega_M can only fall
        cuts = [c["omega_M_by_cut"][k] for k in ("0.01", "0.05", "0.1")]
        assert cuts == sorted(cuts, reverse=True)
    for c in sp["cases"]:
        assert c["omega_M_from_T_i"]["median"] > 0
    b = sp["breathing"][0]
    assert {"network", "omega_g", "hessian_omegas", "omega_from_ek_spectrum"} <= set(b)
    assert b["omega_g"] > 0 and b["hessian_radial_modes"][0]["overlap"] > 0
    cr = json.loads((fig / "crumpling.json").read_text())
    for c in cr["collapse"]:
        assert {"network", "V", "gamma", "replicas", "collapsed", "window", "median_tau_c",
                "ci_low", "ci_high"} <= set(c)
        assert 0 <= c["collapsed"] <= c["replicas"]
        by = c["tau_c_by_reading"]
        assert set(by) == {"0.75", "0.5", "0.25", "onset_to_end"}
        for rd in by.values():
            assert {"collapsed", "replicas", "mean_collapsed", "sd_collapsed", "km_median",
                    "km_low", "km_high", "restricted_mean", "window"} <= set(rd)
            assert rd["restricted_mean"] <= rd["window"] + 1e-9
        # a deeper threshold is crossed later, by no more replicas
        assert by["0.25"]["collapsed"] <= by["0.5"]["collapsed"] <= by["0.75"]["collapsed"]
    assert set(cr["gamma_c"]) == {"regular", "amorphous"}
    assert all("definition" in v for v in cr["gamma_c"].values())
    readings = cr["gamma_c_readings"]
    assert {r["reading"] for r in readings} == {"half_collapsed", "divergence"}
    for r in readings:
        assert {"reading", "threshold", "window", "gamma_c", "low", "high"} <= set(r)
        assert ("name" in r) != ("family" in r)
    # the dt check pairs each crumple_dt run with the crumple run of its network and Gamma
    eq = cr["dt_equivalence"]
    assert [(r["gamma"], r["dt_reference"], r["dt_test"]) for r in eq["per_gamma"]] == \
        [(0.3, 0.02, 0.05), (0.6, 0.02, 0.05)]
    for r in eq["per_gamma"]:
        assert r["paired"] and r["replicas"] == [3, 3]
        assert r["low"] <= r["ratio"] <= r["high"]
        assert r["equivalent"] == (1 - eq["margin"] <= r["low"] and r["high"] <= 1 + eq["margin"])
    assert {p["run"] for p in cr["runs"]} >= {r["runs"][1] for r in eq["per_gamma"]}
    for name, keys in (("speeds", {"gamma"}), ("speeds_gaussian", {"mu", "sigma"})):
        d = json.loads((fig / f"{name}.json").read_text())
        for c in d["cases"]:
            assert {"network", "v_p", "relaxation_time", "gof_time",
                    "noise_floor_time"} | keys <= set(c)
            assert c["v_p"] > 0


def test_precision_products_and_budget_dt(small_run):
    fig = small_run / "results" / "figures"
    wp = json.loads((fig / "work_precision.json").read_text())
    assert wp["slope"] == pytest.approx(2.0, abs=0.2)
    for r in wp["rows"]:
        assert {"network", "V", "gamma", "dt", "steps", "max_rel_energy_error",
                "loop_seconds", "atom_steps_per_second"} <= set(r)
    st = json.loads((fig / "stability.json").read_text())
    outcomes = {r["outcome"] for r in st["rows"]}
    assert {"ok", "refused", "over budget"} <= outcomes
    for r in st["rows"]:
        assert {"case", "network", "k0", "gamma", "dt", "dt_limit", "max_rel_energy_error",
                "outcome", "detected_by"} <= set(r)
        if r["dt"] >= r["dt_limit"] and "run anyway" not in r["case"]:
            assert r["outcome"] == "refused"
    # the speed scene gives no dt: it is chosen from its energy budget, and meets it
    run = json.loads((small_run / f"results/speed/{canon('r20')}/gamma0.1/run.json"
                      ).read_text())
    assert run["dt_from_budget"] and run["dt"] < run["dt_limit"]
    assert run["max_rel_energy_error"] <= run["energy_tolerance"]


def test_adding_a_gamma_adds_only_its_jobs(small_run, root):
    cfg = yaml.safe_load((small_run / "config.yaml").read_text())
    cfg["scenes"]["ratio"]["disturbance"]["gamma"].append(0.2)
    alt = small_run / "config_more.yaml"
    alt.write_text(yaml.safe_dump(cfg))
    proc = snakemake(small_run, root, "-n", "--configfile", str(alt))
    assert proc.returncode == 0, proc.stderr[-2000:]
    out = proc.stdout + proc.stderr
    jobs = dict(re.findall(r"^(\w+)\s+(\d+)$", out, re.M))
    assert jobs.get("nve_ratio") == "2"  # gamma 0.2 on each of the two networks
    assert jobs.get("energy_ratio") == "1"
    assert "minimize" not in jobs and "build_mesh" not in jobs
    # a network added to the scene adds its own jobs only (it is already relaxed)
    cfg = yaml.safe_load((small_run / "config.yaml").read_text())
    cfg["scenes"]["ratio"]["networks"].append("chiral")
    alt.write_text(yaml.safe_dump(cfg))
    out = snakemake(small_run, root, "-n", "--configfile", str(alt))
    jobs = dict(re.findall(r"^(\w+)\s+(\d+)$", out.stdout + out.stderr, re.M))
    assert jobs.get("nve_ratio") == "2" and "minimize" not in jobs, jobs


def _scheduled(proc) -> dict[str, int]:
    return {k: int(v) for k, v in re.findall(r"^(\w+)\s+(\d+)$", proc.stdout + proc.stderr,
                                             re.M)}


def test_every_config_value_a_job_reads_is_a_rule_param(small_run, root):
    """integrator.error_coefficient decides the budget scene's dt and every NVE job's dt
    check, and the stability cases' refusals: changing it schedules exactly those jobs (and
    what reads them), no build, relaxation, modes or work-precision job. The LAMMPS
    timeouts rerun nothing; the work-precision sweep of one network is that network's job's
    param, not the list of networks (reliability issue #37 case 12)."""
    def dry(patch):
        cfg = yaml.safe_load((small_run / "config.yaml").read_text())
        for k, v in patch.items():
            cfg[k] = {**cfg.get(k, {}), **v}
        alt = small_run / "config_param.yaml"
        alt.write_text(yaml.safe_dump(cfg))
        proc = snakemake(small_run, root, "-n", "--configfile", str(alt))
        assert proc.returncode == 0, proc.stderr[-2000:]
        return _scheduled(proc)

    nve_jobs = sum(len(networks.canonical_list(sc["networks"], SMALL)) *
                   len(sc["disturbance"].get("gamma") or sc["disturbance"].get("amplitude")
                       or sc["disturbance"]["mu"]) for sc in SMALL["scenes"].values())
    jobs = dry({"integrator": {"error_coefficient": 0.09}})
    assert sum(v for k, v in jobs.items() if k.startswith("nve_")) == nve_jobs, jobs
    assert jobs.get("stability_cases") == 1, jobs
    for stage in ("build_mesh", "minimize", "modes", "plan", "relax_path",
                  "work_precision_network", "stress_free_method", "stress_free_search"):
        assert stage not in jobs, (stage, jobs)
    # the timeouts and the progress cadence change how a job is watched, not what it
    # computes: changing them reruns nothing (4416eec reran every LAMMPS job)
    jobs = dry({"lammps": {"timeout_floor_s": 500.0, "timeout_factor": 5.0,
                           "progress_s": 3.0}})
    assert not jobs, jobs
    # a work-precision network added runs its own job only; an alias renamed, none
    cfg = yaml.safe_load((small_run / "config.yaml").read_text())
    jobs = dry({"work_precision": {"networks": [*cfg["work_precision"]["networks"],
                                                "chiral"]}})
    assert jobs.get("work_precision_network") == 1, jobs
    jobs = dry({"networks": {"r20_renamed": cfg["networks"]["r20"]},
                "work_precision": {"networks": ["r20_renamed", "amorphous_small"]}})
    assert "work_precision_network" not in jobs, jobs


def test_rerun_has_nothing_to_do(small_run, root):
    assert (small_run / "results/report/reproduction.json").is_file()
    proc = snakemake(small_run, root, "-n")
    assert proc.returncode == 0
    assert "Nothing to be done" in proc.stdout + proc.stderr


@pytest.mark.parametrize("patch,message", [
    ({"networks": {"bad": {"kind": "regular", "p": 0, "q": 0}}}, "0 is less than the minimum of 1"),
    ({"networks": {"bad": {"kind": "amorphous", "n": 10}}}, "'seed' is a required property"),
    ({"networks": {"bad": {"kind": "regular", "p": 2, "q": 1, "n": 5}}},
     "networks.bad.n: unknown key"),
    ({"relaxation": {"dl_c": -1.0}}, "dl_c"),
    ({"unknown_key": 1}, "unknown_key"),
    ({"shapes": {"networks": ["missing_net"]}}, "missing_net"),
    ({"scenes": {"ratio": {**SMALL["scenes"]["ratio"], "dt": 5.0}}},
     "beyond the velocity-Verlet stability limit"),
    ({"scenes": {"ratio": {**SMALL["scenes"]["ratio"], "dt": 0.3}}}, "over the budget"),
])
def test_bad_config_rejected_before_any_job(tmp_path, root, patch, message):
    cfg = json.loads(json.dumps(SMALL))
    for k, v in patch.items():
        cfg[k] = {**cfg[k], **v} if isinstance(v, dict) and k in cfg else v
    if "networks" in patch:
        cfg["shapes"]["networks"] = ["bad"]
    (tmp_path / "config.yaml").write_text(yaml.safe_dump(cfg))
    proc = snakemake(tmp_path, root, "-n")
    assert proc.returncode != 0
    assert message in proc.stdout + proc.stderr
    assert not (tmp_path / "results").exists()


def equivalence(rec: dict) -> str:
    """A verdict recomputed from a report row's recorded band and interval alone."""
    if rec["interval"] is None:
        return "not measured"
    lo, hi = (-float("inf") if rec["band"][0] is None else rec["band"][0],
              float("inf") if rec["band"][1] is None else rec["band"][1])
    a, b = rec["interval"]
    if rec.get("lower_bound"):
        return "disagrees" if a > hi else "agrees" if a >= lo and hi == float("inf") \
            else "inconclusive"
    return "agrees" if lo <= a and b <= hi else "disagrees" if b < lo or a > hi \
        else "inconclusive"


def test_every_verdict_of_the_rebuilt_reference_follows_from_its_numbers(root):
    """The shipped reference's report (rebuilt from its products): each claim's and each
    reading's verdict is the equivalence rule on its recorded band and interval alone, and
    every claim's primary is the row its selector picks from the published table."""
    from springflow.reference import REFERENCE_DIR

    rep = json.loads((root / REFERENCE_DIR / "reproduction.json").read_text())
    assert len(rep["claims"]) == len(CLAIMS) and rep["readings"]
    for c in rep["claims"]:
        if c["verdict"] not in ("not comparable", "not measured"):
            assert equivalence(c) == c["verdict"], c["id"]
        for r in c["readings"]:
            if r["verdict"] in ("agrees", "disagrees", "inconclusive"):
                assert equivalence(r) == r["verdict"], (c["id"], r["definition"])
        if c["measured_value"] is not None:
            assert any(row["how"] == c["how"] and row["value"] == c["measured_value"]
                       for row in rep["readings"]), c["id"]


def test_every_verdict_follows_from_its_numbers(small_run):
    rep = json.loads((small_run / "results/report/reproduction.json").read_text())
    assert len(rep["claims"]) == len(CLAIMS)
    for c in rep["claims"]:
        assert {"id", "section", "claim", "paper_value", "measured_value", "uncertainty",
                "product", "verdict", "reason"} <= set(c)
        tol = Tolerance(c["tolerance"]["kind"], c["tolerance"]["value"])
        assert c["kind"] in ("identity", "physics", "convergence", "bound")
        if c["verdict"] == "not comparable":
            assert c["reason"] and c["id"] == "v_p"
        else:
            own = c["interval"] if c.get("own_interval") else None  # a bootstrap's own
            assert verdict(c["measured_value"], c["paper_value"], tol,
                           c["uncertainty"], c["lower_bound"], own)[0] == c["verdict"], c["id"]
            assert equivalence(c) == c["verdict"], c["id"]
        assert c["readings"][0]["verdict"] == c["verdict"]  # the primary reading
        for r in c["readings"]:
            assert {"definition", "measured_value", "uncertainty", "unit", "verdict",
                    "reason", "band", "interval", "setup"} <= set(r)
            if r["verdict"] in ("agrees", "disagrees", "inconclusive"):
                assert equivalence(r) == r["verdict"], (c["id"], r["definition"])
    assert {c["id"] for c in rep["claims"] if c["kind"] == "identity"} >= {"V_and_f",
                                                                          "f_amorphous"}
    for key in ("springflow_version", "commit", "dirty", "config_hash", "config_file",
                "lammps_version", "date"):
        assert key in rep["provenance"]
    md = (small_run / "results/report/reproduction.md").read_text()
    assert "Physics claims:" in md and "Replicas per run" in md
    table = md.split("## Claim by claim")[1].split("\n## ")[0]
    assert table.count("\n| ") == len(CLAIMS) + 2  # header, separator, one row a claim
    # the changed-verdict list and the reconciliation table: one row per listed claim
    changed = md.split("## Verdicts changed by the paper's own primary reading")[1]
    assert changed.split("\n## ")[0].count("\n| ") == (
        len(rep["changed_from_previous_primary"]) + 2 if rep["changed_from_previous_primary"]
        else 0)
    disagree = [c["id"] for c in rep["claims"] if c["verdict"] == "disagrees"]
    assert [r["id"] for r in rep["reconciliation"]] == disagree
    if disagree:
        rec = md.split("## Reconciliation")[1].split("\n## ")[0]
        assert rec.count("\n| ") == len(disagree) + 2
    more = [c for c in rep["claims"] if len(c["readings"]) > 1]
    assert "strain_law" in {c["id"] for c in more}
    readings = md.split("## Readings")[1]
    # header, separator, a summary row a claim, then its readings
    assert readings.count("\n| ") == sum(len(c["readings"]) + 1 for c in more) + 2
    assert (small_run / "results/report/reproduction.html").stat().st_size > 0


def test_workflow_share_accounts_for_every_job_and_lammps_run(small_run, root, capsys):
    """benchmarks/workflow_share.py, which records the default run's time per rule, reads
    this run's Snakemake log and LAMMPS logs completely."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("workflow_share",
                                                  root / "benchmarks" / "workflow_share.py")
    ws = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(ws)
    results = small_run / "results"
    log = sorted((small_run / ".snakemake" / "log").glob("*.snakemake.log"))[0]
    walls = ws.rule_wall(log)
    finished = log.read_text().count("Finished jobid:")
    assert sum(n for n, _ in walls.values()) == finished > 0
    runs = sorted(results.glob("*/*/*/run.json"))
    assert walls["nve"][0] == len(runs) > 0
    loops = ws.lammps_loops(results)
    # one LAMMPS run (one loop) per NVE job; a halting job retires its collapsed replicas
    # between segments, one loop each (lammps_inputs/in.retire)
    recs = [json.loads(r.read_text()) for r in runs]
    plain = [r for r in recs if not r.get("halt_below_rg2_over_R2")]
    segmented = [r for r in recs if r.get("halt_below_rg2_over_R2")]
    assert plain and segmented
    per_log = sum((small_run / r["log"]).read_text().count("Loop time of") for r in segmented)
    assert per_log > len(segmented)
    assert loops["nve"][1] == len(plain) + per_log
    assert loops["minimize"][1] >= walls["minimize"][0]
    assert sum(json.loads(r.read_text())["provenance"]["loop_seconds"] for r in runs) == \
        pytest.approx(loops["nve"][0], rel=1e-3, abs=1e-3)
    time_txt = small_run / "time.txt"
    time_txt.write_text("\tUser time (seconds): 90.00\n\tSystem time (seconds): 10.00\n"
                        "\tElapsed (wall clock) time (h:mm:ss or m:ss): 1:02.50\n")
    assert ws.cpu_seconds(time_txt) == (100.0, 62.5)
    ws.main([str(results), str(time_txt), str(log)])
    out = capsys.readouterr().out
    assert "| nve |" in out and "**total**" in out


def test_snakemake_report_gives_each_product_its_own_caption(small_run, root):
    """Every product's figure is in the Snakemake report with its own module's caption."""
    from springflow.products import PRODUCTS

    proc = snakemake(small_run, root, "--report", "report.html")
    assert proc.returncode == 0, proc.stderr[-2000:]
    html = (small_run / "report.html").read_text()
    for name, mod in PRODUCTS.items():
        assert f"{name}.png" in html, name
        assert mod.caption.split("(")[0].strip()[:40] in html, name
    # the per-panel captions the product jobs wrote, rendered
    first = (small_run / "results/figures/crumpling.caption.md").read_text().splitlines()[2]
    assert first.startswith("- **(a)**")
    assert "<strong>(a)</strong>" in html  # rendered as a list, its letters bold
    assert json.dumps(first.split("** ", 1)[1][:40])[1:-1] in html  # the report's JSON
    assert "reproduction.html" in html and "every quantitative claim of the paper" in html
    assert "arXiv:2508.18184" in html  # the workflow description


PROVENANCE = {"springflow_version", "commit", "dirty", "config_hash", "config_file",
              "lammps_version", "date"}


def test_provenance_everywhere_and_the_config_kept(small_run):
    """One provenance block in every run record, relaxation record, product JSON and the
    report; the merged config behind its hash kept under results/configs/; files honour
    the umask."""
    import os
    import stat

    results = small_run / "results"
    paths = [*results.glob("*/*/*/run.json"), *results.glob("relaxed/*/relax.json"),
             *results.glob("figures/*.json"), results / "report/reproduction.json"]
    hashes = set()
    for p in paths:
        prov = json.loads(p.read_text())["provenance"]
        assert PROVENANCE <= set(prov), p
        assert prov["config_file"] and prov["config_file"][0].endswith("config.yaml"), p
        hashes.add(prov["config_hash"])
    assert len(hashes) == 1
    kept = results / "configs" / f"{hashes.pop()}.yaml"
    from springflow.config import config_hash

    assert config_hash(yaml.safe_load(kept.read_text())) == kept.stem
    mask = os.umask(0)
    os.umask(mask)
    for p in [*paths[:3], kept, results / "figures/shapes.png"]:
        assert stat.S_IMODE(p.stat().st_mode) == 0o666 & ~mask, p
    md = (results / "report/reproduction.md").read_text()
    assert "Provenance: springflow" in md


def test_results_page_is_written_from_the_products(small_run, tmp_path):
    from springflow.products import PRODUCTS
    from springflow.results_page import main

    out = tmp_path / "results.md"
    assert main([str(small_run), "--out", str(out)]) == 0
    text = out.read_text()
    rep = json.loads((small_run / "results/report/reproduction.json").read_text())
    assert f"Agrees: {rep['counts']['agrees']}, disagrees: {rep['counts']['disagrees']}" in text
    for c in rep["claims"]:
        assert f"| {c['id']}: " in text
    for name in PRODUCTS:
        assert f"(`{name}`)" in text, name
    assert "## Provenance" in text and rep["provenance"]["config_hash"] in text


def test_results_page_sets_the_reference_beside_the_run(small_run, tmp_path, root):
    """Claim by claim, this run's verdict and the shipped paper-fidelity reference's, with
    the replica counts of each, and which disagreements survive."""
    from springflow.reference import REFERENCE_DIR
    from springflow.results_page import main

    out = tmp_path / "results.md"
    assert main([str(small_run), "--out", str(out), "--reference",
                 str(root / REFERENCE_DIR)]) == 0
    text = out.read_text()
    ref = json.loads((root / REFERENCE_DIR / "reproduction.json").read_text())
    assert "## This run against the paper-fidelity reference" in text
    survive = [c["id"] for c in ref["claims"] if c["verdict"] == "disagrees"]
    section = text.split("## This run against the paper-fidelity reference", 1)[1]
    section = section.split("\n## ", 1)[0].splitlines()
    line = next(ln for ln in section if ln.startswith("Disagreements that survive"))
    for c in json.loads((small_run / "results/report/reproduction.json").read_text())["claims"]:
        theirs = next((x for x in ref["claims"] if x["id"] == c["id"]), None)
        row = next(ln for ln in section if ln.startswith(f"| {c['id']} |"))
        if theirs is None:  # a claim added since the reference was shipped
            assert "| not in the reference |" in row
            continue
        assert f"| {c['verdict']} |" in row and f"| {theirs['verdict']} |" in row
        assert (c["id"] in line) == (c["verdict"] == "disagrees" and c["id"] in survive)
    n = ref["replicas"]["crumpling"]  # a sequential reference: its fewest and most
    cell = f"{n['min']}" if n["min"] == n["max"] else f"{n['min']}-{n['max']}"
    assert any(ln.startswith("| tau_c_016 |") and ln.rstrip().endswith(f"| {cell} |")
               for ln in section), cell


def test_shipped_reference_has_the_key_sets_of_the_current_code(small_run, root):
    """Every product JSON the current code writes (here on the small config) has the key
    set of the shipped reference's: a product change that adds or drops a key makes the
    reference stale (rerun it, or decide visibly)."""
    from springflow.reference import product_keys, staleness

    current = {p.stem: product_keys(json.loads(p.read_text()))
               for p in (small_run / "results/figures").glob("*.json")}
    assert len(current) >= 8
    from test_reference import _pending  # an expected failure until the re-ship (#29)

    _pending(staleness(root=root, current_keys=current))


def test_readme_quick_start_commands_work_and_name_real_paths(tmp_path, root):
    """The README's quick start: its install line pins with constraints.txt, its run command
    is `snakemake --cores 2`; that command (as a dry run, then one small target) works on a
    tiny config, and the product paths the README names are where the run puts them."""
    readme = (root / "README.md").read_text()
    block = readme.split("## Set up and run", 1)[1].split("```bash", 1)[1].split("```", 1)[0]
    commands = [ln.split("#")[0].strip() for ln in block.strip().splitlines()]
    assert commands[0] == 'python -m pip install -c constraints.txt -e ".[test]"'
    assert commands[1] == "snakemake --cores 2"
    assert (root / "constraints.txt").is_file()
    tiny = {"networks": {"ico": {"kind": "regular", "p": 1, "q": 0}},
            "relaxation": {"dl_c": 1e-10}, "shapes": {"networks": ["ico"]}}
    (tmp_path / "config.yaml").write_text(yaml.safe_dump(tiny))
    args = commands[1].split()[1:]
    proc = snakemake(tmp_path, root, *[a for a in args if a not in ("--cores", "2")], "-n")
    assert proc.returncode == 0, proc.stderr[-2000:]
    proc = snakemake(tmp_path, root, "results/figures/shapes.json")
    assert proc.returncode == 0, proc.stderr[-2000:]
    # "Every product is `results/figures/<product>.png` and `.pdf` with a sibling `.json`"
    assert "`results/figures/<product>.png`" in readme
    for ext in ("png", "pdf", "json"):
        assert (tmp_path / f"results/figures/shapes.{ext}").is_file(), ext


def test_every_figure_passes_the_review_and_has_its_captions(small_run, monkeypatch):
    """Each product's figure, rendered again from this run's records, has no fault the
    review finds (overlapping texts, legends over data, empty panels or slots, panels
    without data, markers outside the axes, error bars over each other, series told apart
    by close colours alone, internal network names), as its JSON recorded; its caption
    file gives every panel, lettered, a caption of its own."""
    import matplotlib.pyplot as plt

    from springflow import records
    from springflow.plotting import panel_captions
    from springflow.plotting.review import review
    from springflow.products import PRODUCTS, enabled
    from springflow.products.base import figure, internal_names

    monkeypatch.chdir(small_run)
    cfg = yaml.safe_load((small_run / "config.yaml").read_text())
    names = internal_names(cfg)
    assert {"regular_p7_q3"} & names or len(names) > 3
    problems = []
    for name, mod in PRODUCTS.items():
        if not enabled(mod, cfg):
            continue
        data = json.loads((small_run / f"results/figures/{name}.json").read_text())
        assert data["figure_review"] == [], (name, data["figure_review"])
        fig = figure(mod, mod.measure(records.load_all(mod.inputs(cfg)), mod.options(cfg)))
        letters = [ax.get_title(loc="left") for ax in fig.axes if ax.get_title(loc="left")]
        assert letters and letters[0] == "(a)", name
        problems += [f"{name}: {f}" for f in review(fig, names)]
        text = (small_run / f"results/figures/{name}.caption.md").read_text()
        assert text.startswith(mod.caption), name
        for letter, cap in panel_captions(fig):
            assert cap, f"{name} {letter} has no caption"
            assert f"- **{letter}** {cap}" in text, (name, letter)
        plt.close(fig)
    assert not problems, "\n".join(problems)


def test_the_runs_table_lists_every_run(small_run):
    """springflow.runs(workdir): one row per run.json, numbers from the run records
    themselves and from the jobs' benchmarks; the CLI writes the same as CSV."""
    import csv

    import springflow

    table = springflow.runs(small_run)
    records = sorted((small_run / "results").glob("*/*/*/run.json"))
    assert len(table) == len(records) > 10
    rows = table.to_dict("records") if hasattr(table, "to_dict") else table
    by_run = {r["run"]: r for r in rows}
    for p in records:
        rec = json.loads(p.read_text())
        r = by_run[str(p.relative_to(small_run))]
        assert (r["scene"], r["case"], r["dt"], r["replicas"]) == (
            rec["scene"], rec["case"], rec["dt"], rec["replicas"])
        assert r["max_rel_energy_error"] == rec["max_rel_energy_error"]
        assert r["job_seconds"] is not None and r["job_seconds"] > 0
    out = small_run / "runs.csv"
    proc = subprocess.run([sys.executable, "-m", "springflow.runtable", str(small_run),
                           "--csv", str(out)], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert len(list(csv.DictReader(out.open()))) == len(records)


def test_every_mesh_record_names_the_blas_kernels_it_was_built_on(small_run):
    """Each network's topology.json names the BLAS libraries its build loaded and the
    kernels they dispatched to, by file name (RESULTS.md section aa: an amorphous network
    is the same to the bit only on the same kernels)."""
    records = sorted((small_run / "results" / "meshes").glob("*/topology.json"))
    assert records
    for p in records:
        libs = json.loads(p.read_text())["linear_algebra"]
        assert libs, p
        for lib in libs:
            assert lib["api"] and lib["version"] and lib["architecture"], (p, lib)
            assert "/" not in lib["library"], (p, lib)


def test_no_record_holds_an_absolute_machine_path(small_run):
    """Every record, manifest, product and report of a run names files relative to the
    working directory, and so do LAMMPS's own logs, which echo its commands (their
    ``include``, ``read_data`` and output files relative to the run's folder; the package's
    input scripts, installed outside this test's working directory, are reached by a
    relative path that climbs to them, never by an absolute one)."""
    root = str(small_run.resolve())
    inputs = re.compile(r"(?<![\w.])" + re.escape(str(INPUTS_DIR)))
    found, logs = [], 0
    for p in (small_run / "results").rglob("*"):
        if p.is_file() and p.suffix in (".json", ".md", ".html", ".sha256", ".yaml", ".csv",
                                        ".log"):
            text = p.read_text(errors="replace")
            logs += p.suffix == ".log" and text.startswith("LAMMPS (")
            if root in text or inputs.search(text):
                found.append(str(p.relative_to(small_run)))
    assert not found, found
    assert logs > 10  # the LAMMPS logs were among the files read


def test_the_html_report_colours_verdicts_and_links_every_figure(small_run):
    import html as html_lib

    page = (small_run / "results/report/reproduction.html").read_text()
    assert "<h2 id='summary'>Summary</h2>" in page and "<ul>" in page
    assert "class='agrees'" in page and "td.disagrees{" in page
    links = re.findall(r"href='([^'#][^']*)'", page)
    images = re.findall(r"<img src='([^']+)'", page)
    assert links and images
    for href in links + images:  # every figure link and image resolves from the report
        assert (small_run / "results/report" / html_lib.unescape(href)).is_file(), href
    anchors = re.findall(r"href='#([^']+)'", page)
    assert anchors and all(f"id='{a}'" in page for a in anchors), anchors


CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
LAYOUT_PROBE = """<script>
window.addEventListener('load', () => {
  const table = [...document.querySelectorAll('table')].find(
    t => [...t.rows[0].cells].some(c => c.textContent === 'claim'));
  const head = [...table.rows[0].cells].map(c => c.textContent);
  const col = head.indexOf('claim');
  const cells = [...table.rows].slice(1).map(r => r.cells[col]);
  const links = [...document.querySelectorAll('a[href$=".png"]')].map(a => a.getAttribute('href'));
  const out = {claim_column: col, viewport: window.innerWidth,
               claim_widths: cells.map(c => c.getBoundingClientRect().width),
               font_px: parseFloat(getComputedStyle(cells[0]).fontSize), links: {}};
  out.images = [...document.images].map(i => [i.getAttribute('src'), i.naturalWidth,
                                              i.getBoundingClientRect().width]);
  out.anchors = [...document.querySelectorAll('nav a')].map(
    a => [a.getAttribute('href'), !!document.getElementById(a.getAttribute('href').slice(1))]);
  let left = links.length;
  const done = () => { const p = document.createElement('pre'); p.id = 'layout';
                       p.textContent = JSON.stringify(out); document.body.appendChild(p); };
  if (!left) done();
  for (const href of links) {
    const img = new Image();
    img.onload = () => { out.links[href] = img.naturalWidth; if (!--left) done(); };
    img.onerror = () => { out.links[href] = 0; if (!--left) done(); };
    img.src = href;
  }
});
</script>"""


def browser_layout(page: Path, tmp_path: Path) -> dict:
    """What headless Chromium measures in ``page`` at 1280 px (:data:`LAYOUT_PROBE`)."""
    assert CHROMIUM, "SPRINGFLOW_REQUIRE_BROWSER is set but no chromium is installed"
    probe = page.with_name("layout-probe.html")
    probe.write_text(page.read_text().replace("</body>", LAYOUT_PROBE + "</body>"))
    try:
        proc = subprocess.run(
            [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
             "--no-first-run", "--disable-background-networking", "--disable-component-update",
             "--disable-sync", f"--user-data-dir={tmp_path / 'profile'}",
             "--allow-file-access-from-files", "--window-size=1280,900",
             "--virtual-time-budget=10000", "--dump-dom", probe.as_uri()],
            capture_output=True, text=True, timeout=120)
    finally:
        probe.unlink()
    m = re.search(r"<pre id=\"layout\">(.*?)</pre>", proc.stdout, re.S)
    assert m, (proc.returncode, proc.stderr[-2000:])
    import html as _html

    return json.loads(_html.unescape(m.group(1)))


def check_layout(layout: dict, figures: int) -> None:
    """Every claim cell at least 12 characters wide (no three-words-a-line column), every
    figure link and inline image loaded (the summary figure and one per product), no image
    wider than the page, every section of the navigation bar an anchor of the page."""
    assert layout["claim_column"] >= 0 and layout["claim_widths"]
    narrowest = min(layout["claim_widths"])
    assert narrowest >= 12 * layout["font_px"], (narrowest, layout["font_px"])
    assert layout["links"] and all(w > 0 for w in layout["links"].values()), layout["links"]
    assert len(layout["images"]) == figures + 1, layout["images"]
    assert all(natural > 0 and 0 < shown <= layout["viewport"]
               for _, natural, shown in layout["images"]), layout["images"]
    assert layout["anchors"] and all(ok for _, ok in layout["anchors"]), layout["anchors"]


@pytest.mark.skipif(CHROMIUM is None and not os.environ.get("SPRINGFLOW_REQUIRE_BROWSER"),
                    reason="no Chromium (.ci/run installs Debian's chromium)")
def test_the_report_reads_in_a_real_browser(small_run, tmp_path):
    """The reproduction report's HTML, laid out by headless Chromium at 1280 px (measured
    in the page, from the files): readable claim cells, verdict cells coloured, the
    summary figure and every product's figure inline and loaded, sections navigable."""
    page = small_run / "results/report/reproduction.html"
    rep = json.loads(page.with_suffix(".json").read_text())
    check_layout(browser_layout(page, tmp_path),
                 len({c["product"] for c in rep["claims"]} & set(rep["products"])))
    assert "td.disagrees{background" in page.read_text()


@pytest.mark.skipif(CHROMIUM is None and not os.environ.get("SPRINGFLOW_REQUIRE_BROWSER"),
                    reason="no Chromium (.ci/run installs Debian's chromium)")
def test_the_shipped_reference_report_reads_in_a_real_browser(root, tmp_path):
    """The same browser check on the shipped reference's report (in a copy of it), whose
    figures live in its products/ folder."""
    from springflow.reference import REFERENCE_DIR

    ref = tmp_path / "ref"
    shutil.copytree(root / REFERENCE_DIR, ref)
    rep = json.loads((ref / "reproduction.json").read_text())
    check_layout(browser_layout(ref / "reproduction.html", tmp_path),
                 len({c["product"] for c in rep["claims"]} & set(rep["products"])))


def test_lint_leaves_only_the_remarks_the_readme_explains(root, tmp_path):
    """`snakemake --lint` on the workflow: no remark beyond the two the README's
    Dependencies section explains (a conda environment per rule; the environment variable
    the workflow sets for its jobs)."""
    (tmp_path / "config.yaml").write_text((root / "config.yaml").read_text())
    proc = snakemake(tmp_path, root, "--lint")
    remarks = {ln.strip()[2:].split(".:")[0].split(" used but")[0]
               for ln in (proc.stdout + proc.stderr).splitlines()
               if ln.startswith("    * ")}
    assert remarks <= {"Specify a conda environment or container for each rule",
                       "Environment variable SPRINGFLOW_CONFIG_FILES"}, remarks
    readme = (root / "README.md").read_text()
    assert "snakemake --lint" in readme and "SPRINGFLOW_CONFIG_FILES" in readme


def test_the_quick_configuration_is_the_tests_and_the_readmes(root):
    """.test/config.yaml is the configuration the workflow tests run and the README's
    quick first run names."""
    assert SMALL == yaml.safe_load((root / ".test/config.yaml").read_text())
    assert "snakemake --cores 2 --directory .test" in (root / "README.md").read_text()


def test_the_readmes_job_count_and_time_are_a_measured_runs(small_run, root):
    """springflow.runstats reads the jobs and the wall time from the run's own Snakemake
    log (here: the small run's); the README's sentence is one it wrote."""
    from springflow import runstats

    stats = runstats.measure(small_run)  # the newest log of a finished run of the workflow
    log = (small_run / stats.log).read_text()
    total = int(re.findall(r"^\d+ of (\d+) steps \(100%\) done$", log, re.M)[-1])
    assert stats.jobs == total > 20
    assert 0 < stats.wall_seconds < 3600
    readme = (root / "README.md").read_text()
    block = readme.split(runstats.BEGIN)[1].split(runstats.END)[0]
    assert re.fullmatch(r"The last measured default run ran \d+ jobs in \d+ min \d+ s on 2 "
                        r"cores \(\d{4}-\d\d-\d\d; from `\.snakemake/log/[^`]+`, by `python -m "
                        r"springflow\.runstats \. --readme README\.md`\)\.", block), block
    proc = subprocess.run([sys.executable, "-m", "springflow.runstats", str(small_run / "nowhere")],
                          capture_output=True, text=True)
    assert proc.returncode == 2 and "no finished Snakemake run" in proc.stderr


def test_every_case_draws_its_own_start(small_run):
    """Independent starts (#39 part 5): within a scene no two (network, case) runs share a
    seed, and no run's E_K series is a scaled copy of another's (4416eec drew one set of
    velocities per scene: harmonic runs at two Gamma were scaled copies); scenes with one
    seed share each (network, case)'s start, as the crumpling dt check pairs them."""
    from springflow.lammps.outputs import read_ave_time_vector
    from springflow.scenes import case_seed

    runs = [json.loads(p.read_text()) | {"_path": p} for p in
            sorted((small_run / "results").glob("*/*/*/run.json"))]
    by_scene = {}
    for r in runs:
        by_scene.setdefault(r["scene"], []).append(r)
        assert [s[0] for s in r["seeds"]] == [case_seed(r["scene_seed"], r["network"]["name"],
                                                        r["case"])] * r["replicas"]
    for scene, rs in by_scene.items():
        seeds = [r["seeds"][0][0] for r in rs]
        assert len(set(seeds)) == len(seeds), scene
        series = []
        for r in rs:
            if "energies" not in r["files"]:
                continue
            e = read_ave_time_vector(small_run / r["files"]["energies"])[1][:, 0, 0]
            series.append(e[: min(len(e), 200)])
        for i in range(len(series)):
            for j in range(i + 1, len(series)):
                a, b = series[i], series[j]
                n = min(len(a), len(b))
                if n > 2 and np.std(a[:n]) > 0 and np.std(b[:n]) > 0:
                    assert abs(np.corrcoef(a[:n], b[:n])[0, 1]) < 1 - 1e-6, (scene, i, j)
    crumple = {(r["network"]["name"], r["case"]): r["seeds"] for r in by_scene["crumple"]}
    for r in by_scene["crumple_dt"]:
        assert r["seeds"] == crumple[(r["network"]["name"], r["case"])]


def _kinds(results: Path) -> dict[tuple, Path]:
    """One file of each kind a job writes, from the manifests of a finished tree: {(stage,
    the file's name with its job's wildcards blanked): path}. A kept LAMMPS folder (a
    directory output) is one kind: the folder."""
    from springflow.pipeline import STAGES

    kinds: dict[tuple, Path] = {}
    for m in sorted(results.rglob("*.sha256")):
        data = json.loads(m.read_text())
        ident = data["identity"]
        values = [v for k, v in ident.items() if k not in ("stage", "params")]
        kept = STAGES[ident["stage"]].kept
        for rel in [*data["files"], m.name]:
            parts = Path(rel).parts
            if kept and parts[0] == "lammps" and len(parts) > 1:
                rel = "lammps"
            label = rel
            for v in sorted(values, key=len, reverse=True):  # as a whole word only
                label = re.sub(rf"(?<![A-Za-z0-9]){re.escape(v)}(?![A-Za-z0-9])", "{}", label)
            kinds.setdefault((ident["stage"], label), m.parent / rel)
    return kinds


def _missing_output_jobs(out: str) -> list[str]:
    """The output lines of the jobs a dry run schedules because an output is missing."""
    blocks = re.split(r"\n(?=(?:local)?(?:rule|checkpoint) \S+:)", out)
    return [re.search(r"output: ([^\n]*)", b).group(1) for b in blocks
            if "reason: Missing output files" in b]


def test_deleting_any_file_a_job_wrote_reschedules_that_job(small_run, root, tmp_path):
    """Every file a job writes is a declared output, and rule all requests them all: for
    every kind of file (each stage's record, manifest, data, every NVE observable's file,
    each kept LAMMPS folder, every product and report file), deleting one makes
    `snakemake -n` schedule exactly one job for a missing output, the job that wrote it
    (the jobs made from it follow, their input updated). Two copies of the tree are dry-run
    side by side."""
    from concurrent.futures import ThreadPoolExecutor

    kinds = _kinds(small_run / "results")
    stages = {stage for stage, _ in kinds}
    assert {"build", "plan", "minimize", "modes", "search", "method", "relax_path",
            "work_precision", "stability", "nve", "product", "report"} <= stages
    names = {label for stage, label in kinds if stage == "nve"}
    for f in ("run.json", "run.json.sha256", "lammps/energies.txt", "lammps/virial.txt",
              "lammps/rg.txt", "lammps/frames.dump", "lammps/speeds.txt",
              "lammps/velocities.dump", "lammps/ensemble.data", "lammps/nve.log"):
        assert f in names, (f, names)
    copies = []
    for i in range(2):
        work = tmp_path / f"copy{i}"
        shutil.copytree(small_run, work, symlinks=True,
                        ignore=shutil.ignore_patterns("locks", "incomplete", "log"))
        copies.append(work)
    todo = sorted(kinds.items())

    def check(work: Path, items) -> list[str]:
        problems = []
        for kind, path in items:
            rel = path.relative_to(small_run)
            target, aside = work / rel, work.parent / f"{work.name}.aside"
            target.rename(aside)
            try:
                proc = snakemake(work, root, "-n")
            finally:
                aside.rename(target)
            jobs = _missing_output_jobs(proc.stdout + proc.stderr)
            if proc.returncode != 0 or len(jobs) != 1 or str(rel) not in jobs[0].split(", "):
                problems.append(f"{kind} {rel}: rc {proc.returncode}, jobs {jobs}")
        return problems

    with ThreadPoolExecutor(2) as pool:
        found = pool.map(check, copies, [todo[0::2], todo[1::2]])
        problems = [p for part in found for p in part]
    assert not problems, "\n".join(problems)


def test_omega_max_is_measured_once_per_network_on_the_file_the_runs_read(small_run):
    """An NVE job takes omega_max from the relax job only for the bytes it measured: every
    relax record's value is ARPACK's on its data file parsed afresh, and every run's is
    its relax record's, to the bit, named as such (#41: scipy left the NVE jobs)."""
    from springflow.analysis.modes import largest_frequency
    from springflow.io import sha256
    from springflow.lammps.datafile import read_data

    results = small_run / "results"
    relaxed = {}
    for rj in sorted(results.glob("relaxed/*/relax.json")):
        rec, data = json.loads(rj.read_text()), rj.parent / "minimized.data"
        d = read_data(data)
        assert rec["omega_max_of"]["sha256"] == sha256(data)
        assert rec["omega_max"] == largest_frequency(d.positions, d.bonds, d.k0[0], d.l0[0])
        relaxed[rj.parent.name] = rec["omega_max"]
    runs = [json.loads(p.read_text()) for p in sorted(results.glob("*/*/*/run.json"))]
    assert runs and relaxed
    for r in runs:
        net = canon(r["network"]["name"])
        assert r["omega_max"] == relaxed[net], (r["scene"], net, r["case"])
        assert r["omega_max_from"].startswith(f"results/relaxed/{net}/relax.json")
