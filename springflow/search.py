"""Stress-free amorphous networks: a seed search, and methods of finding them compared.

Random triangulations of the sphere with only the twelve five-fold vertices relax
stress-free; with seven-fold (and eight-fold) defects they mostly stall in a strained
minimum, and such defect-free triangulations become rare as V grows. Two tools:

* :func:`find_stress_free`: the first seed (in order) whose amorphous network of n
  particles relaxes stress-free, within a number of seeds and a CPU budget, with every
  seed tried recorded; it fails with a clear message when none is found. The workflow
  runs it for networks of kind ``stressfree`` (``stressfree_n200``).
* :func:`method_rows`: one method of the stress-free study (a relaxation path, or a
  choice of triangulations by their defects) on networks of n particles, within a CPU
  budget; each network tried is a row.
"""

from __future__ import annotations

import time
import warnings
from dataclasses import replace
from pathlib import Path

import numpy as np

from .analysis.shape import bond_strain, radius_of_gyration
from .defaults import FOLDED_RG_OVER_R, STRESS_FREE_STRAIN
from .mesh.topology import topology
from .relax import RelaxationWarning, RelaxStrategy, relax


class SearchFailed(RuntimeError):
    """No stress-free network was found within the search's seeds and budget."""


def _try(n: int, seed: int, strategy: RelaxStrategy, workdir: Path, executable=None,
         mesh=None, timeouts: dict | None = None) -> dict:
    from .mesh.amorphous import amorphous

    t0 = time.process_time()
    w0 = time.perf_counter()
    mesh = amorphous(n, seed) if mesh is None else mesh
    hist = topology(mesh).coordination_histogram
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RelaxationWarning)
        res = relax(mesh, strategy, workdir / f"seed{seed}", executable=executable, probe=False,
                    **(timeouts or {}))
    strain = float(np.abs(bond_strain(res.positions, mesh.bonds)).max())
    lammps_s = sum(a.get("wall_seconds", 0.0) for a in res.attempts)
    return {"seed": int(seed), "n7": int(hist.get(7, 0)),
            "defects": int(sum(v for k, v in hist.items() if k != 6) - 12),
            "stress_free": bool(strain <= STRESS_FREE_STRAIN), "max_strain": strain,
            # a stress-free state from an annealed start can be a folded polyhedron: compare
            "rg_over_R": radius_of_gyration(res.positions) / radius_of_gyration(mesh.positions),
            "attempts": len(res.attempts),
            # LAMMPS runs in child processes: their wall time (one core each) counts as CPU
            "cpu_seconds": time.process_time() - t0 + lammps_s,
            "wall_seconds": time.perf_counter() - w0}


def find_stress_free(n: int, seeds: int, cpu_budget_s: float, strategy: RelaxStrategy,
                     workdir: str | Path, executable: str | None = None,
                     first_seed: int = 1, timeouts: dict | None = None) -> dict:
    """The first seed in ``first_seed``, ``first_seed + 1``, ... whose amorphous network of
    ``n`` particles relaxes stress-free (max strain <= 1e-9) with ``strategy`` to a
    polyhedron near the sphere (not folded: R_g at least FOLDED_RG_OVER_R of the built
    sphere's).

    Stops after ``seeds`` seeds or once ``cpu_budget_s`` CPU seconds are spent.

    Returns
    -------
    {"n", "seed" (the one found), "tried": [rows], "cpu_seconds", ...}

    Raises
    ------
    SearchFailed
        Naming n, the seeds tried, the budget and what to change.
    """
    workdir = Path(workdir)
    tried, spent = [], 0.0
    for seed in range(first_seed, first_seed + seeds):
        if spent >= cpu_budget_s:
            break
        row = _try(n, seed, strategy, workdir, executable, timeouts=timeouts)
        row["folded"] = bool(row["rg_over_R"] < FOLDED_RG_OVER_R)
        tried.append(row)
        spent += row["cpu_seconds"]
        if row["stress_free"] and not row["folded"]:  # a polyhedron near the sphere
            return {"n": n, "seed": seed, "tried": tried, "cpu_seconds": spent,
                    "max_seeds": seeds, "cpu_budget_s": cpu_budget_s}
    raise SearchFailed(
        f"no stress-free amorphous network of n = {n} among seeds {first_seed}.."
        f"{first_seed + len(tried) - 1} ({len(tried)} tried, {spent:.0f} CPU-s of a budget "
        f"of {cpu_budget_s:g}; best max strain {min(r['max_strain'] for r in tried):.2e}, "
        f"{sum(r['stress_free'] and r['folded'] for r in tried)} stress-free but folded): "
        "raise stress_free_search.max_seeds or cpu_budget_s, relax with more "
        "relaxation.starts, or ask for a smaller n")


METHODS = {
    "direct": "one minimization of the built network (cg, polished)",
    "multistart": "the configured relaxation: direct, then compressed, jittered, annealed "
                  "restarts",
    "long_anneal": "multi-start with more starts and longer, hotter annealing",
    "deep_compression": "multi-start from deeper radial compressions",
    "defect_selected": "multi-start on the triangulations with the fewest defects among "
                       "a larger pool of seeds",
    "continuation": "Newton continuation of the zero-energy state in the rest lengths, from "
                    "the Delaunay edge lengths (stress-free by construction) to l0",
    "continuation_stars": "the same continuation along a path that equalises one seven-fold "
                          "star at a time, then every bond",
}
"""Methods of the stress-free study: the first two from the study's own relaxations,
the others run by :func:`method_rows`."""


