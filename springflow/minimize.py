"""One LAMMPS minimization of a spring network (``lammps_inputs/in.minimize``): the step
every relaxation (:mod:`springflow.relax`) is made of."""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np

from . import costs
from .defaults import DEFAULTS
from .io import check_inside
from .lammps.datafile import read_data, write_data
from .lammps.log import halt_fired, stopping_criteria, thermo_blocks
from .lammps.runner import ghost_cutoff, run_lammps

_L = DEFAULTS["lammps"]
MINIMIZERS = ("sd", "cg", "fire", "quickmin", "hftn")
CRITERIA = ("spring_deformation", "net_force")
"""What the minimization stops on: the largest spring deformation max|l - l0| or the
largest net force on a particle max|F_i|/k0, below dl_c."""


@dataclass(frozen=True)
class MinimizeResult:
    """One LAMMPS minimization.

    Attributes
    ----------
    positions : (V, 3) relaxed positions, l0
    max_dl : float, largest |l - l0| over springs, l0 (from LAMMPS, bound sqrt(E_max/K_min))
    max_force : float, largest net force on a particle over k0, l0 (from LAMMPS)
    energy : float, spring energy, k0 l0^2
    iterations : int
    stop : str, LAMMPS's stopping criterion ('fix halt' when dl_c was reached)
    style : str, minimizer
    log : str, path of the LAMMPS log
    lammps_version : str
    wall_seconds : float
    """

    positions: np.ndarray
    max_dl: float
    max_force: float
    energy: float
    iterations: int
    stop: str
    style: str
    log: str
    lammps_version: str
    wall_seconds: float


def minimize(
    positions: np.ndarray,
    bonds: np.ndarray,
    *,
    dl_c: float,
    style: str = "cg",
    maxiter: int = 100000,
    workdir: str | os.PathLike,
    tag: str = "min",
    anneal_steps: int = 0,
    anneal_T: float = 1e-3,
    seed: int = 1,
    executable: str | None = None,
    timeout_factor: float = _L["timeout_factor"],
    timeout_floor_s: float = _L["timeout_floor_s"],
    criterion: str = "spring_deformation",
    force_free_below: float | None = None,
) -> MinimizeResult:
    """Minimize the spring energy with LAMMPS until max|l - l0| < ``dl_c`` or ``maxiter``
    (``criterion="net_force"``: until the largest net force on a particle, |F_i|/k0, is
    below ``dl_c``). With ``force_free_below`` (k0 l0) it also stops once the largest net
    force on a particle is below that: a network that cannot reach ``dl_c`` (one that
    cannot be stress-free) stops when force-free instead of at ``maxiter``.

    Springs have k0 = 1 and l0 = 1 (the units). Files ``<tag>.data``, ``<tag>.out.data``
    and ``<tag>.log`` are written in ``workdir``. The result reports what was reached;
    it does not raise when dl_c was missed (see :func:`relax`). The run is killed after
    :func:`springflow.costs.lammps_timeout` of its largest possible work (``maxiter``
    iterations of 10 force evaluations, plus the annealing).
    """
    if style not in MINIMIZERS:
        raise ValueError(f"minimizer must be one of {MINIMIZERS}, got {style!r}")
    if not (np.isfinite(dl_c) and dl_c > 0):
        raise ValueError(f"dl_c must be a positive number, got {dl_c!r}")
    if criterion not in CRITERIA:
        raise ValueError(f"criterion must be one of {CRITERIA}, got {criterion!r}")
    if not isinstance(maxiter, int) or maxiter < 1:
        raise ValueError(f"maxiter must be a positive integer, got {maxiter!r}")
    if force_free_below is not None and not (np.isfinite(force_free_below)
                                             and force_free_below > 0):
        raise ValueError(f"force_free_below must be a positive number or None, got "
                         f"{force_free_below!r}")
    workdir = check_inside(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    data_in = write_data(workdir / f"{tag}.data", positions, bonds)
    data_out = workdir / f"{tag}.out.data"
    run = run_lammps("in.minimize", {
        "data": data_in.resolve(), "out": data_out.resolve(), "min_style": style,
        "dl_c": f"{dl_c:.6e}", "kmin": 0.5, "maxiter": maxiter, "maxeval": 10 * maxiter,
        "comm_cutoff": ghost_cutoff(positions, bonds),
        "anneal_steps": int(anneal_steps), "anneal_T": f"{anneal_T:.6e}", "seed": int(seed),
        "criterion": criterion,
        **({"f_halt": f"{force_free_below:.6e}"} if force_free_below else {}),
    }, workdir / f"{tag}.log", cwd=workdir, executable=executable,
        timeout=costs.lammps_timeout(costs.minimize_atom_steps(len(positions), maxiter,
                                                               anneal_steps),
                                     timeout_factor, timeout_floor_s))
    last = thermo_blocks(run.log_text)[-1]
    data = read_data(data_out)
    measured = "v_f_max" if criterion == "net_force" else "v_dl_max"
    halted = halt_fired(run.log_text, "converged")
    reached = halted or (float(last[measured][-1]) < dl_c)
    what = "max|F_i|/k0" if criterion == "net_force" else "max|l - l0|"
    stop = f"fix halt: {what} < dl_c" if halted else (
        "fix halt: max|F_i|/k0 < force_free_below (force-free)"
        if halt_fired(run.log_text, "forcefree") and not reached else (
        f"{stopping_criteria(run.log_text)[-1]} ({what} < dl_c at the last iteration)"
        if reached else stopping_criteria(run.log_text)[-1]))
    return MinimizeResult(
        positions=data.positions,
        max_dl=float(last["v_dl_max"][-1]),
        max_force=float(last["v_f_max"][-1]),
        energy=float(last["PotEng"][-1]),
        iterations=int(last["Step"][-1]) - int(last["Step"][0]),
        stop=stop,
        style=style,
        log=str(run.log),
        lammps_version=run.version,
        wall_seconds=run.wall_seconds,
    )
