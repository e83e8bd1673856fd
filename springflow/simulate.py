"""NVE velocity-Verlet runs of disturbed networks in LAMMPS (``lammps_inputs/in.nve``).

Only the observables a scene asks for are switched on, each at its own cadence:

=================  ==========================================  ======================
observable         LAMMPS output                               file
=================  ==========================================  ======================
``energies``       ke/atom + pe/atom bond, reduce/chunk         ``energies.txt``
                   molecule, fix ave/time (per replica); with   ``virial.txt``
                   them the virial observables (obs.virial:
                   bond virial trace, sum m r.v, com, vcm)
``rg``             gyration/chunk molecule, fix ave/time        ``rg.txt``
``velocities``     dump custom id mol vx vy vz (linear or log)  ``velocities.dump``
``frames``         dump custom id mol x y z                     ``frames.dump``
``speeds``         per-atom speed, compute reduce of 64 bins,   ``speeds.txt``
                   fix print (linear or log-spaced)
(always)           thermo: step, time, progress, etotal         the LAMMPS log
=================  ==========================================  ======================
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field, replace

import numpy as np

from .analysis.energy import relative_energy_error
from .costs import lammps_timeout
from .defaults import DEFAULTS
from .dynamics import retirement
from .dynamics.ensemble import Ensemble
from .dynamics.start import (  # noqa: F401 - re-exported: the NVE run's records
    BASIN_TOLERANCE,
    SPEED_BINS,
    basin_record,
    disturbance_energies,
    initial_speeds,
    speed_bin_width,
)
from .io import check_inside
from .lammps.datafile import write_data
from .lammps.log import ProgressReporter, halt_fired, loop_time, thermo_blocks
from .lammps.observables import OBSERVABLES as REGISTRY
from .lammps.outputs import read_ave_time_vector
from .lammps.runner import LammpsError, ghost_cutoff, run_lammps
from .stability import check_residual

OBSERVABLES = tuple(REGISTRY)
"""The observables a scene can ask for (:mod:`springflow.lammps.observables`)."""


class EnergyConservationError(RuntimeError):
    """The measured energy error of a run exceeds its tolerance (``.error`` holds it)."""

    def __init__(self, message: str, error: float = float("nan")):
        super().__init__(message)
        self.error = error


@dataclass
class NVEResult:
    """A finished NVE run.

    Attributes
    ----------
    times : (T,) thermo times, tau0; etotal : (T,) total energy, k0 l0^2
    max_rel_energy_error : max |E(t) - E0| / (E0 - E_min) over the thermo rows (and,
        with ``energies``, over every replica's own energy series), E_min the energy of
        the relaxed minimum (``minimum_energy`` per replica)
    disturbance_energy : (R,) each replica's start energy above E_min, k0 l0^2
    retired_at_step : with retirement, per replica the step after which it was retired
        (None: integrated to the end)
    basin : ``min_ep_above_minimum`` (per replica, from the per-replica energies; None
        without them), ``min_ep_above_minimum_total`` (thermo rows), ``left_basin``
    speeds : with the ``speeds`` observable, ``speed_width`` and ``speeds_initial`` (the
        start's histogram on the same bins, counted here: LAMMPS prints none at step 0)
    files : observable name -> output path
    data : the ensemble's data file; log : the LAMMPS log
    """

    times: np.ndarray
    etotal: np.ndarray
    max_rel_energy_error: float
    files: dict[str, str]
    data: str
    log: str
    lammps_version: str
    command: list[str]
    wall_seconds: float
    loop_seconds: float
    steps: int
    halted: bool = False
    retired_at_step: list | None = None
    disturbance_energy: np.ndarray | None = None
    basin: dict = field(default_factory=dict)
    speeds: dict = field(default_factory=dict)
    extra: dict = field(default_factory=dict)


def check_end(log_text: str, last_step: int, steps: int, halt_asked: bool,
              label: str = "", all_retired: bool = False) -> bool:
    """Whether a run was stopped by its ``fix halt`` or ended with every replica retired
    (``all_retired``); a run that ended early otherwise, or halted without being asked
    to, is an error.

    Raises
    ------
    LammpsError
    """
    fired = halt_fired(log_text)
    if fired and not halt_asked:
        raise LammpsError(f"NVE run {label}: fix halt fired although the run set no halt")
    if last_step < steps and not (fired or all_retired):
        raise LammpsError(f"NVE run {label}: the log ends at step {last_step} of {steps} "
                          "without fix halt (LAMMPS stopped early or its log is cut)")
    return fired or (all_retired and last_step < steps)


@dataclass(frozen=True)
class NVERun:
    """The specification of one NVE run: how long, what it records, how it is checked and
    how LAMMPS is started.

    Attributes
    ----------
    dt : timestep, tau0; steps : number of steps
    workdir : where the data file, log and outputs go
    observables : {name: every} for names in :data:`OBSERVABLES` (every in steps);
        absent names are not computed, stored or dumped at all
    velocity_log_per_decade : > 0 dumps velocities log-spaced in time instead
    halt_rg : > 0 stops the run once every replica's R_g is below it (l0)
    retire_rg : > 0 retires each replica once its R_g is below it (l0): checked every
        ``segment_steps`` steps (a multiple of the ``rg`` cadence), a retired replica's
        bonds are deleted, its velocities zeroed and its atoms leave the integrator
        (``lammps_inputs/in.retire``); its series are masked after its retirement step
    progress_every : thermo cadence, steps (default: 1% of the run)
    energy_tolerance : raise :class:`EnergyConservationError` if the relative energy
        error exceeds it (message names ``label``, dt and the error)
    label : names the run in messages
    executable, nprocs, timeout_factor, timeout_floor_s, progress_s : how LAMMPS is
        started and watched (:func:`springflow.lammps.runner.run_lammps`)
    k0, l0, bond_types : spring stiffness and rest length per bond type (heterogeneous
        springs), as in :func:`springflow.lammps.datafile.write_data`
    speed_width : bin width of the in-LAMMPS speed histograms (default: from the start)
    minimum_energy : spring energy of the relaxed minimum each replica started from
        (k0 l0^2; zero for a stress-free network): energy errors are relative to the
        energy above it
    releasable_energy : what a further minimization of that minimum released
        (:attr:`springflow.relax.RelaxResult.releasable_energy`); given, the run is
        refused (:class:`springflow.stability.StartRefused`) when it exceeds
        ``residual_fraction`` of the smallest replica's disturbance energy, before anything
        is written; ``residual_force`` (the minimum's largest force) goes in the message
    """

    dt: float
    steps: int
    workdir: str | os.PathLike
    observables: dict[str, int] | None = None
    velocity_log_per_decade: int = 0
    halt_rg: float = 0.0
    retire_rg: float = 0.0
    segment_steps: int | None = None
    progress_every: int | None = None
    energy_tolerance: float | None = None
    label: str = ""
    executable: str | None = None
    nprocs: int = 1
    timeout_factor: float = DEFAULTS["lammps"]["timeout_factor"]
    timeout_floor_s: float = DEFAULTS["lammps"]["timeout_floor_s"]
    progress_s: float | None = DEFAULTS["lammps"]["progress_s"]
    k0: float | np.ndarray = 1.0
    l0: float | np.ndarray = 1.0
    bond_types: np.ndarray | None = None
    speed_width: float | None = None
    minimum_energy: float = 0.0
    virial: bool = True
    """With ``energies``, also the virial observables (``virial.txt``; a scene writes them
    only where a product reads them, :func:`springflow.pipeline.writes_virial`)."""
    releasable_energy: float | None = None
    residual_fraction: float = DEFAULTS["scene"]["residual_fraction"]
    residual_force: float | None = None

    @property
    def retire(self) -> float:
        """``retire_rg`` as a number, 0 when unset (no retirement), l0."""
        return float(self.retire_rg or 0.0)


def run_nve(ensemble: Ensemble, spec: NVERun | None = None, **fields) -> NVEResult:
    """Integrate an ensemble with LAMMPS NVE velocity-Verlet.

    Parameters
    ----------
    ensemble : replicas, positions and velocities
    spec : the run's :class:`NVERun`; ``fields`` build one (or replace fields of
        ``spec``): ``run_nve(ens, dt=0.01, steps=1000, workdir="run")``

    Raises
    ------
    LammpsError, EnergyConservationError, ValueError
    """
    try:
        spec = NVERun(**fields) if spec is None else replace(spec, **fields)
    except TypeError as exc:
        raise ValueError(f"run_nve: {exc}") from None
    obs = _checked_observables(spec)
    label, minimum_energy = spec.label, spec.minimum_energy
    segment = 0
    if spec.retire > 0:
        segment = retirement.segment_steps(spec.segment_steps or max(1, spec.steps // 100),
                                           obs.get("rg", 0), spec.steps)
    dist = disturbance_energies(ensemble, minimum_energy, spec.k0, spec.l0, spec.bond_types)
    if spec.releasable_energy is not None:
        check_residual(spec.releasable_energy, float(dist.min()), spec.residual_fraction,
                       where=label, residual_force=spec.residual_force,
                       stored_energy=minimum_energy)
    workdir = check_inside(spec.workdir).resolve()
    workdir.mkdir(parents=True, exist_ok=True)
    data = write_data(workdir / "ensemble.data", ensemble.positions, ensemble.bonds,
                      molecules=ensemble.molecules, velocities=ensemble.velocities,
                      k0=spec.k0, l0=spec.l0, bond_types=spec.bond_types,
                      title=f"springflow ensemble {label}")
    width = float(spec.speed_width or speed_bin_width(ensemble))
    variables = _nve_variables(spec, ensemble, obs, data, workdir, segment, width)
    run = run_lammps("in.nve", variables, workdir / "nve.log", cwd=workdir,
                     executable=spec.executable, nprocs=spec.nprocs,
                     timeout=lammps_timeout(len(ensemble.positions) * spec.steps,
                                            spec.timeout_factor, spec.timeout_floor_s),
                     on_progress=None if not spec.progress_s else ProgressReporter(
                         spec.steps, label, ensemble.replicas * minimum_energy),
                     progress_s=spec.progress_s or 10.0)
    res = _read_back(run, spec, ensemble, obs, workdir, dist, data, width)
    err = res.max_rel_energy_error
    if spec.energy_tolerance is not None and not err <= spec.energy_tolerance:
        raise EnergyConservationError(
            f"{label}: relative energy error {err:.3e} exceeds the tolerance "
            f"{spec.energy_tolerance:.1e} at dt = {spec.dt} tau0 (LAMMPS log: {run.log}); "
            "reduce dt (the error of velocity-Verlet scales as dt^2)", error=err)
    return res


def _read_back(run, spec: NVERun, ensemble: Ensemble, obs: dict[str, int], workdir, dist,
               data, width: float) -> NVEResult:
    """The :class:`NVEResult` of a finished ``in.nve`` run: its thermo blocks, output
    files, retirements, end check and energy error (``dist``: each replica's disturbance
    energy, k0 l0^2)."""
    label, minimum_energy, retire_rg = spec.label, spec.minimum_energy, spec.retire
    try:
        blocks = thermo_blocks(run.log_text)
    except ValueError as exc:
        raise LammpsError(f"NVE run {label}: {exc} (the integration blew up)", run.log) from exc
    if not retire_rg:
        blocks = blocks[-1:]
    th = {k: np.concatenate([b[k] for b in blocks]) for k in blocks[0]}
    E = th["TotEng"]
    e_min_total = ensemble.replicas * minimum_energy
    err = relative_energy_error(E, e_min_total) if E[0] != e_min_total else float("nan")
    files = _output_files(workdir, obs, spec, run.log)
    retired, pe, done = None, th["PotEng"], False
    if retire_rg:
        try:
            retired, err, pe = retirement.read_back(
                run.log_text, files["rg"], retire_rg, spec.steps, ensemble.molecules, blocks,
                dist, minimum_energy)
        except ValueError as exc:
            raise LammpsError(f"NVE run {label}: {exc}", run.log) from exc
        done = all(r is not None for r in retired)
    halted = check_end(run.log_text, int(th["Step"][-1]), spec.steps, spec.halt_rg > 0, label,
                       done)
    ev = None
    if "energies" in files:
        es, ev = read_ave_time_vector(files["energies"])
        ev = retirement.mask_retired(es, ev, retired)
        err = max(err, relative_energy_error(ev[:, :, 0] + ev[:, :, 1], minimum_energy))
    return NVEResult(times=th["Time"], etotal=E, max_rel_energy_error=err, files=files,
                     data=str(data), log=str(run.log), lammps_version=run.version,
                     command=run.command, wall_seconds=run.wall_seconds,
                     loop_seconds=loop_time(run.log_text, every=bool(retire_rg)),
                     steps=int(th["Step"][-1]), halted=halted, retired_at_step=retired,
                     disturbance_energy=dist,
                     basin=basin_record(pe, None if ev is None else ev[:, :, 1],
                                        minimum_energy, dist),
                     speeds=initial_speeds(ensemble, width) if "speeds" in obs else {})


def _checked_observables(spec: NVERun) -> dict[str, int]:
    """``spec.observables`` as {name: cadence in steps}, after checking it, ``dt`` and
    ``steps`` (ValueError naming the bad value)."""
    obs = dict(spec.observables or {})
    unknown = set(obs) - set(OBSERVABLES)
    if unknown:
        raise ValueError(f"unknown observables {sorted(unknown)}; allowed: {OBSERVABLES}")
    if not (np.isfinite(spec.dt) and spec.dt > 0):
        raise ValueError(f"dt must be > 0, got {spec.dt!r}")
    if not isinstance(spec.steps, int) or spec.steps < 1:
        raise ValueError(f"steps must be a positive integer, got {spec.steps!r}")
    for k, v in obs.items():
        if not isinstance(v, int) or v < 1:
            raise ValueError(f"observable {k}: cadence must be a positive integer of steps, "
                             f"got {v!r}")
    return obs


def _nve_variables(spec: NVERun, ensemble: Ensemble, obs: dict[str, int], data, workdir,
                   segment: int, width: float) -> dict[str, object]:
    """The ``-var`` values of ``in.nve`` for ``spec`` (cadences in steps; 0 switches an
    output off); ``segment`` is the retirement segment in steps (0 without retirement),
    ``width`` the speed histograms' bin width, l0/tau0."""
    steps = spec.steps
    log_per_decade = spec.velocity_log_per_decade
    return {
        "data": data, "prefix": f"{workdir}/", "dt": repr(float(spec.dt)), "steps": steps,
        "comm_cutoff": ghost_cutoff(ensemble.positions, ensemble.bonds),
        "progress_every": spec.progress_every or max(1, steps // 100),
        "energies_every": obs.get("energies", 0), "rg_every": obs.get("rg", 0),
        "virial": int(bool(spec.virial)),
        "vel_every": obs.get("velocities", 0) if not log_per_decade else 0,
        "vel_log": log_per_decade if "velocities" in obs else 0,
        "frames_every": obs.get("frames", 0), "halt_rg": spec.halt_rg,
        "retire_rg": repr(spec.retire), "segment_steps": segment or 1000,
        "speeds_cadence": obs.get("speeds", 0) if not log_per_decade else 0,
        "speeds_log": log_per_decade if "speeds" in obs else 0,
        "speed_width": repr(width),
    }


def _output_files(workdir, obs: dict[str, int], spec: NVERun, log) -> dict[str, str]:
    """{observable: path} of the files the run was asked for; LammpsError if one is
    missing."""
    wanted = {k: REGISTRY[k].files[0] for k in obs}
    if "energies" in obs and spec.virial:  # obs.virial rides on the energies cadence
        wanted["virial"] = REGISTRY["energies"].files[1]
    files = {}
    for k, name in wanted.items():
        p = workdir / name
        if not p.is_file():
            raise LammpsError(f"NVE run {spec.label}: expected output {p.name} is missing", log)
        files[k] = str(p)
    return files
