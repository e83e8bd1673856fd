"""The workflow configuration: the checks the schema cannot express, its hash.

Parsing a config builds nothing: network names resolve through the registry
(:mod:`springflow.networks`), and timesteps are checked against cheap bounds on omega_max
(:func:`check_scene_dt`); every NVE job checks its dt exactly on the relaxed network.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import numpy as np

from . import networks
from .defaults import MAX_STRAIN_FOR_BOUNDS, section


def merged_config(*paths) -> dict:
    """The configuration Snakemake builds from ``config.yaml`` and ``--configfile`` files:
    each file merged onto the ones before (``snakemake.utils.update_config``: nested
    mappings merge, lists and values replace)."""
    import copy

    import yaml
    from snakemake.utils import update_config

    out: dict = {}
    for p in paths:
        update_config(out, copy.deepcopy(yaml.safe_load(Path(p).read_text()) or {}))
    return out


def study_networks(config: dict) -> list[str]:
    """Canonical names of the amorphous networks of the stress-free study."""
    st = config.get("stress_free_study") or {}
    return [networks.canonical_name({"kind": "amorphous", "n": n, "seed": s})
            for n in st.get("sizes", []) for s in st.get("seeds", [])]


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
    from .stability import DtRefused, dt_for_budget, predicted_error

    sc = config["scenes"][scene_name]
    if "dt" not in sc:
        return "budget"
    dt, tol, c = float(sc["dt"]), float(sc["energy_tolerance"]), error_coefficient(config)
    spec = networks.resolve(network, config)
    lower, upper = networks.omega_max_bounds(spec, max_strain=MAX_STRAIN_FOR_BOUNDS)
    where = f"scenes.{scene_name} on {network}"
    if dt >= 2.0 / lower:
        raise DtRefused(f"{where}: dt = {dt:g} tau0 is beyond the velocity-Verlet stability "
                        f"limit 2/omega_max <= {2.0 / lower:.4g} tau0 of any relaxed network "
                        f"of unit springs (omega_max >= {lower:.4g}); dt = "
                        f"{dt_for_budget(tol, lower, c):.3g} or less is needed for the "
                        f"energy budget {tol:g}")
    err = predicted_error(dt, lower, c)
    if err > tol:
        raise DtRefused(f"{where}: dt = {dt:g} tau0 has a predicted energy error of at least "
                        f"{err:.2e} (omega_max >= {lower:.4g}), over the budget {tol:g}; "
                        f"dt = {dt_for_budget(tol, lower, c):.3g} or less is needed")
    if upper is not None and dt < 2.0 / upper and predicted_error(dt, upper, c) <= tol:
        return "safe"
    return "job"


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


def config_hash(config: dict) -> str:
    """Short SHA-256 of the configuration (key order independent)."""
    blob = json.dumps(config, sort_keys=True, default=str).encode()
    return hashlib.sha256(blob).hexdigest()[:16]


def check_duplicate_keys(paths) -> None:
    """Raise ValueError if a YAML config file repeats a key in one mapping (YAML loaders
    silently keep the last one, so a duplicated network or scene would vanish)."""
    import yaml

    class Loader(yaml.SafeLoader):
        pass

    def construct(loader, node, deep=False):
        seen = set()
        for key_node, _ in node.value:
            key = loader.construct_object(key_node, deep=deep)
            if key in seen:
                raise ValueError(f"{node.start_mark.name}: duplicate key {key!r} at line "
                                 f"{key_node.start_mark.line + 1}")
            seen.add(key)
        return yaml.SafeLoader.construct_mapping(loader, node, deep=deep)

    Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, construct)
    for p in paths:
        with open(p) as fh:
            yaml.load(fh, Loader=Loader)  # noqa: S506 - SafeLoader subclass


def _resolve_all(key: str, names, config: dict) -> None:
    """Every name resolves, and no two name one network (an alias and its canonical name,
    two spellings of one canonical name)."""
    seen: dict[str, str] = {}
    for name in names:
        try:
            canon = networks.canonical(name, config)
        except networks.NetworkError as exc:
            raise ValueError(f"{key}: {exc}") from None
        if canon in seen:
            raise ValueError(f"{key}: {seen[canon]!r} and {name!r} are one network ({canon}); "
                             "list it once")
        seen[canon] = name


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

    lim = section("limits", config)
    names = set(config.get("shapes", {}).get("networks", []))
    names |= {n for sc in (config.get("scenes") or {}).values() for n in sc["networks"]}
    names |= set((config.get("work_precision") or {}).get("networks", []))
    names |= set(study_networks(config))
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
                                         sc.get("velocity_log_per_decade", 0))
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


def _need_scenes(config, product, key, names, kinds, observable):
    scenes = config.get("scenes") or {}
    for n in names:
        if n not in scenes:
            raise ValueError(f"{product}.{key}: scene {n!r} is not defined under scenes "
                             f"(defined: {sorted(scenes)})")
        if scenes[n]["disturbance"]["kind"] not in kinds:
            raise ValueError(f"{product}.{key}: scene {n!r} must use a {' or '.join(kinds)} "
                             "disturbance")
        wanted = (observable,) if isinstance(observable, str) else tuple(observable)
        if not any(o in scenes[n]["observables"] for o in wanted):
            raise ValueError(f"{product}.{key}: scene {n!r} must list the "
                             f"{' or '.join(repr(o) for o in wanted)} observable")


def check_config(config: dict) -> None:
    """Cross-key checks the JSON schema cannot express; raises ValueError naming the key.

    Cheap: resolves names, checks references between sections and each scene's dt against
    bounds on omega_max. Builds no network.
    """
    from .stability import DtRefused

    check_finite(config)
    check_path(Path.cwd())
    for name, spec in (config.get("networks") or {}).items():
        try:
            networks.normalize(dict(spec), where=f"networks.{name}")
        except networks.NetworkError as exc:
            raise ValueError(str(exc)) from None
    _resolve_all("shapes.networks", config.get("shapes", {}).get("networks", []), config)
    scenes = config.get("scenes") or {}
    for sname, sc in scenes.items():
        _resolve_all(f"scenes.{sname}.networks", sc["networks"], config)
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
    if sp := config.get("spectra"):
        _need_scenes(config, "spectra", "main_scene", [sp["main_scene"]], ["uniform"],
                     "energies")
        _need_scenes(config, "spectra", "table_scene", [sp["table_scene"]], ["uniform"],
                     "energies")
        _need_scenes(config, "spectra", "breathing_scene", [sp["breathing_scene"]],
                     ["breathing"], "rg")
    if cp := config.get("crumpling"):
        _need_scenes(config, "crumpling", "scenes", cp["scenes"], ["uniform"], "rg")
        for n in cp["scenes"]:
            hb = scenes[n].get("halt_below")
            if hb is not None and hb >= cp["threshold"]:
                raise ValueError(f"scenes.{n}.halt_below = {hb} must be below "
                                 f"crumpling.threshold = {cp['threshold']}, or collapse "
                                 "times are cut off")
            deepest = min(cp.get("thresholds") or [cp["threshold"]])
            if hb is not None and hb > deepest:
                raise ValueError(f"scenes.{n}.halt_below = {hb} must be <= min("
                                 f"crumpling.thresholds) = {deepest}: a run must go on until "
                                 "every replica has passed the deepest threshold")
        if check := cp.get("dt_check"):
            name = check["scene"]
            _need_scenes(config, "crumpling", "dt_check.scene", [name], ["uniform"], "rg")
            if name in cp["scenes"]:
                raise ValueError(f"crumpling.dt_check.scene = {name!r} is one of "
                                 "crumpling.scenes: the check's runs would enter tau_c and "
                                 "Gamma_c")
            sc = scenes[name]
            nets = set(networks.canonical_list(sc["networks"], config))
            ref = [n for n in cp["scenes"] if nets & set(networks.canonical_list(
                scenes[n]["networks"], config))]
            if not ref:
                raise ValueError(f"crumpling.dt_check.scene = {name!r}: none of its networks "
                                 f"{sorted(nets)} is in a crumpling scene")
            for n in ref:
                for k in ("duration", "seed", "halt_below"):
                    if scenes[n].get(k) != sc.get(k):
                        raise ValueError(f"scenes.{name}.{k} = {sc.get(k)} must equal "
                                         f"scenes.{n}.{k} = {scenes[n].get(k)} (the dt check "
                                         "compares like with like but for dt)")
        _resolve_all("crumpling.series_network", [cp["series_network"]], config)
        nets = {networks.canonical(n, config) for sc in cp["scenes"]
                for n in scenes[sc]["networks"]}
        if networks.canonical(cp["series_network"], config) not in nets:
            raise ValueError(f"crumpling.series_network {cp['series_network']!r} is not a "
                             f"network of the crumpling scenes ({sorted(nets)})")
    for prod, kinds in (("speeds", ["uniform"]), ("speeds_gaussian", ["gaussian"])):
        if pc := config.get(prod):
            _need_scenes(config, prod, "scene", [pc["scene"]], kinds, ("speeds", "velocities"))
    if wp := config.get("work_precision"):
        _resolve_all("work_precision.networks", wp["networks"], config)
    if er := config.get("energy_ratio"):
        for key, names in (("series_scene", [er["series_scene"]]),
                           ("strain_scenes", er["strain_scenes"]),
                           ("series_scenes", er.get("series_scenes") or []),
                           ("window_scene", [er["window_scene"]] if er.get("window_scene")
                            else [])):
            # plotted against Gamma: uniform disturbances only
            _need_scenes(config, "energy_ratio", key, names, ["uniform"], "energies")
    check_limits(config)
