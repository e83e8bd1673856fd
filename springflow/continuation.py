"""Rest-length continuation of an amorphous network towards a stress-free state.

A spherical Delaunay network is stress-free by construction with rest lengths equal to its
own edge lengths L_b. Along l_b(t) = (1 - t) L_b + t l0 (t from 0 to 1: every rest length
to l0), Newton's method tracks a zero-energy state x(t) with |x_i - x_j| = l_b(t) for
every bond: an Euler predictor along the path's tangent (J dx/dt = dl/dt, minimum norm),
then Newton corrections (J dx = -(|d| - l), minimum norm), the step halved when they do
not converge. J is the rigidity matrix (E x 3V, a row per bond: the unit bond vector at
i, its negative at j). A closed triangulated sphere has E = 3V - 6: J is square up to the
six rigid motions, and its smallest singular value sigma_min measures how far the
framework is from a state of self-stress. Where sigma_min reaches zero the branch can end
in a fold (sigma_min^2 falls linearly in t towards t_f: the tangent turns back) or meet
another branch; :func:`fold_fit` tells them apart from the recorded sigma_min(t).

Dense linear algebra up to ``DENSE_MAX_BONDS`` bonds; above, sparse LU of J J^T for the
minimum-norm steps and shift-invert Lanczos on J J^T for the singular values.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

DENSE_MAX_BONDS = 300
"""Above this many bonds the steps come from a sparse LU of J J^T and the smallest singular
values from scipy's eigsh; up to it, from dense least squares and SVD."""


@dataclass
class ContinuationResult:
    """Where a rest-length continuation got.

    Attributes
    ----------
    reached : t = 1 was reached (every spring at rest length l0 to ``tol``)
    t_end : the last t with a converged state
    positions : (V, 3) that state, l0
    max_strain : max |l - l0| / l0 of that state against uniform l0 (the stress-free test)
    sigma : smallest singular values of J at ``t_end`` (ascending)
    history : (t, sigma_min) along the path
    steps : accepted steps; cpu_seconds : the CPU time spent
    stop : why it stopped ("reached", "step below min_step", "budget", "singular rigidity
        matrix")
    self_stress_overlap : |w . dl| / |dl| at the end, w the unit left singular vector of
        sigma_min (the nearest self-stress) and dl the last leg's rest-length change: away
        from zero at a fold (a limit point: the self-stress is transverse to the path),
        zero at a symmetric bifurcation; 1/sqrt(E) is the size of a random overlap
    """

    reached: bool
    t_end: float
    positions: np.ndarray
    max_strain: float
    sigma: list[float]
    history: list[tuple[float, float]] = field(default_factory=list)
    steps: int = 0
    cpu_seconds: float = 0.0
    stop: str = ""
    self_stress_overlap: float | None = None


def rigidity_matrix(x: np.ndarray, bonds: np.ndarray):
    """The rigidity matrix J (E x 3V, scipy CSR): row b holds the unit vector of bond b at
    particle i's three columns and its negative at particle j's."""
    from scipy.sparse import csr_matrix

    d = x[bonds[:, 1]] - x[bonds[:, 0]]
    u = d / np.linalg.norm(d, axis=1, keepdims=True)
    E, V = len(bonds), len(x)
    rows = np.repeat(np.arange(E), 6)
    cols = np.concatenate([3 * bonds[:, [0]] + np.arange(3), 3 * bonds[:, [1]]
                           + np.arange(3)], axis=1).ravel()
    vals = np.concatenate([-u, u], axis=1).ravel()
    return csr_matrix((vals, (rows, cols)), shape=(E, 3 * V))


