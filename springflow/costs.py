"""What a job will cost, estimated before any job runs: memory, LAMMPS time, output size.

Used for the cluster's resource requests (``workflow/rules/dynamics.smk``) and for the
configuration's limits (``limits:``, :func:`springflow.config.check_limits`). Conservative
on purpose: a request or a refusal should err towards the larger number.
"""

from __future__ import annotations

import math

CONSERVATIVE_RATE = 1.0e7
"""Atom-steps per second per core assumed for estimates (benchmarks measure 2-4.5e7)."""

BYTES_PER_ATOM_FRAME = 60
"""Bytes of one atom in a text dump row (``id mol type x y z`` or velocities)."""

BYTES_PER_REPLICA_ROW = 50
"""Bytes of one replica's row in a ``fix ave/time`` vector output."""

BYTES_PER_VIRIAL_ROW = 192
"""Bytes of one replica's row of ``virial.txt`` (its index and eight numbers at %.16e,
``lammps_inputs/obs.virial``)."""

BUILD_BYTES_PER_PARTICLE = 2000
"""Peak memory of building a network, per particle (measured: 5.4 GB for V = 4e6 is 1350)."""


def nve_memory_mb(V: int, replicas: int) -> int:
    """Memory request of an NVE job, MB: Python and LAMMPS start-up plus the ensemble."""
    return 500 + V * replicas // 50


def nve_minutes(V: int, replicas: int, steps: int,
                atom_steps_per_second: float = CONSERVATIVE_RATE) -> int:
    """Runtime request of an NVE job: its atom-steps at a conservative rate, doubled, plus a
    minute of start-up, in whole minutes (at least 2)."""
    return int(max(2, 1 + 2 * nve_seconds(V, replicas, steps, atom_steps_per_second) / 60))


CLUSTER_JOB_SECONDS = 10.0
"""What a job of its own costs on a cluster before its work, s: on the one-node SLURM
cluster of ``profiles/slurm/local`` an NVE job of 0.4 s of work held its allocation 7 s (the
executor's submission and polling, Snakemake's start inside the job; benchmarks/RESULTS.md
section y); a real cluster's queue adds to that. Jobs estimated to work less than this are
grouped on a cluster (:func:`small_on_cluster`)."""


def nve_seconds(V: int, replicas: int, steps: int,
                atom_steps_per_second: float = CONSERVATIVE_RATE) -> float:
    """An NVE job's LAMMPS time at a conservative rate, s (the runtime request's basis)."""
    return V * replicas * steps / atom_steps_per_second


def small_on_cluster(seconds: float, nprocs: int = 1) -> bool:
    """Whether a job of ``seconds`` of estimated work on ``nprocs`` ranks costs more as a
    cluster job of its own than its work (:data:`CLUSTER_JOB_SECONDS`): such jobs share a
    group job (``profiles/slurm``: ``group-components``). A multi-rank job is never small:
    it asked for an allocation of its own."""
    return nprocs == 1 and seconds < CLUSTER_JOB_SECONDS


GROUP_JOBS = 20
"""Jobs per cluster group job at most: the small jobs of a group are laid out in chunks of
this many (sorted, :func:`chunks`), one group job each, run one after another on one core;
more chunks run side by side."""

SMALL_BUILD = "small_build"
"""The cluster group of the builds (rules build_mesh and plan): a network's construction
in Python, seconds at most. Its chunks' ids are ``small_build_0``, ``small_build_1``, ..."""
SMALL_NVE = "small_nve"
"""The cluster group of the NVE jobs of scenes whose every job is small on a cluster
(:func:`small_on_cluster`); chunks ``small_nve_0``, ..."""
GROUPS = (SMALL_BUILD, SMALL_NVE)
"""The cluster groups, by name (``profiles/slurm``'s group-components count each)."""


def chunks(keys: list, size: int = GROUP_JOBS) -> dict:
    """{key: its chunk's index} for ``keys`` in order: as few chunks of at most ``size``
    keys as hold them all, their sizes differing by one at most (41 keys: 14, 14, 13)."""
    n = -(-len(keys) // size)
    return {key: i * n // len(keys) for i, key in enumerate(keys)}


def nve_priority(V: int, replicas: int, steps: int) -> int:
    """A scene's Snakemake priority from the atom-steps of its largest job: 10 per decade
    (0 for 1e6 atom-steps or fewer), so that the scenes of the longest jobs start first and
    a long job does not start last on the critical path."""
    return int(max(0.0, 10.0 * math.log10(max(V * replicas * steps, 1) / 1e6)))


def build_memory_mb(V: int) -> int:
    """Peak memory of building (and relaxing) a network of V particles, MB."""
    return 300 + V * BUILD_BYTES_PER_PARTICLE // 1_000_000


def nve_output_bytes(V: int, replicas: int, duration: float, dt: float,
                     observables: dict, velocity_log_per_decade: int = 0,
                     virial: bool = False) -> int:
    """Bytes an NVE job writes: each observable's frames times its row size (``virial``:
    the energies come with the virial observables, :func:`springflow.pipeline.writes_virial`)."""
    steps = max(1, int(round(duration / dt)))
    total = 0
    for name, every in (observables or {}).items():
        frames = duration / every + 1
        if name in ("velocities", "speeds") and velocity_log_per_decade:
            frames = velocity_log_per_decade * (math.log10(steps) + 1) + 1
        if name in ("energies", "rg"):
            total += frames * replicas * BYTES_PER_REPLICA_ROW
            if name == "energies" and virial:
                total += frames * replicas * BYTES_PER_VIRIAL_ROW
        elif name == "speeds":  # one row of 67 numbers a frame, whatever V
            total += frames * 67 * 12
        else:
            total += frames * V * replicas * BYTES_PER_ATOM_FRAME
    return int(total)


def lammps_timeout(atom_steps: float, factor: float, floor_s: float) -> float:
    """Seconds a LAMMPS run may take before it is killed: ``factor`` times its predicted
    time at :data:`CONSERVATIVE_RATE`, at least ``floor_s`` (busy machines, start-up)."""
    return max(float(floor_s), float(factor) * atom_steps / CONSERVATIVE_RATE)


def minimize_atom_steps(V: int, maxiter: int, anneal_steps: int = 0) -> float:
    """Upper bound of a minimization's work in atom-steps: LAMMPS allows 10 force
    evaluations per iteration (maxeval = 10 maxiter), plus the annealing steps."""
    return float(V) * (10 * maxiter + anneal_steps)


def timeouts(lammps: dict | None) -> dict:
    """{timeout_factor, timeout_floor_s} of a ``lammps`` config section (defaults filled in),
    the keyword arguments every LAMMPS-running function takes."""
    from .defaults import section

    lmp = section("lammps", {"lammps": lammps or {}})
    return {"timeout_factor": float(lmp["timeout_factor"]),
            "timeout_floor_s": float(lmp["timeout_floor_s"])}
