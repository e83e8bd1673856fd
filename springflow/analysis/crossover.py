"""The anharmonic soft modes counted collectively: how many Hessian modes act quartic at a
disturbance Gamma, and the E_K/E_P that equipartition then predicts.

Model: the N_q(Gamma) vibrational modes with omega^2 < c Gamma^alpha act as exact quartic
modes (<K> = 2 <U> each, the virial theorem for U ~ x^4), the others as harmonic ones
(<K> = <U>); with the rigid-body kinetic energy a fraction f of the vibrational energy,
:func:`springflow.analysis.modes.equipartition_ratio` gives the late ratio (momentum
removed, f = 0: 2(3V - 6) / (2(3V - 6) - N_q)). Gamma is a speed (v0 = l0/tau0): one mode's
crossover from harmonic to quartic already scales as omega*^2 ~ Gamma, so alpha = 1 is the
model and a fitted alpha its check. c is fitted on some networks' cases and predicts the
others' (held out); nothing caps the mode count.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .modes import equipartition_ratio

RIGID = 6
"""The rigid-body modes (three translations, three rotations), never counted quartic."""
C_GRID = np.logspace(-3, 3, 601)
"""The c values searched (k0/m per unit Gamma): the prediction is a step function of c."""
ALPHA_GRID = np.linspace(0.1, 2.0, 77)
"""The exponents searched in the check."""
SIGMAS = 2.0
"""A held-out case fits when its measured ratio is within this many standard errors."""


def quartic_count(omega2: np.ndarray, gamma: float, c: float, alpha: float = 1.0) -> int:
    """The vibrational modes (all but the six lowest) with omega^2 < c Gamma^alpha."""
    w2 = np.sort(np.asarray(omega2, float))[RIGID:]
    return int(np.searchsorted(w2, c * gamma ** alpha))


def predict(case: dict, omega2: np.ndarray, c: float, alpha: float = 1.0) -> float:
    """The late E_K/(E_P - E_min) of ``case`` (``V``, ``gamma``, ``rigid_fraction``)."""
    n = quartic_count(omega2, case["gamma"], c, alpha)
    return equipartition_ratio(case["V"], n, case["rigid_fraction"])


def _chi2(cases, spectra, c, alpha=1.0):
    z = [(x["late_ratio"] - predict(x, spectra[x["name"]], c, alpha)) / x["late_ratio_err"]
         for x in cases]
    return float(np.sum(np.square(z)))


@dataclass
class CrossoverFit:
    """c (and the check's c, alpha) fitted on ``fit_set``, tested on ``test_set``."""

    c: float
    chi2_fit: float
    alpha_check: float
    c_at_alpha: float
    fit_set: list[str]
    test_set: list[str]
    test: list[dict] = field(default_factory=list)

    @property
    def held_out_fit(self) -> str:
        ok = sum(1 for t in self.test if abs(t["sigmas"]) <= SIGMAS)
        return f"{ok} of {len(self.test)} held-out cases within {SIGMAS:g} standard errors"

    @property
    def supported(self) -> bool:
        return bool(self.test) and all(abs(t["sigmas"]) <= SIGMAS for t in self.test)


def fit_crossover(cases: list[dict], spectra: dict[str, np.ndarray],
                  fit_networks: list[str]) -> CrossoverFit | None:
    """Fit c (alpha = 1) on the cases of ``fit_networks`` by least squares in standard
    errors over :data:`C_GRID`, and (c, alpha) as the check; predict every other case.

    ``cases``: rows with ``name``, ``V``, ``gamma``, ``rigid_fraction``, ``late_ratio``,
    ``late_ratio_err`` (> 0); ``spectra``: each network's Hessian eigenvalues (k0/m).
    None when either set is empty.
    """
    usable = [x for x in cases if x["name"] in spectra and x["late_ratio_err"]
              and x["late_ratio_err"] > 0]
    fit = [x for x in usable if x["name"] in fit_networks]
    test = [x for x in usable if x["name"] not in fit_networks]
    if not fit or not test:
        return None
    chi = np.array([_chi2(fit, spectra, c) for c in C_GRID])
    k = int(np.argmin(chi))
    c = float(C_GRID[k])
    grid = np.array([[_chi2(fit, spectra, cc, a) for cc in C_GRID[::10]] for a in ALPHA_GRID])
    i, j = np.unravel_index(int(np.argmin(grid)), grid.shape)
    rows = []
    for x in test:
        p = predict(x, spectra[x["name"]], c)
        rows.append({"name": x["name"], "gamma": x["gamma"],
                     "remove_momentum": x.get("remove_momentum"),
                     "quartic_modes": quartic_count(spectra[x["name"]], x["gamma"], c),
                     "measured": x["late_ratio"], "err": x["late_ratio_err"],
                     "predicted": p, "sigmas": (x["late_ratio"] - p) / x["late_ratio_err"]})
    return CrossoverFit(c=c, chi2_fit=float(chi[k]), alpha_check=float(ALPHA_GRID[i]),
                        c_at_alpha=float(C_GRID[::10][j]),
                        fit_set=sorted({x["name"] for x in fit}),
                        test_set=sorted({x["name"] for x in test}), test=rows)
