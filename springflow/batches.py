"""A scene job's replicas in batches (the sequential design of
:mod:`springflow.analysis.sequential`), merged into the files one run would write.

Batch b runs replicas ``first .. first + size - 1`` of the fixed design (the same seeds:
:func:`springflow.dynamics.ensemble.build_ensemble` with ``first_replica``) in a LAMMPS run
of its own; after each, the case's collapse times to the halt threshold decide whether
another batch runs. The merged ensemble data file, R_g file, frames and log are those of
the replicas run (:mod:`springflow.lammps.merge`), and the merged result is the
:class:`springflow.simulate.NVEResult` the job records.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np

from .dynamics.ensemble import Ensemble, build_ensemble
from .io import remove_tree

SEQUENTIAL_OBSERVABLES = ("rg", "frames")
"""The observables a sequential scene may ask for (the ones the merge knows)."""


def check_sequential(scene: dict, where: str) -> None:
    """Refuse a ``sequential`` scene the design cannot run, naming the key."""
    seq = scene.get("sequential")
    if not seq:
        return
    if not scene.get("halt_below"):
        raise ValueError(f"{where}.sequential needs {where}.halt_below: the design decides "
                         "on the collapse times to the halt threshold")
    obs = set(scene.get("observables") or {})
    if "rg" not in obs or obs - set(SEQUENTIAL_OBSERVABLES):
        raise ValueError(f"{where}.observables = {sorted(obs)}: a sequential scene records "
                         f"rg and may record {', '.join(SEQUENTIAL_OBSERVABLES[1:])} only")


def collapse_of(res, dt: float, R: float, threshold: float):
    """(times, collapsed) of a batch's replicas: the first time R_g^2/R^2 < ``threshold``
    in its R_g file (a retired replica's rows after its retirement masked)."""
    from .analysis.collapse import collapse_times
    from .dynamics.retirement import mask_retired
    from .lammps.outputs import read_ave_time_vector

    steps, v = read_ave_time_vector(res.files["rg"])
    y = (mask_retired(steps, v, res.retired_at_step)[:, :, 0] / R) ** 2
    return collapse_times(steps * dt, y, threshold)


def run_batches(relaxed, disturbance: dict, replicas: int, seed: int, protocol: str, run,
                sequential: dict, R: float, threshold: float):
    """Run the design's batches of ``relaxed`` (a data file) until the case is decided.

    Returns
    -------
    (ensemble of the replicas run, merged NVEResult, per-batch records)
    """
    from .analysis.sequential import batch_sizes, decide
    from .simulate import run_nve

    workdir = Path(run.workdir)
    times, collapsed, results, batches, first = [], [], [], [], 0
    for b, size in enumerate(batch_sizes(int(replicas), int(sequential["batch"]))):
        ens = build_ensemble(relaxed.positions, relaxed.bonds, disturbance, size, seed,
                             remove_momentum=protocol, first_replica=first)
        res = run_nve(ens, replace(run, workdir=str(workdir / f"batch{b + 1}"),
                                   label=f"{run.label}, batch {b + 1}"))
        t, c = collapse_of(res, run.dt, R, threshold)
        times += t.tolist()
        collapsed += c.tolist()
        d = decide(times, collapsed, float(sequential["precision"]))
        results.append(res)
        batches.append({"batch": b + 1, "first_replica": first, "replicas": size,
                        "steps_run": res.steps, "loop_seconds": res.loop_seconds,
                        "decided": d.decided, "reason": d.reason,
                        "collapsed_so_far": d.collapsed, "fraction_interval":
                        [d.fraction_low, d.fraction_high], "relative_sem": d.relative_sem})
        first += size
        print(f"{run.label}: batch {b + 1}, {first} replicas: {d.reason}"
              + ("" if d.decided else "; another batch"), flush=True)
        if d.decided:
            break
    ens = build_ensemble(relaxed.positions, relaxed.bonds, disturbance, first, seed,
                         remove_momentum=protocol)
    merged = merge_results(ens, results, run)
    for b in range(len(results)):
        remove_tree(workdir / f"batch{b + 1}")
    return ens, merged, batches


def merge_results(ens: Ensemble, results: list, run):
    """The :class:`springflow.simulate.NVEResult` of the batches' runs as one: files
    merged into ``run.workdir``, per-replica fields in replica order, times summed, the
    energy error the largest of the batches' (each relative to its own batch's energy)."""
    from .lammps.datafile import write_data
    from .lammps.merge import merge_ave_time, merge_dump, merge_logs
    from .simulate import NVEResult

    workdir = Path(run.workdir)
    sizes = [len(r.disturbance_energy) for r in results]
    V = len(ens.positions) // ens.replicas
    data = write_data(workdir / "ensemble.data", ens.positions, ens.bonds,
                      molecules=ens.molecules, velocities=ens.velocities, k0=run.k0,
                      l0=run.l0, bond_types=run.bond_types,
                      title=f"springflow ensemble {run.label}")
    files = {"rg": merge_ave_time([r.files["rg"] for r in results], workdir / "rg.txt")}
    if "frames" in results[0].files:
        files["frames"] = merge_dump([r.files["frames"] for r in results],
                                     [V * s for s in sizes], sizes, workdir / "frames.dump")
    log = merge_logs([r.log for r in results], workdir / "nve.log")
    per = [r.basin.get("min_ep_above_minimum") for r in results]
    first = results[0]
    return NVEResult(
        times=first.times, etotal=first.etotal,
        max_rel_energy_error=max(r.max_rel_energy_error for r in results), files=files,
        data=str(data), log=log, lammps_version=first.lammps_version,
        command=first.command, wall_seconds=sum(r.wall_seconds for r in results),
        loop_seconds=sum(r.loop_seconds for r in results),
        steps=max(r.steps for r in results), halted=all(r.halted for r in results),
        retired_at_step=[s for r in results for s in (r.retired_at_step or [None] * len(
            r.disturbance_energy))],
        disturbance_energy=np.concatenate([r.disturbance_energy for r in results]),
        basin={"min_ep_above_minimum": None if None in per else [x for p in per for x in p],
               # each batch's minimum over its thermo rows, summed: a lower bound of the
               # minimum of the whole ensemble's sum
               "min_ep_above_minimum_total": float(sum(
                   r.basin["min_ep_above_minimum_total"] for r in results)),
               "left_basin": any(r.basin["left_basin"] for r in results)},
        speeds={})
