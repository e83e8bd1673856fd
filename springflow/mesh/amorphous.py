"""Amorphous networks: random points relaxed on a sphere, bonded by spherical Delaunay."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .base import Mesh, bonds_from_triangles, check_int, check_l0, hull_triangles

_R6 = 2.0 ** (1.0 / 6.0)


def random_points_on_sphere(n: int, rng: np.random.Generator) -> np.ndarray:
    """``n`` points uniform on the unit sphere (normalized isotropic Gaussians)."""
    x = rng.standard_normal((n, 3))
    return x / np.linalg.norm(x, axis=1, keepdims=True)


def ideal_spacing(n: int, radius: float = 1.0) -> float:
    """Spacing a of a triangular lattice of ``n`` points covering a sphere's area.

    Each particle occupies (sqrt(3)/2) a^2, so a = sqrt(8 pi R^2 / (sqrt(3) n)). This is
    the mean neighbour distance that the Lennard-Jones minimum is set to.
    """
    return float(np.sqrt(8.0 * np.pi * radius**2 / (np.sqrt(3.0) * n)))


def _pair_energy(r: np.ndarray, rm: float, kind: str) -> tuple[np.ndarray, np.ndarray]:
    """Pair energy u(r) and du/dr in units of epsilon.

    kind="soft": u = (1 - r/rm)^2 for r < rm (bounded, for overlapping random starts);
    kind="lj": shifted-force 12-6 Lennard-Jones with its minimum at rm, cut at 2.5 sigma.
    """
    if kind == "soft":
        s = np.clip(1.0 - r / rm, 0.0, None)
        return s * s, -2.0 * s / rm
    rc = 2.5 * rm / _R6

    def lj(x):
        y = (rm / x) ** 6
        return y * y - 2.0 * y, (-12.0 * y * y + 12.0 * y) / x

    uc, duc = lj(rc)
    u, du = lj(r)
    return u - uc - (r - rc) * duc, du - duc


class _PairList:
    """Verlet pair list with a skin, rebuilt when a particle has moved more than skin/2."""

    def __init__(self, cutoff: float, skin: float):
        self.cutoff, self.skin = cutoff, skin
        self.ref: np.ndarray | None = None
        self.pairs = np.empty((0, 2), np.int64)

    def __call__(self, x: np.ndarray) -> np.ndarray:
        if self.ref is None or self.ref.shape != x.shape or (
            np.max(np.sum((x - self.ref) ** 2, axis=1)) > (0.5 * self.skin) ** 2
        ):
            self.ref = x.copy()
            from scipy.spatial import cKDTree  # lazy: NVE jobs never build
            self.pairs = cKDTree(x).query_pairs(self.cutoff + self.skin, output_type="ndarray")
        return self.pairs


def _energy_gradient(x: np.ndarray, rm: float, kind: str, plist: _PairList):
    """Pair energy (epsilon) and its Cartesian gradient dU/dx for points x."""
    pairs = plist(x)
    d = x[pairs[:, 1]] - x[pairs[:, 0]]
    r = np.linalg.norm(d, axis=1)
    cut = rm if kind == "soft" else 2.5 * rm / _R6
    inside = r < cut
    pairs, d, r = pairs[inside], d[inside], r[inside]
    u, du = _pair_energy(r, rm, kind)
    f = (du / r)[:, None] * d
    n = len(x)
    g = np.column_stack([
        np.bincount(pairs[:, 1], f[:, k], n) - np.bincount(pairs[:, 0], f[:, k], n)
        for k in range(3)
    ])
    return float(u.sum()), g


def _tangential(g: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Component of per-particle vectors g tangent to the unit sphere at x."""
    return g - np.sum(g * x, axis=1, keepdims=True) * x


def _lj_calculator(radius: float):
    """An ASE calculator of the Lennard-Jones relaxation (ASE imported here, on first use,
    so that reading a built network does not pay for it)."""
    from ase.calculators.calculator import Calculator, all_changes

    class _LJCalculator(Calculator):
        """ASE calculator: shifted-force Lennard-Jones with its minimum at r = 1 (rm units)."""

        implemented_properties = ["energy", "forces"]

        def __init__(self, radius: float):
            super().__init__()
            self.radius = radius
            self.plist = _PairList(2.5 / _R6, 0.3)

        def check_state(self, atoms, tol=1e-15):
            """Only positions change during the relaxation: compare those alone.

            ASE's default compares every property of the Atoms with ``allclose`` on each call,
            a third of the relaxation's time at n = 1000 (measured with cProfile). The test is
            the same as ASE's for positions: changed when some |x - x_cached| > ``tol``.
            """
            if self.atoms is None or self.atoms.positions.shape != atoms.positions.shape or not (
                    np.max(np.abs(self.atoms.positions - atoms.positions)) <= tol):
                return ["positions"]
            return []

        def calculate(self, atoms=None, properties=("energy",), system_changes=all_changes):
            super().calculate(atoms, properties, system_changes)
            e, g = _energy_gradient(self.atoms.positions, 1.0, "lj", self.plist)
            self.results = {"energy": e, "forces": -g}

    return _LJCalculator(radius)


