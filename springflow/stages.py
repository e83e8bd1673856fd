"""The workflow's stages as file adapters: build, plan, relax, modes, NVE, numerics.

Each function reads its input files, calls the library rooms (:mod:`springflow.networks`,
:mod:`springflow.relax`, :mod:`springflow.simulate`, :mod:`springflow.analysis`), and
writes its outputs atomically. No product is made here (see :mod:`springflow.products`).
"""

from __future__ import annotations

import json
import shutil
import time
from pathlib import Path

import numpy as np

from . import networks
from .analysis.shape import bond_strain, radius_of_gyration, spring_energy
from .config import error_coefficient
from .defaults import DEFAULTS, STRESS_FREE_STRAIN, section, with_scene_defaults
from .io import sha256, verify, write_json
from .lammps.datafile import read_data, write_data
from .mesh.io import load_mesh, save_mesh
from .mesh.topology import topology
from .provenance import keep_config, provenance
from .records import rel


def build_mesh_files(name: str, spec: dict, data: str, npz: str, info: str,
                     search_json: str | None = None) -> None:
    """Build network ``spec``; write its LAMMPS data file, mesh and topology JSON.

    A searched kind (``stressfree``) is built as the amorphous network of the seed its
    search job found (``search_json``)."""
    t0 = time.perf_counter()
    found = None
    if networks.searched(spec):
        from .mesh.amorphous import amorphous

        if not search_json:
            raise ValueError(f"network {name}: a {spec['kind']} network needs its search file")
        found = json.loads(Path(search_json).read_text())
        mesh = amorphous(int(found["n"]), int(found["seed"]))
        mesh.meta["search"] = {"seed": found["seed"], "tried": len(found["tried"]),
                               "file": rel(search_json)}
    else:
        mesh = networks.build(spec)
    topo = topology(mesh)
    write_data(data, mesh.positions, mesh.bonds, title=f"springflow network {name}")
    save_mesh(mesh, npz)
    write_json(info, {"network": {"name": name, **spec}, "topology": topo.as_dict(),
                      "meta": mesh.meta, "build_seconds": time.perf_counter() - t0,
                      "checksums": {Path(p).name: sha256(p) for p in (data, npz)}})


def relax_strategy(relaxation: dict) -> tuple:
    """(RelaxStrategy, its options as plain values, the relaxation section with defaults)
    of a config's ``relaxation`` section (``accept_unconverged`` is a workflow choice, not a
    strategy field)."""
    from .relax import RelaxStrategy

    relaxation = {**DEFAULTS["relaxation"], **relaxation}
    opts = {k: v for k, v in relaxation.items() if k != "accept_unconverged"}
    opts["compressions"] = tuple(opts["compressions"])
    return RelaxStrategy(**opts), opts, relaxation


def search_files(name: str, spec: dict, out_json: str, relaxation: dict, search: dict,
                 workdir: str, config: dict, executable: str | None = None) -> dict:
    """The seed search of a ``stressfree`` network (:func:`springflow.search.find_stress_free`)
    with the configured relaxation; writes the seeds tried and the one found."""
    from dataclasses import replace

    from .search import find_stress_free

    strategy, opts, _ = relax_strategy(relaxation)
    strategy = replace(strategy, multistart_max_V=None)
    shutil.rmtree(workdir, ignore_errors=True)
    rec = find_stress_free(int(spec["n"]), int(search["max_seeds"]),
                           float(search["cpu_budget_s"]), strategy, workdir,
                           executable=executable)
    rec = {"network": {"name": name, **spec}, **rec,
           "strategy": {**opts, "compressions": list(strategy.compressions)},
           "provenance": provenance(config)}
    write_json(out_json, rec)
    shutil.rmtree(workdir, ignore_errors=True)
    return rec


def method_files(method: str, n: int, study: dict, relaxation: dict, out_json: str,
                 workdir: str, config: dict, executable: str | None = None) -> list[dict]:
    """One method of the stress-free study on networks of ``n`` particles
    (:func:`springflow.search.method_rows`), within ``study['cpu_budget_s']``."""
    from .search import method_rows

    shutil.rmtree(workdir, ignore_errors=True)
    rows = method_rows(method, n, list(study["seeds"]), study["methods"][method],
                       relax_strategy(relaxation)[0], float(study["cpu_budget_s"]), workdir,
                       executable=executable)
    write_json(out_json, {"method": method, "V": n, "rows": rows,
                          "options": study["methods"][method],
                          "cpu_budget_s": float(study["cpu_budget_s"]),
                          "provenance": provenance(config)})
    shutil.rmtree(workdir, ignore_errors=True)
    return rows


