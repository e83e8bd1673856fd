"""Numerical stability of velocity-Verlet on spring networks: limits, error model, dt choice.

Velocity-Verlet is stable for dt < 2/omega_max, omega_max the largest normal-mode
frequency (:func:`springflow.analysis.modes.largest_frequency`). Below the limit its
relative energy error is a bounded oscillation of amplitude ~ C dt^2 (no drift); the
error model used here is C = c omega_max^2 with c measured by the ``work_precision``
product (docs/methods.md).
"""

from __future__ import annotations

import numpy as np

from .defaults import DEFAULTS

DEFAULT_ERROR_COEFFICIENT = DEFAULTS["integrator"]["error_coefficient"]
"""c in max|dE|/E ~ c (omega_max dt)^2; measured: 0.46 dt^2 on (7,0) with omega_max = 2.42."""


class DtRefused(ValueError):
    """A timestep beyond the stability limit, or predicted to exceed the energy budget."""


def dt_limit(omega_max: float) -> float:
    """Velocity-Verlet stability limit 2/omega_max (tau0)."""
    if not (np.isfinite(omega_max) and omega_max > 0):
        raise ValueError(f"omega_max must be positive, got {omega_max!r}")
    return 2.0 / omega_max


def predicted_error(dt: float, omega_max: float, c: float = DEFAULT_ERROR_COEFFICIENT) -> float:
    """Predicted max relative energy error c (omega_max dt)^2."""
    return float(c * (omega_max * dt) ** 2)


def dt_for_budget(budget: float, omega_max: float, c: float = DEFAULT_ERROR_COEFFICIENT,
                  safety: float = 0.5) -> float:
    """Largest dt whose predicted error is ``safety`` x ``budget`` (and below 0.2 dt_limit)."""
    if not (np.isfinite(budget) and budget > 0):
        raise ValueError(f"energy budget must be positive, got {budget!r}")
    dt = np.sqrt(safety * budget / c) / omega_max
    return float(min(dt, 0.2 * dt_limit(omega_max)))


def scene_dt(scene: dict, omega_built: float | None, c: float = DEFAULT_ERROR_COEFFICIENT
             ) -> tuple[float, bool]:
    """The one rule for a job's timestep: (dt, chosen from the budget?).

    The scene's ``dt``; for a scene without one, the largest dt that divides the scene's
    ``duration`` into whole steps and whose predicted energy error is at most half the
    scene's ``energy_tolerance`` on the network as built (``omega_built``, from its plan
    job), so the duration is never rounded. Every dt a job runs is then checked by
    :func:`check_dt` on the relaxed network.
    """
    import math

    if "dt" in scene:
        return float(scene["dt"]), False
    if omega_built is None:
        raise ValueError("a scene without dt needs the network's plan (omega_max) file")
    budget_dt = dt_for_budget(scene["energy_tolerance"], omega_built, c)
    duration = float(scene["duration"])
    return duration / math.ceil(duration / budget_dt - 1e-9), True


def check_dt(dt: float, omega_max: float, budget: float | None,
             c: float = DEFAULT_ERROR_COEFFICIENT, where: str = "") -> None:
    """Refuse ``dt`` beyond the stability limit or predicted over ``budget``.

    Raises
    ------
    DtRefused
        Naming the limit, the predicted error and the dt that would meet the budget.
    """
    lim = dt_limit(omega_max)
    pre = f"{where}: " if where else ""
    if dt >= lim:
        hint = f"; dt = {dt_for_budget(budget, omega_max, c):.3g} meets the energy budget " \
               f"{budget:g}" if budget else ""
        raise DtRefused(f"{pre}dt = {dt:g} tau0 is beyond the velocity-Verlet stability limit "
                        f"2/omega_max = {lim:.4g} tau0 (omega_max = {omega_max:.4g}){hint}")
    if budget is not None:
        err = predicted_error(dt, omega_max, c)
        if err > budget:
            raise DtRefused(f"{pre}dt = {dt:g} tau0 has a predicted energy error {err:.2e} over "
                            f"the budget {budget:g}; dt = {dt_for_budget(budget, omega_max, c):.3g}"
                            f" meets it (stability limit {lim:.4g} tau0)")


