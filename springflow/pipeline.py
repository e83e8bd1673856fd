"""Stage functions behind the workflow's scripts: files in, files out, physics elsewhere.

Each function reads and writes plain files (atomically) and calls the library rooms
(:mod:`springflow.mesh`, :mod:`springflow.relax`, :mod:`springflow.analysis`,
:mod:`springflow.plotting`).
"""

from __future__ import annotations

import json
import os
import shutil
import time
from pathlib import Path

import numpy as np

from .analysis.shape import (
    angle_deficits,
    bond_strain,
    out_of_plane,
    radius_of_gyration,
    spring_energy,
)
from .config import build_network, config_hash
from .io import atomic_path, write_json
from .lammps.datafile import read_data, write_data
from .mesh.base import Mesh
from .mesh.topology import coordination, topology
from .relax import RelaxStrategy, relax

STRESS_FREE_STRAIN = 1e-9
"""A network is called stress-free when max|l - l0|/l0 <= this."""

N7_BINS = [(0, 0), (1, 4), (5, 9), (10, 19), (20, np.inf)]
"""Bins of the number of seven-fold vertices in the stress-free study."""


def save_mesh(mesh: Mesh, path: str | os.PathLike) -> None:
    """Save positions, bonds and triangles to an ``.npz`` file (atomically)."""
    with atomic_path(path) as tmp, open(tmp, "wb") as fh:
        np.savez(fh, positions=mesh.positions, bonds=mesh.bonds, triangles=mesh.triangles,
                 meta=json.dumps(mesh.meta))


def load_mesh(path: str | os.PathLike) -> Mesh:
    """Load a mesh saved by :func:`save_mesh`."""
    with np.load(path) as z:
        return Mesh(z["positions"], z["bonds"], z["triangles"], json.loads(str(z["meta"])))


def build_mesh_files(name: str, spec: dict, data: str, npz: str, info: str) -> None:
    """Build network ``spec``; write its LAMMPS data file, mesh and topology JSON."""
    t0 = time.perf_counter()
    mesh = build_network(spec)
    topo = topology(mesh)
    write_data(data, mesh.positions, mesh.bonds, title=f"springflow network {name}")
    save_mesh(mesh, npz)
    write_json(info, {"network": {"name": name, **spec}, "topology": topo.as_dict(),
                      "meta": mesh.meta, "build_seconds": time.perf_counter() - t0})


def relax_files(name: str, spec: dict, npz: str, data_out: str, info_out: str,
                relaxation: dict, workdir: str, config: dict,
                executable: str | None = None) -> dict:
    """Relax a built network with LAMMPS; write the relaxed data file and a JSON record.

    Raises
    ------
    RuntimeError
        If dl_c was not reached and ``relaxation['accept_unconverged']`` is false; the
        message gives the value reached.
    """
    mesh = load_mesh(npz)
    opts = {k: v for k, v in relaxation.items() if k != "accept_unconverged"}
    if "compressions" in opts:
        opts["compressions"] = tuple(opts["compressions"])
    strategy = RelaxStrategy(**opts)
    shutil.rmtree(workdir, ignore_errors=True)
    t0 = time.perf_counter()
    res = relax(mesh, strategy, workdir, executable=executable)
    wall = time.perf_counter() - t0
    if not res.reached and not relaxation.get("accept_unconverged", False):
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
        "minimizer": res.minimizer,
        "iterations": res.iterations,
        "best_attempt": res.best_attempt,
        "attempts": res.attempts,
        "strategy": {**opts, "compressions": list(strategy.compressions)},
        "provenance": {"config_hash": config_hash(config), "lammps_version": res.lammps_version,
                       "lammps_input": "lammps_inputs/in.minimize", "wall_seconds": wall,
                       "workdir": str(workdir)},
    }
    write_json(info_out, record)
    return record


