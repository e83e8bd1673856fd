"""Parsing a config builds nothing: a dry run on networks far too large to build is fast and
leaves no file, and the dt checks of parse time use only the cheap bounds."""


import pytest
import yaml
from conftest import snakemake

from springflow.config import check_scene_dt
from springflow.stability import DtRefused

pytestmark = pytest.mark.workflow

HUGE = {
    "networks": {"huge": {"kind": "regular", "p": 2000, "q": 0},
                 "crowd": {"kind": "amorphous", "n": 10_000_000, "seed": 1}},
    "relaxation": {"dl_c": 1e-8},
    "shapes": {"networks": ["huge", "crowd"]},
    "scenes": {"s": {"networks": ["huge", "crowd"],
                     "disturbance": {"kind": "uniform", "gamma": [0.1]}, "replicas": 1,
                     "duration": 1.0, "energy_tolerance": 1e-3,
                     "observables": {"energies": 0.1}}},
    "energy_ratio": {"series_scene": "s", "strain_scenes": ["s"], "late_time": 0.5,
                     "blocks": 2},
    # over the default limits (that refusal is tested in test_config_matrix); raised here
    "limits": {"max_particles": 100_000_000, "max_job_memory_mb": 10_000_000},
}


def test_dry_run_builds_nothing(tmp_path, root):
    (tmp_path / "config.yaml").write_text(yaml.safe_dump(HUGE))
    proc = snakemake(tmp_path, root, "-n")
    assert proc.returncode == 0, proc.stderr[-2000:]
    out = proc.stdout + proc.stderr
    assert "regular_p2000_q0" in out and "amorphous_n10000000_s1" in out
    assert "rule plan" in out  # the dt of a scene without one is chosen by a job
    # nothing built or cached (building (2000,0) takes a minute and 5 GB; n = 1e7, hours)
    assert not (tmp_path / "results").exists()
    assert not list((tmp_path / ".snakemake").glob("springflow*"))


def test_cheap_bounds_decide_what_they_can():
    cfg = {"networks": {"r": {"kind": "regular", "p": 3, "q": 0},
                        "a": {"kind": "amorphous", "n": 50, "seed": 1}},
           "scenes": {"s": {"networks": ["r", "a"], "dt": 0.01, "energy_tolerance": 1e-4}}}
    assert check_scene_dt(cfg, "s", "r") == "safe"     # z_max = 6 bounds omega_max
    assert check_scene_dt(cfg, "s", "a") == "job"      # no bound: the NVE job decides
    cfg["scenes"]["s"]["dt"] = 2.0
    with pytest.raises(DtRefused, match="stability limit"):
        check_scene_dt(cfg, "s", "a")
    del cfg["scenes"]["s"]["dt"]
    assert check_scene_dt(cfg, "s", "r") == "budget"
