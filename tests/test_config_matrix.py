"""Bad configurations are rejected before any job runs, with the key and value named."""

import copy
import json
import re

import pytest
from snakemake.utils import validate
from test_workflow import SMALL

from springflow.config import check_config, check_config_files

SCHEMA = "workflow/schemas/config.schema.yaml"


def _check(cfg, root):
    from springflow.configfiles import check_schema

    check_schema(cfg, root / SCHEMA)  # what the Snakefile runs first: one line, key first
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
    ("networks.ico.n", 10, r"networks.ico.n: unknown key \(allowed here: kind, p, q\)"),
    ("networks.../escape", {"kind": "regular", "p": 1, "q": 0}, "does not match"),
    ("relaxation.dl_c", 0.0, "0.0 is less than or equal to the minimum of 0"),
    ("relaxation.minimizer", "newton", "'newton' is not one of"),
    ("relaxation.maxiter", 0, "0 is less than the minimum of 1"),
    ("relaxation.starts", -1, "-1 is less than the minimum of 0"),
    ("relaxation.force_free_below", 0.0, "0.0 is less than or equal to the minimum of 0"),
    ("relaxation.force_free_kinds", ["cubic"], "'cubic' is not one of"),
    ("relaxation.force_free_min_V", 2, "2 is less than the minimum of 4"),
    ("relaxation.force_free_min_V", 501, "relaxation.force_free_min_V = 501 limits a stop "
                                         "that is off"),
    ("relaxation.compressions", [], "should be non-empty"),
    ("relaxation.colour", "red", "relaxation.colour: unknown key"),
    ("relaxation.dl_cc", 1e-10, "relaxation.dl_cc: unknown key; did you mean 'dl_c'"),
    ("relaxation.dl_c", "1e-3", "YAML 1.1 reads '1e-3' as a string"),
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
    ("scenes.ratio.observables.pressure", 1.0, "scenes.ratio.observables.pressure: unknown key"),
    ("scenes.ratio.observables.energies", 0.001, "is shorter than dt"),
    ("scenes.ratio.energy_tolerance", _DELETE, "'energy_tolerance' is a required property"),
    ("scenes.speed_g.disturbance.sigma_over_mu", [-0.1], "-0.1 is less than the minimum"),
    ("energy_ratio.series_scene", "nope", "scene 'nope' is not defined"),
    ("energy_ratio.strain_scenes", ["speed_g"], "must use a uniform disturbance|uniform"),
    ("speeds.scene", "ratio", "must list the 'speeds' or 'velocities' observable"),
    ("crumpling.threshold", 1.5, "1.5 is greater than or equal to the maximum of 1"),
    ("crumpling.threshold", 0.1, "halt_below = 0.2 must be below crumpling.threshold"),
    ("crumpling.series_network", "ico", "is not a network of the crumpling scenes"),
    ("work_precision.networks", ["ghost"], "work_precision.networks: unknown network"),
    ("work_precision.dt", [0.01], "is too short|should be non-empty|minItems"),
    ("lammps.nprocs", 0, "0 is less than the minimum of 1"),
    ("lammps.nprocs", 5000, "5000 is greater than the maximum of 1024"),
    # integrity issue: refused at dry-run time, naming the key
    ("lammps.nprocs", 1.0, r"lammps.nprocs = 1.0: 1.0 is not of type 'integer'"),
    ("scenes.ratio.replicas", 2.0, r"scenes.ratio.replicas = 2.0: 2.0 is not of type"),
    ("scenes.ratio.thermo_every", 5.0, r"scenes.ratio.thermo_every = 5.0 leaves fewer than "
                                       r"10 thermo rows"),
    ("work_precision.thermo_every", 1.0, "work_precision.thermo_every = 1.0 leaves fewer"),
    ("energy_ratio.late_time", 30.0, r"energy_ratio.late_time = 30.0 is not before the end "
                                     r"of scene 'ratio'"),
    ("energy_ratio.blocks", 1000, r"energy_ratio.blocks = 1000 is more than the 150 energy "
                                  r"samples of scene 'ratio'"),
    ("energy_ratio.windows", [0.2, 10.0], r"energy_ratio.windows: 0.2 is shorter than "
                                          r"blocks x the energy cadence"),
    ("crumpling.plateau", 0.4, r"crumpling.plateau = 0.4 must be above every threshold"),
    # second round (reliability issue): labels, duplicates, canonical names
    ("scenes.ratio.disturbance.gamma", [0.1, 0.1000000000001], "share the case label"),
    ("energy_ratio.strain_scenes", ["ratio", "ratio"], "has non-unique elements"),
    ("crumpling.scenes", ["crumple", "crumple"], "has non-unique elements"),
    ("shapes.networks", ["r20", "regular_p2_q0"], "'r20' and 'regular_p2_q0' are one network"),
    ("shapes.networks", ["regular_p02_q0", "regular_p2_q0"], "are one network"),
    ("scenes.ratio.networks", ["r20", "regular_p2_q0"], "are one network"),
    ("shapes.networks", ["regular_p\u0662_q0"], "unknown network"),
    ("shapes.networks", ["regular_p0_q0"], "p = 0: must be an integer >= 1"),
    ("shapes.networks", ["amorphous_n3_s1"], "n = 3: must be an integer >= 4"),
    ("shapes.networks", ["regular_p2_q0\n"], "unknown network"),
    # non-finite numbers, each key named
    ("scenes.ratio.disturbance.gamma", [float("nan")],
     r"scenes.ratio.disturbance.gamma\[0\] = nan"),
    ("scenes.ratio.dt", float("nan"), "scenes.ratio.dt = nan: numbers in the config must be"),
    ("scenes.ratio.duration", float("inf"), "scenes.ratio.duration = inf"),
    ("scenes.ratio.observables.energies", float("nan"), "observables.energies = nan"),
    ("scenes.ratio.energy_tolerance", float("inf"), "energy_tolerance = inf"),
    ("scenes.ratio.energy_tolerance", float("nan"), "energy_tolerance = nan"),
    ("relaxation.dl_c", float("nan"), "relaxation.dl_c = nan"),
    ("integrator", {"error_coefficient": float("nan")}, "error_coefficient = nan"),
    # sizes and costs, estimated before any job
    ("networks.ico", {"kind": "regular", "p": 2000, "q": 0}, "over limits.max_particles"),
    ("networks.amorphous_small", {"kind": "amorphous", "n": 10_000_000, "seed": 1},
     "over limits.max_particles"),
    # energies 20 GB and, energy_ratio reading the scene, their virial observables 76.8 GB
    ("scenes.ratio.duration", 2.0e7, "estimated output 96.8 GB per job is over "
     "limits.max_output_gb"),
    ("scenes.spec_table.duration", 2.0e7, "estimated output 25 GB per job is over "
     "limits.max_output_gb"),
    ("scenes.ratio", {**SMALL["scenes"]["ratio"], "replicas": 10000, "duration": 2.0e5},
     "LAMMPS time .* is over limits.max_job_hours"),
    ("scenes.ratio", {**SMALL["scenes"]["ratio"], "networks": ["regular_p5_q0"],
                      "replicas": 10000, "duration": 10.0},
     "estimated memory 5.09e\\+04 MB per job is over limits.max_job_memory_mb"),
    # cadences and durations that are not whole numbers of steps
    ("scenes.ratio.observables.energies", 0.03, "is not a whole number of steps of dt = 0.02"),
    ("scenes.ratio.duration", 20.01, "duration = 20.01 is not a whole number of steps"),
    ("scenes.ratio.observables.energies", 40.0, "is longer than the duration"),
    ("unknown_top", 1, "unknown_top: unknown key"),
    # third round (reliability issue #37): one relaxation path per label (case 1)
    ("shapes.relaxation_paths.paths", [{"minimizer": "sd", "dl_c": 1e-5},
                                       {"minimizer": "sd", "dl_c": 1e-5}],
     r"paths\[1\] = .* is the same relaxation path as paths\[0\]"),
    ("shapes.relaxation_paths.paths", [{"minimizer": "sd", "dl_c": 1e-5},
                                       {"minimizer": "sd", "dl_c": 1e-5,
                                        "stop": "spring_deformation"}],
     "is the same relaxation path as paths"),
    # a scene named like a folder of the workflow's own files (case 5)
    ("scenes.benchmarks", copy.deepcopy(SMALL["scenes"]["ratio"]),
     "scenes.benchmarks: this name is taken"),
    ("scenes.configs", copy.deepcopy(SMALL["scenes"]["ratio"]),
     "scenes.configs: this name is taken"),
    ("scenes.figures", copy.deepcopy(SMALL["scenes"]["ratio"]),
     "scenes.figures: this name is taken"),
    # sweeps refused at parse time with their count, starts with their energy (cases 9, 10)
    ("scenes.ratio.disturbance.gamma", [0.01 + 1e-5 * i for i in range(20000)],
     r"the scenes ask for 40\d\d\d NVE jobs \(the most: scenes.ratio, 20000 cases x 2 "
     r"networks\), over limits.max_nve_jobs = 5000"),
    ("scenes.ratio.disturbance.gamma", [1e308],
     r"scenes.ratio.disturbance: Gamma = 1e\+308 starts with about inf k0 l0\^2 per "
     "particle, over limits.max_energy_per_particle"),
    ("scenes.ratio.disturbance.gamma", [2000.0], "over limits.max_energy_per_particle"),
    ("scenes.speed_g.disturbance.mu", [1e200], r"mu = 1e\+200, sigma = .* over limits"),
    ("scenes.breathe.disturbance.amplitude", [1e200], r"radial amplitude 1e\+200 l0 starts"),
    ("lammps.executable", "/nonexistent/lmp",
     "lammps.executable = '/nonexistent/lmp': LAMMPS executable .* was not found"),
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
        check_config_files([p])


