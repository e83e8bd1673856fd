"""The registry of disturbance kinds: every fact about a kind of disturbance lives here.

A *kind* (``uniform``, ``gaussian``, ``breathing``) knows the config keys of a scene's
``disturbance`` block, how they expand into one case per value (its case labels), how one
case disturbs a replica (velocities and, for ``breathing``, a displacement), the fields a
product row carries for it, the keys two cases must share to be compared, and its label in
figures. Nothing outside this module branches on a disturbance's kind: code asks the
registry (:func:`cases`, :func:`velocities`, :func:`label`, ...), and an unknown kind is an
error everywhere.

To add a kind, add a :class:`DisturbanceKind` to :data:`KINDS` and its block to the
schema's ``disturbance`` (see docs/architecture.md).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np


def fmt(x: float) -> str:
    """A value in a case label: 12 significant digits (labels of values closer than that
    would collide and are refused by :func:`cases`)."""
    return f"{float(x):.12g}"


def _sq(x) -> float:
    """x^2, inf rather than OverflowError past the float range."""
    return float(x) * float(x)


def _no_displacement(x: np.ndarray, spec: dict) -> np.ndarray:
    return x


def _radial(x: np.ndarray, spec: dict) -> np.ndarray:
    """Every particle moved radially (from the centroid) by ``amplitude`` l0."""
    c = x.mean(axis=0)
    r = x - c
    return x + float(spec["amplitude"]) * r / np.linalg.norm(r, axis=1, keepdims=True)


def uniform(n: int, gamma: float, rng: np.random.Generator, v0: float = 1.0) -> np.ndarray:
    """The paper's disturbance v = Gamma v0 xi, components of xi iid uniform in [-1, 1].

    Parameters
    ----------
    n : number of particles
    gamma : Gamma > 0, dimensionless strength
    rng : numpy Generator
    v0 : characteristic speed l0/tau0 (1 in reduced units)

    Returns
    -------
    (n, 3) velocities. E_K(0) = n m v0^2 Gamma^2 / 2 on average.
    """
    if not (np.isfinite(gamma) and gamma > 0):
        raise ValueError(f"gamma must be a positive number, got {gamma!r}")
    if n < 1:
        raise ValueError(f"n must be >= 1, got {n}")
    return gamma * v0 * rng.uniform(-1.0, 1.0, size=(n, 3))


def gaussian_speed(n: int, mu: float, sigma: float, rng: np.random.Generator) -> np.ndarray:
    """Isotropic velocities with Gaussian speeds |v| ~ N(mu, sigma) (paper's Appendix).

    No cutoff: a negative draw reverses the direction, as a signed speed along a uniformly
    random axis. Directions are uniform on the sphere by inverse-transform sampling,
    theta = arccos(1 - 2u), phi uniform in [0, 2 pi).

    Returns
    -------
    (n, 3) velocities, v0.
    """
    if not (np.isfinite(mu) and mu > 0):
        raise ValueError(f"mu must be a positive number, got {mu!r}")
    if not (np.isfinite(sigma) and sigma >= 0):
        raise ValueError(f"sigma must be a non-negative number, got {sigma!r}")
    speed = rng.normal(mu, sigma, size=n)
    theta = np.arccos(1.0 - 2.0 * rng.uniform(0.0, 1.0, size=n))
    phi = rng.uniform(0.0, 2.0 * np.pi, size=n)
    direction = np.column_stack([np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi),
                                 np.cos(theta)])
    return speed[:, None] * direction


def _uniform_v(n: int, spec: dict, rng: np.random.Generator) -> np.ndarray:
    return uniform(n, float(spec["gamma"]), rng)


def _gaussian_v(n: int, spec: dict, rng: np.random.Generator) -> np.ndarray:
    return gaussian_speed(n, float(spec["mu"]), float(spec["sigma"]), rng)


def _zero_v(n: int, spec: dict, rng: np.random.Generator) -> np.ndarray:
    return np.zeros((n, 3))


@dataclass(frozen=True)
class DisturbanceKind:
    """One kind of disturbance.

    Attributes
    ----------
    kind : the ``kind`` value of a scene's ``disturbance`` block
    keys : the block's keys (each a list of values; the schema's block states the same)
    expand : the block -> [(case label, case spec)], one per value
    velocities : (n, case spec, Generator) -> (n, 3) initial velocities, v0
    displace : (positions, case spec) -> positions of the disturbed start, l0
    match : the case keys two runs must share to be compared (prestress comparisons)
    label : case spec -> its label in figures (mathtext)
    text : case spec (or a product row holding its ``match`` keys) -> plain-text label
    energy : case spec -> the start's energy per particle, k0 l0^2: an upper bound
        (uniform: 3 Gamma^2 / 2; breathing: 6 amplitude^2, two ends of three bonds a
        particle moved by the amplitude) or the mean (gaussian: (mu^2 + sigma^2) / 2), for
        the config's refusal of starts whose energies overflow
    """

    kind: str
    keys: tuple[str, ...]
    expand: Callable[[dict], list[tuple[str, dict]]]
    velocities: Callable[[int, dict, np.random.Generator], np.ndarray]
    match: tuple[str, ...]
    label: Callable[[dict], str]
    text: Callable[[dict], str]
    displace: Callable[[np.ndarray, dict], np.ndarray] = _no_displacement
    energy: Callable[[dict], float] = lambda s: 0.0

    def fields(self, spec: dict) -> dict:
        """The case's values a product row carries (its ``match`` keys)."""
        return {k: spec[k] for k in self.match}


