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
    """
    x = np.asarray(positions, float)
    b = np.asarray(bonds)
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
                 H: scipy.sparse.csr_matrix | None = None) -> Modes:
    """Eigenvalues of the Hessian; soft modes counted below ``soft_threshold`` (k0/m).

    Dense ``scipy.linalg.eigvalsh`` for 3V <= ``dense_limit`` (every eigenvalue, so the
    soft modes are counted exactly); for larger networks sparse ``eigsh`` gives the
    largest eigenvalue and the soft count is not computed (-1). ``H``: the Hessian, if the
    caller has built it already.
    """
    if H is None:
        H = hessian(positions, bonds, k0, l0)
    n = H.shape[0]
    if n <= dense_limit:
        w2 = scipy.linalg.eigvalsh(H.toarray())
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


def equipartition_ratio(V: int, E: int, soft: int = 0) -> float:
    """E_K/E_P predicted by equipartition with ``soft`` quartic modes.

    3V kinetic degrees of freedom (the six rigid-body ones keep their initial share); of
    the 3V - 6 vibrational modes, ``soft`` have no harmonic stiffness: to lowest order their
    energy is quartic, and the virial theorem gives them <E_P> = k_B T / 4 instead of
    k_B T / 2. With soft = 0 and E = 3V - 6 this is the paper's V/(V - 2).
    """
    harmonic = 3 * V - 6 - soft
    return 3 * V / (harmonic + soft / 2.0)


def soft_mode_counts(omega2: np.ndarray, thresholds: list[float]) -> dict[str, int]:
    """{threshold: number of modes with omega^2 below it, beyond the six rigid ones}."""
    return {f"{t:g}": int(np.count_nonzero(omega2 < t)) - 6 for t in thresholds}


def breathing_rayleigh_omega(positions: np.ndarray, H) -> float:
    """sqrt of the Rayleigh quotient of a uniform radial (breathing) displacement: its
    frequency if it were a normal mode (tau0^-1)."""
    r = positions - positions.mean(axis=0)
    u = (r / np.linalg.norm(r, axis=1, keepdims=True)).ravel()
    return float(np.sqrt(u @ (H @ u) / (u @ u)))


def soft_modes_explaining(ratio: float, V: int, omega2: np.ndarray) -> dict:
    """How many quartic soft modes would explain a measured E_K/E_P (inverting
    :func:`equipartition_ratio` with E = 3V - 6), and the omega^2 below which the Hessian
    has that many."""
    needed = 2.0 * (3 * V - 6 - 3 * V / ratio)
    w2 = np.sort(omega2)[6:]
    k = int(np.clip(np.ceil(needed), 0, len(w2)))
    return {"soft_modes_needed": float(needed),
            "omega2_at_needed": float(w2[k - 1]) if k >= 1 else 0.0}
