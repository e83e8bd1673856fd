"""Reading the workflow configuration: network specs, names, relaxation strategy."""

from __future__ import annotations

import hashlib
import json
import os
import re
from pathlib import Path

from .mesh.base import Mesh

_REGULAR = re.compile(r"^regular_p(\d+)_q(\d+)$")
_AMORPHOUS = re.compile(r"^amorphous_n(\d+)_s(\d+)$")


def canonical_name(spec: dict) -> str:
    """Canonical network name: ``regular_p7_q0`` or ``amorphous_n100_s1``."""
    if spec.get("kind") == "regular":
        return f"regular_p{int(spec['p'])}_q{int(spec.get('q', 0))}"
    if spec.get("kind") == "amorphous":
        return f"amorphous_n{int(spec['n'])}_s{int(spec['seed'])}"
    raise ValueError(f"network kind must be 'regular' or 'amorphous', got {spec.get('kind')!r}")


def resolve_network(name: str, config: dict) -> dict:
    """Spec of network ``name``: from ``config['networks']`` or parsed from a canonical name."""
    nets = config.get("networks", {}) or {}
    if name in nets:
        return dict(nets[name])
    if m := _REGULAR.match(name):
        return {"kind": "regular", "p": int(m.group(1)), "q": int(m.group(2))}
    if m := _AMORPHOUS.match(name):
        return {"kind": "amorphous", "n": int(m.group(1)), "seed": int(m.group(2))}
    raise ValueError(f"unknown network {name!r}: not in config 'networks' and not a canonical "
                     "name like regular_p7_q0 or amorphous_n100_s1")


def build_network(spec: dict) -> Mesh:
    """Build the mesh of a network spec (``kind`` regular with p, q; amorphous with n, seed)."""
    from .mesh import amorphous, regular

    kind = spec.get("kind")
    if kind == "regular":
        return regular(spec["p"], spec.get("q", 0))
    if kind == "amorphous":
        return amorphous(spec["n"], spec["seed"])
    raise ValueError(f"network kind must be 'regular' or 'amorphous', got {kind!r}")


def study_networks(config: dict) -> list[str]:
    """Canonical names of the amorphous networks of the stress-free study."""
    st = config.get("stress_free_study") or {}
    return [canonical_name({"kind": "amorphous", "n": n, "seed": s})
            for n in st.get("sizes", []) for s in st.get("seeds", [])]


def omega_max_estimate(name: str, config: dict,
                       cache: str | os.PathLike = ".snakemake/springflow/omega_max.json"
                       ) -> float:
    """Largest normal-mode frequency of a network as built (before relaxation), tau0^-1.

    Used to check scene timesteps before any job runs; the NVE job checks again on the
    relaxed network. Cached on disk by network spec (amorphous builds take seconds).
    """
    from .analysis.modes import largest_frequency

    spec = resolve_network(name, config)
    key = json.dumps(spec, sort_keys=True)
    path = Path(cache)
    data = {}
    if path.is_file():
        try:
            data = json.loads(path.read_text())
        except ValueError:
            data = {}
    if key not in data:
        mesh = build_network(spec)
        data[key] = largest_frequency(mesh.positions, mesh.bonds)
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(".tmp")
        tmp.write_text(json.dumps(data, indent=1))
        os.replace(tmp, path)
    return float(data[key])


def error_coefficient(config: dict) -> float:
    from .stability import DEFAULT_ERROR_COEFFICIENT

    return float((config.get("integrator") or {}).get("error_coefficient",
                                                      DEFAULT_ERROR_COEFFICIENT))


def scene_dt(config: dict, scene_name: str, network: str) -> float:
    """The timestep of a scene's job on ``network``: ``dt`` if the scene gives it, else the
    largest dt predicted to keep the energy error within half the scene's
    ``energy_tolerance`` (:func:`springflow.stability.dt_for_budget`)."""
    from .stability import dt_for_budget

    sc = config["scenes"][scene_name]
    if "dt" in sc:
        return float(sc["dt"])
    dt = dt_for_budget(sc["energy_tolerance"], omega_max_estimate(network, config),
                       error_coefficient(config))
    return float(f"{dt:.3g}")  # three digits: a stable parameter for Snakemake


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