def relax_path_files(name: str, npz: str, topology_json: str, path: dict, out_json: str,
                     workdir: str, config: dict, thresholds: list[float],
                     executable: str | None = None) -> dict:
    """One relaxation path of a network (the paper's steepest descent beside cg): relaxed
    from the built network with ``path``'s minimizer alone (no polish, no multi-start) to
    its dl_c, and what it reached: max strain, out-of-plane deviation, soft Hessian modes."""
    import warnings

    from .analysis.modes import hessian, normal_modes, soft_mode_counts
    from .analysis.shape import out_of_plane
    from .mesh.topology import coordination
    from .relax import RelaxationWarning, RelaxStrategy, relax

    mesh = load_built(npz, topology_json)
    strategy = RelaxStrategy(dl_c=float(path["dl_c"]), minimizer=path["minimizer"],
                             polish=None, starts=0,
                             maxiter=int(path.get("maxiter", DEFAULTS["relaxation"]["maxiter"])))
    shutil.rmtree(workdir, ignore_errors=True)
    t0 = time.perf_counter()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RelaxationWarning)
        res = relax(mesh, strategy, workdir, executable=executable, probe=False)
    wall = time.perf_counter() - t0
    x = res.positions
    z = coordination(mesh.bonds, mesh.V)
    w2 = normal_modes(x, mesh.bonds, soft_threshold=min(thresholds),
                      H=hessian(x, mesh.bonds)).omega2
    oop = out_of_plane(x, np.flatnonzero(z == 5)) if networks.icosahedral(
        networks.resolve(name, config)) else None
    rec = {"network": name, "minimizer": path["minimizer"], "dl_c": float(path["dl_c"]),
           "reached_dl_c": res.reached, "max_dl_lammps": res.max_dl,
           "max_strain": float(np.abs(bond_strain(x, mesh.bonds)).max()),
           "residual_energy": spring_energy(x, mesh.bonds),
           "iterations": res.iterations, "stop": res.attempts[0]["stop"],
           "out_of_plane_max": None if oop is None else oop.max,
           "out_of_plane_mean": None if oop is None else oop.mean,
           "soft_modes": soft_mode_counts(w2, thresholds), "wall_seconds": wall,
           "provenance": provenance(config, res.lammps_version)}
    write_json(out_json, rec)
    shutil.rmtree(workdir, ignore_errors=True)
    return rec


def load_built(npz: str, topology_json: str):
    """The built mesh, checked against the checksum its build job recorded."""
    verify(npz, json.loads(Path(topology_json).read_text()), topology_json)
    return load_mesh(npz)


def read_relaxed(data: str, relax_json: str) -> tuple:
    """(relaxed data file, relax record), the file checked against its recorded checksum."""
    rec = json.loads(Path(relax_json).read_text())
    verify(data, rec, relax_json)
    return read_data(data), rec


def plan_files(npz: str, topology_json: str, out_json: str) -> dict:
    """omega_max of a network as built (sparse ARPACK), for the timestep of scenes that
    choose it from their energy budget; the NVE jobs read it."""
    from .analysis.modes import largest_frequency

    mesh = load_built(npz, topology_json)
    rec = {"V": mesh.V, "omega_max_built": largest_frequency(mesh.positions, mesh.bonds),
           "method": "scipy.sparse.linalg.eigsh of the spring Hessian of the built network"}
    write_json(out_json, rec)
    return rec


