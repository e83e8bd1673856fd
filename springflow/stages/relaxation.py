"""The relaxation stages: relax a built network, the seed search, the stress-free methods
and the relaxation paths (LAMMPS minimizations)."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from .. import costs, networks
from ..analysis.shape import bond_strain, residual_force_max, spring_energy
from ..defaults import DEFAULTS, FORCE_FREE_SCOPE, STRESS_FREE_STRAIN
from ..io import remove_tree, sha256, write_json
from ..lammps.datafile import write_data
from ..provenance import keep_config, provenance
from .files import load_built

OMEGA_METHOD = ("scipy.sparse.linalg.eigsh of the spring Hessian of the relaxed data file "
                "as read back (springflow.analysis.modes.largest_frequency)")


def relaxed_omega_max(data: str) -> float:
    """omega_max (1/tau0) of a relaxed data file as an NVE job reads it (the positions,
    bonds, k0 and l0 of :func:`springflow.lammps.datafile.read_data`): the same call on
    the same values as :func:`springflow.dynamics.start.measure_start`, so the same bits."""
    from ..analysis.modes import largest_frequency
    from ..lammps.datafile import read_data

    d = read_data(data)
    return largest_frequency(d.positions, d.bonds, d.k0[0], d.l0[0])


def relax_strategy(relaxation: dict) -> tuple:
    """(RelaxStrategy, its options as plain values, the relaxation section with defaults)
    of a config's ``relaxation`` section (``accept_unconverged`` is a workflow choice, not a
    strategy field)."""
    from ..relax import RelaxStrategy

    scoped = sorted(set(FORCE_FREE_SCOPE) & set(relaxation))
    if scoped:
        raise ValueError(f"relaxation {scoped}: resolve the section for one network first "
                         "(springflow.defaults.relaxation_for)")
    relaxation = {**DEFAULTS["relaxation"], **relaxation}
    opts = {k: v for k, v in relaxation.items() if k != "accept_unconverged"}
    opts["compressions"] = tuple(opts["compressions"])
    return RelaxStrategy(**opts), opts, relaxation


def search_files(job) -> dict:
    """The seed search of a ``stressfree`` network (:func:`springflow.search.find_stress_free`)
    with the configured relaxation; writes the seeds tried and the one found."""
    from dataclasses import replace

    from ..search import find_stress_free

    name, spec, search = job.wildcards["network"], job.params["spec"], job.params["search"]
    relaxation, workdir, lammps, config = (job.params["relaxation"], job.workdir, job.lammps,
                                           job.config)
    strategy, opts, _ = relax_strategy(relaxation)
    strategy = replace(strategy, multistart_max_V=None)
    remove_tree(workdir)
    rec = find_stress_free(int(spec["n"]), int(search["max_seeds"]),
                           float(search["cpu_budget_s"]), strategy, workdir,
                           executable=lammps.get("executable"),
                           timeouts=costs.timeouts(lammps))
    rec = {"network": {"name": name, **spec}, **rec,
           "strategy": {**opts, "compressions": list(strategy.compressions)},
           "provenance": provenance(config)}
    write_json(job.output["json"], rec)
    remove_tree(workdir)
    return rec


def method_files(job) -> list[dict]:
    """One method of the stress-free study on networks of ``size`` particles
    (:func:`springflow.search.method_rows`), within ``study['cpu_budget_s']``."""
    from ..search import method_rows

    method, n = job.wildcards["method"], int(job.wildcards["size"])
    study, relaxation, workdir, lammps = (job.params["study"], job.params["relaxation"],
                                          job.workdir, job.lammps)
    remove_tree(workdir)
    rows = method_rows(method, n, list(study["seeds"]), study["methods"][method],
                       relax_strategy(relaxation)[0], float(study["cpu_budget_s"]), workdir,
                       executable=lammps.get("executable"),
                       timeouts=costs.timeouts(lammps))
    write_json(job.output["json"], {"method": method, "V": n, "rows": rows,
                                    "options": study["methods"][method],
                                    "cpu_budget_s": float(study["cpu_budget_s"]),
                                    "provenance": provenance(job.config)})
    remove_tree(workdir)
    return rows


def relax_path_files(job) -> dict:
    """One relaxation path of a network (the paper's steepest descent beside cg): relaxed
    from the built network with the path's minimizer alone (no polish, no multi-start) to
    its dl_c, and what it reached: max strain, out-of-plane deviation, soft Hessian modes."""
    import warnings

    from ..analysis.modes import hessian, normal_modes, soft_mode_counts
    from ..analysis.shape import out_of_plane
    from ..mesh.topology import coordination
    from ..products import relax_path
    from ..relax import RelaxationWarning, RelaxStrategy, relax

    name, config, workdir, lammps = (job.wildcards["network"], job.config, job.workdir,
                                     job.lammps)
    path, thresholds = relax_path(config, job.params["path"]), job.params["thresholds"]
    mesh = load_built(job.input["mesh"], job.input["topology"], config)
    strategy = RelaxStrategy(dl_c=float(path["dl_c"]), minimizer=path["minimizer"],
                             polish=None, starts=0,
                             maxiter=int(path.get("maxiter", DEFAULTS["relaxation"]["maxiter"])))
    remove_tree(workdir)
    t0 = time.perf_counter()
    criterion = path.get("stop", "spring_deformation")
    if criterion == "net_force":  # the minimizer alone, stopping on the net force
        from ..minimize import minimize

        m = minimize(mesh.positions, mesh.bonds, dl_c=strategy.dl_c, style=strategy.minimizer,
                     maxiter=strategy.maxiter, workdir=workdir, tag="path",
                     executable=lammps.get("executable"), criterion=criterion,
                     **costs.timeouts(lammps))
        reached, iterations, stop, version = m.max_force < strategy.dl_c, m.iterations, \
            m.stop, m.lammps_version
        x, max_dl = m.positions, m.max_dl
    else:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RelaxationWarning)
            res = relax(mesh, strategy, workdir, executable=lammps.get("executable"),
                        probe=False, **costs.timeouts(lammps))
        x, max_dl, reached = res.positions, res.max_dl, res.reached
        iterations, stop, version = res.iterations, res.attempts[0]["stop"], res.lammps_version
    wall = time.perf_counter() - t0
    z = coordination(mesh.bonds, mesh.V)
    w2 = normal_modes(x, mesh.bonds, soft_threshold=min(thresholds),
                      H=hessian(x, mesh.bonds)).omega2
    oop = out_of_plane(x, np.flatnonzero(z == 5)) if networks.icosahedral(
        networks.resolve(name, config)) else None
    rec = {"network": name, "minimizer": path["minimizer"], "dl_c": float(path["dl_c"]),
           "criterion": criterion,
           "reached_dl_c": reached, "max_dl_lammps": max_dl,
           "max_strain": float(np.abs(bond_strain(x, mesh.bonds)).max()),
           "max_net_force": residual_force_max(x, mesh.bonds),
           "residual_energy": spring_energy(x, mesh.bonds),
           "iterations": iterations, "stop": stop,
           "out_of_plane_max": None if oop is None else oop.max,
           "out_of_plane_mean": None if oop is None else oop.mean,
           "soft_modes": soft_mode_counts(w2, thresholds), "wall_seconds": wall,
           "provenance": provenance(config, version)}
    write_json(job.output["json"], rec)
    remove_tree(workdir)
    return rec


def relax_files(job) -> dict:
    """Relax a built network with LAMMPS; write the relaxed data file and a JSON record.

    Raises
    ------
    RuntimeError
        If dl_c was not reached and ``relaxation['accept_unconverged']`` is false; the
        message gives the value reached.
    """
    from ..relax import relax

    name, spec, config, workdir, lammps = (job.wildcards["network"], job.params["spec"],
                                           job.config, job.workdir, job.lammps)
    data_out, info_out = job.output["data"], job.output["info"]
    mesh = load_built(job.input["mesh"], job.input["topology"], config)
    strategy, opts, relaxation = relax_strategy(job.params["relaxation"])
    remove_tree(workdir)
    t0 = time.perf_counter()
    res = relax(mesh, strategy, workdir, executable=lammps.get("executable"),
                on_unreached="warn" if relaxation["accept_unconverged"] else "ignore",
                **costs.timeouts(lammps))
    wall = time.perf_counter() - t0
    if not res.reached and not relaxation["accept_unconverged"]:
        raise RuntimeError(
            f"network {name}: minimization did not reach max|l - l0| < {strategy.dl_c:.1e}; "
            f"best reached {res.max_dl:.3e} l0 after {len(res.attempts)} attempt(s). "
            "Raise relaxation.starts/maxiter, or set relaxation.accept_unconverged: true "
            "to report strained minima")
    write_data(data_out, res.positions, mesh.bonds, title=f"springflow relaxed {name}")
    strain = bond_strain(res.positions, mesh.bonds)
    data_sha = sha256(data_out)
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
        # measured here once for every NVE job of the network (which would pay scipy's
        # import for it: springflow.dynamics.start.recorded_omega_max)
        "omega_max": relaxed_omega_max(data_out),
        "omega_max_of": {"file": Path(data_out).name, "sha256": data_sha,
                         "method": OMEGA_METHOD},
        "probe": res.probe,
        "minimizer": res.minimizer,
        "iterations": res.iterations,
        "best_attempt": res.best_attempt,
        "attempts": res.attempts,
        "strategy": {**opts, "compressions": list(strategy.compressions)},
        "checksums": {Path(data_out).name: data_sha},
        "provenance": {**provenance(config, res.lammps_version),
                       "lammps_input": "lammps_inputs/in.minimize", "wall_seconds": wall,
                       "workdir": str(workdir)},
    }
    keep_config(config)
    write_json(info_out, record)
    print(f"{name}: max|l-l0| = {record['max_strain']:.3e} l0 ({record['minimizer']}, "
          f"{record['iterations']} iterations, stress_free={record['stress_free']})")
    return record