def check_config(config: dict) -> None:
    """Cross-key checks the JSON schema cannot express; raises ValueError naming the key."""
    nets = config.get("networks", {}) or {}
    for name, spec in nets.items():
        canonical_name(spec)
        if spec["kind"] == "regular" and ("n" in spec or "seed" in spec):
            raise ValueError(f"networks.{name}: a regular network takes p and q, not n/seed")
        if spec["kind"] == "amorphous" and ("p" in spec or "q" in spec):
            raise ValueError(f"networks.{name}: an amorphous network takes n and seed, not p/q")
    for name in config.get("shapes", {}).get("networks", []):
        try:
            resolve_network(name, config)
        except ValueError as exc:
            raise ValueError(f"shapes.networks: {exc}") from None
    scenes = config.get("scenes") or {}
    for sname, sc in scenes.items():
        for name in sc["networks"]:
            try:
                resolve_network(name, config)
            except ValueError as exc:
                raise ValueError(f"scenes.{sname}.networks: {exc}") from None
        from .stability import DtRefused, check_dt

        for name in sc["networks"]:
            dt = scene_dt(config, sname, name)
            try:
                check_dt(dt, omega_max_estimate(name, config), sc["energy_tolerance"],
                         error_coefficient(config), where=f"scenes.{sname} on {name}")
            except DtRefused as exc:
                raise ValueError(str(exc)) from None
            if dt >= sc["duration"]:
                raise ValueError(f"scenes.{sname}: dt = {dt} must be smaller than duration "
                                 f"= {sc['duration']}")
            for obs, every in (sc.get("observables") or {}).items():
                if every < dt:
                    raise ValueError(f"scenes.{sname}.observables.{obs} = {every} is shorter "
                                     f"than dt = {dt}")
    def need(product, key, names, kinds, observable):
        for n in names:
            if n not in scenes:
                raise ValueError(f"{product}.{key}: scene {n!r} is not defined under scenes "
                                 f"(defined: {sorted(scenes)})")
            if scenes[n]["disturbance"]["kind"] not in kinds:
                raise ValueError(f"{product}.{key}: scene {n!r} must use a {' or '.join(kinds)} "
                                 "disturbance")
            if observable not in scenes[n]["observables"]:
                raise ValueError(f"{product}.{key}: scene {n!r} must list the "
                                 f"{observable!r} observable")

    if sp := config.get("spectra"):
        need("spectra", "main_scene", [sp["main_scene"]], ["uniform"], "energies")
        need("spectra", "table_scene", [sp["table_scene"]], ["uniform"], "energies")
        need("spectra", "breathing_scene", [sp["breathing_scene"]], ["breathing"], "rg")
    if cp := config.get("crumpling"):
        need("crumpling", "scenes", cp["scenes"], ["uniform"], "rg")
        for n in cp["scenes"]:
            hb = scenes[n].get("halt_below")
            if hb is not None and hb >= cp["threshold"]:
                raise ValueError(f"scenes.{n}.halt_below = {hb} must be below "
                                 f"crumpling.threshold = {cp['threshold']}, or collapse "
                                 "times are cut off")
    for prod, kinds in (("speeds", ["uniform"]), ("speeds_gaussian", ["gaussian"])):
        if pc := config.get(prod):
            need(prod, "scene", [pc["scene"]], kinds, "velocities")
    if wp := config.get("work_precision"):
        for name in wp["networks"]:
            try:
                resolve_network(name, config)
            except ValueError as exc:
                raise ValueError(f"work_precision.networks: {exc}") from None
    if cp := config.get("crumpling"):
        nets = {n for sc in cp["scenes"] for n in scenes[sc]["networks"]}
        if cp["series_network"] not in nets:
            raise ValueError(f"crumpling.series_network {cp['series_network']!r} is not a "
                             f"network of the crumpling scenes ({sorted(nets)})")
    er = config.get("energy_ratio")
    if er:
        for key, names in (("series_scene", [er["series_scene"]]),
                           ("strain_scenes", er["strain_scenes"])):
            for n in names:
                if n not in scenes:
                    raise ValueError(f"energy_ratio.{key}: scene {n!r} is not defined under "
                                     f"scenes (defined: {sorted(scenes)})")
                if scenes[n]["disturbance"]["kind"] != "uniform":
                    raise ValueError(f"energy_ratio.{key}: scene {n!r} must use the uniform "
                                     "disturbance (it is plotted against Gamma)")
                if "energies" not in scenes[n]["observables"]:
                    raise ValueError(f"energy_ratio.{key}: scene {n!r} must list the "
                                     "'energies' observable")
