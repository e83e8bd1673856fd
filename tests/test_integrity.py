"""Integrity of the workflow's files and processes: API arguments refused like config
values, no deletion or write through a symbolic link out of the working directory, every
LAMMPS job kind stopped by the configured timeouts, no MPICH shared-memory segment left
behind by a killed LAMMPS."""

import glob
import os
import time
from pathlib import Path

import numpy as np
import pytest

from springflow import integrity
from springflow.analysis.modes import largest_frequency, normal_modes
from springflow.dynamics import build_ensemble
from springflow.io import OutsideWorkdir, atomic_path, remove_tree
from springflow.lammps.runner import LammpsError, LammpsTimeout, run_lammps
from springflow.mesh import regular
from springflow.stages.job import Job, make_job, run

ICO = {"kind": "regular", "p": 1, "q": 0}
CONFIG = {"networks": {}, "relaxation": {"dl_c": 1e-10}}


@pytest.mark.parametrize("call,message", [
    (lambda m: largest_frequency(m.positions, m.bonds, k0=-1.0),
     r"k0 must be positive and finite, got -1.0"),
    (lambda m: largest_frequency(m.positions, m.bonds, l0=0.0),
     r"l0 must be positive and finite, got 0.0"),
    (lambda m: normal_modes(m.positions, m.bonds[:0]),
     r"bonds must be a non-empty \(E, 2\) array of particle indices, got shape \(0, 2\)"),
    (lambda m: normal_modes(m.positions, m.bonds + 100),
     r"bonds index particles 100..\d+ outside 0..11"),
    (lambda m: build_ensemble(m.positions, m.bonds + 5, {"kind": "uniform", "gamma": 0.1},
                              1, 1), r"bonds index particles 5..16 outside 0..11"),
    (lambda m: build_ensemble(m.positions, np.c_[m.bonds[:, 0], m.bonds[:, 0]],
                              {"kind": "uniform", "gamma": 0.1}, 1, 1),
     r"bonds join a particle to itself"),
    (lambda m: largest_frequency(m.positions[:, :2], m.bonds),
     r"positions must have shape \(V, 3\), got \(12, 2\)"),
])
def test_api_arguments_are_refused_naming_them(call, message):
    with pytest.raises(ValueError, match=message):
        call(regular(1, 0))


def test_no_delete_or_write_through_a_link_out_of_the_workdir(tmp_path, monkeypatch):
    outside = tmp_path / "precious"
    outside.mkdir()
    (outside / "keep.txt").write_text("mine")
    work = tmp_path / "work"
    (work / "results" / "relaxed").mkdir(parents=True)
    os.symlink(outside, work / "results" / "relaxed" / "regular_p1_q0")
    monkeypatch.chdir(work)
    target = Path("results/relaxed/regular_p1_q0/lammps")
    with pytest.raises(OutsideWorkdir, match=r"results/relaxed/regular_p1_q0/lammps: a "
                                             r"symbolic link leads it to .*precious"):
        remove_tree(target)
    with pytest.raises(OutsideWorkdir, match="outside the working directory"):
        with atomic_path("results/relaxed/regular_p1_q0/relax.json") as tmp:
            tmp.write_text("{}")
    assert (outside / "keep.txt").read_text() == "mine"
    assert sorted(p.name for p in outside.iterdir()) == ["keep.txt"]
    # a link inside the working directory is fine, and a linked work dir is removed as
    # a link, never followed
    (work / "elsewhere").mkdir()
    (work / "elsewhere" / "x").write_text("x")
    os.symlink(work / "elsewhere", work / "results" / "inner")
    remove_tree("results/inner")
    assert not (work / "results" / "inner").exists()
    assert (work / "elsewhere" / "x").is_file()


def _hanging_lmp(tmp_path: Path) -> str:
    exe = tmp_path / "fake-lmp"
    exe.write_text("#!/bin/sh\nexec sleep 307\n")
    exe.chmod(0o755)
    return str(exe)