def check_dt_bounds(dt: float, lower: float, upper: float | None, budget: float,
                    c: float = DEFAULT_ERROR_COEFFICIENT, where: str = "") -> str:
    """The configuration's check of a dt against bounds on omega_max (``lower`` <=
    omega_max <= ``upper``, :func:`springflow.networks.omega_max_bounds`), building
    nothing: "safe" (proved stable and within ``budget``) or "job" (the bounds do not
    decide; the NVE job's :func:`check_dt` does, on the relaxed network).

    Raises
    ------
    DtRefused
        When the lower bound proves dt unstable or over the budget.
    """
    if dt >= 2.0 / lower:
        raise DtRefused(f"{where}: dt = {dt:g} tau0 is beyond the velocity-Verlet stability "
                        f"limit 2/omega_max <= {2.0 / lower:.4g} tau0 of any relaxed network "
                        f"of unit springs (omega_max >= {lower:.4g}); dt = "
                        f"{dt_for_budget(budget, lower, c):.3g} or less is needed for the "
                        f"energy budget {budget:g}")
    err = predicted_error(dt, lower, c)
    if err > budget:
        raise DtRefused(f"{where}: dt = {dt:g} tau0 has a predicted energy error of at least "
                        f"{err:.2e} (omega_max >= {lower:.4g}), over the budget {budget:g}; "
                        f"dt = {dt_for_budget(budget, lower, c):.3g} or less is needed")
    if upper is not None and dt < 2.0 / upper and predicted_error(dt, upper, c) <= budget:
        return "safe"
    return "job"


class StartRefused(DtRefused):
    """A start from an unfinished relaxation: a further minimization would release more
    than the allowed fraction of the disturbance energy."""


def check_residual(releasable_energy: float, disturbance_energy: float,
                   max_fraction: float = 1e-3, where: str = "",
                   residual_force: float | None = None, stored_energy: float | None = None,
                   ) -> None:
    """Refuse a start whose relaxation was not finished.

    What a run must be protected from is residual *force*: an unfinished relaxation
    releases its ``releasable_energy`` (what a further minimization to dl_c/10 released,
    :func:`springflow.relax.relax`) into the dynamics, where it is indistinguishable from
    the disturbance. The energy *stored* in a force-free strained minimum is not
    refused: it is released only if the run leaves the minimum's basin, which the run
    records (``min_ep_above_minimum``).

    Parameters
    ----------
    releasable_energy : k0 l0^2; disturbance_energy : energy of the disturbance above the
        relaxed minimum (the smallest over replicas), k0 l0^2
    max_fraction : largest allowed releasable / disturbance
    residual_force, stored_energy : reported in the message

    Raises
    ------
    StartRefused
        Naming both energies and the fix.
    """
    if not (disturbance_energy > 0):
        return
    ratio = releasable_energy / disturbance_energy
    if ratio > max_fraction:
        pre = f"{where}: " if where else ""
        extra = "" if residual_force is None else \
            f" (largest residual force {residual_force:.2e} k0 l0"
        if stored_energy is not None:
            extra += f"; stored energy {stored_energy:.3e} k0 l0^2 is not counted"
        extra += ")" if extra else ""
        raise StartRefused(
            f"{pre}the relaxation is unfinished: a further minimization releases "
            f"{releasable_energy:.3e} k0 l0^2, {ratio:.2e} of the disturbance energy "
            f"{disturbance_energy:.3e} k0 l0^2 (allowed: {max_fraction:g}){extra}; the signal "
            "would be the relaxation, not the disturbance. Tighten relaxation.dl_c")