def relax_files(name: str, spec: dict, npz: str, topology_json: str, data_out: str,
                info_out: str, relaxation: dict, workdir: str, config: dict,
                executable: str | None = None) -> dict:
    """Relax a built network with LAMMPS; write the relaxed data file and a JSON record.

    Raises
    ------
    RuntimeError
        If dl_c was not reached and ``relaxation['accept_unconverged']`` is false; the
        message gives the value reached.
    """
    from .relax import relax

    mesh = load_built(npz, topology_json)
    strategy, opts, relaxation = relax_strategy(relaxation)
    shutil.rmtree(workdir, ignore_errors=True)
    t0 = time.perf_counter()
    lmp = section("lammps", config)
    res = relax(mesh, strategy, workdir, executable=executable,
                timeout_factor=lmp["timeout_factor"], timeout_floor_s=lmp["timeout_floor_s"],
                on_unreached="warn" if relaxation["accept_unconverged"] else "ignore")
    wall = time.perf_counter() - t0
    if not res.reached and not relaxation["accept_unconverged"]:
        raise RuntimeError(
            f"network {name}: minimization did not reach max|l - l0| < {strategy.dl_c:.1e}; "
            f"best reached {res.max_dl:.3e} l0 after {len(res.attempts)} attempt(s). "
            "Raise relaxation.starts/maxiter, or set relaxation.accept_unconverged: true "
            "to report strained minima")
    write_data(data_out, res.positions, mesh.bonds, title=f"springflow relaxed {name}")
    strain = bond_strain(res.positions, mesh.bonds)
    record = {
        "network": {"name": name, **spec},
        "V": mesh.V, "E": mesh.E, "F": mesh.F,
        "dl_c": strategy.dl_c,
        "reached_dl_c": res.reached,
        "max_dl_lammps": res.max_dl,
        "max_strain": float(np.abs(strain).max()),
        "residual_energy": spring_energy(res.positions, mesh.bonds),
        "stress_free": bool(np.abs(strain).max() <= STRESS_FREE_STRAIN),
        "residual_force_max": res.residual_force_max,
        "force_free": res.force_free,
        "releasable_energy": res.releasable_energy,
        "probe": res.probe,
        "minimizer": res.minimizer,
        "iterations": res.iterations,
        "best_attempt": res.best_attempt,
        "attempts": res.attempts,
        "strategy": {**opts, "compressions": list(strategy.compressions)},
        "checksums": {Path(data_out).name: sha256(data_out)},
        "provenance": {**provenance(config, res.lammps_version),
                       "lammps_input": "lammps_inputs/in.minimize", "wall_seconds": wall,
                       "workdir": str(workdir)},
    }
    keep_config(config)
    write_json(info_out, record)
    return record


def modes_files(npz: str, topology_json: str, data: str, relax_json: str, out_json: str,
                thresholds: list[float],
                quartic_below: float = DEFAULTS["modes"]["quartic_below"]) -> dict:
    """Normal modes of a relaxed network: soft-mode counts, lowest and largest frequency."""
    from .analysis.modes import (
        ZERO_MODE,
        breathing_rayleigh_omega,
        equipartition_ratio,
        hessian,
        normal_modes,
        radial_overlaps,
        soft_mode_counts,
        soft_modes_with_crossover,
    )

    mesh = load_built(npz, topology_json)
    x = read_relaxed(data, relax_json)[0].positions
    H = hessian(x, mesh.bonds)
    eig = None
    if mesh.V <= RADIAL_OVERLAP_MAX_V:  # every eigenpair, once, for all the uses below
        import scipy.linalg

        eig = scipy.linalg.eigh(H.toarray())
    m = normal_modes(x, mesh.bonds, soft_threshold=min(thresholds), H=H,
                     omega2=None if eig is None else eig[0])
    counts = soft_mode_counts(m.omega2, thresholds)
    rec = {"V": mesh.V, "E": mesh.E, "omega_max": m.omega_max,
           "dt_limit_verlet": 2.0 / m.omega_max,
           "lowest_nonzero_omegas": m.lowest_nonzero(5),
           "breathing_rayleigh_omega": breathing_rayleigh_omega(x, H),
           "soft_modes": counts,
           "predicted_ratio_soft": {t: equipartition_ratio(mesh.V, c)
                                    for t, c in counts.items()},
           "predicted_ratio_soft_protocol": "none (K_rb/W = 2/(V - 2))",
           "zero_modes": int(np.count_nonzero(m.omega2 < ZERO_MODE)) - 6,
           "zero_mode_threshold": ZERO_MODE,
           "quartic": soft_modes_with_crossover(x, mesh.bonds, H, m.omega2, quartic_below,
                                                vectors=None if eig is None else eig[1]),
           "radial_overlap": radial_overlaps(x, H, eig=eig) if eig is not None else None,
           "predicted_ratio_paper": mesh.V / (mesh.V - 2),
           "omega2_histogram": np.histogram(np.log10(np.clip(m.omega2, 1e-16, None)),
                                            bins=np.arange(-16, 1.5, 0.5))[0].tolist(),
           "omega2": m.omega2.tolist(),
           "method": "dense scipy.linalg.eigvalsh of the sparse spring Hessian"}
    write_json(out_json, rec)
    return rec


