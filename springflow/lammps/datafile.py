"""LAMMPS data files for spring networks: atom_style bond, units lj, harmonic bonds."""

from __future__ import annotations

import itertools
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..io import atomic_path


@dataclass(frozen=True)
class DataFile:
    """Contents of a spring-network data file (atoms sorted by id).

    Attributes
    ----------
    positions : (N, 3) float, l0
    molecules : (N,) int, molecule id of each atom (one per network replica)
    bonds : (E, 2) int, 0-based atom indices, each row i < j
    bond_types : (E,) int, 1-based bond types
    bond_coeffs : (n_types, 2) float, LAMMPS harmonic (K, r0) per type, K = k0/2
    velocities : (N, 3) float or None, l0/tau0
    masses : (n_atom_types,) float, m
    box : (3, 2) float, box bounds
    """

    positions: np.ndarray
    molecules: np.ndarray
    bonds: np.ndarray
    bond_types: np.ndarray
    bond_coeffs: np.ndarray
    velocities: np.ndarray | None
    masses: np.ndarray
    box: np.ndarray

    @property
    def k0(self) -> np.ndarray:
        """Spring stiffness per bond type, k0 = 2 K."""
        return 2.0 * self.bond_coeffs[:, 0]

    @property
    def l0(self) -> np.ndarray:
        """Rest length per bond type."""
        return self.bond_coeffs[:, 1]


def write_data(
    path: str | os.PathLike,
    positions: np.ndarray,
    bonds: np.ndarray,
    *,
    k0: float | np.ndarray = 1.0,
    l0: float | np.ndarray = 1.0,
    bond_types: np.ndarray | None = None,
    molecules: np.ndarray | None = None,
    velocities: np.ndarray | None = None,
    mass: float = 1.0,
    title: str = "springflow spring network",
) -> Path:
    """Write a LAMMPS data file (atom_style bond) for a spring network.

    LAMMPS's harmonic bond energy is K (r - r0)^2 with no factor 1/2, so the spring
    energy k0 (l - l0)^2 / 2 is written as K = k0/2, r0 = l0. No pair coefficients are
    written: springs are the only interaction.

    Parameters
    ----------
    path : output file, written atomically (temporary name, then moved into place).
    positions : (N, 3) float, l0.
    bonds : (E, 2) int, 0-based particle indices.
    k0, l0 : float, or (n_types,) arrays indexed by ``bond_types - 1`` for spatially
        varying springs. Stiffness in k0 units, rest length in l0 units; both > 0.
    bond_types : (E,) int in 1..n_types, or None (all type 1).
    molecules : (N,) int >= 1, molecule id per particle (one per replica); default 1.
    velocities : (N, 3) float or None; written as a Velocities section, l0/tau0.
    mass : float, particle mass in m.

    Returns
    -------
    Path of the written file.
    """
    x, b = _checked_network(positions, bonds)
    k0, l0, bt = _checked_springs(k0, l0, bond_types, len(b))
    n_types = k0.size
    mol = np.ones(len(x), int) if molecules is None else np.asarray(molecules, int)
    if mol.shape != (len(x),) or mol.min() < 1:
        raise ValueError("molecules must be (N,) integers >= 1")
    v = None if velocities is None else np.asarray(velocities, float)
    if v is not None and (v.shape != x.shape or not np.all(np.isfinite(v))):
        raise ValueError(f"velocities must be finite with shape {x.shape}")
    if not (np.isfinite(mass) and mass > 0):
        raise ValueError(f"mass must be positive, got {mass}")

    lo, hi = x.min(axis=0), x.max(axis=0)
    pad = 0.5 * max(float(np.max(hi - lo)), 1.0)
    lines = [f"# {title}", "", f"{len(x)} atoms", f"{len(b)} bonds", "1 atom types",
             f"{n_types} bond types", ""]
    for k, ax in enumerate("xyz"):
        lines.append(f"{lo[k] - pad:.16e} {hi[k] + pad:.16e} {ax}lo {ax}hi")
    lines += ["", "Masses", "", f"1 {mass:.16e}", "", "Bond Coeffs # harmonic", ""]
    lines += [f"{t + 1} {k0[t] / 2.0:.16e} {l0[t]:.16e}" for t in range(n_types)]
    lines += ["", "Atoms # bond", ""]
    lines += _rows("%d %d 1 %.16e %.16e %.16e", mol, *x.T)
    if v is not None:
        lines += ["", "Velocities", ""]
        lines += _rows("%d %.16e %.16e %.16e", *v.T)
    lines += ["", "Bonds", ""]
    lines += _rows("%d %d %d %d", bt, *(b + 1).T)
    with atomic_path(path) as tmp:
        tmp.write_text("\n".join(lines) + "\n")
    return Path(path)


