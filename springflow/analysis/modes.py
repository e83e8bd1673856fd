"""Normal modes of a spring network: Hessian, frequencies, soft modes, stability limit."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg
import scipy.sparse
import scipy.sparse.linalg


def hessian(positions: np.ndarray, bonds: np.ndarray, k0: float | np.ndarray = 1.0,
            l0: float | np.ndarray = 1.0) -> scipy.sparse.csr_matrix:
    """Sparse 3V x 3V Hessian of sum_b k0_b (l_b - l0_b)^2 / 2 at ``positions``.

    Per bond with unit vector n and length l the 3x3 block is
    k0 [n n^T + (1 - l0/l)(I - n n^T)]; the second term (tension) vanishes at rest length.
    Units: k0 (per unit mass: the eigenvalues are omega^2 in tau0^-2 for m = 1).

    Raises
    ------
    ValueError
        Naming the argument: positions not (V, 3) finite, bonds empty or out of range,
        k0 or l0 not positive (:func:`springflow.mesh.base.check_springs`).
    """
    from ..mesh.base import check_springs

    x, b = check_springs(positions, bonds, k0, l0)
    d = x[b[:, 1]] - x[b[:, 0]]
    ln = np.linalg.norm(d, axis=1)
    n = d / ln[:, None]
    k = np.broadcast_to(np.asarray(k0, float), (len(b),))
    r0 = np.broadcast_to(np.asarray(l0, float), (len(b),))
    t = 1.0 - r0 / ln
    blocks = k[:, None, None] * (np.einsum("bi,bj->bij", n, n) * (1 - t)[:, None, None]
                                 + t[:, None, None] * np.eye(3)[None])
    V = len(x)
    rows, cols, vals = [], [], []
    ii, jj = np.meshgrid(np.arange(3), np.arange(3), indexing="ij")
    for a, c, sign in ((0, 0, 1), (1, 1, 1), (0, 1, -1), (1, 0, -1)):
        rows.append((3 * b[:, a, None, None] + ii).ravel())
        cols.append((3 * b[:, c, None, None] + jj).ravel())
        vals.append((sign * blocks).ravel())
    ij = (np.concatenate(rows), np.concatenate(cols))
    H = scipy.sparse.coo_matrix((np.concatenate(vals), ij), shape=(3 * V, 3 * V))
    return H.tocsr()


ZERO_MODE = 1e-10
"""omega^2 (k0/m) below which a vibrational mode counts as exactly zero (a mechanism:
no harmonic stiffness at all); the rigid-body eigenvalues sit at ~1e-13."""


@dataclass(frozen=True)
class Modes:
    """Normal-mode summary (m = 1).

    Attributes
    ----------
    omega2 : sorted eigenvalues omega^2 (tau0^-2); all 3V when computed densely
    rigid : number of rigid-body (zero) modes expected, 6
    soft : eigenvalues with omega^2 below ``soft_threshold``, beyond the six rigid ones
    omega_max : largest frequency, tau0^-1
    soft_threshold : the threshold used
    """

    omega2: np.ndarray
    soft: int
    omega_max: float
    soft_threshold: float
    rigid: int = 6

    def lowest_nonzero(self, count: int = 5) -> list[float]:
        """The lowest ``count`` frequencies above the soft threshold, tau0^-1."""
        w2 = self.omega2[self.omega2 > self.soft_threshold]
        return [float(np.sqrt(v)) for v in w2[:count]]


def normal_modes(positions: np.ndarray, bonds: np.ndarray, k0=1.0, l0=1.0,
                 soft_threshold: float = 1e-6, dense_limit: int = 9000,
                 H: scipy.sparse.csr_matrix | None = None,
                 omega2: np.ndarray | None = None) -> Modes:
    """Eigenvalues of the Hessian; soft modes counted below ``soft_threshold`` (k0/m).

    Dense ``scipy.linalg.eigvalsh`` for 3V <= ``dense_limit`` (every eigenvalue, so the
    soft modes are counted exactly); for larger networks sparse ``eigsh`` gives the
    largest eigenvalue and the soft count is not computed (-1). ``H``: the Hessian, and
    ``omega2``: its sorted eigenvalues, if the caller has them already.
    """
    if H is None:
        H = hessian(positions, bonds, k0, l0)
    n = H.shape[0]
    if n <= dense_limit:
        w2 = scipy.linalg.eigvalsh(H.toarray()) if omega2 is None else np.asarray(omega2)
        soft = int(np.count_nonzero(w2 < soft_threshold)) - 6
        return Modes(omega2=w2, soft=soft, omega_max=float(np.sqrt(w2[-1])),
                     soft_threshold=soft_threshold)
    top = _largest_eigenvalue(H)
    return Modes(omega2=np.array(top), soft=-1, omega_max=float(np.sqrt(top[0])),
                 soft_threshold=soft_threshold)


def largest_frequency(positions: np.ndarray, bonds: np.ndarray, k0=1.0, l0=1.0) -> float:
    """omega_max (tau0^-1) from sparse ``eigsh``; velocity-Verlet is stable for
    dt < 2 / omega_max."""
    H = hessian(positions, bonds, k0, l0)
    return float(np.sqrt(_largest_eigenvalue(H)[0]))


def _largest_eigenvalue(H) -> np.ndarray:
    """Largest eigenvalue of a symmetric sparse matrix with ARPACK, from a fixed seeded
    start vector (ARPACK's default start is random, which changes the last digits from run
    to run; a seeded one makes omega_max, and the dt derived from it, reproducible)."""
    v0 = np.random.default_rng(0).standard_normal(H.shape[0])
    return scipy.sparse.linalg.eigsh(H, k=1, which="LA", v0=v0, return_eigenvectors=False)


def rigid_fraction(V: int, protocol: str = "none") -> float:
    """Expected K_rb / (E0 - K_rb) of a uniform start: 2/(V - 2) with no momentum removed,
    1/(V - 2) with only the linear momentum removed, 0 with both (see
    :func:`springflow.analysis.energy.equipartition_prediction`)."""
    return {"none": 2.0 / (V - 2), "linear": 1.0 / (V - 2), "linear+angular": 0.0}[protocol]


def equipartition_ratio(V: int, soft: int = 0, rigid: float | None = None) -> float:
    """E_K/E_P predicted by equipartition with ``soft`` quartic vibrational modes.

    The six rigid-body modes keep their initial kinetic energy K_rb = ``rigid`` x W, W
    the vibrational energy (default: the expectation for no momentum removal,
    :func:`rigid_fraction`); the N = 3V - 6 vibrational modes share W at one temperature:
    a harmonic mode holds <K> = <U> = kT/2, a quartic one (no harmonic stiffness) <K> =
    kT/2 and <U> = kT/4 (virial theorem). With W = kT (N_h + 3 N_q / 4):

        E_K/E_P = (f D + N/2) / (N_h/2 + N_q/4),  D = N_h + 3 N_q/4,  f = K_rb/W.

    With soft = 0 this is 1 + 2 f: (V + 2)/(V - 2) with no removal, V/(V - 2) with the
    linear momentum removed, 1 with both.
    """
    f = rigid_fraction(V) if rigid is None else float(rigid)
    n = 3 * V - 6
    nh, nq = n - soft, soft
    return (f * (nh + 0.75 * nq) + n / 2) / (nh / 2 + nq / 4)


def quartic_stiffness(positions: np.ndarray, bonds: np.ndarray,
                      vectors: np.ndarray) -> np.ndarray:
    """Leading quartic coefficient c4 of the spring energy along each unit mode vector.

    Along a displacement a u, bond b stretches by a n.D + a^2 |D_perp|^2 / (2 l) + O(a^3)
    (D the difference of u at its ends, n the bond direction); for a soft mode n.D ~ 0 on
    every bond, so E(a) - E(0) = omega^2 a^2 / 2 + c4 a^4 with c4 = sum_b |D_perp|^4 / 8
    (k0 = l0 = 1).

    Parameters
    ----------
    vectors : (3V, K) unit mode vectors (columns)
    """
    x = np.asarray(positions, float)
    b = np.asarray(bonds)
    d = x[b[:, 1]] - x[b[:, 0]]
    ln = np.linalg.norm(d, axis=1)
    n = d / ln[:, None]
    U = np.asarray(vectors, float).reshape(len(x), 3, -1)
    D = U[b[:, 1]] - U[b[:, 0]]                       # (E, 3, K)
    par = np.einsum("ei,eik->ek", n, D)
    perp2 = np.einsum("eik,eik->ek", D, D) - par ** 2
    return np.sum(perp2 ** 2 / (8 * ln[:, None] ** 2), axis=0)


def crossover_gamma(omega2: np.ndarray, c4: np.ndarray, V: int) -> np.ndarray:
    """Gamma above which a soft mode acts quartic (l0/tau0).

    The quartic term equals the harmonic one at the energy E_c = omega^4 / (4 c4); a
    uniform start of speed Gamma gives every vibrational mode about V Gamma^2 / (2 (3V -
    6)), so Gamma_x = sqrt(2 (3V - 6) E_c / V). Zero modes (omega^2 <= 0) have Gamma_x = 0.
    """
    w2 = np.clip(np.asarray(omega2, float), 0.0, None)
    ec = w2 ** 2 / (4 * np.asarray(c4, float))
    return np.sqrt(2 * (3 * V - 6) * ec / V)


def soft_modes_with_crossover(positions: np.ndarray, bonds: np.ndarray, H,
                              omega2: np.ndarray, omega2_below: float,
                              max_modes: int = 300, vectors: np.ndarray | None = None) -> dict:
    """The vibrational modes with omega^2 < ``omega2_below`` (the six rigid ones excluded;
    at most ``max_modes``): omega^2, quartic coefficient c4 and crossover Gamma.

    ``omega2``: every eigenvalue of ``H`` (sorted); the vectors come from ``vectors`` (all
    eigenvectors, if the caller has them) or a dense ``eigh`` of the lowest ones only.
    """
    V = len(positions)
    k = min(int(np.count_nonzero(np.asarray(omega2) < omega2_below)), 6 + max_modes)
    if k <= 6:
        return {"omega2": [], "c4": [], "gamma_crossover": [], "below": omega2_below}
    if vectors is not None:
        vals, vecs = np.asarray(omega2)[6:k], vectors[:, 6:k]
    else:
        vals, vecs = scipy.linalg.eigh(H.toarray(), subset_by_index=[0, k - 1])
        vals, vecs = vals[6:], vecs[:, 6:]
    c4 = quartic_stiffness(positions, bonds, vecs)
    return {"omega2": vals.tolist(), "c4": c4.tolist(),
            "gamma_crossover": crossover_gamma(vals, c4, V).tolist(), "below": omega2_below}


def soft_mode_counts(omega2: np.ndarray, thresholds: list[float]) -> dict[str, int]:
    """{threshold: number of modes with omega^2 below it, beyond the six rigid ones}."""
    return {f"{t:g}": int(np.count_nonzero(omega2 < t)) - 6 for t in thresholds}


def ultrasoft_modes(omega2, windows) -> list[dict]:
    """The vibrational modes too slow for each averaging window: omega < 2 pi / window
    (less than one period in the window), beyond the six rigid-body modes (the six
    smallest omega^2). At harmonic order such a mode's deformation costs almost no energy
    over the window: omega^2 of it, k0/m units, is the energy per unit squared amplitude.

    Parameters
    ----------
    omega2 : every eigenvalue of the Hessian (3V of them), k0/m
    windows : averaging windows, tau0

    Returns
    -------
    [{"window", "omega_below", "omega2_below", "count"}] one per window
    """
    w2 = np.sort(np.asarray(omega2, float))[6:]
    out = []
    for w in windows:
        cut = 2 * np.pi / float(w)
        out.append({"window": float(w), "omega_below": cut, "omega2_below": cut * cut,
                    "count": int(np.count_nonzero(w2 < cut * cut))})
    return out


def breathing_rayleigh_omega(positions: np.ndarray, H) -> float:
    """sqrt of the Rayleigh quotient of a uniform radial (breathing) displacement: its
    frequency if it were a normal mode (tau0^-1)."""
    r = positions - positions.mean(axis=0)
    u = (r / np.linalg.norm(r, axis=1, keepdims=True)).ravel()
    return float(np.sqrt(u @ (H @ u) / (u @ u)))


def radial_overlaps(positions: np.ndarray, H, count: int = 3,
                    eig: tuple[np.ndarray, np.ndarray] | None = None) -> list[dict]:
    """The normal modes with the largest overlap |<u, e_k>|^2 with a uniform radial
    displacement u (unit norm): their omega (tau0^-1) and overlap (dense ``eigh``, or the
    caller's (eigenvalues, eigenvectors) ``eig``)."""
    r = positions - positions.mean(axis=0)
    u = (r / np.linalg.norm(r, axis=1, keepdims=True)).ravel()
    u /= np.linalg.norm(u)
    w2, vec = eig if eig is not None else scipy.linalg.eigh(H.toarray())
    ov = (vec.T @ u) ** 2
    top = np.argsort(ov)[::-1][:count]
    return [{"omega": float(np.sqrt(max(w2[k], 0.0))), "overlap": float(ov[k]),
             "index": int(k)} for k in top]


def soft_modes_explaining(ratio: float, V: int, omega2: np.ndarray,
                          rigid: float | None = None) -> dict:
    """How many quartic soft modes would explain a measured E_K/E_P (inverting
    :func:`equipartition_ratio` for ``soft``), and the omega^2 below which the Hessian
    has that many."""
    f = rigid_fraction(V) if rigid is None else float(rigid)
    n = 3 * V - 6
    # ratio (N/2 - N_q/4) = f (N - N_q/4) + N/2  ->  N_q
    needed = (ratio * n / 2 - f * n - n / 2) / (ratio / 4 - f / 4) if ratio > f else 0.0
    w2 = np.sort(omega2)[6:]
    k = int(np.clip(np.ceil(needed), 0, len(w2)))
    return {"soft_modes_needed": float(needed),
            "omega2_at_needed": float(w2[k - 1]) if k >= 1 else 0.0}
