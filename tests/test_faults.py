"""Fault injection, second round: corrupt intermediates, runaway and early-ending LAMMPS,
a killed Snakemake, write failures and paths with spaces. Each fails with its cause named
and leaves no output that looks complete."""

import errno
import json
import os
import signal
import subprocess
import time
from pathlib import Path

import pytest
import yaml
from conftest import snakemake

from springflow.dynamics import build_ensemble
from springflow.io import write_json
from springflow.lammps.runner import LammpsError, run_lammps
from springflow.mesh import regular
from springflow.records import load
from springflow.simulate import check_end, run_nve
from springflow.verify import verify_tree

CFG = {
    "networks": {"r20": {"kind": "regular", "p": 2, "q": 0}},
    "relaxation": {"dl_c": 1e-10},
    "shapes": {"networks": ["r20"]},
    "scenes": {"ratio": {"networks": ["r20"], "disturbance": {"kind": "uniform",
                                                              "gamma": [0.1]},
                         "replicas": 2, "duration": 20.0, "dt": 0.02,
                         "energy_tolerance": 1e-3, "observables": {"energies": 0.1}}},
    "energy_ratio": {"series_scene": "ratio", "strain_scenes": ["ratio"], "late_time": 5.0,
                     "blocks": 4},
}
RELAXED = "results/relaxed/regular_p2_q0"
RUN = "results/ratio/regular_p2_q0/gamma0.1/run.json"


def _trim(path: Path, n: int = 2) -> None:
    data = path.read_bytes()
    path.write_bytes(data[:-n - 1] + data[-1:])  # drop n bytes before the final newline


@pytest.fixture(scope="module")
def relaxed(tmp_path_factory, root):
    work = tmp_path_factory.mktemp("faults")
    (work / "config.yaml").write_text(yaml.safe_dump(CFG))
    proc = snakemake(work, root, f"{RELAXED}/relax.json")
    assert proc.returncode == 0, proc.stderr[-3000:]
    return work


@pytest.mark.workflow
@pytest.mark.lammps
def test_corrupt_relaxed_data_fails_the_nve_job_naming_the_file(relaxed, root, tmp_path):
    work = tmp_path / "w"
    subprocess.run(["cp", "-a", str(relaxed), str(work)], check=True)
    data = work / RELAXED / "minimized.data"
    _trim(data)  # the last bond "41 42" becomes "41 4": still parses, wrong network
    proc = snakemake(work, root, RUN)
    assert proc.returncode != 0
    log = (work / "logs/nve/ratio/regular_p2_q0/gamma0.1.log").read_text()
    assert "minimized.data was changed after it was written" in log
    assert not (work / RUN).exists()
    _, problems = verify_tree(work / "results")
    assert any("minimized.data" in p for p in problems)


@pytest.mark.workflow
@pytest.mark.lammps
def test_corrupt_run_output_fails_the_product_naming_the_file(relaxed, root, tmp_path):
    work = tmp_path / "w"
    subprocess.run(["cp", "-a", str(relaxed), str(work)], check=True)
    proc = snakemake(work, root, "results/figures/energy_ratio.json")
    assert proc.returncode == 0, proc.stderr[-3000:]
    energies = work / "results/ratio/regular_p2_q0/gamma0.1/lammps/energies.txt"
    _trim(energies)
    (work / "results/figures/energy_ratio.json").unlink()
    proc = snakemake(work, root, "results/figures/energy_ratio.json")
    assert proc.returncode != 0
    log = (work / "logs/energy_ratio.log").read_text()
    assert "energies.txt was changed after it was written" in log
    assert not (work / "results/figures/energy_ratio.json").exists()
    # a damaged file that no job reads again is found by the tree check
    network = work / "results/meshes/regular_p2_q0/network.data"
    _trim(network)
    checked, problems = verify_tree(work / "results")
    assert checked >= 5
    assert any("network.data" in p for p in problems)
    assert any("energies.txt" in p for p in problems)


def test_garbage_record_names_the_file(tmp_path):
    bad = tmp_path / "results" / "x" / "run.json"
    bad.parent.mkdir(parents=True)
    bad.write_text('{"V": 12, "files": ')
    with pytest.raises(ValueError, match=f"{bad}: no manifest lists it"):
        load(bad)  # never trusted without its manifest
    from springflow.integrity import write_manifest

    write_manifest(bad, [], {"stage": "nve", "scene": "results", "network": "x",
                             "case": "run.json"})
    with pytest.raises(ValueError, match=f"{bad}: not a valid JSON record"):
        load(bad)


def test_a_run_that_ends_early_without_halt_is_an_error():
    log = "Step Time TotEng\n0 0 1\n500 5 1\nLoop time of 1 on 1 procs\n"
    with pytest.raises(LammpsError, match="ends at step 500 of 1000 without fix halt"):
        check_end(log, 500, 1000, halt_asked=True)
    halted = log + "Fix halt condition for fix-id collapsed met on step 500 with value 3.08\n"
    with pytest.raises(LammpsError, match="fix halt fired although the run set no halt"):
        check_end(halted, 500, 1000, halt_asked=False)
    assert check_end(halted, 500, 1000, halt_asked=True)
    assert check_end(log + "Fix halt condition met on step 500\n", 500, 1000, True)
    assert not check_end(log, 1000, 1000, halt_asked=False)