def method_strategy(base: RelaxStrategy, method: str, options: dict) -> RelaxStrategy:
    """The relaxation strategy of ``method``: ``base`` overlaid with the method's options
    (RelaxStrategy fields; ``pool`` is the defect selection's, not a strategy field)."""
    if method not in METHODS or method in ("direct", "multistart"):
        raise ValueError(f"stress_free_study.methods: unknown method {method!r}; run "
                         f"methods are {sorted(set(METHODS) - {'direct', 'multistart'})}")
    fields = {k: (tuple(v) if k == "compressions" else v) for k, v in options.items()
              if k != "pool"}
    return replace(base, restart_above=STRESS_FREE_STRAIN, multistart_max_V=None, **fields)


def method_rows(method: str, n: int, seeds: list[int], options: dict,
                base: RelaxStrategy, cpu_budget_s: float, workdir: str | Path,
                executable: str | None = None, timeouts: dict | None = None) -> list[dict]:
    """Networks of ``n`` particles tried by ``method`` within ``cpu_budget_s``, one row each.

    ``defect_selected`` builds ``options['pool']`` seeds (from the largest of ``seeds``
    up), and relaxes them in order of fewest defects (coordinations other than six,
    beyond the twelve five-fold vertices); the other methods relax ``seeds`` in order.
    """
    from .mesh.amorphous import amorphous

    if method.startswith("continuation"):
        return continuation_rows(method, n, seeds, cpu_budget_s)
    strategy = method_strategy(base, method, options)
    workdir = Path(workdir)
    order = [(s, None) for s in seeds]
    if method == "defect_selected":
        pool = int(options.get("pool", 4 * len(seeds)))
        cands = []
        for s in range(max(seeds) + 1, max(seeds) + 1 + pool):
            m = amorphous(n, s)
            hist = topology(m).coordination_histogram
            cands.append((int(sum(v for k, v in hist.items() if k != 6) - 12), s, m))
        cands.sort(key=lambda c: (c[0], c[1]))
        order = [(s, m) for _, s, m in cands]
    rows, spent = [], 0.0
    for s, mesh in order:
        if spent >= cpu_budget_s:
            break
        row = _try(n, s, strategy, workdir, executable, mesh, timeouts)
        rows.append({**row, "method": method, "V": n})
        spent += row["cpu_seconds"]
    return rows


def continuation_row(method: str, n: int, seed: int, budget_s: float | None = None) -> dict:
    """One network of ``n`` particles tried by rest-length continuation
    (:mod:`springflow.continuation`): where its path ends, the smallest singular values of
    the rigidity matrix there, whether sigma_min^2 fell linearly (a fold), and the angle
    sums of its seven-fold vertices over 2 pi."""
    from .analysis.shape import angle_deficits
    from .continuation import continue_rest_lengths, fold_fit, star_targets
    from .mesh.amorphous import amorphous

    w0 = time.perf_counter()
    mesh = amorphous(n, seed)
    hist = topology(mesh).coordination_histogram
    targets = None
    if method == "continuation_stars":
        L = np.linalg.norm(mesh.positions[mesh.bonds[:, 1]] - mesh.positions[mesh.bonds[:, 0]],
                           axis=1)
        targets = star_targets(mesh.bonds, mesh.V, L)
    res = continue_rest_lengths(mesh.positions, mesh.bonds, cpu_budget_s=budget_s,
                                targets=targets)
    z = np.bincount(mesh.bonds.ravel(), minlength=mesh.V)
    sums = 1.0 - angle_deficits(res.positions, mesh.triangles) / (2 * np.pi)
    legs = 1 if targets is None else len(targets)
    return {"seed": int(seed), "n7": int(hist.get(7, 0)),
            "defects": int(sum(v for k, v in hist.items() if k != 6) - 12),
            "stress_free": bool(res.reached and res.max_strain <= STRESS_FREE_STRAIN),
            "max_strain": res.max_strain,
            "rg_over_R": radius_of_gyration(res.positions) / radius_of_gyration(mesh.positions),
            "attempts": 1, "cpu_seconds": res.cpu_seconds,
            "wall_seconds": time.perf_counter() - w0,
            "path_end": res.t_end / legs, "legs": legs, "stop": res.stop,
            "sigma_smallest": res.sigma,
            "sigma_vanishing": int(sum(x < 1e-2 for x in res.sigma)),
            "self_stress_overlap": res.self_stress_overlap,
            "random_overlap": float(1.0 / np.sqrt(len(mesh.bonds))),
            "fold": fold_fit(res.history),
            "seven_fold_angle_sum_over_2pi": [float(x) for x in sums[z == 7]]}


def continuation_rows(method: str, n: int, seeds: list[int], cpu_budget_s: float) -> list[dict]:
    """:func:`continuation_row` for ``seeds`` in order, within ``cpu_budget_s`` (on one BLAS
    thread: a job has one core)."""
    from threadpoolctl import threadpool_limits  # MDAnalysis's dependency, pinned

    rows, spent = [], 0.0
    with threadpool_limits(1):
        for s in seeds:
            if spent >= cpu_budget_s:
                break
            row = continuation_row(method, n, s, cpu_budget_s - spent)
            rows.append({**row, "method": method, "V": n})
            spent += row["cpu_seconds"]
    return rows