def _checked_network(positions, bonds) -> tuple[np.ndarray, np.ndarray]:
    """Positions (N, 3) and bonds (E, 2) as arrays; ValueError unless the positions are
    finite and every bond joins two distinct particles of 0..N-1."""
    x = np.asarray(positions, float)
    b = np.asarray(bonds)
    if x.ndim != 2 or x.shape[1] != 3 or len(x) == 0:
        raise ValueError(f"positions must have shape (N, 3) with N >= 1, got {x.shape}")
    if not np.all(np.isfinite(x)):
        raise ValueError("positions contain NaN or inf")
    if b.ndim != 2 or b.shape[1] != 2 or not np.issubdtype(b.dtype, np.integer):
        raise ValueError(f"bonds must be an (E, 2) integer array, got shape {b.shape}")
    if b.size and (b.min() < 0 or b.max() >= len(x)):
        raise ValueError(f"bonds index a particle outside 0..{len(x) - 1}")
    if np.any(b[:, 0] == b[:, 1]):
        raise ValueError("a bond joins a particle to itself")
    return x, b


def _checked_springs(k0, l0, bond_types, n_bonds: int):
    """k0 and l0 per bond type (a scalar broadcast to the other's types) and each bond's
    type (default 1); ValueError unless both are positive and finite and every type is
    one of them."""
    k0 = np.atleast_1d(np.asarray(k0, float))
    l0 = np.atleast_1d(np.asarray(l0, float))
    if k0.shape != l0.shape:
        if k0.size == 1:
            k0 = np.full(l0.shape, k0[0])
        elif l0.size == 1:
            l0 = np.full(k0.shape, l0[0])
        else:
            raise ValueError(f"k0 and l0 have different numbers of types: {k0.size} != {l0.size}")
    if not (np.all(np.isfinite(k0)) and np.all(k0 > 0)):
        raise ValueError(f"k0 must be positive and finite, got {k0}")
    if not (np.all(np.isfinite(l0)) and np.all(l0 > 0)):
        raise ValueError(f"l0 must be positive and finite, got {l0}")
    bt = np.ones(n_bonds, int) if bond_types is None else np.asarray(bond_types, int)
    if bt.shape != (n_bonds,) or (bt.size and (bt.min() < 1 or bt.max() > k0.size)):
        raise ValueError(f"bond_types must be (E,) integers in 1..{k0.size}")
    return k0, l0, bt


def _rows(fmt: str, *columns: np.ndarray) -> list[str]:
    """The section's rows as one text (none for no rows): row i (from 1) is ``fmt`` over
    i and the columns' i-th values. One %-formatting of Python ints and floats (tolist)
    gives the same text as an f-string per row, in about two thirds of its time."""
    cols = [c.tolist() for c in columns]
    n = len(cols[0])
    if n == 0:
        return []
    values = tuple(itertools.chain.from_iterable(zip(range(1, n + 1), *cols, strict=True)))
    return [((fmt + "\n") * n % values)[:-1]]


_HEADER_KEYS = {"atoms", "bonds", "atom types", "bond types"}
_SECTIONS = {"Masses", "Bond Coeffs", "Atoms", "Velocities", "Bonds", "Pair Coeffs",
             "PairIJ Coeffs", "Angles", "Angle Coeffs", "Dihedrals", "Impropers"}