HANG_S = 313
"""How long the fake LAMMPS hangs; the test looks for exactly ``sleep 313`` (anchored), so a
shell that merely mentions a sleep on its command line is not mistaken for it."""


def _hanging_lmp(tmp_path: Path) -> Path:
    exe = tmp_path / "lmp"
    exe.write_text(f"#!/bin/sh\nexec sleep {HANG_S}\n")
    exe.chmod(0o755)
    return exe


def test_runaway_lammps_is_killed_after_its_timeout(tmp_path):
    m = regular(2, 0)
    ens = build_ensemble(m.positions, m.bonds, {"kind": "uniform", "gamma": 0.1}, 1, 1)
    exe = _hanging_lmp(tmp_path)
    t0 = time.monotonic()
    with pytest.raises(LammpsError, match="killed after its 2 s timeout"):
        run_nve(ens, dt=0.01, steps=100, workdir=tmp_path / "run", executable=str(exe),
                timeout_factor=1.0, timeout_floor_s=2.0)
    assert time.monotonic() - t0 < 60
    left = subprocess.run(["pgrep", "-f", f"^sleep {HANG_S}$"], capture_output=True,
                          text=True)
    assert not left.stdout.strip(), left.stdout


@pytest.mark.workflow
@pytest.mark.lammps
def test_killed_snakemake_leaves_no_job_or_lammps_running(tmp_path, root):
    """SIGKILL to Snakemake: its job script gets SIGTERM, LAMMPS SIGKILL (parent-death
    signals), so nothing of the job goes on running."""
    long = json.loads(json.dumps(CFG))
    long["scenes"]["ratio"].update(replicas=4000, duration=1000.0,
                                   observables={"energies": 10.0})
    long["energy_ratio"]["late_time"] = 500.0
    (tmp_path / "config.yaml").write_text(yaml.safe_dump(long))
    proc = snakemake(tmp_path, root, RUN, wait=False)
    deadline = time.time() + 180
    pattern = str(tmp_path / "results")
    while time.time() < deadline:
        if subprocess.run(["pgrep", "-f", "in.nve"], capture_output=True).returncode == 0 \
                and (tmp_path / "results/ratio").exists():
            break
        time.sleep(0.5)
    else:
        proc.kill()
        pytest.fail("the NVE job never started")
    time.sleep(2)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    for _ in range(20):
        left = subprocess.run(["pgrep", "-af", pattern], capture_output=True, text=True)
        if not left.stdout.strip():
            break
        time.sleep(0.5)
    assert not left.stdout.strip(), f"left running after Snakemake was killed: {left.stdout}"
    assert not (tmp_path / RUN).exists()


def test_white_space_in_a_path_is_refused_up_front(tmp_path, root):
    spaced = tmp_path / "my project"
    spaced.mkdir()
    m = regular(1, 0)
    from springflow.lammps.datafile import write_data

    data = write_data(spaced / "n.data", m.positions, m.bonds)
    with pytest.raises(ValueError, match="contains white space"):
        run_lammps("in.minimize", {"data": data}, spaced / "t.log", cwd=spaced)
    (spaced / "config.yaml").write_text(yaml.safe_dump(CFG))
    proc = snakemake(spaced, root, "-n")
    assert proc.returncode != 0
    assert "contains white space" in proc.stdout + proc.stderr
    assert not (spaced / "results").exists()


def test_write_failure_names_the_path_and_the_os_error(tmp_path, monkeypatch):
    target = tmp_path / "out" / "product.json"

    def full(src, dst):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr("springflow.io.os.replace", full)
    with pytest.raises(OSError, match=f"could not write {target}: No space left on device"):
        write_json(target, {"x": 1})
    assert not target.exists()
    assert not list(target.parent.glob("*.tmp"))


@pytest.mark.lammps
def test_a_real_fix_halt_is_recognised(tmp_path):
    """A run whose fix halt fires (every replica below halt_rg at once) ends early,
    halted, and LAMMPS's own message is what tells it."""
    m = regular(2, 0)
    ens = build_ensemble(m.positions, m.bonds, {"kind": "uniform", "gamma": 0.1}, 2, 1)
    res = run_nve(ens, dt=0.01, steps=2000, workdir=tmp_path, observables={"rg": 10},
                  halt_rg=100.0)
    assert res.halted and res.steps < 2000
    from springflow.lammps.log import halt_fired

    assert halt_fired((tmp_path / "nve.log").read_text())


@pytest.mark.lammps
def test_a_running_job_writes_increasing_progress_lines(tmp_path, capsys):
    """While LAMMPS runs, the job's log (stdout) gets progress lines: step, percent, energy
    error so far, in increasing steps, before the run ends."""
    import re

    m = regular(4, 0)
    ens = build_ensemble(m.positions, m.bonds, {"kind": "uniform", "gamma": 0.05}, 200, 1)
    run_nve(ens, dt=0.01, steps=8000, workdir=tmp_path, progress_every=100,
            progress_s=0.3, label="test")
    out = capsys.readouterr().out
    steps = [int(s) for s in re.findall(r"progress test: step (\d+) of 8000 \(", out)]
    assert len(steps) >= 3, out
    assert steps == sorted(steps) and len(set(steps)) == len(steps)
    assert "energy error so far" in out