def test_a_name_with_a_trailing_newline_is_refused(root):
    """The schema's name pattern lets a trailing newline through (``$``); the config check
    takes whole names only (it would create ``results/ratio\\n/``)."""
    cfg = copy.deepcopy(SMALL)
    cfg["scenes"]["ratio\n"] = cfg["scenes"]["ratio_long"]
    with pytest.raises(ValueError, match=r"scenes.'ratio\\n': a name must be letters"):
        _check(cfg, root)


def test_a_budget_dt_divides_the_duration():
    """A scene without dt runs a whole number of steps of its duration, within the budget."""
    from springflow.stability import dt_for_budget, predicted_error, scene_dt

    scene = {"duration": 5.0, "energy_tolerance": 1e-4}
    dt, budget = scene_dt(scene, 2.246, 0.08)
    assert budget and dt <= dt_for_budget(1e-4, 2.246, 0.08)
    n = 5.0 / dt
    assert abs(n - round(n)) < 1e-9 and round(n) * dt == pytest.approx(5.0, rel=1e-15)
    assert predicted_error(dt, 2.246, 0.08) <= 0.5e-4


@pytest.mark.parametrize("other", [{"maxiter": 3}, {"dl_c": 1.0000001e-5},
                                   {"stop": "net_force"}])
def test_relaxation_paths_that_differ_in_any_field_are_two_jobs(root, other):
    """Two paths that differ in maxiter, in the seventh digit of dl_c or in the stop rule are
    two paths with two labels (4416eec gave both one label: the second never ran)."""
    from springflow import layout

    first = {"minimizer": "sd", "dl_c": 1e-5}
    second = {**first, **other}
    assert layout.path_label(first) != layout.path_label(second)
    cfg = copy.deepcopy(SMALL)
    cfg["shapes"]["relaxation_paths"]["paths"] = [first, second]
    _check(cfg, root)
    from springflow.products.shapes import relax_path_files, relax_path_spec

    files = relax_path_files(cfg)
    assert len(set(files)) == 2
    assert relax_path_spec(cfg, layout.path_label(second)) == second