def smallest_singular_values(J, k: int = 3, vectors: bool = False):
    """The ``k`` smallest singular values of J (E <= 3V rows: all E of them count),
    ascending; with ``vectors``, also their unit left singular vectors (E, k): the first is
    the nearest state of self-stress (bond tensions w with J^T w ~ 0)."""
    if J.shape[0] <= DENSE_MAX_BONDS:
        if not vectors:
            return np.linalg.svd(J.toarray(), compute_uv=False)[::-1][:k]
        u, s, _ = np.linalg.svd(J.toarray(), full_matrices=False)
        return s[::-1][:k], u[:, ::-1][:, :k]
    from scipy.sparse.linalg import eigsh

    A = (J @ J.T).tocsc()
    # ARPACK's start vector, fixed: without it ARPACK draws a random one and the last
    # digits of a run's values vary from run to run
    v0 = np.random.default_rng(0).standard_normal(A.shape[0])
    if not vectors:
        w = eigsh(A, k=k, sigma=-1e-9, which="LM", return_eigenvectors=False, v0=v0)
        return np.sqrt(np.clip(np.sort(w), 0.0, None))
    w, v = eigsh(A, k=k, sigma=-1e-9, which="LM", v0=v0)
    order = np.argsort(w)
    return np.sqrt(np.clip(w[order], 0.0, None)), v[:, order] / np.linalg.norm(v[:, order],
                                                                              axis=0)


def _min_norm(J, r: np.ndarray) -> np.ndarray | None:
    """The minimum-norm solution of J dx = r (rigid motions left out): dense least squares
    up to ``DENSE_MAX_BONDS`` bonds; above, dx = J^T y with (J J^T) y = r by a sparse LU
    (J has full row rank E away from a state of self-stress, so J J^T is positive
    definite), refined once. None where J J^T is singular (at a self-stress)."""
    if J.shape[0] <= DENSE_MAX_BONDS:
        return np.linalg.lstsq(J.toarray(), r, rcond=None)[0]
    from scipy.sparse.linalg import splu

    try:
        lu = splu((J @ J.T).tocsc())
    except RuntimeError:  # "Factor is exactly singular"
        return None
    dx = J.T @ lu.solve(r)
    dx = dx + J.T @ lu.solve(r - J @ dx)
    return dx if np.all(np.isfinite(dx)) else None


def _residual(x, bonds, lengths):
    d = x[bonds[:, 1]] - x[bonds[:, 0]]
    return np.linalg.norm(d, axis=1) - lengths


def _correct(y: np.ndarray, bonds: np.ndarray, target: np.ndarray, tol: float,
             newton_max: int) -> tuple[np.ndarray, bool, int]:
    """Newton's corrections of the predicted positions ``y`` (V, 3) until every edge
    length is within ``tol`` of ``target`` (E,), l0: the positions, whether they
    converged, and the corrections it took (at most ``newton_max``)."""
    ok, iters = False, 0
    for iters in range(1, newton_max + 1):  # noqa: B007 - counts the corrections
        g = _residual(y, bonds, target)
        if np.max(np.abs(g)) < tol:
            ok = True
            break
        dy = _min_norm(rigidity_matrix(y, bonds), -g)
        if dy is None:
            break
        y = y + dy.reshape(-1, 3)
        if not np.all(np.isfinite(y)):
            break
    return y, ok, iters


