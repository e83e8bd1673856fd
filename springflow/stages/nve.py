"""The NVE stage: one (scene, network, case) ensemble run in LAMMPS and its record."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..defaults import STRESS_FREE_STRAIN, section, with_scene_defaults
from ..integrity import read_json
from ..io import remove_tree, sha256, write_json
from ..lammps.runner import portable_command
from ..provenance import keep_config, provenance
from ..records import rel
from .files import read_relaxed


def scene_timestep(scene: dict, plan_json: str | None, error_coefficient: float,
                   config: dict | None = None) -> tuple[float, bool]:
    """(dt, chosen from the budget?) of a job (:func:`springflow.stability.scene_dt`, with
    omega_max as built from the network's plan job and the error model's coefficient)."""
    from ..stability import scene_dt

    omega = None if plan_json is None else read_json(plan_json, config)["omega_max_built"]
    return scene_dt(scene, omega, error_coefficient)


def nve_spec(scene: dict, dt: float, workdir: str, label: str, start, releasable,
             lammps: dict, virial: bool = True):
    """The :class:`springflow.simulate.NVERun` of one scene job on the measured ``start``
    (:class:`springflow.dynamics.start.Start`); ``virial``: with the energies, also the
    virial observables (:func:`springflow.pipeline.writes_virial`)."""
    from ..scenes import cadence_steps
    from ..simulate import NVERun

    halt, thermo = scene.get("halt_below"), scene.get("thermo_every")
    retire = float(scene.get("retire_every") or 0.0)
    return NVERun(
        dt=dt, steps=int(round(float(scene["duration"]) / dt)), workdir=workdir,
        observables={k: cadence_steps(v, dt) for k, v in (scene.get("observables")
                                                          or {}).items()},
        velocity_log_per_decade=int(scene["velocity_log_per_decade"]),
        halt_rg=float(np.sqrt(halt) * start.R) if halt else 0.0,
        # a replica below the halt threshold is retired (in.retire) every retire_every
        retire_rg=float(np.sqrt(halt) * start.R) if halt and retire else 0.0,
        segment_steps=cadence_steps(retire, dt) if halt and retire else None,
        progress_every=cadence_steps(thermo, dt) if thermo else None,
        energy_tolerance=float(scene["energy_tolerance"]), label=label, virial=virial,
        executable=lammps.get("executable"), nprocs=int(lammps.get("nprocs", 1)),
        minimum_energy=start.energy,
        # refuses an unfinished relaxation (StartRefused) before writing anything
        releasable_energy=releasable, residual_fraction=float(scene["residual_fraction"]),
        residual_force=start.residual_force,
        **{k: lammps[k] for k in ("timeout_factor", "timeout_floor_s", "progress_s")})


def run_scene_files(job) -> dict:
    """Run one (scene, network, case) ensemble in LAMMPS and record it in the job's
    ``run`` output.

    The job's ``scene`` parameter holds its settings, its ``disturbance`` the single case's
    spec (see :func:`springflow.scenes.job_params`); ``error_coefficient`` is the error
    model's c; the config is only recorded (provenance) and checks the inputs' identities.
    """
    from ..dynamics.scene import atom_steps, scene_start
    from ..dynamics.start import recorded_omega_max
    from ..scenes import case_seed

    w, config, workdir = job.wildcards, job.config, job.workdir
    scene_name, network, case = w["scene"], w["network"], w["case"]
    scene, spec = with_scene_defaults(job.params["scene"]), job.params["spec"]
    relax_json = job.input["relax"]
    disturbance = scene["disturbance"]
    relaxed, relax_rec = read_relaxed(job.input["data"], relax_json, config)
    # the releasable energy needs a minimization, run once by the relax job on this very
    # file (read_relaxed checked its checksum)
    releasable = relax_rec.get("releasable_energy")
    lammps = section("lammps", {"lammps": job.lammps})
    c = float(job.params["error_coefficient"])
    dt, from_budget = scene_timestep(scene, job.input.get("plan"), c, config)
    label = f"scene {scene_name}, network {network}, {case}"
    seed = case_seed(int(scene["seed"]), network, case)  # the case's own draw
    # the start as LAMMPS will read it, measured here (never copied from relax.json), but
    # omega_max: the relax job measured it on these very bytes (their checksum is the one
    # it recorded), which spares every NVE job scipy's import and an ARPACK solve
    omega = recorded_omega_max(relax_rec, sha256(job.input["data"]))
    begun = scene_start(relaxed, disturbance, scene["replicas"],
                        seed, scene["remove_momentum"],
                        dt, scene["energy_tolerance"], c, label, omega)
    start, proto = begun.start, begun.protocol
    run = nve_spec(scene, dt, workdir, label, start, releasable, lammps,
                   virial=bool(job.params.get("virial", True)))
    remove_tree(workdir)
    begun, res, design = _integrate(begun, relaxed, scene, seed, run)
    ens = begun.ensemble
    integrated = atom_steps(ens.molecules, res.steps, res.retired_at_step)
    rec = {
        "scene": scene_name, "case": case,
        "network": {"name": network, **spec}, "V": start.V, "E": int(len(relaxed.bonds)),
        "disturbance": disturbance, "replicas": ens.replicas, "seeds": ens.seeds,
        "scene_seed": int(scene["seed"]),  # the case's own seed is case_seed(it, network, case)
        "remove_momentum": proto,
        "design": design or {"kind": "fixed", "max_replicas": int(scene["replicas"])},
        **_run_fields(scene, run, res, start, dt, from_budget, c),
        "omega_max_from": "measured here (ARPACK)" if omega is None else
        f"{rel(relax_json)} (ARPACK on this data file as read back; its sha256 matched)",
        **_start_fields(begun, relaxed, res, releasable),
        "checksums": {Path(p).name: sha256(p) for p in [*res.files.values(), res.data]},
        "provenance": {**provenance(config, res.lammps_version),
                       "lammps_command": portable_command(res.command),
                       "wall_seconds": res.wall_seconds, "loop_seconds": res.loop_seconds,
                       "atom_steps_per_second": integrated / res.loop_seconds
                       if res.loop_seconds > 0 else None,
                       "atom_steps": integrated,
                       "relaxation": rel(relax_json)},
    }
    if design:
        rec["energy_error_definition"] += ("; a sequential design's: the largest of its "
                                           "batches' errors, each over its own replicas")
    write_json(job.output["run"], rec)
    job.known.update({p: rec["checksums"][Path(p).name]
                      for p in [*res.files.values(), res.data]})
    keep_config(config)
    print(f"{scene_name}/{network}/{case}: {rec['steps_run']} steps, "
          f"energy error {rec['max_rel_energy_error']:.2e}")
    return rec


def _integrate(begun, relaxed, scene: dict, seed: int, run):
    """Run the scene's ensemble: in one LAMMPS run (the fixed design), or in batches of the
    fixed design's replicas until decided (``scene["sequential"]``). Returns the start
    (holding the ensemble that ran), the NVEResult and the sequential design's record
    (None for the fixed design)."""
    from ..simulate import run_nve

    if not scene.get("sequential"):
        return begun, run_nve(begun.ensemble, run), None
    from dataclasses import replace

    from ..batches import run_batches

    ens, res, batches = run_batches(
        relaxed, scene["disturbance"], scene["replicas"], seed, begun.protocol, run,
        scene["sequential"], begun.start.R, float(scene["halt_below"]))
    design = {"kind": "sequential", **scene["sequential"],
              "max_replicas": int(scene["replicas"]), "batches": batches}
    return replace(begun, ensemble=ens), res, design


def _run_fields(scene: dict, run, res, start, dt: float, from_budget: bool,
                c: float) -> dict:
    """The run record's fields on the integration: its timestep and how it was chosen,
    steps, retirement, cadences, files and energy error."""
    from ..stability import dt_limit, predicted_error

    asked = {k: float(v) for k, v in scene["observables"].items()}
    return {
        "dt": dt, "steps": run.steps, "duration": run.steps * dt, "steps_run": res.steps,
        "R": start.R, "halt_below_rg2_over_R2": scene.get("halt_below"),
        "halted": res.halted, "retired_at_step": res.retired_at_step,
        "retired_replicas": None if res.retired_at_step is None else
        sum(s is not None for s in res.retired_at_step),
        "omega_max": start.omega_max, "dt_limit": dt_limit(start.omega_max),
        "predicted_energy_error": predicted_error(dt, start.omega_max, c),
        "dt_from_budget": from_budget,
        "observables_every_steps": run.observables,
        # what the scene asked for, as the whole steps run (a budget dt rounds cadences)
        "observables_every": {k: v * dt for k, v in run.observables.items()},
        "cadences_rounded": {k: {"asked": asked[k], "run": v * dt}
                             for k, v in run.observables.items()
                             if abs(v * dt - asked[k]) > 1e-9 * asked[k]},
        "files": {k: rel(v) for k, v in res.files.items()},
        "data": rel(res.data), "log": rel(res.log),
        "max_rel_energy_error": res.max_rel_energy_error,
        "energy_tolerance": float(scene["energy_tolerance"]),
        "energy_error_definition": "max|E(t) - E0| / (E0 - E_min), E_min = replicas x "
                                   "minimum_energy (the relaxed data file's spring energy)",
    }


def _start_fields(begun, relaxed, res, releasable: float | None) -> dict:
    """The run record's fields on its start: the replicas' energies, the relaxed
    minimum's energy, forces, virial and strain, and the residual check."""
    from ..dynamics.scene import relaxed_virial
    from ..dynamics.start import replica_start_energies

    start = begun.start
    ek0, k_rb = replica_start_energies(begun.ensemble)
    return {
        "initial_kinetic_energy": ek0,
        "rigid_body_kinetic_energy": [sum(k) for k in k_rb],
        "rigid_body_kinetic_linear_angular": [list(k) for k in k_rb],
        "disturbance_energy": res.disturbance_energy.tolist(),
        "minimum_energy": start.energy,
        # the mass of one replica (m), for its centre-of-mass kinetic energy in the virial
        # identity (springflow.analysis.virial); one atom type, from the relaxed data file
        "replica_mass": float(start.V * float(np.asarray(relaxed.masses)[0])),
        # the virial of the relaxed positions (0 at an exact minimum: the residual forces)
        "relaxed_virial": relaxed_virial(relaxed),
        "residual_energy": start.energy,
        "residual_force_max": start.residual_force,
        "releasable_energy": releasable,
        "residual_check": "ok" if releasable is not None else
        "not checked: the relax record has no releasable_energy",
        **res.basin, **res.speeds,
        "max_strain": start.max_strain,
        "stress_free": bool(start.max_strain <= STRESS_FREE_STRAIN),
        "residual_over_disturbance": start.energy / max(np.mean(ek0), 1e-300),
    }