def _job(stage, w=None, params=None, config=None, lammps=None, workdir=None, **files):
    """A job of ``stage`` run through the one job runner (springflow.stages.job)."""
    return run(Job(stage, dict(w or {}), files.get("input", {}), files.get("output", {}),
                   params or {}, config or {}, workdir, lammps or {}))


@pytest.fixture
def built(tmp_path, monkeypatch, lmp):
    """A built and a relaxed (1,0), relative paths as the workflow has them."""
    monkeypatch.chdir(tmp_path)
    mesh = "results/meshes/regular_p1_q0"
    net = {"network": "regular_p1_q0"}
    run(make_job("build", CONFIG, net, output={
        "data": f"{mesh}/network.data", "mesh": f"{mesh}/mesh.npz",
        "info": f"{mesh}/topology.json"}))
    rel = "results/relaxed/regular_p1_q0"
    run(make_job("minimize", CONFIG, net, workdir=f"{rel}/lammps",
                 input={"mesh": f"{mesh}/mesh.npz", "topology": f"{mesh}/topology.json"},
                 output={"data": f"{rel}/minimized.data", "info": f"{rel}/relax.json",
                         "lammps": f"{rel}/lammps"}))
    return {"npz": f"{mesh}/mesh.npz", "topology": f"{mesh}/topology.json",
            "data": f"{rel}/minimized.data", "relax": f"{rel}/relax.json"}


def test_every_lammps_job_kind_obeys_the_configured_timeout(built, tmp_path):
    lammps = {"executable": _hanging_lmp(tmp_path), "timeout_factor": 1e-9,
              "timeout_floor_s": 2.0}
    b = built
    mesh = {"mesh": b["npz"], "topology": b["topology"]}
    relaxed = {"data": b["data"], "relax": b["relax"]}
    net = {"network": "regular_p1_q0"}
    jobs = {
        "minimize": lambda: _job(
            "minimize", net, {"spec": ICO, "relaxation": {"dl_c": 1e-10}}, lammps=lammps,
            workdir="work/minimize", input=mesh,
            output={"data": "out/min.data", "info": "out/relax.json"}),
        "stress_free_search": lambda: _job(
            "search", {"network": "stressfree_n20"},
            {"spec": {"kind": "stressfree", "n": 20}, "relaxation": {"dl_c": 1e-10},
             "search": {"max_seeds": 1, "cpu_budget_s": 60.0}}, lammps=lammps,
            workdir="work/search", output={"json": "out/search.json"}),
        "stress_free_method": lambda: _job(
            "method", {"method": "long_anneal", "size": 20},
            {"study": {"seeds": [1], "methods": {"long_anneal": {}}, "cpu_budget_s": 60.0},
             "relaxation": {"dl_c": 1e-10}}, lammps=lammps, workdir="work/method",
            output={"json": "out/method.json"}),
        "relax_path": lambda: _job(
            "relax_path", {**net, "path": "sd_dl1e-05"},
            {"path": "sd_dl1e-05", "thresholds": [1e-6]},
            {"networks": {}, "shapes": {"relaxation_paths": {
                "paths": [{"minimizer": "sd", "dl_c": 1e-5}]}}},
            lammps=lammps, workdir="work/path", input=mesh, output={"json": "out/path.json"}),
        "nve": lambda: _job(
            "nve", {"scene": "s", **net, "case": "gamma0.1"},
            {"scene": {"disturbance": {"kind": "uniform", "gamma": 0.1}, "replicas": 1,
                       "duration": 1.0, "dt": 0.01, "energy_tolerance": 1e-3,
                       "observables": {"energies": 0.1}},
             "spec": ICO, "error_coefficient": 0.08}, lammps=lammps, workdir="work/nve",
            input=relaxed, output={"run": "out/run.json"}),
        "work_precision": lambda: _job(
            "work_precision", net,
            {"spec": ICO, "sweep": {"gamma": [0.01], "dt": [0.01], "duration": 1.0,
                                    "thermo_every": 0.1}},
            lammps=lammps, workdir="work/wp", input=relaxed, output={"rows": "out/rows.json"}),
        "stability": lambda: _job(
            "stability", {}, {"options": {"energy_budget": 1e-4, "large_p": 2},
                              "error_coefficient": 0.08},
            lammps=lammps, workdir="work/stability", input={"base": b["npz"]},
            output={"rows": "out/stability.json"}),
    }
    for kind, job in jobs.items():
        t0 = time.monotonic()
        with pytest.raises(LammpsTimeout, match="killed after its 2 s timeout"):
            job()
            pytest.fail(f"{kind}: not stopped")
        assert time.monotonic() - t0 < 60, kind
        assert not Path("out").exists() or not any(Path("out").iterdir()), kind


