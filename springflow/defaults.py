"""Every default of springflow in one place.

The workflow's schema (``workflow/schemas/config.schema.yaml``) carries the same values as
``default:`` entries (Snakemake fills them in before any job); ``tests/test_defaults.py``
checks that the two agree key for key. The Python API (``RelaxStrategy``, the products'
options) reads its defaults from here.
"""

from __future__ import annotations

import copy

STRESS_FREE_STRAIN = 1e-9
"""A relaxed network is called stress-free when max|l - l0|/l0 <= this (l0)."""

DEFAULTS: dict[str, dict] = {
    "lammps": {"executable": None, "nprocs": 1, "timeout_factor": 10.0, "timeout_floor_s": 600.0,
               "progress_s": 10.0},
    "limits": {"max_particles": 2_000_000, "max_job_memory_mb": 20000, "max_job_hours": 48.0,
               "max_output_gb": 5.0, "max_nve_jobs": 5000, "max_energy_per_particle": 1.0e6},
    "relaxation": {
        "dl_c": 1.0e-10, "minimizer": "cg", "polish": "fire", "maxiter": 100000,
        "starts": 0, "compressions": [0.95, 0.9, 0.85], "jitter": 0.05, "anneal_steps": 0,
        "anneal_T": 1.0e-2, "seed": 1, "restart_above": STRESS_FREE_STRAIN,
        "multistart_max_V": None, "accept_unconverged": False,
    },
    # every scene (under scenes.<name>)
    "scene": {"seed": 1, "remove_momentum": False, "velocity_log_per_decade": 0,
              "residual_fraction": 1.0e-3, "retire_every": 10.0},
    "integrator": {"error_coefficient": 0.08},
    "stress_free_search": {"max_seeds": 24, "cpu_budget_s": 300.0},
    "stress_free_study": {"methods": {}, "method_sizes": [], "cpu_budget_s": 60.0},
    "modes": {"soft_thresholds": [1.0e-6, 1.0e-4], "quartic_below": 1.0e-3},
    "energy_ratio": {"late_time": 50.0, "blocks": 10, "series_scenes": [], "window_scene": None,
                     "windows": [100.0, 300.0, 1000.0, 3000.0]},
    "spectra": {"fraction": 0.01, "windows": [1000, 2000, 5000],
                "fractions": [0.01, 0.05, 0.1]},
    "crumpling": {"snapshot_gamma": None, "thresholds": [0.75, 0.5, 0.25], "plateau": 0.9,
                  "min_replicas_interval": 20, "bootstrap": 500, "ratio_bootstrap": 20000,
                  "dt_check": None},
    "work_precision": {"thermo_every": 0.02, "paper_dt_scene": None},
    "stability": {"energy_budget": 1.0e-4, "large_p": 32},
}
"""Defaults by config section (``scene``: the keys of every scene)."""

SPECTRA_DOMINANT = 8
"""Number of dominant early frequencies the spectra product lists."""

N7_BINS = [(0, 0), (1, 4), (5, 9), (10, 19), (20, float("inf"))]
"""Bins of the number of seven-fold vertices in the stress-free study."""

FOLDED_RG_OVER_R = 0.7
"""A relaxed network whose radius of gyration is below this fraction of its built
sphere's is folded (crumpled), not a polyhedron near the sphere. Measured on the default
run: direct and multi-start relaxations 0.79-0.99; the stress-free states of hot annealing
(long_anneal, T = 0.03) 0.42-0.59."""

DT_CHECK_MARGIN = 0.1
"""Equivalence margin of the crumpling dt check (crumpling.dt_check.margin): mean collapse
times at the larger dt within 10% of the reference dt's (the performance issue's margin)."""

MAX_STRAIN_FOR_BOUNDS = 0.01
"""Largest bond strain of a relaxed network assumed by the cheap omega_max bounds of the
configuration check (measured: at most 0.87% on the amorphous networks of the workflow)."""


def section(name: str, config: dict | None = None) -> dict:
    """The defaults of config section ``name`` overlaid with what ``config`` sets there."""
    out = copy.deepcopy(DEFAULTS[name])
    out.update((config or {}).get(name) or {})
    return out


FORCE_FREE_SCOPE = ("force_free_kinds", "force_free_min_V")
"""``relaxation`` keys that say which networks ``force_free_below`` applies to; resolved
per network by :func:`relaxation_for`, never read by a relaxation."""


def relaxation_for(relaxation: dict, kind: str, V: int) -> dict:
    """The ``relaxation`` section one network of ``kind`` with ``V`` particles is relaxed
    with: ``force_free_below`` kept only where ``force_free_kinds`` (absent: every kind)
    and ``force_free_min_V`` (absent: every size) admit the network, and the two scope keys
    resolved away. A network outside the scope gets the section it had before the stop
    existed, and so keeps its job's identity."""
    out = {k: v for k, v in relaxation.items() if k not in FORCE_FREE_SCOPE}
    kinds, min_V = relaxation.get("force_free_kinds"), relaxation.get("force_free_min_V")
    if (kinds is not None and kind not in kinds) or (min_V is not None and V < min_V):
        out.pop("force_free_below", None)
    return out


def with_scene_defaults(scene: dict) -> dict:
    """A scene's settings with the scene defaults filled in."""
    return {**copy.deepcopy(DEFAULTS["scene"]), **scene}


LAMMPS_EXECUTION = ("timeout_factor", "timeout_floor_s", "progress_s")
"""``lammps`` keys that change how a job is run and watched, never what it computes: no
rule's param (changing one reruns nothing); a job reads them from the config."""


def lammps_params(config: dict | None) -> dict:
    """The ``lammps`` settings a LAMMPS job's results depend on (a rule's ``lammps``
    param): the section without :data:`LAMMPS_EXECUTION`."""
    return {k: v for k, v in section("lammps", config).items() if k not in LAMMPS_EXECUTION}


def job_lammps(params: dict, config: dict | None) -> dict:
    """A job's ``lammps`` settings: its rule's param, with the execution settings
    (:data:`LAMMPS_EXECUTION`) of the config it runs under."""
    return {**section("lammps", config), **params}

