"""Bad configurations are rejected before any job runs, with the key and value named."""

import copy
import json
import re

import pytest
from snakemake.utils import validate
from test_workflow import SMALL

from springflow.config import check_config, check_duplicate_keys

SCHEMA = "workflow/schemas/config.schema.yaml"


def _check(cfg, root):
    validate(cfg, str(root / SCHEMA))
    check_config(cfg)


def _set(cfg, path, value):
    keys = path.split(".")
    d = cfg
    for k in keys[:-1]:
        d = d[k]
    if value is _DELETE:
        del d[keys[-1]]
    else:
        d[keys[-1]] = value


_DELETE = object()

BAD = [
    ("networks.ico.p", 0, "0 is less than the minimum of 1"),
    ("networks.ico.q", -1, "-1 is less than the minimum of 0"),
    ("networks.ico.p", 1.5, "1.5 is not of type 'integer'"),
    ("networks.ico.kind", "cubic", "'cubic' is not one of"),
    ("networks.amorphous_small.n", 3, "3 is less than the minimum of 4"),
    ("networks.amorphous_small.seed", -2, "-2 is less than the minimum of 0"),
    ("networks.amorphous_small.seed", _DELETE, "'seed' is a required property"),
    ("networks.ico.n", 10, "'n' was unexpected"),
    ("networks.../escape", {"kind": "regular", "p": 1, "q": 0}, "does not match"),
    ("relaxation.dl_c", 0.0, "0.0 is less than or equal to the minimum of 0"),
    ("relaxation.minimizer", "newton", "'newton' is not one of"),
    ("relaxation.maxiter", 0, "0 is less than the minimum of 1"),
    ("relaxation.starts", -1, "-1 is less than the minimum of 0"),
    ("relaxation.compressions", [], "should be non-empty"),
    ("relaxation.colour", "red", "'colour' was unexpected"),
    ("shapes.networks", ["nowhere"], "unknown network 'nowhere'"),
    ("shapes.networks", ["ico", "ico"], "has non-unique elements"),
    ("scenes.ratio.replicas", 0, "0 is less than the minimum of 1"),
    ("scenes.ratio.dt", -0.01, "-0.01 is less than or equal to the minimum of 0"),
    ("scenes.ratio.dt", 5.0, "beyond the velocity-Verlet stability limit"),
    ("scenes.ratio.dt", 0.3, "over the budget"),
    ("scenes.ratio.duration", 0, "0 is less than or equal to the minimum of 0"),
    ("scenes.ratio.disturbance.gamma", [0.0], "0.0 is less than or equal to the minimum"),
    ("scenes.ratio.disturbance.gamma", [0.1, 0.1], "has non-unique elements"),
    ("scenes.ratio.disturbance.kind", "thermal", "'thermal' is not one of"),
    ("scenes.ratio.networks", ["ghost"], "scenes.ratio.networks: unknown network 'ghost'"),
    ("scenes.ratio.observables.pressure", 1.0, "'pressure' was unexpected"),
    ("scenes.ratio.observables.energies", 0.001, "is shorter than dt"),
    ("scenes.ratio.energy_tolerance", _DELETE, "'energy_tolerance' is a required property"),
    ("scenes.speed_g.disturbance.sigma_over_mu", [-0.1], "-0.1 is less than the minimum"),
    ("energy_ratio.series_scene", "nope", "scene 'nope' is not defined"),
    ("energy_ratio.strain_scenes", ["speed_g"], "must use a uniform disturbance|uniform"),
    ("speeds.scene", "ratio", "must list the 'velocities' observable"),
    ("crumpling.threshold", 1.5, "1.5 is greater than or equal to the maximum of 1"),
    ("crumpling.threshold", 0.1, "halt_below = 0.2 must be below crumpling.threshold"),
    ("crumpling.series_network", "ico", "is not a network of the crumpling scenes"),
    ("work_precision.networks", ["ghost"], "work_precision.networks: unknown network"),
    ("work_precision.dt", [0.01], "is too short|should be non-empty|minItems"),
    ("lammps.nprocs", 0, "0 is less than the minimum of 1"),
    ("unknown_top", 1, "'unknown_top' was unexpected"),
]


def test_base_config_is_valid(root):
    _check(copy.deepcopy(SMALL), root)


@pytest.mark.parametrize("path,value,message", BAD, ids=[b[0] + "=" + json.dumps(
    b[1] if b[1] is not _DELETE else "<deleted>") for b in BAD])
def test_bad_config(root, path, value, message):
    cfg = copy.deepcopy(SMALL)
    cfg.setdefault("lammps", {})
    if path.startswith("networks.../"):
        cfg["networks"]["../escape"] = value
    else:
        _set(cfg, path, value)
    with pytest.raises(Exception) as info:
        _check(cfg, root)
    assert re.search(message, str(info.value)), str(info.value)[:500]


def test_duplicate_keys_rejected(tmp_path):
    p = tmp_path / "c.yaml"
    p.write_text("networks:\n  a: {kind: regular, p: 1, q: 0}\n  a: {kind: regular, p: 2, q: 0}\n")
    with pytest.raises(ValueError, match="duplicate key 'a' at line 3"):
        check_duplicate_keys([p])