def test_a_killed_lammps_leaves_no_shared_memory_segment(tmp_path):
    """A real LAMMPS (MPICH) killed at its timeout: its /dev/shm segment is removed."""
    if not Path("/dev/shm").is_dir():
        pytest.skip("no /dev/shm on this machine")
    script = tmp_path / "in.sleep"
    script.write_text("shell sleep 300\n")
    before = set(glob.glob("/dev/shm/mpich_shm_*"))
    with pytest.raises(LammpsError, match="killed after its 3 s timeout"):
        run_lammps(script, {}, tmp_path / "sleep.log", cwd=tmp_path, timeout=3.0)
    new = set(glob.glob("/dev/shm/mpich_shm_*")) - before

    def alive(path):
        try:
            os.kill(int(path.split("_")[2], 16), 0)
            return True
        except ProcessLookupError:
            return False
    assert not [p for p in new if not alive(p)], new


def test_results_page_refuses_an_incomplete_run(tmp_path, capsys):
    from springflow import results_page
    from springflow.integrity import write_manifest
    from springflow.io import write_json

    fig = tmp_path / "results" / "figures"
    write_json(fig / "shapes.json", {"networks": []})
    write_manifest(fig / "shapes.json", [], {"stage": "product", "product": "shapes"})
    assert results_page.main([str(tmp_path)]) == 2
    assert "no reproduction report; run the workflow" in capsys.readouterr().err
    rep = tmp_path / "results" / "report" / "reproduction.json"
    write_json(rep, {"claims": [], "counts": {}, "products": {
        "shapes": "results/figures/shapes.json", "spectra": "results/figures/spectra.json"}})
    write_manifest(rep, [], {"stage": "report"})
    assert results_page.main([str(tmp_path)]) == 2
    assert "the products ['spectra'] of the report are missing" in capsys.readouterr().err
    write_json(rep, {"claims": [], "counts": {}, "products": {
        "shapes": "results/figures/shapes.json"}})
    write_manifest(rep, [], {"stage": "report"})
    (fig / "shapes.json").write_text("[]")
    assert results_page.main([str(tmp_path)]) == 2
    assert "shapes.json was changed after it was written" in capsys.readouterr().err


def test_the_report_refuses_a_product_that_is_not_a_record(tmp_path, monkeypatch):
    from springflow.integrity import write_manifest
    from springflow.io import CorruptFile, write_json
    from springflow.report import write_report

    monkeypatch.chdir(tmp_path)
    write_json("shapes.json", [])
    write_manifest("shapes.json", [], {"stage": "product"})
    with pytest.raises(CorruptFile, match="shapes.json: not a product record"):
        write_report({"shapes": "shapes.json"}, "r.md", "r.html", "r.json")
    assert not Path("r.json").exists()