def continue_rest_lengths(positions: np.ndarray, bonds: np.ndarray, l0: float = 1.0,
                          step: float = 0.02, min_step: float = 1e-5, tol: float = 1e-11,
                          newton_max: int = 12, cpu_budget_s: float | None = None,
                          targets: list[np.ndarray] | None = None) -> ContinuationResult:
    """Track the zero-energy state from the network's own edge lengths (t = 0) to every
    rest length ``l0`` (t = 1), or along a path of several legs.

    Parameters
    ----------
    positions : (V, 3) the built network, l0; bonds : (E, 2)
    step : the first step in t; it doubles after an easy step, halves after a failed one
    min_step : the path ends where the step must fall below this
    tol : Newton's convergence, max |l_b - l_b(t)| in l0
    cpu_budget_s : stop when this much CPU time is spent (None: no limit)
    targets : rest lengths (E,) the path visits in turn, straight in between (None: l0
        only); t counts the legs, t_end / len(targets) is the fraction of the path done
    """
    t0 = time.process_time()
    x = np.array(positions, float)
    bonds = np.asarray(bonds)
    legs = [np.full(len(bonds), float(l0))] if targets is None else \
        [np.asarray(v, float) for v in targets]
    start = np.linalg.norm(x[bonds[:, 1]] - x[bonds[:, 0]], axis=1)
    history = [(0.0, float(smallest_singular_values(rigidity_matrix(x, bonds), 1)[0]))]
    n, stop, done = 0, "", 0.0
    for k, goal in enumerate(legs):
        dl = goal - start
        t, h = 0.0, float(step)
        while t < 1.0:
            if cpu_budget_s is not None and time.process_time() - t0 > cpu_budget_s:
                stop = "budget"
                break
            h = min(h, 1.0 - t)
            tangent = _min_norm(rigidity_matrix(x, bonds), dl)
            if tangent is None:
                stop = "singular rigidity matrix"
                break
            y, ok, iters = _correct(x + h * tangent.reshape(-1, 3), bonds,
                                    start + (t + h) * dl, tol, newton_max)
            if ok:
                x, t, n = y, t + h, n + 1
                history.append((k + t, float(smallest_singular_values(
                    rigidity_matrix(x, bonds), 1)[0])))
                if iters <= 3:
                    h *= 2.0
            else:
                h /= 2.0
                if h < min_step:
                    stop = "step below min_step"
                    break
        done = k + t
        if t < 1.0:
            break
        start = goal
    reached = done >= len(legs)
    strain = float(np.max(np.abs(np.linalg.norm(x[bonds[:, 1]] - x[bonds[:, 0]], axis=1)
                                 - l0)) / l0)
    sigma, U = smallest_singular_values(rigidity_matrix(x, bonds), 3, vectors=True)
    # at a fold (a limit point) the nearest self-stress is transverse to the path: w.dl != 0
    overlap = float(abs(U[:, 0] @ dl) / max(np.linalg.norm(dl), 1e-300))
    return ContinuationResult(reached=reached, t_end=float(done), positions=x,
                              max_strain=strain, sigma=[float(s) for s in sigma],
                              history=history, steps=n, cpu_seconds=time.process_time() - t0,
                              stop="reached" if reached else stop,
                              self_stress_overlap=overlap)


def star_targets(bonds: np.ndarray, V: int, lengths: np.ndarray, l0: float = 1.0
                 ) -> list[np.ndarray]:
    """A path that equalises one seven-fold star at a time: leg k sets the bonds of the k-th
    seven-fold vertex's star (its spokes and the ring of its neighbours) to ``l0``, keeping
    every other bond where the previous leg left it; the last leg sets every bond to l0."""
    z = np.bincount(bonds.ravel(), minlength=V)
    nbr = [set() for _ in range(V)]
    for i, j in bonds:
        nbr[i].add(j)
        nbr[j].add(i)
    cur, legs = np.array(lengths, float), []
    for v in np.flatnonzero(z == 7):
        ring = nbr[v] | {v}
        star = np.array([(i in ring and j in ring) and (i == v or j == v or
                                                         (i in nbr[v] and j in nbr[v]))
                         for i, j in bonds])
        cur = np.where(star, l0, cur)
        legs.append(cur.copy())
    legs.append(np.full(len(bonds), float(l0)))
    return legs


def fold_fit(history: list[tuple[float, float]], last: int = 6) -> dict:
    """What the end of a path looks like: a straight-line fit of sigma_min^2 against t over
    its ``last`` recorded points. At a fold sigma_min ~ sqrt(t_f - t), so sigma_min^2 is
    linear with negative slope and reaches zero at t_f; the fit's relative residual says
    how well a line describes it (``linear``: below 5%)."""
    h = np.array(history[-last:], float)
    if len(h) < 3:
        return {"t_fold": None, "slope": None, "relative_residual": None, "linear": False}
    t, s2 = h[:, 0], h[:, 1] ** 2
    a, b = np.polyfit(t, s2, 1)
    res = float(np.sqrt(np.mean((a * t + b - s2) ** 2)) / max(np.ptp(s2), 1e-300))
    return {"t_fold": float(-b / a) if a < 0 else None, "slope": float(a),
            "relative_residual": res, "linear": bool(a < 0 and res < 0.05)}
