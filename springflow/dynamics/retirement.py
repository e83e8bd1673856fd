"""Retiring collapsed replicas: what ``lammps_inputs/in.retire`` did, read back and checked.

A crumpling ensemble integrates many independent replicas; once one has collapsed below
the deepest threshold its products need, integrating it further only costs. In.retire runs
in segments and, after each, deletes the bonds of every replica whose R_g is below
``retire_rg``, zeroes its velocities and takes it out of the integrator. This module

* chooses the segment length (:func:`segment_steps`),
* infers which replica retired at which step from the run's own R_g file and checks that
  against the atom counts LAMMPS printed (:func:`retirement_steps`),
* masks a retired replica's series after its retirement (:func:`mask_retired`), and
* measures the energy error of what is still integrated (:func:`energy_error`): a
  retired replica's energy leaves the total when its bonds and velocities go.
"""

from __future__ import annotations

import re

import numpy as np

RETIRE_LINE = re.compile(r"^SPRINGFLOW_RETIRE step (\d+) atoms (\d+)", re.M)
LOOP_LINE = re.compile(r"^Loop time of \S+ on \d+ procs for (\d+) steps", re.M)


def run_ends(log_text: str) -> list[int]:
    """The step at which each run of a log ended (its "Loop time ... for N steps" lines
    added up; a halted run's thermo misses its last step, its loop line does not)."""
    return [int(s) for s in np.cumsum([int(n) for n in LOOP_LINE.findall(log_text)])]


def segment_steps(asked: int, rg_every: int, steps: int) -> int:
    """The retirement segment in steps: ``asked`` rounded up to a multiple of the ``rg``
    cadence (the check reads the R_g LAMMPS computed on that step), at most the run.

    Raises
    ------
    ValueError
        Without an ``rg`` cadence, or a non-positive segment.
    """
    if not isinstance(rg_every, int) or rg_every < 1:
        raise ValueError(f"retirement needs the rg observable (a cadence in steps), got "
                         f"{rg_every!r}")
    if not asked >= 1:
        raise ValueError(f"retirement segment must be >= 1 step, got {asked!r}")
    n = int(np.ceil(asked / rg_every)) * rg_every
    return int(min(n, max(rg_every, steps)))


def retirement_steps(rg_steps: np.ndarray, rg: np.ndarray, retire_rg: float,
                     check_steps: list[int], replica_sizes: np.ndarray,
                     log_text: str) -> list[int | None]:
    """Per replica, the check step at which it retired (None: integrated to the end).

    A replica retires at the first check (the end of a segment, or of a halted run) at
    which its R_g, as LAMMPS wrote it to the ``rg`` file, is below ``retire_rg``: the same
    numbers the input's test read (``%.16e`` round-trips a double). The atoms so inferred
    must be the atoms LAMMPS printed as retired at each step.

    Parameters
    ----------
    rg_steps : (S,) steps of the ``rg`` rows; rg : (S, R) per replica, l0
    check_steps : the steps after which in.retire checked
    replica_sizes : (R,) atoms per replica

    Raises
    ------
    ValueError
        If the inferred retirements differ from the log's.
    """
    rg_steps = np.asarray(rg_steps)
    rg = np.asarray(rg, float)
    row = {int(s): i for i, s in enumerate(rg_steps)}
    out: list[int | None] = [None] * rg.shape[1]
    for s in sorted(check_steps):
        if s not in row:
            raise ValueError(f"retirement check at step {s} has no R_g row")
        for r in np.flatnonzero(rg[row[s]] < retire_rg):
            if out[r] is None:
                out[r] = int(s)
    inferred: dict[int, int] = {}
    for r, s in enumerate(out):
        if s is not None:
            inferred[s] = inferred.get(s, 0) + int(replica_sizes[r])
    printed = {int(s): int(n) for s, n in RETIRE_LINE.findall(log_text)}
    if inferred != printed:
        raise ValueError(f"retired atoms by step: LAMMPS printed {printed}, the R_g file "
                         f"gives {inferred}")
    return out


def mask_retired(steps: np.ndarray, values: np.ndarray,
                 retired_at: list[int | None] | None) -> np.ndarray:
    """``values`` (S, R, ...) with NaN for each replica's rows after its retirement step."""
    v = np.array(values, float)
    if not retired_at:
        return v
    steps = np.asarray(steps)
    for r, s in enumerate(retired_at):
        if s is not None:
            v[steps > s, r] = np.nan
    return v


def energy_error(blocks: list[dict], retired_at: list[int | None],
                 start_energy: np.ndarray, minimum_energy: float) -> float:
    """max |E(t) - E_expected(t)| / (E_expected(t) - E_min(t)) over the thermo rows of a
    run in segments.

    ``E_expected`` is the first row's total energy less the start energies of the replicas
    retired before the row's segment (each replica's energy is conserved on its own: the
    replicas do not interact); ``E_min`` is the minimum energy of those still integrated.
    Without retirement this is :func:`springflow.analysis.energy.relative_energy_error`.

    Parameters
    ----------
    blocks : thermo tables, one per segment (``Step``, ``TotEng``)
    retired_at : :func:`retirement_steps`
    start_energy : (R,) each replica's start energy above its minimum, k0 l0^2
    minimum_energy : a replica's relaxed minimum energy, k0 l0^2
    """
    start_energy = np.asarray(start_energy, float)
    e0 = float(blocks[0]["TotEng"][0])
    gone = np.array([s is not None for s in retired_at])
    at = np.array([np.inf if s is None else s for s in retired_at], float)
    worst = 0.0
    for b in blocks:
        first = float(b["Step"][0])
        out = gone & (at <= first) if first > 0 else np.zeros(len(at), bool)
        if out.all():
            continue
        expected = e0 - np.sum(start_energy[out] + minimum_energy)
        above = np.sum(start_energy[~out])
        worst = max(worst, float(np.max(np.abs(b["TotEng"] - expected)) / abs(above)))
    return worst


def read_back(log_text: str, rg_file: str, retire_rg: float, steps: int,
              molecules: np.ndarray, blocks: list[dict], start_energy: np.ndarray,
              minimum_energy: float) -> tuple[list[int | None], float, np.ndarray]:
    """(retired_at, energy error, spring energy series) of a finished run with retirement.

    The spring energy is the thermo ``PotEng`` with each retired replica's minimum energy
    added back, so that the basin check (E_P >= replicas x E_min) still reads it.

    Raises
    ------
    ValueError
        :func:`retirement_steps`.
    """
    from ..lammps.outputs import read_ave_time_vector

    rs, rv = read_ave_time_vector(rg_file)
    retired = retirement_steps(rs, rv[:, :, 0], retire_rg,
                               [e for e in run_ends(log_text) if e < steps],
                               np.bincount(np.asarray(molecules) - 1), log_text)
    err = energy_error(blocks, retired, start_energy, minimum_energy)
    gone = [sum(s is not None and 0 < s <= b["Step"][0] for s in retired) for b in blocks]
    pe = np.concatenate([b["PotEng"] + minimum_energy * n
                         for b, n in zip(blocks, gone, strict=True)])
    return retired, err, pe
