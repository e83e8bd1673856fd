"""The exact virial identity of a phantom spring network, measured term by term.

For springs whose energy depends on the bond lengths only (no pair interaction, no
external field), G = sum_i m r_i . v_i in the centre-of-mass frame obeys
dG/dt = 2 K' - W, W = sum_b l_b dU_b/dl_b = sum_b k0 dl_b (l0 + dl_b) (the trace of the
bond virial), K' the kinetic energy in the centre-of-mass frame. Averaged over a window
[t1, t2] of length T and written against the relaxed minimum (W = 0 there: no force; its
energy E_min = (k0/2) sum dl0_b^2):

    <K'> / <E_P - E_min> = 1 + A + B,
    A = k0 l0 <sum_b (dl_b - dl0_b)> / (k0 <sum_b (dl_b^2 - dl0_b^2)>)
      = (<W> - 2 <E_P - E_min>) / (2 <E_P - E_min>)         (mean-extension term)
    B = [G(t2) - G(t1)] / (2 T <E_P - E_min>)                (boundary term)

(k0 l0 sum dl = W - 2 E_P for any rest lengths.) A relaxed file is a minimum only to its
residual forces: W0, the virial of the relaxed positions, enters as a force term
F = W0 / (2 <E_P - E_min>), so that R = 1 + A + B + F with A measured against the relaxed
strains; F is nothing at an exact minimum and matters only where E_P - E_min is tiny. The
residual R - 1 - A - B - F is the integration error of the run and the quadrature of the
sampled averages (Simpson's rule, scipy.integrate.simpson, on the energies cadence: the
trapezoid's error on the O(Gamma) oscillation of W, divided by the O(Gamma^2) energy, reached
1e-2 at Gamma = 1e-5). Every quantity comes from the run's own files: E_K, E_P per replica
(``energies.txt``), W, sum m r.v, the centre of mass and its velocity (``virial.txt``), the
replica's mass, E_min and W0 from its record (measured by the NVE job on the relaxed data
file it read).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class VirialTerms:
    """The identity over one window, per replica and pooled over the replicas.

    Attributes
    ----------
    ratio, extension, boundary, force, residual : (R,) per replica: <K'>/<E_P - E_min>,
        A, B, F and ratio - 1 - A - B - F
    pooled : the same five for sums over the replicas (the late ratio's statistic)
    window : (t1, t2), tau0; samples : number of samples in the window
    """

    ratio: np.ndarray
    extension: np.ndarray
    boundary: np.ndarray
    force: np.ndarray
    residual: np.ndarray
    pooled: dict
    window: tuple[float, float]
    samples: int


def time_mean(t: np.ndarray, y: np.ndarray) -> np.ndarray:
    """The time average of ``y`` (T, ...) over ``t`` by Simpson's rule."""
    from scipy.integrate import simpson

    return simpson(y, x=t, axis=0) / (t[-1] - t[0])


def centre_of_mass_frame(ek: np.ndarray, rv: np.ndarray, com: np.ndarray, vcm: np.ndarray,
                         mass: float) -> tuple[np.ndarray, np.ndarray]:
    """(K', G) per sample and replica: E_K - M |v_cm|^2 / 2 and sum m r.v - M r_cm . v_cm.

    Parameters
    ----------
    ek, rv : (T, R) kinetic energy (k0 l0^2) and sum m r.v (m l0^2/tau0)
    com, vcm : (T, R, 3) centre of mass (l0) and its velocity (l0/tau0)
    mass : M, the mass of one replica (m)
    """
    k_com = 0.5 * mass * np.sum(vcm * vcm, axis=-1)
    g = rv - mass * np.sum(com * vcm, axis=-1)
    return ek - k_com, g


def virial_terms(t: np.ndarray, ek: np.ndarray, ep: np.ndarray, w: np.ndarray,
                 rv: np.ndarray, com: np.ndarray, vcm: np.ndarray, mass: float,
                 e_min: float | np.ndarray, t1: float, t2: float | None = None,
                 w_min: float | np.ndarray = 0.0) -> VirialTerms:
    """The identity's terms over [t1, t2] (``t2``: the end of the series).

    Parameters
    ----------
    t : (T,) sample times (tau0); ek, ep, w, rv : (T, R); com, vcm : (T, R, 3)
    mass : one replica's mass (m); e_min : E_min of each replica (k0 l0^2)
    w_min : W0, the virial of the relaxed positions (k0 l0^2; 0 at an exact minimum)

    Raises
    ------
    ValueError
        With fewer than three samples in the window, or a retired (NaN) replica in it.
    """
    t = np.asarray(t, float)
    sel = (t >= t1 - 1e-9) & (t <= (t[-1] if t2 is None else t2) + 1e-9)
    if sel.sum() < 3:
        raise ValueError(f"the window [{t1}, {t2}] holds {int(sel.sum())} samples; need 3")
    ts = t[sel]
    kp, g = centre_of_mass_frame(np.asarray(ek, float)[sel], np.asarray(rv, float)[sel],
                                 np.asarray(com, float)[sel], np.asarray(vcm, float)[sel],
                                 float(mass))
    above = np.asarray(ep, float)[sel] - np.broadcast_to(np.asarray(e_min, float),
                                                         kp.shape[1:])
    ws = np.asarray(w, float)[sel]
    if not (np.all(np.isfinite(kp)) and np.all(np.isfinite(above)) and
            np.all(np.isfinite(ws))):
        raise ValueError("a replica retired inside the window (NaN samples)")
    T = ts[-1] - ts[0]
    k_mean, p_mean, w_mean = (time_mean(ts, y) for y in (kp, above, ws))
    dg = g[-1] - g[0]
    w0 = np.broadcast_to(np.asarray(w_min, float), k_mean.shape)

    def terms(k, p, wm, d, w0):
        ratio = k / p
        ext = (wm - w0 - 2.0 * p) / (2.0 * p)
        bnd = d / (2.0 * T * p)
        force = w0 / (2.0 * p)
        return ratio, ext, bnd, force, ratio - 1.0 - ext - bnd - force

    per = terms(k_mean, p_mean, w_mean, dg, w0)
    pooled = dict(zip(("ratio", "extension", "boundary", "force", "residual"),
                      (float(x) for x in terms(k_mean.sum(), p_mean.sum(), w_mean.sum(),
                                               dg.sum(), w0.sum())), strict=True))
    return VirialTerms(*per, pooled=pooled, window=(float(ts[0]), float(ts[-1])),
                       samples=int(sel.sum()))
