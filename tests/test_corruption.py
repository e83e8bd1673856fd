"""Every kind of intermediate corrupted in a parseable way (one number changed, a line
dropped, a field edited, its manifest or checksums deleted, a file from another case): the
job or product downstream refuses with the file named, and ``springflow.verify`` run from
any directory finds it. Real Snakemake, real LAMMPS, a tiny configuration."""

import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from conftest import snakemake

pytestmark = [pytest.mark.workflow, pytest.mark.lammps]

NET = "regular_p2_q0"
CFG = {
    "networks": {"r20": {"kind": "regular", "p": 2, "q": 0}},
    "relaxation": {"dl_c": 1e-10},
    "shapes": {"networks": ["r20"]},
    "scenes": {
        "ratio": {"networks": ["r20"], "disturbance": {"kind": "uniform",
                                                       "gamma": [0.05, 0.1]},
                  "replicas": 2, "duration": 10.0, "dt": 0.02, "energy_tolerance": 1e-3,
                  "observables": {"energies": 0.1, "frames": 1.0}},
        "budget": {"networks": ["r20"], "disturbance": {"kind": "uniform", "gamma": [0.1]},
                   "replicas": 1, "duration": 2.0, "energy_tolerance": 1e-3,
                   "observables": {"energies": 0.2}},
    },
    "energy_ratio": {"series_scene": "ratio", "strain_scenes": ["ratio"], "late_time": 2.0,
                     "blocks": 2},
}
RUN = f"results/ratio/{NET}/gamma0.1/run.json"
BUDGET_RUN = f"results/budget/{NET}/gamma0.1/run.json"


@pytest.fixture(scope="module")
def done(tmp_path_factory, root):
    work = tmp_path_factory.mktemp("clean")
    (work / "config.yaml").write_text(yaml.safe_dump(CFG))
    proc = snakemake(work, root, "results/figures/shapes.json",
                     "results/figures/energy_ratio.json", BUDGET_RUN)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return work


def _copy(done, tmp_path) -> Path:
    work = tmp_path / "w"
    shutil.copytree(done, work, symlinks=True)
    return work


def _edit_json(path: Path, fn) -> None:
    data = json.loads(path.read_text())
    fn(data)
    path.write_text(json.dumps(data, indent=2) + "\n")


def _one_number(path: Path) -> None:
    """Change one coordinate of a LAMMPS data file (the first atom's x) by 1e-3."""
    lines = path.read_text().splitlines()
    i = lines.index("Atoms # molecular") + 2 if "Atoms # molecular" in lines else \
        next(k for k, ln in enumerate(lines) if ln.startswith("Atoms")) + 2
    parts = lines[i].split()
    parts[3] = repr(float(parts[3]) + 1e-3)
    lines[i] = " ".join(parts)
    path.write_text("\n".join(lines) + "\n")


def _scale_npz(path: Path) -> None:
    with np.load(path) as z:
        data = dict(z)
    data["positions"] = data["positions"] * 1.05
    with open(path, "wb") as fh:
        np.savez(fh, **data)


