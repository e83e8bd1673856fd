"""Real Snakemake, real LAMMPS, end to end on a small configuration."""

import json
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

pytestmark = [pytest.mark.workflow, pytest.mark.lammps]

SMALL = {
    "networks": {
        "amorphous_small": {"kind": "amorphous", "n": 30, "seed": 1},
        "ico": {"kind": "regular", "p": 1, "q": 0},
        "chiral": {"kind": "regular", "p": 2, "q": 1},
        "r20": {"kind": "regular", "p": 2, "q": 0},
    },
    "relaxation": {"dl_c": 1e-10, "starts": 2, "anneal_steps": 1000,
                   "accept_unconverged": True},
    "shapes": {"networks": ["amorphous_small", "ico", "chiral", "r20"]},
    "stress_free_study": {"sizes": [20, 30], "seeds": [1, 2]},
}

SHAPES_KEYS = {"network", "V", "E", "F", "max_strain", "residual_energy", "out_of_plane_max",
               "out_of_plane_mean", "disclination_curvature", "total_curvature", "stress_free",
               "minimizer", "iterations", "minimized_data"}


def snakemake(workdir: Path, root: Path, *args: str) -> subprocess.CompletedProcess:
    exe = Path(sys.executable).parent / "snakemake"
    return subprocess.run([str(exe), "--snakefile", str(root / "Snakefile"), "--directory",
                           str(workdir), "--cores", "2", *args],
                          capture_output=True, text=True)


@pytest.fixture(scope="module")
def small_run(tmp_path_factory, root):
    work = tmp_path_factory.mktemp("wf")
    (work / "config.yaml").write_text(yaml.safe_dump(SMALL))
    proc = snakemake(work, root)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return work


def test_products_and_contract(small_run):
    fig = small_run / "results" / "figures"
    for product in ("shapes", "stress_free_study"):
        for ext in ("png", "pdf", "json"):
            assert (fig / f"{product}.{ext}").stat().st_size > 0
    data = json.loads((fig / "shapes.json").read_text())
    rows = {r["name"]: r for r in data["networks"]}
    assert set(rows) == set(SMALL["shapes"]["networks"])
    for name, row in rows.items():
        assert SHAPES_KEYS <= set(row), name
        assert (small_run / row["minimized_data"]).is_file()
        assert row["total_curvature"] == pytest.approx(4 * 3.141592653589793, abs=1e-8)
        assert row["stress_free"] == (row["max_strain"] <= 1e-9)
    assert rows["chiral"]["V"] == 72 and rows["chiral"]["network"] == {
        "kind": "regular", "p": 2, "q": 1}
    assert len(rows["r20"]["disclination_curvature"]) == 12
    assert rows["amorphous_small"]["out_of_plane_max"] is None
    # logs and benchmarks exist for the LAMMPS rules
    assert (small_run / "logs" / "minimize" / "chiral.log").is_file()
    assert (small_run / "results" / "benchmarks" / "minimize" / "chiral.tsv").is_file()
    study = json.loads((fig / "stress_free_study.json").read_text())
    assert sum(g["networks"] for g in study["by_V"]) == 4


def test_rerun_has_nothing_to_do(small_run, root):
    proc = snakemake(small_run, root, "-n")
    assert proc.returncode == 0
    assert "Nothing to be done" in proc.stdout + proc.stderr


@pytest.mark.parametrize("patch,message", [
    ({"networks": {"bad": {"kind": "regular", "p": 0, "q": 0}}}, "0 is less than the minimum of 1"),
    ({"networks": {"bad": {"kind": "amorphous", "n": 10}}}, "'seed' is a required property"),
    ({"networks": {"bad": {"kind": "regular", "p": 2, "q": 1, "n": 5}}}, "'n' was unexpected"),
    ({"relaxation": {"dl_c": -1.0}}, "dl_c"),
    ({"unknown_key": 1}, "unknown_key"),
    ({"shapes": {"networks": ["missing_net"]}}, "missing_net"),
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
