"""The workflow configuration: the checks the schema cannot express, its hash.

Parsing a config builds nothing: network names resolve through the registry
(:mod:`springflow.networks`), and timesteps are checked against cheap bounds on omega_max
(:func:`check_scene_dt`); every NVE job checks its dt exactly on the relaxed network.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from . import networks
from .checks import (  # noqa: F401 - the checks products use, re-exported
    MIN_THERMO_ROWS,
    NAME,
    check_names,
    check_thermo,
    resolve_all,
)
from .configfiles import check_config_files  # noqa: F401 - the config's first check
from .defaults import MAX_STRAIN_FOR_BOUNDS, section
from .integrity import params_hash as config_hash  # noqa: F401 - one hash of settings


def merged_config(*paths) -> dict:
    """The configuration Snakemake builds from ``config.yaml`` and ``--configfile`` files:
    each file merged onto the ones before (``snakemake.utils.update_config``: nested
    mappings merge, lists and values replace)."""
    from snakemake.utils import update_config

    from .configfiles import load_config_file

    out: dict = {}
    for p in paths:
        update_config(out, load_config_file(p))
    return out


def error_coefficient(config: dict) -> float:
    """c of the energy-error model max|dE|/E = c (omega_max dt)^2."""
    return float(section("integrator", config)["error_coefficient"])


def check_scene_dt(config: dict, scene_name: str, network: str) -> str:
    """The configuration's check of a scene's dt on a network, from cheap bounds on
    omega_max (:func:`springflow.networks.omega_max_bounds`), building nothing.

    Returns "safe" (proved stable and within the energy budget), "job" (the bounds do not
    decide: the NVE job decides on the relaxed network, as every NVE job does anyway) or
    "budget" (the scene has no dt: the job chooses it).

    Raises
    ------
    DtRefused
        When the lower bound proves dt unstable or over the budget.
    """
    from .stability import check_dt_bounds

    sc = config["scenes"][scene_name]
    if "dt" not in sc:
        return "budget"
    spec = networks.resolve(network, config)
    lower, upper = networks.omega_max_bounds(spec, max_strain=MAX_STRAIN_FOR_BOUNDS)
    return check_dt_bounds(float(sc["dt"]), lower, upper, float(sc["energy_tolerance"]),
                           error_coefficient(config), where=f"scenes.{scene_name} on {network}")


def estimated_dt(config: dict, scene_name: str, network: str) -> float:
    """A scene's dt, or for a scene without one an estimate of the dt its job will choose
    (from the upper bound on omega_max, or 12-fold coordination where the kind does not fix
    it): for resource requests, never for physics."""
    from .stability import dt_for_budget

    sc = config["scenes"][scene_name]
    if "dt" in sc:
        return float(sc["dt"])
    spec = networks.resolve(network, config)
    upper = networks.omega_max_bounds(spec)[1] or float(np.sqrt(2.0 * 12 * 1.01))
    return dt_for_budget(sc["energy_tolerance"], upper, error_coefficient(config))


def check_path(path: Path) -> None:
    """Refuse a working directory whose path holds white space: the LAMMPS input scripts
    name files by path, and LAMMPS splits input lines at spaces."""
    if any(c.isspace() for c in str(path.resolve())):
        raise ValueError(f"the working directory {str(path.resolve())!r} contains white "
                         "space: LAMMPS splits its input lines at spaces and could not read "
                         "the files of the runs; move the project or run it from a path "
                         "without spaces (snakemake --directory)")


def check_finite(config, where: str = "") -> None:
    """Refuse NaN and infinities anywhere in the config (JSON-schema comparisons with NaN
    are all false, so the schema's ranges let them through), naming the key."""
    if isinstance(config, dict):
        for k, v in config.items():
            check_finite(v, f"{where}.{k}" if where else str(k))
    elif isinstance(config, list):
        for i, v in enumerate(config):
            check_finite(v, f"{where}[{i}]")
    elif isinstance(config, float) and not np.isfinite(config):
        raise ValueError(f"{where} = {config!r}: numbers in the config must be finite")


def _multiple(value: float, dt: float) -> bool:
    n = value / dt
    return abs(n - round(n)) <= 1e-9 * max(1.0, abs(n))


def check_scene_times(sname: str, sc: dict, dt: float) -> None:
    """dt below the duration; the duration and every output cadence whole multiples of dt;
    no cadence longer than the duration."""
    if dt >= sc["duration"]:
        raise ValueError(f"scenes.{sname}: dt = {dt} must be smaller than duration "
                         f"= {sc['duration']}")
    if not _multiple(sc["duration"], dt):
        raise ValueError(f"scenes.{sname}.duration = {sc['duration']} is not a whole number "
                         f"of steps of dt = {dt} (it would be rounded)")
    for obs, every in (sc.get("observables") or {}).items():
        if every < dt:
            raise ValueError(f"scenes.{sname}.observables.{obs} = {every} is shorter "
                             f"than dt = {dt}")
        if not _multiple(every, dt):
            raise ValueError(f"scenes.{sname}.observables.{obs} = {every} is not a whole "
                             f"number of steps of dt = {dt} (it would be rounded)")
        if every > sc["duration"]:
            raise ValueError(f"scenes.{sname}.observables.{obs} = {every} is longer than "
                             f"the duration {sc['duration']}: no sample after the first")


def check_limits(config: dict) -> None:
    """Refuse a network or a job whose estimated size, memory, LAMMPS time or output exceeds
    ``limits:`` (:mod:`springflow.costs`), with the estimate and the key that raises it."""
    from . import costs
    from .pipeline import writes_virial
    from .products import PRODUCTS
    from .products.base import networks_of

    lim = section("limits", config)
    names = {n for sc in (config.get("scenes") or {}).values() for n in sc["networks"]}
    for product in PRODUCTS.values():
        names |= set(networks_of(product, config))
    for name in sorted(names):
        V = networks.size(networks.resolve(name, config))
        if V > lim["max_particles"]:
            raise ValueError(
                f"network {name}: V = {V} particles is over limits.max_particles = "
                f"{lim['max_particles']} (building it needs about "
                f"{costs.build_memory_mb(V) / 1000:.1f} GB); raise limits.max_particles if "
                "the machine can take it")
    for sname, sc in (config.get("scenes") or {}).items():
        for name in sc["networks"]:
            V, R = networks.size(networks.resolve(name, config)), sc["replicas"]
            dt = estimated_dt(config, sname, name)
            steps = int(round(sc["duration"] / dt))
            mem = costs.nve_memory_mb(V, R)
            hours = V * R * steps / costs.CONSERVATIVE_RATE / 3600
            out = costs.nve_output_bytes(V, R, sc["duration"], dt, sc.get("observables"),
                                         sc.get("velocity_log_per_decade", 0),
                                         virial=writes_virial(config, sname))
            where = f"scenes.{sname} on {name}"
            for est, key, unit, text in (
                    (mem, "max_job_memory_mb", "MB", "memory"),
                    (hours, "max_job_hours", "h", "LAMMPS time (at 1e7 atom-steps/s)"),
                    (out / 1e9, "max_output_gb", "GB", "output")):
                if est > lim[key]:
                    raise ValueError(f"{where}: estimated {text} {est:.3g} {unit} per job is "
                                     f"over limits.{key} = {lim[key]}; lower replicas, "
                                     "duration or the observables' cadence, or raise "
                                     f"limits.{key}")


def check_sweep(config: dict) -> None:
    """Before anything walks the scenes' cases: at most ``limits.max_nve_jobs`` NVE jobs
    (Snakemake plans every job before it runs any) and no start whose energy per particle
    is over ``limits.max_energy_per_particle`` (:func:`springflow.disturbances.start_energy`),
    each refused with the count or the value and the key."""
    from . import disturbances

    lim = section("limits", config)
    total, counts = 0, []
    for sname, sc in (config.get("scenes") or {}).items():
        try:
            cases = disturbances.cases(sc["disturbance"])
        except (ValueError, KeyError, TypeError):
            continue  # named by the scene checks that follow
        total += len(cases) * len(sc.get("networks") or [])
        counts.append((len(cases) * len(sc.get("networks") or []), sname, len(cases)))
        for _, spec in cases:
            e = disturbances.start_energy(spec)
            if not e <= lim["max_energy_per_particle"]:
                raise ValueError(
                    f"scenes.{sname}.disturbance: {disturbances.describe(spec)} starts with "
                    f"about {e:.3g} k0 l0^2 per particle, over limits.max_energy_per_particle "
                    f"= {lim['max_energy_per_particle']:g} (the springs' energies would "
                    "overflow); give a smaller value")
    if total > lim["max_nve_jobs"]:
        n, sname, ncase = max(counts)
        raise ValueError(f"the scenes ask for {total} NVE jobs (the most: scenes.{sname}, "
                         f"{ncase} cases x {n // max(ncase, 1)} networks), over "
                         f"limits.max_nve_jobs = {lim['max_nve_jobs']} (Snakemake would plan "
                         "for minutes before the first job); split the sweep into several "
                         "runs or raise limits.max_nve_jobs")


def check_lammps(config: dict) -> str:
    """The LAMMPS executable the jobs will start (``lammps.executable``, ``$SPRINGFLOW_LMP``
    or the wheel's) exists and answers ``-h`` as LAMMPS does; returns its version line.
    Raises ValueError naming the key and the path otherwise."""
    from .lammps.runner import LammpsNotFound, executable_version, find_lmp

    exe = section("lammps", config)["executable"]
    where = ("lammps.executable = " + repr(exe) if exe else
             "$SPRINGFLOW_LMP = " + repr(os.environ["SPRINGFLOW_LMP"])
             if os.environ.get("SPRINGFLOW_LMP") else "the lammps wheel's lmp")
    try:
        return executable_version(find_lmp(exe))
    except LammpsNotFound as exc:
        raise ValueError(f"{where}: {exc}; point it at a LAMMPS binary (or unset it to use "
                         "the lammps wheel's)") from None


def check_force_free(relaxation: dict) -> None:
    """The force-free stop's scope keys name a stop that is set."""
    from .defaults import FORCE_FREE_SCOPE

    for key in FORCE_FREE_SCOPE:
        if key in relaxation and "force_free_below" not in relaxation:
            raise ValueError(f"relaxation.{key} = {relaxation[key]!r} limits a stop that is "
                             "off: set relaxation.force_free_below, or remove the key")


def check_config(config: dict) -> None:
    """Cross-key checks the JSON schema cannot express; raises ValueError naming the key.

    Cheap: resolves names, checks references between sections and each scene's dt against
    bounds on omega_max. Builds no network.
    """
    from .stability import DtRefused

    check_finite(config)
    check_path(Path.cwd())
    check_names(config)
    check_sweep(config)
    check_force_free(config.get("relaxation") or {})
    for name, spec in (config.get("networks") or {}).items():
        try:
            networks.normalize(dict(spec), where=f"networks.{name}")
        except networks.NetworkError as exc:
            raise ValueError(str(exc)) from None
    scenes = config.get("scenes") or {}
    for sname, sc in scenes.items():
        resolve_all(f"scenes.{sname}.networks", sc["networks"], config)
        for name in sc["networks"]:
            try:
                check_scene_dt(config, sname, name)
            except DtRefused as exc:
                raise ValueError(str(exc)) from None
        try:
            from .scenes import scene_cases

            scene_cases(sc)
        except ValueError as exc:
            raise ValueError(f"scenes.{sname}.disturbance: {exc}") from None
        if "dt" in sc:
            check_scene_times(sname, sc, float(sc["dt"]))
        check_thermo(f"scenes.{sname}", sc.get("thermo_every"), sc["duration"])
        from .batches import check_sequential

        check_sequential(sc, f"scenes.{sname}")
    from .products import PRODUCTS
    from .products.base import check

    for product in PRODUCTS.values():  # each product's own cross-key checks
        check(product, config)
    check_limits(config)
    check_lammps(config)