def scene_timestep(scene: dict, plan_json: str | None, config: dict) -> tuple[float, bool]:
    """(dt, chosen from the budget?) of a job: the scene's ``dt``, or the largest dt whose
    predicted energy error is half the scene's ``energy_tolerance`` on the network as built
    (omega_max from its plan job), rounded to three digits."""
    from .stability import dt_for_budget

    if "dt" in scene:
        return float(scene["dt"]), False
    if plan_json is None:
        raise ValueError("a scene without dt needs the network's plan (omega_max) file")
    omega = json.loads(Path(plan_json).read_text())["omega_max_built"]
    dt = dt_for_budget(scene["energy_tolerance"], omega, error_coefficient(config))
    return float(f"{dt:.3g}"), True


def run_scene_files(scene_name: str, scene: dict, network: str, spec: dict, case: str,
                    relaxed_data: str, relax_json: str, out_json: str, workdir: str,
                    config: dict, plan_json: str | None = None,
                    executable: str | None = None, nprocs: int = 1) -> dict:
    """Run one (scene, network, case) ensemble in LAMMPS and record it in ``out_json``.

    ``scene`` holds the job's settings, its ``disturbance`` the single case's spec
    (see :func:`springflow.scenes.job_params`).
    """
    from .analysis.energy import protocol, rigid_body_kinetic
    from .analysis.modes import largest_frequency
    from .analysis.shape import residual_force_max
    from .dynamics.ensemble import build_ensemble
    from .scenes import cadence_steps
    from .simulate import run_nve
    from .stability import check_dt, dt_limit, predicted_error

    scene = with_scene_defaults(scene)
    disturbance = scene["disturbance"]
    relaxed, relax_rec = read_relaxed(relaxed_data, relax_json)
    # the start as LAMMPS will read it, measured here (never copied from relax.json);
    # the releasable energy needs a minimization, run once by the relax job on this very
    # file (read_relaxed checked its checksum)
    start_strain = float(np.abs(bond_strain(relaxed.positions, relaxed.bonds)).max())
    start_energy = spring_energy(relaxed.positions, relaxed.bonds)
    fmax = residual_force_max(relaxed.positions, relaxed.bonds)
    releasable = relax_rec.get("releasable_energy")
    proto = protocol(scene["remove_momentum"])
    dt, from_budget = scene_timestep(scene, plan_json, config)
    steps = int(round(float(scene["duration"]) / dt))
    obs = {k: cadence_steps(v, dt) for k, v in (scene.get("observables") or {}).items()}
    ens = build_ensemble(relaxed.positions, relaxed.bonds, disturbance,
                         int(scene["replicas"]), int(scene["seed"]),
                         remove_momentum=proto)
    label = f"scene {scene_name}, network {network}, {case}"
    omega_max = largest_frequency(relaxed.positions, relaxed.bonds, relaxed.k0[0],
                                  relaxed.l0[0])
    c = error_coefficient(config)
    check_dt(dt, omega_max, float(scene["energy_tolerance"]), c, where=label)
    R = radius_of_gyration(relaxed.positions)
    halt = scene.get("halt_below")
    halt_rg = float(np.sqrt(halt) * R) if halt else 0.0
    V = relaxed.positions.shape[0]
    shutil.rmtree(workdir, ignore_errors=True)
    thermo = scene.get("thermo_every")
    res = run_nve(ens, dt=dt, steps=steps, workdir=workdir, observables=obs,
                  velocity_log_per_decade=int(scene["velocity_log_per_decade"]),
                  halt_rg=halt_rg, progress_every=cadence_steps(thermo, dt) if thermo else None,
                  energy_tolerance=float(scene["energy_tolerance"]), label=label,
                  executable=executable, nprocs=nprocs, minimum_energy=start_energy,
                  # refuses an unfinished relaxation (StartRefused) before writing anything
                  releasable_energy=releasable,
                  residual_fraction=float(scene["residual_fraction"]), residual_force=fmax,
                  **{k: section("lammps", config)[k]
                     for k in ("timeout_factor", "timeout_floor_s", "progress_s")})
    ek0 = [0.5 * float(np.sum(ens.velocities[r * V:(r + 1) * V] ** 2))
           for r in range(ens.replicas)]
    k_rb = [rigid_body_kinetic(ens.positions[r * V:(r + 1) * V],
                               ens.velocities[r * V:(r + 1) * V]) for r in range(ens.replicas)]
    residual = "ok" if releasable is not None else \
        "not checked: the relax record has no releasable_energy"
    rec = {
        "scene": scene_name, "case": case,
        "network": {"name": network, **spec}, "V": V, "E": int(len(relaxed.bonds)),
        "disturbance": disturbance, "replicas": ens.replicas, "seeds": ens.seeds,
        "remove_momentum": proto,
        "dt": dt, "steps": steps, "duration": steps * dt, "steps_run": res.steps,
        "R": R, "halt_below_rg2_over_R2": halt, "halted": res.halted,
        "omega_max": omega_max, "dt_limit": dt_limit(omega_max),
        "predicted_energy_error": predicted_error(dt, omega_max, c),
        "dt_from_budget": from_budget,
        "observables_every_steps": obs,
        "files": {k: rel(v) for k, v in res.files.items()},
        "data": rel(res.data), "log": rel(res.log),
        "max_rel_energy_error": res.max_rel_energy_error,
        "energy_tolerance": float(scene["energy_tolerance"]),
        "initial_kinetic_energy": ek0,
        "rigid_body_kinetic_energy": [sum(k) for k in k_rb],
        "rigid_body_kinetic_linear_angular": [list(k) for k in k_rb],
        "disturbance_energy": res.disturbance_energy.tolist(),
        "minimum_energy": start_energy,
        "residual_energy": start_energy,
        "residual_force_max": fmax,
        "releasable_energy": releasable,
        "residual_check": residual,
        **res.basin, **res.speeds,
        "max_strain": start_strain,
        "stress_free": bool(start_strain <= STRESS_FREE_STRAIN),
        "residual_over_disturbance": start_energy / max(np.mean(ek0), 1e-300),
        "energy_error_definition": "max|E(t) - E0| / (E0 - E_min), E_min = replicas x "
                                   "minimum_energy (the relaxed data file's spring energy)",
        "checksums": {Path(p).name: sha256(p) for p in [*res.files.values(), res.data]},
        "provenance": {**provenance(config, res.lammps_version),
                       "lammps_command": " ".join(res.command),
                       "wall_seconds": res.wall_seconds, "loop_seconds": res.loop_seconds,
                       "atom_steps_per_second": ens.positions.shape[0] * res.steps
                       / res.loop_seconds if res.loop_seconds > 0 else None,
                       "relaxation": rel(relax_json)},
    }
    write_json(out_json, rec)
    keep_config(config)
    return rec


