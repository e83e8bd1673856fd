"""Numerical experiments behind the ``work_precision`` and ``stability`` products: real
LAMMPS runs of error against dt and of the stiff and extreme cases."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .analysis.modes import largest_frequency
from .analysis.shape import spring_energy
from .defaults import DEFAULTS
from .dynamics import build_ensemble
from .io import remove_tree, without_workdir
from .lammps.runner import LammpsError, LammpsTimeout
from .relax import RelaxStrategy, relax
from .simulate import EnergyConservationError, run_nve
from .stability import (
    DtRefused,
    check_dt,
    dt_for_budget,
    dt_limit,
    predicted_error,
)


def work_precision_rows(name: str, spec: dict, positions: np.ndarray, bonds: np.ndarray,
                        gammas: list[float], dts: list[float], duration: float,
                        thermo_every: float, workdir: str, executable=None,
                        timeouts: dict | None = None) -> list[dict]:
    """Max relative energy error and LAMMPS loop time for every (Gamma, dt)."""
    rows = []
    omega = largest_frequency(positions, bonds)
    e_min = spring_energy(positions, bonds)
    for g in gammas:
        ens = build_ensemble(positions, bonds, {"kind": "uniform", "gamma": g}, 1, 1)
        for dt in dts:
            steps = int(round(duration / dt))
            wd = Path(workdir) / f"gamma{g:g}_dt{dt:g}"
            remove_tree(wd)
            row = {"network": spec, "name": name, "V": len(positions), "gamma": g, "dt": dt,
                   "steps": steps, "dt_limit": dt_limit(omega)}
            try:
                check_dt(dt, omega, None)
                res = run_nve(ens, dt=dt, steps=steps, workdir=wd,
                              progress_every=max(1, int(round(thermo_every / dt))),
                              label=f"work-precision {name}", executable=executable,
                              minimum_energy=e_min, **(timeouts or {}))
                row.update(max_rel_energy_error=res.max_rel_energy_error,
                           loop_seconds=res.loop_seconds,
                           atom_steps_per_second=len(positions) * steps / res.loop_seconds,
                           outcome="ok")
            except LammpsTimeout:
                raise
            except (DtRefused, LammpsError) as exc:
                row.update(max_rel_energy_error=None, loop_seconds=None,
                           atom_steps_per_second=None, outcome="refused or blew up",
                           reason=without_workdir(exc)[:300])
            rows.append(row)
    return rows


BLEW_UP_ERROR = 1.0
"""A relative energy error above this is an integration that blew up (the energy above the
minimum more than doubled or vanished), not one over its budget."""


def classify(dt: float, dt_limit_: float, error: float | None, budget: float) -> tuple[str, str]:
    """(outcome, advice) of a run from its dt against the stability limit 2/omega_max and
    its measured relative energy error: beyond the limit velocity-Verlet is unstable, the
    error grows without bound and a smaller error budget does not help; within it the
    error scales as dt^2."""
    beyond = dt >= dt_limit_
    if beyond or (error is not None and error > BLEW_UP_ERROR):
        return "blew up", (f"dt = {dt:g} is beyond the stability limit 2/omega_max = "
                           f"{dt_limit_:.4g}: take dt below it (the error does not scale "
                           "as dt^2 there)" if beyond else
                           f"energy error {error:.3g}: unstable although dt = {dt:g} is "
                           f"below 2/omega_max = {dt_limit_:.4g}; check the start (strain, "
                           "forces) and the springs")
    if error is not None and error > budget:
        return "over budget", (f"reduce dt: below the stability limit the error scales as "
                               f"dt^2 (dt x {(budget / error) ** 0.5:.2g} meets {budget:g})")
    return "ok", ""


def _case(row: dict, fn, budget: float = 1e-4) -> dict:
    try:
        out = fn()
        row.update(out)
        row.setdefault("outcome", "ok")
        row.setdefault("detected_by", "energy error within the budget")
    except DtRefused as exc:
        row.update(outcome="refused",
                   detected_by=f"check before the run: {without_workdir(exc)}")
    except EnergyConservationError as exc:
        row.update(outcome="over budget",
                   detected_by=f"measured energy error: {without_workdir(exc)}",
                   max_rel_energy_error=exc.error)
    except LammpsTimeout:
        raise
    except LammpsError as exc:
        row.update(outcome="blew up", detected_by=f"run failure: {without_workdir(exc)}")
    if row["outcome"] == "refused":
        row["advice"] = "none needed: the check before the run refused it"
        return row
    outcome, advice = classify(row["dt"], row["dt_limit"], row.get("max_rel_energy_error"),
                               budget)
    if row["outcome"] == "blew up" and outcome != "blew up":  # LAMMPS failed below the limit
        advice = "the run failed below the stability limit: see how it was detected"
    else:
        row["outcome"] = outcome
    row["advice"] = advice
    return row


STABILITY_NETWORKS = {"base": {"kind": "regular", "p": 3, "q": 1},
                      "smallest": {"kind": "regular", "p": 1, "q": 0}}
"""The networks of the stability experiment besides the large one ((large_p, 0))."""


@dataclass
class _StabilityRuns:
    """Where and how the stability cases run: ``work`` their directory, ``budget`` the
    relative energy error allowed, ``c`` the error coefficient of velocity-Verlet."""

    work: Path
    budget: float
    c: float
    executable: object = None
    timeouts: dict = field(default_factory=dict)

    def nve(self, tag, x, bonds, dt, gamma=0.1, k0=1.0, types=None, duration=5.0,
            force=False, minimum_energy=0.0, releasable=None) -> dict:
        """One uniform-disturbance replica run for ``duration`` tau0; refused before the run
        (DtRefused) unless ``force`` when dt's predicted error exceeds the budget."""
        kb = k0 if types is None else np.asarray(k0)[types - 1]
        omega = largest_frequency(x, bonds, kb)
        if not force:
            check_dt(dt, omega, self.budget, self.c, where=tag)
        ens = build_ensemble(x, bonds, {"kind": "uniform", "gamma": gamma}, 1, 1)
        steps = max(1, int(round(duration / dt)))
        res = run_nve(ens, dt=dt, steps=steps, workdir=self.work / tag,
                      energy_tolerance=self.budget, progress_every=max(1, steps // 400),
                      label=tag, k0=k0, bond_types=types, executable=self.executable,
                      minimum_energy=minimum_energy, releasable_energy=releasable,
                      **self.timeouts)
        return {"max_rel_energy_error": res.max_rel_energy_error, "steps": steps}

    def row(self, case, network, k0, gamma, dt, omega) -> dict:
        """A case's row before its run: the dt limit and the error predicted at ``dt``."""
        return {"case": case, "network": network, "k0": k0, "gamma": gamma, "dt": dt,
                "dt_limit": dt_limit(omega), "predicted_error": predicted_error(dt, omega, self.c),
                "max_rel_energy_error": None}

    def dt_ok(self, omega: float) -> float:
        """The dt of the budget at ``omega``, to 3 significant digits."""
        return float(f"{dt_for_budget(self.budget, omega, self.c):.3g}")

    def case(self, row: dict, fn) -> dict:
        """``row`` completed by running ``fn``: its outcome, how it was detected, advice."""
        return _case(row, fn, budget=self.budget)


_NET31 = {"kind": "regular", "p": 3, "q": 1}


def stability_cases(workdir: str, meshes: dict,
                    budget: float = DEFAULTS["stability"]["energy_budget"],
                    c: float = DEFAULTS["integrator"]["error_coefficient"],
                    large_p: int = DEFAULTS["stability"]["large_p"], executable=None,
                    timeouts: dict | None = None) -> list[dict]:
    """The stiff and extreme cases of the ``stability`` product (docs/outputs.md).

    ``meshes``: the built networks {"base": (3,1), "smallest": (1,0), "large":
    (large_p, 0)} (:data:`STABILITY_NETWORKS`).
    """
    runs = _StabilityRuns(Path(workdir), budget, c, executable, dict(timeouts or {}))
    remove_tree(runs.work)
    base = meshes["base"]
    relaxed = relax(base, RelaxStrategy(dl_c=1e-10), runs.work / "relax31", executable,
                    **runs.timeouts).positions
    om1 = largest_frequency(relaxed, base.bonds)  # k0 = 1: the dt of the Gamma cases
    # every start is a relaxed regular network or a deformation of one; regular networks
    # relax stress-free, so their minimum energy is 0 (measured where relaxed)
    return (_stiff_cases(runs, relaxed, base.bonds)
            + _heterogeneous_cases(runs, relaxed, base.bonds)
            + _disturbance_cases(runs, relaxed, base.bonds, om1)
            + _network_cases(runs, meshes, relaxed, base.bonds, large_p)
            + [_loose_case(runs, base, om1)])


def _stiff_cases(runs: _StabilityRuns, relaxed, bonds) -> list[dict]:
    """(3,1) at k0 = 1, 100, 1e4: the budget's dt, 1.2x the limit (refused, then run
    anyway) and half the limit."""
    rows = []
    for k0 in (1.0, 100.0, 1e4):
        om = largest_frequency(relaxed, bonds, k0)
        for label, dt, force in (("budget dt", runs.dt_ok(om), False),
                                 ("1.2 x limit", 1.2 * dt_limit(om), False),
                                 ("1.2 x limit, run anyway", 1.2 * dt_limit(om), True),
                                 ("0.5 x limit", 0.5 * dt_limit(om), True)):
            name = "reference k0=1 (the unit)" if k0 == 1.0 else f"stiff k0={k0:g}"
            r = runs.row(f"{name}, {label}", _NET31, k0, 0.1, dt, om)
            rows.append(runs.case(r, lambda dt=dt, force=force, k0=k0, label=label: runs.nve(
                f"k{k0:g}_{label.replace(' ', '_').replace(',', '')}", relaxed, bonds,
                dt, k0=k0, force=force)))
    return rows


def _heterogeneous_cases(runs: _StabilityRuns, relaxed, bonds) -> list[dict]:
    """(3,1) with 10% of its bonds (seeded draw) 10 and 1000 times stiffer."""
    rows = []
    rng = np.random.default_rng(3)
    for ratio in (10.0, 1e3):
        types = np.where(rng.random(len(bonds)) < 0.1, 2, 1)
        kb = np.array([1.0, ratio])[types - 1]
        om = largest_frequency(relaxed, bonds, kb)
        dt_ok = runs.dt_ok(om)
        r = runs.row(f"heterogeneous k ratio {ratio:g} (10% stiff)", _NET31, [1.0, ratio],
                     0.1, dt_ok, om)
        rows.append(runs.case(r, lambda types=types, ratio=ratio, dt_ok=dt_ok: runs.nve(
            f"het{ratio:g}", relaxed, bonds, dt_ok, k0=[1.0, ratio], types=types)))
    return rows


def _disturbance_cases(runs: _StabilityRuns, relaxed, bonds, om1: float) -> list[dict]:
    """(3,1) disturbed at Gamma = 1e-6, 1 and 3, at the budget's dt (``om1``: omega_max of
    ``relaxed``, tau0^-1)."""
    dt1 = runs.dt_ok(om1)
    return [runs.case(runs.row(f"disturbance Gamma={g:g}", _NET31, 1.0, g, dt1, om1),
                      lambda g=g: runs.nve(f"gamma{g:g}", relaxed, bonds, dt1, gamma=g))
            for g in (1e-6, 1.0, 3.0)]


def _network_cases(runs: _StabilityRuns, meshes: dict, relaxed, bonds, large_p) -> list[dict]:
    """The smallest network (1,0), a large unrelaxed (large_p, 0) and (3,1) compressed to
    0.7, each at its budget's dt."""
    ico, big, squeezed = meshes["smallest"], meshes["large"], 0.7 * relaxed
    omi = largest_frequency(ico.positions, ico.bonds)
    omb = largest_frequency(big.positions, big.bonds)
    oms = largest_frequency(squeezed, bonds)
    dti, dtb, dts = runs.dt_ok(omi), runs.dt_ok(omb), runs.dt_ok(oms)
    return [
        runs.case(runs.row("smallest network (1,0)", {"kind": "regular", "p": 1, "q": 0}, 1.0,
                           0.1, dti, omi),
                  lambda: runs.nve("ico", ico.positions, ico.bonds, dti)),
        runs.case(runs.row(f"large network ({large_p},0), V={big.V}, unrelaxed (prestressed)",
                           {"kind": "regular", "p": large_p, "q": 0}, 1.0, 0.1, dtb, omb),
                  lambda: runs.nve("large", big.positions, big.bonds, dtb, duration=2.0)),
        runs.case(runs.row("strongly prestressed start (compressed to 0.7)", _NET31, 1.0, 0.1,
                           dts, oms), lambda: runs.nve("squeezed", squeezed, bonds, dts)),
    ]


def _loose_case(runs: _StabilityRuns, base, om1: float) -> dict:
    """Gamma = 1e-6 on (3,1) relaxed only to dl_c = 1e-3, at the dt of the fully relaxed
    network (``om1``, its omega_max): the unfinished relaxation would release more energy
    than the disturbance brings."""
    dt1 = runs.dt_ok(om1)
    loose = relax(base, RelaxStrategy(dl_c=1e-3, polish=None), runs.work / "loose",
                  runs.executable, on_unreached="ignore", **runs.timeouts)
    res_e = spring_energy(loose.positions, base.bonds)
    dist_e = 0.5 * base.V * 1e-12
    r = runs.row("Gamma=1e-6 on a network relaxed to dl_c=1e-3", _NET31, 1.0, 1e-6, dt1, om1)
    r.update(residual_over_disturbance=res_e / dist_e,
             releasable_over_disturbance=loose.releasable_energy / dist_e,
             residual_force_max=loose.residual_force_max)
    return runs.case(r, lambda: runs.nve("loose", loose.positions, base.bonds, dt1,
                                         gamma=1e-6, minimum_energy=res_e,
                                         releasable=loose.releasable_energy))
