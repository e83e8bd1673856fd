"""The registry of network kinds: every fact about a kind of network lives here.

A *kind* (``regular``, ``amorphous``) knows its parameters, how to build itself, its size
without building, its canonical name, its label in figures, its family (how products
group it) and the cheap facts the configuration check uses. Nothing outside this module
branches on a network's kind: code asks the registry (:func:`kind_of`, :func:`label`,
:func:`family`, ...), and an unknown kind is an error everywhere.

Names
-----
Every network has one canonical name (``regular_p7_q0``, ``amorphous_n1000_s1``); a
configuration may give it other names (aliases under ``networks:``). Every alias and
every spelling of a canonical name (``regular_p07_q0``) resolves to the same canonical
name, so one network is built and relaxed once. (p, q) and (q, p) are mirror images:
different networks with different names.

To add a kind, add a :class:`NetworkKind` to :data:`KINDS` (see docs/architecture.md).
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from dataclasses import dataclass

from .mesh.base import Mesh


class NetworkError(ValueError):
    """A network name or spec that does not name a buildable network."""


def _build_regular(spec: dict) -> Mesh:
    from .mesh.regular import regular

    return regular(spec["p"], spec["q"])


def _build_flat(spec: dict) -> Mesh:
    from .mesh.regular import regular

    return regular(spec["p"], spec["q"], flat=True)


def _build_blended(spec: dict) -> Mesh:
    from .mesh.regular import regular

    return regular(spec["p"], spec["q"], blend=spec["b"] / 100.0)


def _build_amorphous(spec: dict) -> Mesh:
    from .mesh.amorphous import amorphous

    return amorphous(spec["n"], spec["seed"])


def _build_searched(spec: dict) -> Mesh:
    raise NetworkError(
        f"a {spec['kind']} network is the result of a seed search (it relaxes LAMMPS "
        "minimizations): the workflow's stress_free_search job runs it, or call "
        "springflow.search.find_stress_free and build amorphous(n, seed) with its seed")


@dataclass(frozen=True)
class NetworkKind:
    """One kind of network.

    Attributes
    ----------
    kind : the ``kind`` value of a spec
    params : {parameter: minimum}, every parameter an integer (ASCII digits in names)
    prefixes : the letter before each parameter in the canonical name
    build : spec -> Mesh
    size : spec -> number of particles V, without building
    label : spec -> human label for figures, e.g. "(7,0)"
    family : how products group networks of this kind ("regular", "amorphous")
    max_coordination : largest coordination of any vertex, if the kind fixes it (used for
        a cheap upper bound on omega_max); None if only a build tells
    icosahedral : whether its twelve five-fold vertices span an icosahedron whose faces are
        the reference triangles of the out-of-plane deviation (Caspar--Klug networks)
    searched : whether the network is found by a seed search (``stressfree``): built from
        the seed the search job recorded, not from the spec alone
    """

    kind: str
    params: dict[str, int]
    prefixes: tuple[str, ...]
    build: Callable[[dict], Mesh]
    size: Callable[[dict], int]
    label: Callable[[dict], str]
    family: str
    max_coordination: int | None = None
    icosahedral: bool = False
    searched: bool = False

    @property
    def pattern(self) -> re.Pattern:
        parts = "_".join(f"{p}([0-9]+)" for p in self.prefixes)
        return re.compile(rf"{self.kind}_{parts}")

    def canonical(self, spec: dict) -> str:
        return self.kind + "".join(f"_{p}{spec[k]}" for p, k in zip(self.prefixes, self.params,
                                                                       strict=True))


KINDS: dict[str, NetworkKind] = {
    k.kind: k for k in (
        NetworkKind(
            kind="regular", params={"p": 1, "q": 0}, prefixes=("p", "q"),
            build=_build_regular,
            size=lambda s: 10 * (s["p"] ** 2 + s["p"] * s["q"] + s["q"] ** 2) + 2,
            label=lambda s: f"({s['p']},{s['q']})", family="regular", max_coordination=6,
            icosahedral=True),
        NetworkKind(
            kind="flatfaced", params={"p": 1, "q": 0}, prefixes=("p", "q"),
            build=_build_flat,
            size=lambda s: 10 * (s["p"] ** 2 + s["p"] * s["q"] + s["q"] ** 2) + 2,
            label=lambda s: f"({s['p']},{s['q']}) flat-faced", family="regular",
            max_coordination=6, icosahedral=True),
        NetworkKind(
            kind="blended", params={"p": 1, "q": 0, "b": 0}, prefixes=("p", "q", "b"),
            build=_build_blended,
            size=lambda s: 10 * (s["p"] ** 2 + s["p"] * s["q"] + s["q"] ** 2) + 2,
            label=lambda s: f"({s['p']},{s['q']}) blended {s['b']}%",
            family="regular", max_coordination=6, icosahedral=True),
        NetworkKind(
            kind="amorphous", params={"n": 4, "seed": 0}, prefixes=("n", "s"),
            build=_build_amorphous, size=lambda s: s["n"],
            label=lambda s: f"amorphous, V = {s['n']}", family="amorphous"),
        NetworkKind(
            kind="stressfree", params={"n": 4}, prefixes=("n",),
            build=_build_searched, size=lambda s: s["n"],
            label=lambda s: f"amorphous, V = {s['n']} (stress-free search)",
            family="amorphous", searched=True),
    )
}
"""Every network kind springflow builds, by ``kind``."""

FAMILIES = tuple(dict.fromkeys(k.family for k in KINDS.values()))


def kind_of(spec: dict) -> NetworkKind:
    """The registered kind of a spec; NetworkError for any other."""
    kind = spec.get("kind") if isinstance(spec, dict) else None
    if kind not in KINDS:
        raise NetworkError(f"network kind must be one of {sorted(KINDS)}, got {kind!r}")
    return KINDS[kind]


def normalize(spec: dict, where: str = "network") -> dict:
    """The spec with exactly its kind's parameters, as ints, each checked against its
    minimum. Raises NetworkError naming ``where``, the key and the value."""
    k = kind_of(spec)
    extra = set(spec) - set(k.params) - {"kind"}
    if extra:
        raise NetworkError(f"{where}: a {k.kind} network takes {sorted(k.params)}, "
                           f"not {sorted(extra)}")
    out = {"kind": k.kind}
    for name, minimum in k.params.items():
        if name not in spec:
            raise NetworkError(f"{where}: {k.kind} network needs {name!r}")
        v = spec[name]
        if isinstance(v, bool) or not isinstance(v, int) or v < minimum:
            raise NetworkError(f"{where}.{name} = {v!r}: must be an integer >= {minimum}")
        out[name] = int(v)
    return out


def canonical_name(spec: dict) -> str:
    """Canonical name of a spec: ``regular_p7_q0``, ``amorphous_n100_s1``."""
    s = normalize(spec)
    return kind_of(s).canonical(s)


def parse_canonical(name: str) -> dict | None:
    """The spec a canonical-form name spells (``regular_p07_q0`` too), or None."""
    if not isinstance(name, str):
        return None
    for k in KINDS.values():
        if m := k.pattern.fullmatch(name):
            return {"kind": k.kind, **{p: int(g) for p, g in zip(k.params, m.groups(),
                                                                  strict=True)}}
    return None


def resolve(name: str, config: dict) -> dict:
    """Normalized spec of network ``name``: a config alias or a canonical-form name.

    Raises
    ------
    NetworkError
        Unknown name, or a spec outside its kind's rules (the key and value named).
    """
    nets = config.get("networks") or {}
    if name in nets:
        return normalize(dict(nets[name]), where=f"networks.{name}")
    spec = parse_canonical(name)
    if spec is None:
        examples = " or ".join(f"{k.canonical({p: m for p, m in k.params.items()})}"
                               for k in KINDS.values())
        raise NetworkError(f"unknown network {name!r}: not in config 'networks' and not a "
                           f"canonical name like {examples}")
    return normalize(spec, where=name)


def canonical(name: str, config: dict) -> str:
    """The canonical name of network ``name`` (an alias or a canonical-form name)."""
    return canonical_name(resolve(name, config))


def canonical_list(names, config: dict) -> list[str]:
    """Canonical names of ``names``, in order, each network once."""
    return list(dict.fromkeys(canonical(n, config) for n in names))


def aliases(config: dict) -> dict[str, str]:
    """{alias: canonical name} of the config's named networks."""
    return {a: canonical_name(normalize(dict(s), where=f"networks.{a}"))
            for a, s in (config.get("networks") or {}).items()}