def read_data(path: str | os.PathLike) -> DataFile:
    """Read a spring-network data file written by :func:`write_data` or LAMMPS write_data.

    Raises
    ------
    ValueError
        If the file is truncated or corrupt: a section holds fewer or more rows than
        the header announces, a row does not parse, a bond names an unknown atom, joins
        an atom to itself, repeats another bond, or has an undeclared type.
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"data file not found: {path}")
    lines = path.read_text().splitlines()
    header, box, read = _parse_header(path, lines[1:])
    sections = _sections(path, lines, 1 + read)
    _check_counts(path, header, sections)
    n = header["atoms"]
    atoms, vel, br, coeffs, masses = _parse_rows(path, sections, n)
    if len(br) and (br[:, 2:].min() < 1 or br[:, 2:].max() > n):
        raise ValueError(f"{path}: a bond names an atom outside 1..{n}")
    bonds = np.sort(br[:, 2:] - 1, axis=1)
    _check_bonds(path, bonds, br[:, 1], header["bond types"])
    if not np.all(np.isfinite(atoms[:, 3:6])):
        raise ValueError(f"{path}: non-finite coordinates")
    return DataFile(
        positions=atoms[:, 3:6],
        molecules=atoms[:, 1].astype(int),
        bonds=bonds,
        bond_types=br[:, 1].astype(int),
        bond_coeffs=coeffs.reshape(-1, 2),
        velocities=vel,
        masses=masses,
        box=box,
    )


def _sections(path: Path, lines: list[str], i: int) -> dict[str, list[list[str]]]:
    """{section name: its rows split into tokens} from line ``i`` on; ValueError on a line
    that is neither a section name nor blank."""
    sections: dict[str, list[list[str]]] = {}
    while i < len(lines):
        name = lines[i].split("#")[0].strip()
        if name not in _SECTIONS:
            if name:
                raise ValueError(f"{path}:{i + 1}: unexpected line {lines[i]!r}")
            i += 1
            continue
        rows: list[list[str]] = []
        i += 1
        while i < len(lines) and not lines[i].strip():
            i += 1
        while i < len(lines) and lines[i].strip():
            rows.append(lines[i].split("#")[0].split())
            i += 1
        sections[name] = rows
    return sections


def _check_counts(path: Path, header: dict, sections: dict) -> None:
    """ValueError unless each section holds the rows its header count announces (Bond
    Coeffs may be absent: set in the input script instead)."""
    expect = {"Masses": header["atom types"], "Atoms": header["atoms"],
              "Bonds": header["bonds"],
              "Bond Coeffs": header["bond types"]}
    for name, count in expect.items():
        got = len(sections.get(name, []))
        if name == "Bond Coeffs" and got == 0:
            continue  # coefficients may be set in the input script instead
        if got != count:
            raise ValueError(f"{path}: section '{name}' has {got} rows, header announces "
                             f"{count} (truncated or corrupt file)")


def _parse_rows(path: Path, sections: dict, n: int):
    """The Atoms rows sorted by id (checked to be 1..n), Velocities in the same order (or
    None), the Bonds rows, Bond Coeffs and Masses, as arrays; ValueError on a row that
    does not parse."""
    try:
        atoms = np.array([[float(t) for t in r[:6]] for r in sections["Atoms"]])
        order = np.argsort(atoms[:, 0])
        atoms = atoms[order]
        ids = atoms[:, 0].astype(int)
        if not np.array_equal(ids, np.arange(1, n + 1)):
            raise ValueError("atom ids are not 1..N")
        vel = None
        if "Velocities" in sections:
            vr = np.array([[float(t) for t in r[:4]] for r in sections["Velocities"]])
            if len(vr) != n:
                raise ValueError(f"Velocities has {len(vr)} rows, expected {n}")
            vel = vr[np.argsort(vr[:, 0])][:, 1:4]
        br = np.array([[int(t) for t in r[:4]] for r in sections["Bonds"]], dtype=np.int64)
        br = br.reshape(-1, 4)
        coeffs = np.array([[float(t) for t in r[1:3]] for r in sections.get("Bond Coeffs", [])])
        masses = np.array([float(r[1]) for r in sections["Masses"]])
    except (ValueError, IndexError) as exc:
        raise ValueError(f"{path}: corrupt data file ({exc})") from exc
    return atoms, vel, br, coeffs, masses


def data_header(path: str | os.PathLike) -> dict[str, int]:
    """The counts a data file's header declares (``atoms``, ``bonds``, ``atom types``,
    ``bond types``), read up to its first section only.

    Raises
    ------
    ValueError
        If a count is missing (corrupt or not a data file).
    """
    with open(path) as fh:
        return _parse_header(Path(path), itertools.islice(fh, 1, None))[0]


def _parse_header(path: Path, lines) -> tuple[dict[str, int], np.ndarray, int]:
    """(counts, box (3, 2), lines read) of a data file's header, from its second line up
    to its first section's name (not read)."""
    header: dict[str, int] = {}
    box = np.zeros((3, 2))
    read = 0
    for line in lines:
        s = line.split("#")[0].strip()
        if s in _SECTIONS:
            break
        read += 1
        toks = s.split()
        if len(toks) >= 2:
            key = " ".join(t for t in toks if not _isnum(t))
            if key in _HEADER_KEYS:
                header[key] = int(toks[0])
            for k, ax in enumerate("xyz"):
                if key == f"{ax}lo {ax}hi":
                    box[k] = [float(toks[0]), float(toks[1])]
    for key in ("atoms", "bonds", "atom types", "bond types"):
        if key not in header:
            raise ValueError(f"{path}: header has no '{key}' line (corrupt or not a data file)")
    return header, box, read


def _check_bonds(path: Path, bonds: np.ndarray, types: np.ndarray, ntypes: int) -> None:
    """A spring network's bonds: no bond of a particle with itself, no pair bonded twice
    (LAMMPS would add both springs: that spring's stiffness doubled), every bond of a type
    the header declares."""
    if len(bonds) and np.any(bonds[:, 0] == bonds[:, 1]):
        k = int(np.flatnonzero(bonds[:, 0] == bonds[:, 1])[0])
        raise ValueError(f"{path}: bond {k + 1} joins atom {bonds[k, 0] + 1} to itself "
                         "(corrupt data file)")
    if len(bonds):
        pairs, first, counts = np.unique(bonds, axis=0, return_index=True, return_counts=True)
        if counts.max() > 1:
            a, b = pairs[np.argmax(counts)] + 1
            raise ValueError(f"{path}: atoms {a} and {b} are bonded {counts.max()} times (a "
                             "duplicated bond line doubles that spring; corrupt data file)")
    if len(types) and (types.min() < 1 or types.max() > ntypes):
        bad = int(types[(types < 1) | (types > ntypes)][0])
        raise ValueError(f"{path}: a bond of type {bad}, but the header declares {ntypes} "
                         "bond types (corrupt data file)")


def _isnum(t: str) -> bool:
    try:
        float(t)
        return True
    except ValueError:
        return False