def _rel(path: str | os.PathLike) -> str:
    try:
        return str(Path(path).resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        return str(path)


def shape_record(relax_json: str, npz: str, data: str) -> dict:
    """Shape observables of one relaxed network (the ``shapes`` product's row)."""
    rec = json.loads(Path(relax_json).read_text())
    mesh = load_mesh(npz)
    x = read_data(data).positions
    z = coordination(mesh.bonds, mesh.V)
    K = angle_deficits(x, mesh.triangles)
    max_strain = float(np.abs(bond_strain(x, mesh.bonds)).max())
    row = {
        "network": {k: v for k, v in rec["network"].items() if k != "name"},
        "name": rec["network"]["name"],
        "V": mesh.V, "E": mesh.E, "F": mesh.F,
        "coordination_histogram": {str(k): int(v) for k, v in
                                   zip(*np.unique(z, return_counts=True), strict=True)},
        "max_strain": max_strain,
        "residual_energy": spring_energy(x, mesh.bonds),
        "stress_free": bool(max_strain <= STRESS_FREE_STRAIN),
        "rg_over_R": radius_of_gyration(x) / radius_of_gyration(mesh.positions),
        "total_curvature": float(K.sum()),
        "total_curvature_over_4pi": float(K.sum() / (4 * np.pi)),
        "disclination_curvature": [float(k) for k in K[z == 5]],
        "curvature_at_disclinations_fraction": float(K[z == 5].sum() / K.sum()),
        "minimizer": rec["minimizer"],
        "iterations": rec["iterations"],
        "reached_dl_c": rec["reached_dl_c"],
        "dl_c": rec["dl_c"],
        "attempts": len(rec["attempts"]),
        "minimized_data": _rel(data),
        "lammps_version": rec["provenance"]["lammps_version"],
        "config_hash": rec["provenance"]["config_hash"],
    }
    if rec["network"]["kind"] == "regular":
        oop = out_of_plane(x, np.flatnonzero(z == 5))
        row["out_of_plane_max"] = oop.max
        row["out_of_plane_mean"] = oop.mean
    else:
        row["out_of_plane_max"] = None
        row["out_of_plane_mean"] = None
    return row


def shapes_product(names: list[str], relax_jsons: list[str], npzs: list[str],
                   datas: list[str], png: str, pdf: str, out_json: str) -> None:
    """The ``shapes`` product: figure of relaxed shapes and its JSON."""
    from .plotting import save_figure
    from .plotting.shapes import plot_shapes

    rows = [shape_record(r, m, d) for r, m, d in zip(relax_jsons, npzs, datas, strict=True)]
    meshes = [load_mesh(m).with_positions(read_data(d).positions) for m, d in zip(npzs, datas,
                                                                                   strict=True)]
    fig = plot_shapes(meshes, rows)
    save_figure(fig, png, pdf)
    write_json(out_json, {
        "product": "shapes",
        "stress_free_threshold": STRESS_FREE_STRAIN,
        "networks": rows,
        "runs": [_rel(r) for r in relax_jsons],
    })


def stress_free_study_product(relax_jsons: list[str], topo_jsons: list[str], png: str,
                              pdf: str, out_json: str) -> None:
    """Fraction of amorphous networks relaxing stress-free, against V and n7."""
    from .analysis.stats import wilson_interval
    from .plotting import save_figure
    from .plotting.study import plot_stress_free_study

    rows = []
    for rj, tj in zip(relax_jsons, topo_jsons, strict=True):
        rec = json.loads(Path(rj).read_text())
        topo = json.loads(Path(tj).read_text())["topology"]
        hist = {int(k): v for k, v in topo["coordination_histogram"].items()}
        rows.append({
            "network": {k: v for k, v in rec["network"].items() if k != "name"},
            "V": rec["V"], "n5": hist.get(5, 0), "n7": hist.get(7, 0),
            "n_over7": sum(v for k, v in hist.items() if k > 7),
            "n_under5": sum(v for k, v in hist.items() if k < 5),
            "max_strain": rec["max_strain"], "residual_energy": rec["residual_energy"],
            "stress_free": rec["stress_free"], "best_attempt": rec["best_attempt"],
            "attempts": len(rec["attempts"]),
            "direct_max_strain": rec["attempts"][0]["max_dl"],
        })

    def group(key, bins):
        out = []
        for lo_edge, hi_edge in bins:
            sel = [r for r in rows if lo_edge <= r[key] <= hi_edge]
            if not sel:
                continue
            k = sum(r["stress_free"] for r in sel)
            lo, hi = wilson_interval(k, len(sel))
            out.append({key: float(np.mean([r[key] for r in sel])), f"{key}_range":
                        [lo_edge, hi_edge if np.isfinite(hi_edge) else None],
                        "networks": len(sel), "stress_free": k, "fraction": k / len(sel),
                        "ci95_low": lo, "ci95_high": hi})
        return out

    by_V = group("V", [(v, v) for v in sorted({r["V"] for r in rows})])
    by_n7 = group("n7", N7_BINS)
    fig = plot_stress_free_study(rows, by_V, by_n7)
    save_figure(fig, png, pdf)
    write_json(out_json, {"product": "stress_free_study", "stress_free_threshold":
                          STRESS_FREE_STRAIN, "by_V": by_V, "by_n7": by_n7, "networks": rows,
                          "runs": [_rel(r) for r in relax_jsons],
                          "strategy": json.loads(Path(relax_jsons[0]).read_text())["strategy"]
                          if relax_jsons else None})


def modes_files(npz: str, data: str, out_json: str, thresholds: list[float]) -> dict:
    """Normal modes of a relaxed network: soft-mode counts, lowest and largest frequency."""
    from .analysis.modes import equipartition_ratio, hessian, normal_modes

    mesh = load_mesh(npz)
    x = read_data(data).positions
    H = hessian(x, mesh.bonds)
    m = normal_modes(x, mesh.bonds, soft_threshold=min(thresholds), H=H)
    counts = {f"{t:g}": int(np.count_nonzero(m.omega2 < t)) - 6 for t in thresholds}
    # Rayleigh quotient of a uniform radial (breathing) displacement: its frequency if it
    # were a normal mode
    r = x - x.mean(axis=0)
    u = (r / np.linalg.norm(r, axis=1, keepdims=True)).ravel()
    breathing = float(np.sqrt(u @ (H @ u) / (u @ u)))
    rec = {"V": mesh.V, "E": mesh.E, "omega_max": m.omega_max,
           "dt_limit_verlet": 2.0 / m.omega_max,
           "lowest_nonzero_omegas": m.lowest_nonzero(5),
           "breathing_rayleigh_omega": breathing,
           "soft_modes": counts,
           "predicted_ratio_soft": {t: equipartition_ratio(mesh.V, mesh.E, c)
                                    for t, c in counts.items()},
           "predicted_ratio_paper": mesh.V / (mesh.V - 2),
           "omega2_histogram": np.histogram(np.log10(np.clip(m.omega2, 1e-16, None)),
                                            bins=np.arange(-16, 1.5, 0.5))[0].tolist(),
           "omega2": m.omega2.tolist(),
           "method": "dense scipy.linalg.eigvalsh of the sparse spring Hessian"}
    write_json(out_json, rec)
    return rec


def run_scene_files(scene_name: str, scene: dict, network: str, spec: dict, case: str,
                    relaxed_data: str, relax_json: str, out_json: str, workdir: str,
                    config: dict, executable: str | None = None, nprocs: int = 1) -> dict:
    """Run one (scene, network, case) ensemble in LAMMPS and record it in ``out_json``.

    ``scene`` holds the job's settings, its ``disturbance`` the single case's spec
    (see :func:`springflow.scenes.job_params`).
    """
    from .dynamics.ensemble import build_ensemble
    from .scenes import cadence_steps
    from .simulate import run_nve

    disturbance = scene["disturbance"]
    relaxed = read_data(relaxed_data)
    relax_rec = json.loads(Path(relax_json).read_text())
    dt = float(scene["dt"])
    steps = int(round(float(scene["duration"]) / dt))
    obs = {k: cadence_steps(v, dt) for k, v in (scene.get("observables") or {}).items()}
    ens = build_ensemble(relaxed.positions, relaxed.bonds, disturbance,
                         int(scene["replicas"]), int(scene["seed"]),
                         remove_momentum=bool(scene.get("remove_momentum", False)))
    label = f"scene {scene_name}, network {network}, {case}"
    from .analysis.modes import largest_frequency
    from .config import error_coefficient
    from .stability import check_dt, dt_limit, predicted_error

    omega_max = largest_frequency(relaxed.positions, relaxed.bonds, relaxed.k0[0],
                                  relaxed.l0[0])
    c = error_coefficient(config)
    check_dt(dt, omega_max, float(scene["energy_tolerance"]), c, where=label)
    R = radius_of_gyration(relaxed.positions)
    halt = scene.get("halt_below")
    halt_rg = float(np.sqrt(halt) * R) if halt else 0.0
    shutil.rmtree(workdir, ignore_errors=True)
    thermo = scene.get("thermo_every")
    res = run_nve(ens, dt=dt, steps=steps, workdir=workdir, observables=obs,
                  velocity_log_per_decade=int(scene.get("velocity_log_per_decade", 0)),
                  halt_rg=halt_rg, progress_every=cadence_steps(thermo, dt) if thermo else None,
                  energy_tolerance=float(scene["energy_tolerance"]), label=label,
                  executable=executable, nprocs=nprocs)
    V = relaxed.positions.shape[0]
    ek0 = [0.5 * float(np.sum(ens.velocities[r * V:(r + 1) * V] ** 2))
           for r in range(ens.replicas)]
    rec = {
        "scene": scene_name, "case": case,
        "network": {"name": network, **spec}, "V": V, "E": int(len(relaxed.bonds)),
        "disturbance": disturbance, "replicas": ens.replicas, "seeds": ens.seeds,
        "remove_momentum": bool(scene.get("remove_momentum", False)),
        "dt": dt, "steps": steps, "duration": steps * dt, "steps_run": res.steps,
        "R": R, "halt_below_rg2_over_R2": halt, "halted": res.halted,
        "omega_max": omega_max, "dt_limit": dt_limit(omega_max),
        "predicted_energy_error": predicted_error(dt, omega_max, c),
        "dt_from_budget": bool(scene.get("dt_from_budget", False)),
        "observables_every_steps": obs,
        "files": {k: _rel(v) for k, v in res.files.items()},
        "data": _rel(res.data), "log": _rel(res.log),
        "max_rel_energy_error": res.max_rel_energy_error,
        "energy_tolerance": float(scene["energy_tolerance"]),
        "initial_kinetic_energy": ek0,
        "residual_energy": relax_rec["residual_energy"],
        "stress_free": relax_rec["stress_free"],
        "residual_over_disturbance": relax_rec["residual_energy"] / max(np.mean(ek0), 1e-300),
        "provenance": {"config_hash": config_hash(config),
                       "lammps_version": res.lammps_version,
                       "lammps_command": " ".join(res.command),
                       "wall_seconds": res.wall_seconds, "loop_seconds": res.loop_seconds,
                       "atom_steps_per_second": ens.positions.shape[0] * res.steps
                       / res.loop_seconds if res.loop_seconds > 0 else None,
                       "relaxation": _rel(relax_json)},
    }
    write_json(out_json, rec)
    return rec


def soft_modes_explaining(ratio: float, V: int, omega2: np.ndarray) -> dict:
    """How many quartic soft modes would explain a measured E_K/E_P, and the omega^2 below
    which the Hessian has that many (see :func:`springflow.analysis.modes.equipartition_ratio`).
    """
    needed = 2.0 * (3 * V - 6 - 3 * V / ratio)
    w2 = np.sort(omega2)[6:]
    k = int(np.clip(np.ceil(needed), 0, len(w2)))
    return {"soft_modes_needed": float(needed),
            "omega2_at_needed": float(w2[k - 1]) if k >= 1 else 0.0}


def _energies(run: dict) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    from .lammps.outputs import read_ave_time_vector

    steps, v = read_ave_time_vector(run["files"]["energies"])
    return steps * run["dt"], v[:, :, 0], v[:, :, 1]


def energy_ratio_product(series_runs: list[str], strain_runs: list[str], modes: dict,
                         late_time: float, blocks: int, png: str, pdf: str,
                         out_json: str) -> None:
    """The ``energy_ratio`` product: E_K/E_P(t), late-time ratios, the bond-strain law."""
    from .analysis.energy import late_ratio, mean_squared_strain
    from .plotting import save_figure
    from .plotting.energy import plot_energy_ratio

    cases, series = [], []
    for path in series_runs:
        run = json.loads(Path(path).read_text())
        t, ek, ep = _energies(run)
        lr = late_ratio(t, ek, ep, late_time, blocks)
        m = modes[run["network"]["name"]]
        V, E = run["V"], run["E"]
        net = {k: v for k, v in run["network"].items() if k != "name"}
        cases.append({
            "network": net, "name": run["network"]["name"], "V": V, "E": E,
            "gamma": run["disturbance"]["gamma"], "replicas": run["replicas"],
            "late_ratio": lr.mean, "late_ratio_err": lr.error, "late_window": [late_time,
                                                                               float(t[-1])],
            "predicted_ratio": V / (V - 2),
            "predicted_ratio_soft_modes": m["predicted_ratio_soft"],
            "soft_modes": m["soft_modes"],
            "deviation_sigma": (lr.mean - V / (V - 2)) / lr.error if lr.error > 0 else None,
            **soft_modes_explaining(lr.mean, V, np.asarray(m["omega2"])),
            "max_rel_energy_error": run["max_rel_energy_error"], "dt": run["dt"],
            "stress_free": run["stress_free"], "residual_energy": run["residual_energy"],
            "residual_over_disturbance": run["residual_over_disturbance"],
            "run": _rel(path),
        })
        series.append((run, t, ek, ep))
    strain = []
    for path in strain_runs:
        run = json.loads(Path(path).read_text())
        t, ek, ep = _energies(run)
        sel = t >= late_time
        msq = mean_squared_strain(ep[sel], run["E"])
        per_rep = msq.mean(axis=0)
        g = run["disturbance"]["gamma"]
        strain.append({
            "network": {k: v for k, v in run["network"].items() if k != "name"},
            "name": run["network"]["name"], "V": run["V"], "E": run["E"], "gamma": g,
            "replicas": run["replicas"],
            "mean_sq_strain": float(msq.mean()),
            "mean_sq_strain_err": float(per_rep.std(ddof=1) / np.sqrt(len(per_rep)))
            if len(per_rep) > 1 else None,
            "predicted": run["V"] / (2 * run["E"]) * g * g,
            "ratio_to_predicted": float(msq.mean()) / (run["V"] / (2 * run["E"]) * g * g),
            "residual_mean_sq_strain": 2 * run["residual_energy"] / run["E"],
            "max_rel_energy_error": run["max_rel_energy_error"], "dt": run["dt"],
            "run": _rel(path),
        })
    fig = plot_energy_ratio(series, cases, strain, late_time)
    save_figure(fig, png, pdf)
    write_json(out_json, {
        "product": "energy_ratio", "late_time": late_time, "blocks": blocks,
        "cases": cases, "strain_law": strain,
        "modes": modes,
        "notes": ("late_ratio = <E_K>/<E_P> over t >= late_time, error from block averages "
                  "(blocks per replica x replicas). predicted_ratio = V/(V-2) (paper); "
                  "predicted_ratio_soft_modes treats the Hessian's soft modes (omega^2 below "
                  "each threshold) as quartic, <E_P> = kT/4 each. mean_sq_strain = "
                  "2<E_P>/(k0 E), exact for uniform springs; it includes the relaxed "
                  "network's residual strain (residual_mean_sq_strain)."),
        "runs": [_rel(p) for p in [*series_runs, *strain_runs]],
    })