def test_a_record_of_another_network_is_refused(tmp_path, monkeypatch):
    """A relax record (with its manifest) copied into another network's folder: its
    manifest names the other network, and the checked read refuses it, naming both."""
    from springflow.integrity import checked, write_manifest
    from springflow.io import CorruptFile, write_json

    monkeypatch.chdir(tmp_path)
    src = Path("results/relaxed/regular_p2_q0/relax.json")
    write_json(src, {"V": 42})
    write_manifest(src, [], integrity.identity("minimize", CONFIG, network="regular_p2_q0"))
    dst = Path("results/relaxed/regular_p1_q0")
    dst.mkdir(parents=True)
    for f in ("relax.json", "relax.json.sha256"):
        (dst / f).write_bytes((src.parent / f).read_bytes())
    checked(src, CONFIG)
    with pytest.raises(CorruptFile, match=r"relax.json: its manifest .* is of another job "
                                          r"\(network 'regular_p2_q0', expected "
                                          r"'regular_p1_q0'"):
        checked(dst / "relax.json", CONFIG)
    # other parameters than the config's: refused too
    other = {**CONFIG, "relaxation": {"dl_c": 1e-8}}
    with pytest.raises(CorruptFile, match="params"):
        checked(src, other)


@pytest.mark.parametrize("error", [
    "from springflow.io import CorruptFile; raise CorruptFile('results/x.json: changed')",
    "raise PermissionError(13, 'Permission denied', 'results/figures/shapes.png')",
    "raise FileNotFoundError(2, 'No such file or directory', 'results/relaxed/a/relax.json')",
])
def test_a_job_ends_a_user_error_in_one_line(tmp_path, error):
    """What a job script does first (springflow.joblog.log_to): a user error (a corrupt
    file, a read-only results folder, an input deleted while it ran) ends in one line
    naming the file, no traceback, in the job's log and on Snakemake's output."""
    import subprocess
    import sys

    log = tmp_path / "job.log"
    code = f"from springflow.joblog import log_to\nlog_to({str(log)!r})\n{error}\n"
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert proc.returncode != 0
    lines = log.read_text().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: ") and "results/" in lines[0]
    assert "Traceback" not in proc.stderr and proc.stderr.strip() == lines[0]


def test_a_lammps_jobs_identity_carries_the_content_of_its_input_scripts(tmp_path,
                                                                          monkeypatch):
    """Editing an input script changes the identity of exactly the stages that run or
    include it: in.minimize the minimizations' (not an NVE run's), obs.rg an NVE run's
    (not a minimization's); a stage that runs no LAMMPS carries no script."""
    import shutil

    from springflow import pipeline
    from springflow.config import merged_config

    cfg = merged_config(Path(__file__).parents[1] / "config.yaml")
    w_nve = {"scene": "speeds", "case": "gamma0.01", "network": "regular_p10_q0"}
    jobs = {"minimize": {"network": "regular_p7_q0"}, "nve": w_nve,
            "modes": {"network": "regular_p7_q0"}}

    def identities():
        pipeline.scripts_digest.cache_clear()
        return {s: integrity.identity(s, cfg, **w) for s, w in jobs.items()}

    try:
        before = identities()
        assert "lammps_inputs" not in pipeline.stage_params("modes", cfg, network="regular_p7_q0")
        copy = tmp_path / "lammps_inputs"
        shutil.copytree(pipeline.scripts_dir(), copy)
        monkeypatch.setattr(pipeline, "scripts_dir", lambda: copy)
        assert identities() == before  # the same bytes elsewhere: the same identities
        (copy / "in.minimize").write_text((copy / "in.minimize").read_text() + "\n# edited\n")
        edited = identities()
        assert edited["minimize"] != before["minimize"]
        assert edited["nve"] == before["nve"] and edited["modes"] == before["modes"]
        (copy / "obs.rg").write_text((copy / "obs.rg").read_text() + "\n# edited\n")
        again = identities()
        assert again["nve"] != before["nve"] and again["minimize"] == edited["minimize"]
        (copy / "in.anneal").unlink()
        with pytest.raises(ValueError, match="no LAMMPS input script 'in.anneal'"):
            identities()
    finally:  # no digest of the edited copy outlives the test
        pipeline.scripts_digest.cache_clear()