KINDS: dict[str, DisturbanceKind] = {
    k.kind: k for k in (
        DisturbanceKind(
            kind="uniform", keys=("gamma",),
            expand=lambda d: [(f"gamma{fmt(g)}", {"kind": "uniform", "gamma": float(g)})
                              for g in d["gamma"]],
            velocities=_uniform_v, match=("gamma",),
            label=lambda s: rf"$\Gamma$ = {s['gamma']:g}",
            text=lambda s: f"Gamma = {s['gamma']:g}",
            energy=lambda s: 1.5 * _sq(s["gamma"])),
        DisturbanceKind(
            kind="gaussian", keys=("mu", "sigma_over_mu"),
            expand=lambda d: [(f"mu{fmt(mu)}_sigma{fmt(r * mu)}",
                               {"kind": "gaussian", "mu": float(mu), "sigma": float(r * mu)})
                              for mu in d["mu"] for r in d["sigma_over_mu"]],
            velocities=_gaussian_v, match=("mu", "sigma"),
            label=lambda s: rf"$\mu$ = {s['mu']:g}, $\sigma$ = {s['sigma']:g}",
            text=lambda s: f"mu = {s['mu']:g}, sigma = {s['sigma']:g}",
            energy=lambda s: 0.5 * (_sq(s["mu"]) + _sq(s["sigma"]))),
        DisturbanceKind(
            kind="breathing", keys=("amplitude",),
            expand=lambda d: [(f"breathe{fmt(a)}", {"kind": "breathing",
                                                    "amplitude": float(a)})
                              for a in d["amplitude"]],
            velocities=_zero_v, displace=_radial, match=("amplitude",),
            label=lambda s: f"radial amplitude {s['amplitude']:g} $l_0$",
            text=lambda s: f"radial amplitude {s['amplitude']:g} l0",
            energy=lambda s: 6.0 * _sq(s["amplitude"])),
    )
}
"""Every disturbance kind springflow runs, by ``kind``."""


def kind_of(spec: dict) -> DisturbanceKind:
    """The registered kind of a disturbance block or case spec; ValueError for any other."""
    kind = (spec or {}).get("kind")
    if kind not in KINDS:
        raise ValueError(f"disturbance kind must be {', '.join(KINDS)}, got {kind!r}")
    return KINDS[kind]


def cases(block: dict) -> list[tuple[str, dict]]:
    """[(case label, case spec)] of a scene's ``disturbance`` block."""
    return kind_of(block).expand(block)


def check_case(spec: dict, where: str = "disturbance") -> DisturbanceKind:
    """The kind of a case spec whose keys are exactly ``kind`` and the kind's case keys
    (its ``match``: ``gamma``; ``mu`` and ``sigma``; ``amplitude``), each a finite number
    >= 0; ValueError naming the argument ``where`` and the key otherwise (a typo such as
    ``gamm`` is named, with the key it should be)."""
    import difflib
    import math

    kind = kind_of(spec)
    unknown = sorted(set(spec) - {"kind", *kind.match})
    missing = [k for k in kind.match if k not in spec]
    if unknown or missing:
        hint = "".join(f"; {u!r}: did you mean {m[0]!r}?" for u in unknown
                       if (m := difflib.get_close_matches(u, missing or kind.match, 1)))
        raise ValueError(f"{where}: a {kind.kind} case takes {list(kind.match)}"
                         + (f", missing {missing}" if missing else "")
                         + (f", not {unknown}" if unknown else "") + hint)
    for k in kind.match:
        v = spec[k]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) \
                or v < 0:
            raise ValueError(f"{where}: {k} must be a finite number >= 0, got {v!r}")
    return kind


def start_energy(spec: dict) -> float:
    """The start's energy per particle of the case ``spec`` (k0 l0^2,
    :attr:`DisturbanceKind.energy`)."""
    return kind_of(spec).energy(spec)


def velocities(n: int, spec: dict, rng: np.random.Generator) -> np.ndarray:
    """Velocities of one replica of ``n`` particles for the case ``spec`` (v0)."""
    return check_case(spec).velocities(n, spec, rng)


def displace(positions: np.ndarray, spec: dict) -> np.ndarray:
    """The disturbed start's positions for the case ``spec`` (l0)."""
    return check_case(spec).displace(positions, spec)


def label(spec: dict) -> str:
    """The case's label in figures."""
    return kind_of(spec).label(spec)


def fields(spec: dict) -> dict:
    """The case's values a product row carries ({gamma} or {mu, sigma} or {amplitude})."""
    return kind_of(spec).fields(spec)


def match(kind: str) -> tuple[str, ...]:
    """The keys two cases of ``kind`` must share to be compared."""
    return kind_of({"kind": kind}).match


def describe(row: dict) -> str:
    """Plain-text label of the disturbance of a product row (a case spec, or a row that
    carries one kind's ``match`` keys, as the products' case rows do)."""
    if "kind" in row and row["kind"] in KINDS:
        return KINDS[row["kind"]].text(row)
    for k in KINDS.values():
        if all(key in row for key in k.match):
            return k.text(row)
    raise ValueError(f"no disturbance kind matches the keys {sorted(row)}")