def _drop_line(path: Path) -> None:
    lines = path.read_text().splitlines(keepends=True)
    del lines[len(lines) // 2]
    path.write_text("".join(lines))


CASES = {
    # name: (what is corrupted, how, the product (or job output) that must refuse, the
    #        file its log must name)
    "relaxed data, one number": (f"results/relaxed/{NET}/minimized.data", _one_number,
                                 "shapes", "minimized.data"),
    "mesh scaled 1.05": (f"results/meshes/{NET}/mesh.npz", _scale_npz, "shapes", "mesh.npz"),
    "relax.json field": (f"results/relaxed/{NET}/relax.json",
                         lambda p: _edit_json(p, lambda d: d.update(iterations=1)),
                         "shapes", "relax.json"),
    "run.json R x 0.9": (RUN, lambda p: _edit_json(p, lambda d: d.update(R=d["R"] * 0.9)),
                         "energy_ratio", "run.json"),
    "run.json checksums deleted": (RUN, lambda p: _edit_json(p, lambda d: d.pop("checksums")),
                                   "energy_ratio", "run.json"),
    "energies line dropped": (f"results/ratio/{NET}/gamma0.1/lammps/energies.txt",
                              _drop_line, "energy_ratio", "energies.txt"),
    "modes.json field": (f"results/modes/{NET}/modes.json",
                         lambda p: _edit_json(p, lambda d: d.update(omega_max=9.0)),
                         "energy_ratio", "modes.json"),
}


@pytest.mark.parametrize("case", list(CASES))
def test_a_corrupt_intermediate_is_refused_downstream_and_found_by_verify(done, root,
                                                                         tmp_path, case):
    rel, corrupt, product, named = CASES[case]
    work = _copy(done, tmp_path)
    corrupt(work / rel)
    out = work / "results" / "figures" / f"{product}.json"
    out.unlink()
    proc = snakemake(work, root, f"results/figures/{product}.json")
    assert proc.returncode != 0, case
    # the first job downstream refuses: the product itself, or a job between (a mesh
    # newer than its relaxation makes Snakemake rerun the relaxation, which refuses it)
    log = "\n".join(p.read_text() for p in sorted((work / "logs").rglob("*.log"))
                    if p.stat().st_mtime >= (work / rel).parent.stat().st_mtime - 1)
    assert f"{named} was changed after it was written" in log or \
        f"{named}: no manifest lists it" in log, proc.stderr[-2000:]
    assert not out.exists()
    # verify, run from another results tree, checks the tree it is given
    verify = subprocess.run([sys.executable, "-m", "springflow.verify",
                             str(work / "results")], capture_output=True, text=True,
                            cwd=done)
    assert verify.returncode == 1, verify.stdout
    assert named in verify.stdout
    clean = subprocess.run([sys.executable, "-m", "springflow.verify", "results"],
                           capture_output=True, text=True, cwd=done)
    assert clean.returncode == 0, clean.stdout[-2000:]


def test_a_deleted_run_manifest_reruns_its_job(done, root, tmp_path):
    """A run's manifest is a declared output of its NVE job and a declared input of the
    products that read the run: deleting it makes the default target schedule that job,
    and a product remade after it reruns that job first (at 4416eec the product failed,
    "no manifest lists it"); the tree verifies."""
    work = _copy(done, tmp_path)
    (work / (RUN + ".sha256")).unlink()
    dry = snakemake(work, root, "-n")
    assert dry.returncode == 0 and "Missing output files: " + RUN + ".sha256" in dry.stdout, \
        dry.stdout[-2000:]
    (work / "results/figures/energy_ratio.json").unlink()
    proc = snakemake(work, root, "results/figures/energy_ratio.json")
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert (work / (RUN + ".sha256")).is_file()
    verify = subprocess.run([sys.executable, "-m", "springflow.verify", str(work / "results")],
                            capture_output=True, text=True)
    assert verify.returncode == 0, verify.stdout[-2000:]


def test_a_case_copied_over_another_is_refused(done, root, tmp_path):
    work = _copy(done, tmp_path)
    a, b = (work / f"results/ratio/{NET}/gamma{g}" for g in ("0.05", "0.1"))
    shutil.rmtree(b)
    shutil.copytree(a, b)
    (work / "results/figures/energy_ratio.json").unlink()
    proc = snakemake(work, root, "results/figures/energy_ratio.json")
    assert proc.returncode != 0
    log = (work / "logs/energy_ratio.log").read_text()
    assert "is of another job (case 'gamma0.05', expected 'gamma0.1';" in log, log[-2000:]
    verify = subprocess.run([sys.executable, "-m", "springflow.verify", str(work / "results")],
                            capture_output=True, text=True)
    assert verify.returncode == 1 and "case 'gamma0.05', expected 'gamma0.1'" in verify.stdout


def test_a_plan_edited_is_refused_by_the_budget_scene_job(done, root, tmp_path):
    work = _copy(done, tmp_path)
    _edit_json(work / f"results/plan/{NET}/omega_max.json",
               lambda d: d.update(omega_max_built=d["omega_max_built"] * 1.5))
    (work / BUDGET_RUN).unlink()
    proc = snakemake(work, root, BUDGET_RUN)
    assert proc.returncode != 0
    log = (work / f"logs/nve/budget/{NET}/gamma0.1.log").read_text()
    assert "omega_max.json was changed after it was written" in log, log[-2000:]


def test_trajectory_export_verifies_the_dump(done, tmp_path):
    work = _copy(done, tmp_path)
    dump = work / f"results/ratio/{NET}/gamma0.1/lammps/frames.dump"
    ok = subprocess.run([sys.executable, "-m", "springflow.export", str(work / RUN),
                         "frames", str(tmp_path / "ok.xyz")], capture_output=True, text=True,
                        cwd=tmp_path)
    assert ok.returncode == 0, ok.stderr
    text = dump.read_text()
    last = text.rindex("ITEM: TIMESTEP")
    dump.write_text(text[:last])  # the last frame cut at a frame boundary
    cut = subprocess.run([sys.executable, "-m", "springflow.export", str(work / RUN),
                          "frames", str(tmp_path / "cut.xyz")], capture_output=True,
                         text=True, cwd=tmp_path)
    assert cut.returncode == 2
    assert "frames.dump was changed after it was written" in cut.stderr
    assert not (tmp_path / "cut.xyz").exists()
    none = subprocess.run([sys.executable, "-m", "springflow.export",
                           str(work / BUDGET_RUN), "frames", str(tmp_path / "x.xyz")],
                          capture_output=True, text=True, cwd=tmp_path)
    assert none.returncode == 2 and "recorded no frames dump" in none.stderr


def _other_tree(done, tmp_path, name, edit, *targets, root):
    """A copy of the clean tree run again with one config value changed (``edit``)."""
    other = tmp_path / name
    shutil.copytree(done, other, symlinks=True)
    cfg = yaml.safe_load((other / "config.yaml").read_text())
    edit(cfg)
    (other / "config.yaml").write_text(yaml.safe_dump(cfg))
    proc = snakemake(other, root, *targets)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return other


def _verify(results: Path):
    return subprocess.run([sys.executable, "-m", "springflow.verify", str(results)],
                          capture_output=True, text=True)


def test_a_run_copied_from_a_tree_relaxed_differently_is_refused(done, root, tmp_path):
    """Identities chain (issue #36, #37 case 2): an NVE run made from another relaxation has
    the parameters of this tree's run, but its manifest records the digest of the
    relaxation it was made from; the product reading it and verify refuse it, naming the
    relaxation."""
    other = _other_tree(done, tmp_path, "other",
                        lambda c: c["relaxation"].update(dl_c=1e-9), RUN, root=root)
    work = _copy(done, tmp_path)
    case = Path(RUN).parent
    shutil.rmtree(work / case)
    shutil.copytree(other / case, work / case)
    (work / "results/figures/energy_ratio.json").unlink()
    proc = snakemake(work, root, "results/figures/energy_ratio.json")
    assert proc.returncode != 0
    log = (work / "logs/energy_ratio.log").read_text()
    relax = f"results/relaxed/{NET}/relax.json.sha256"
    assert "run.json" in log and "its job was made from " in log and relax in log, log[-2000:]
    verify = _verify(work / "results")
    assert verify.returncode == 1
    assert any(RUN + ".sha256" in ln and relax in ln for ln in verify.stdout.splitlines()), \
        verify.stdout
    # in its own tree the run is consistent (the runs and products not rerun there are
    # stale: made from the relaxation before, and verify names them)
    own = _verify(other / "results").stdout.splitlines()
    assert not [ln for ln in own if ln.split(":")[0].endswith(RUN + ".sha256")], own
    assert any("gamma0.05/run.json.sha256: its job was made from" in ln for ln in own), own


def test_a_product_copied_from_a_tree_of_another_config_is_refused(done, root, tmp_path):
    """A product made with other options (another config) and copied in with its manifest
    is refused by the report (its identity holds its options) and found by verify (the
    report's manifest holds the digest of the product it was made from). 4416eec accepted
    it: the report's claims changed, and verify said every file matched."""
    report = "results/report/reproduction.json"
    work = _copy(done, tmp_path)
    assert snakemake(work, root, report).returncode == 0
    other = _other_tree(work, tmp_path, "other",
                        lambda c: c["energy_ratio"].update(late_time=4.0),
                        "results/figures/energy_ratio.json", root=root)
    for f in (other / "results/figures").glob("energy_ratio.*"):
        shutil.copy2(f, work / "results/figures" / f.name)
    verify = _verify(work / "results")
    assert verify.returncode == 1
    assert any(report + ".sha256" in ln and "energy_ratio.json.sha256" in ln
               for ln in verify.stdout.splitlines()), verify.stdout
    proc = snakemake(work, root, report)
    assert proc.returncode != 0
    log = (work / "logs/reproduction_report.log").read_text()
    assert "energy_ratio.json: its manifest" in log and "is of another job (params" in log, \
        log[-2000:]


def test_a_failed_job_leaves_no_working_folder(done, root, tmp_path):
    """A job that fails midway (here LAMMPS killed by its timeout; at 4416eec a full disk)
    leaves nothing: Snakemake removes its declared outputs, the job its LAMMPS working
    folder, the end of whose log is copied into the job's log."""
    work = _copy(done, tmp_path)
    cfg = yaml.safe_load((work / "config.yaml").read_text())
    cfg["lammps"] = {"timeout_floor_s": 0.01}
    (work / "config.yaml").write_text(yaml.safe_dump(cfg))
    proc = snakemake(work, root, RUN, "--forcerun", "nve_ratio")
    assert proc.returncode != 0
    case = (work / RUN).parent
    assert not (work / RUN).exists() and not (case / "lammps").exists(), \
        sorted(p.name for p in case.rglob("*"))
    log = (work / f"logs/nve/ratio/{NET}/gamma0.1.log").read_text()
    assert "timeout" in log, log[-2000:]