def build(spec: dict) -> Mesh:
    """Build the mesh of a spec."""
    s = normalize(spec)
    return kind_of(s).build(s)


def size(spec: dict) -> int:
    """Number of particles V of a spec, without building it."""
    s = normalize(spec)
    return int(kind_of(s).size(s))


def label(spec: dict) -> str:
    """Human label of a network for figures: "(7,0)", "amorphous, V = 1002"."""
    s = normalize({k: v for k, v in spec.items() if k != "name"})
    return kind_of(s).label(s)


def family(spec: dict) -> str:
    """The family a network belongs to ("regular" or "amorphous")."""
    return kind_of(spec).family


def icosahedral(spec: dict) -> bool:
    """Whether the network has icosahedral reference triangles (see :class:`NetworkKind`)."""
    return kind_of(spec).icosahedral


def searched(spec: dict) -> bool:
    """Whether the network comes from a seed search (see :class:`NetworkKind`)."""
    return kind_of(spec).searched


def max_coordination(spec: dict) -> int | None:
    return kind_of(spec).max_coordination


def omega_max_bounds(spec: dict, k0: float = 1.0, max_strain: float = 0.01
                     ) -> tuple[float, float | None]:
    """Cheap bounds (lower, upper) on omega_max of a relaxed network of springs k0, unit
    masses, without building it (tau0^-1; upper is None where the kind does not fix the
    coordination).

    lower: the Rayleigh quotient of one bond stretched antisymmetrically, u = (n, -n)/sqrt 2
    on its two ends, is 2 k0 plus the non-negative terms of the neighbouring bonds at rest
    length; tension terms of strained neighbours (at most 20 of them, each |t| <=
    ``max_strain``) can lower it by at most 20 ``max_strain`` of it.
    upper: block Gershgorin, omega^2 <= 2 k0 z_max (1 + ``max_strain``).
    The NVE job still checks dt exactly on the relaxed network it runs.
    """
    lower = math.sqrt(2.0 * k0 * max(0.0, 1.0 - 20.0 * max_strain))
    z = max_coordination(spec)
    upper = None if z is None else math.sqrt(2.0 * k0 * z * (1.0 + max_strain))
    return lower, upper