@pytest.mark.parametrize("body", ["exit 0", "echo garbage; exit 0", "exit 3"])
def test_an_executable_that_is_not_lammps_is_refused_before_any_job(root, tmp_path,
                                                                     monkeypatch, body):
    """$SPRINGFLOW_LMP (or lammps.executable) pointing at a program that is not LAMMPS is
    refused by the config check in one line, before any job builds or relaxes (4416eec
    found out in the first LAMMPS job, with a traceback)."""
    fake = tmp_path / "lmp"
    fake.write_text(f"#!/bin/sh\n{body}\n")
    fake.chmod(0o755)
    monkeypatch.setenv("SPRINGFLOW_LMP", str(fake))
    with pytest.raises(ValueError, match=r"\$SPRINGFLOW_LMP = .*lmp': .* is not LAMMPS"):
        _check(copy.deepcopy(SMALL), root)


def test_a_job_started_with_a_program_that_is_not_lammps_says_so(tmp_path):
    """Past the config check (the API), a run whose executable wrote no LAMMPS log is named
    as possibly not LAMMPS, with the keys to fix."""
    from springflow.lammps.runner import LammpsError, run_lammps

    fake = tmp_path / "lmp"
    fake.write_text("#!/bin/sh\nexit 0\n")
    fake.chmod(0o755)
    script = tmp_path / "in.x"
    script.write_text("print hello\n")
    with pytest.raises(LammpsError, match="wrote no LAMMPS log .* it may not be LAMMPS; "
                                          "point lammps.executable"):
        run_lammps(script, {}, tmp_path / "log.lammps", cwd=tmp_path, executable=str(fake))


def test_a_huge_sweep_file_is_refused_by_its_size_not_called_an_alias_bomb(tmp_path):
    """200,000 Gamma values written out (no alias): refused quickly, with the count and the
    advice to split the sweep (4416eec called it an alias bomb)."""
    p = tmp_path / "big.yaml"
    values = ", ".join(f"{0.01 + 1e-7 * i:.7f}" for i in range(200_000))
    p.write_text(f"scenes:\n  s:\n    disturbance: {{kind: uniform, gamma: [{values}]}}\n")
    with pytest.raises(ValueError, match=r"holds 2e\+05 values.*split the sweep"):
        check_config_files([p])