class _OnSphere:
    """ASE constraint keeping every atom on the sphere of radius R about the origin."""

    def __init__(self, radius: float):
        self.radius = radius

    def adjust_positions(self, atoms, new):
        new *= self.radius / np.linalg.norm(new, axis=1, keepdims=True)

    def adjust_forces(self, atoms, forces):
        forces[:] = _tangential(forces, atoms.positions / self.radius)

    def todict(self):
        return {"name": "OnSphere", "kwargs": {"radius": self.radius}}


@dataclass(frozen=True)
class SphereRelaxation:
    """Diagnostics of the relaxation on the sphere (energies in epsilon, forces in epsilon/rm)."""

    energy: float
    max_tangential_force: float
    iterations: int
    rm: float


def relax_on_sphere(
    x0: np.ndarray, ftol: float = 1e-6, maxiter: int = 50000
) -> tuple[np.ndarray, SphereRelaxation]:
    """Relax points on the unit sphere under Lennard-Jones (minimum at the ideal spacing).

    Two stages, neither with a step size to tune:

    1. a bounded soft repulsion u = (1 - r/rm)^2 separates overlapping random points,
       minimized by L-BFGS over unconstrained y with x = y/|y| (points stay on the sphere);
    2. shifted-force 12-6 Lennard-Jones (minimum at rm, cut at 2.5 sigma) minimized by
       ASE's FIRE with a constraint that projects positions onto the sphere and forces onto
       its tangent plane. FIRE uses forces only, so it converges to tight force tolerances
       where energy-based line searches lose precision (relative energy changes < 1e-16).

    Parameters
    ----------
    x0 : (n, 3) array of unit vectors.
    ftol : float
        Required largest tangential force, in epsilon / rm.
    maxiter : int
        FIRE step budget.

    Returns
    -------
    x : (n, 3) relaxed unit vectors
    info : SphereRelaxation

    Raises
    ------
    RuntimeError
        If the largest tangential force is still above ``ftol``.
    """
    from ase import Atoms
    from ase.optimize import FIRE
    from scipy import optimize

    x0 = np.asarray(x0, float)
    n = len(x0)
    rm = ideal_spacing(n)
    plist = _PairList(rm, 0.3 * rm)

    def soft(yflat: np.ndarray) -> tuple[float, np.ndarray]:
        y = yflat.reshape(-1, 3)
        ny = np.linalg.norm(y, axis=1, keepdims=True)
        x = y / ny
        e, g = _energy_gradient(x, rm, "soft", plist)
        return e, (_tangential(g, x) / ny).ravel()

    res = optimize.minimize(soft, x0.ravel(), jac=True, method="L-BFGS-B",
                            options={"maxiter": maxiter, "gtol": 1e-10})
    x = res.x.reshape(-1, 3)
    x /= np.linalg.norm(x, axis=1, keepdims=True)

    radius = 1.0 / rm  # work in units of rm
    atoms = Atoms(positions=x * radius)
    atoms.set_constraint(_OnSphere(radius))
    atoms.calc = _lj_calculator(radius)
    opt = FIRE(atoms, logfile=None, maxstep=0.1)
    opt.run(fmax=ftol, steps=maxiter)
    fmax = float(np.max(np.linalg.norm(atoms.get_forces(), axis=1)))
    its = int(res.nit) + int(opt.nsteps)
    if not fmax <= ftol:
        raise RuntimeError(
            f"Lennard-Jones relaxation on the sphere did not converge: largest tangential "
            f"force {fmax:.3e} epsilon/rm > {ftol:.1e} after {its} iterations")
    x = atoms.positions / radius
    return x, SphereRelaxation(float(atoms.get_potential_energy()), fmax, its, rm)


def amorphous(n: int, seed: int, l0: float = 1.0, ftol: float = 1e-6) -> Mesh:
    """Amorphous spherical network of ``n`` particles, reproducible from ``seed``.

    n uniform random points on a sphere are relaxed on the sphere under Lennard-Jones
    (see :func:`relax_on_sphere`), bonded by the spherical Delaunay triangulation (the
    convex hull) and scaled so that the mean bond length is ``l0``.

    Parameters
    ----------
    n : int, >= 4
    seed : int, >= 0
    l0 : float, > 0
    ftol : float
        Convergence criterion of the relaxation, in epsilon / rm.

    Returns
    -------
    Mesh, with ``meta["sphere_relaxation"]`` holding the residual tangential force.
    """
    n = check_int("n", n, 4, " (a tetrahedron is the smallest closed network)")
    seed = check_int("seed", seed, 0)
    l0 = check_l0(l0)
    rng = np.random.default_rng(seed)
    x, info = relax_on_sphere(random_points_on_sphere(int(n), rng), ftol=ftol)
    tri = hull_triangles(x)
    bonds = bonds_from_triangles(tri)
    lengths = np.linalg.norm(x[bonds[:, 1]] - x[bonds[:, 0]], axis=1)
    pos = x * (l0 / lengths.mean())
    return Mesh(pos, bonds, tri, {
        "kind": "amorphous", "n": int(n), "seed": int(seed), "l0": l0,
        "sphere_relaxation": {"lj_energy": info.energy,
                              "max_tangential_force": info.max_tangential_force,
                              "iterations": info.iterations},
    })