RADIAL_OVERLAP_MAX_V = 800
"""The modes job finds the normal modes closest to a breathing motion (dense eigenvectors)
for networks up to this size."""

def work_precision_files(name: str, spec: dict, data: str, relax_json: str, sweep: dict,
                         workdir: str, out_json: str,
                         executable: str | None = None) -> list[dict]:
    """The work-precision sweep of one relaxed network (every Gamma x dt), as rows."""
    from .numerics import work_precision_rows

    d = read_relaxed(data, relax_json)[0]
    rows = work_precision_rows(name, spec, d.positions, d.bonds, sweep["gamma"], sweep["dt"],
                               sweep["duration"], sweep["thermo_every"], workdir,
                               executable=executable)
    write_json(out_json, {"rows": rows})
    return rows


def stability_networks(large_p: int) -> dict[str, str]:
    """{role: canonical name} of the networks the stability experiment runs."""
    from .numerics import STABILITY_NETWORKS

    specs = {**STABILITY_NETWORKS, "large": {"kind": "regular", "p": large_p, "q": 0}}
    return {role: networks.canonical_name(s) for role, s in specs.items()}


def stability_files(options: dict, meshes: dict[str, str], workdir: str, out_json: str,
                    config: dict, executable: str | None = None) -> list[dict]:
    """The stiff and extreme cases of the stability experiment, as rows; ``meshes``
    {role: mesh.npz} of :func:`stability_networks` (each beside its topology.json)."""
    from .numerics import stability_cases

    built = {k: load_built(v, str(Path(v).with_name("topology.json")))
             for k, v in meshes.items()}
    rows = stability_cases(workdir, built,
                           budget=options["energy_budget"],
                           c=error_coefficient(config), large_p=options["large_p"],
                           executable=executable)
    write_json(out_json, {"rows": rows})
    return rows
