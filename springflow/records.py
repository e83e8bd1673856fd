"""Reading what the stages wrote, for every product: run records and their series,
relaxed networks, normal modes, rows of the numerics experiments.

A product's ``measure`` gets these objects, never paths: a :class:`Run` gives its series
(energies, R_g, velocity and position trajectories) as arrays or MDAnalysis Universes,
read from the files on first use. A test builds the same objects from arrays
(``Run(record, series=..., universes=...)``) without any file.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np


def rel(path: str | os.PathLike) -> str:
    """``path`` relative to the working directory (as the products record it)."""
    try:
        return str(Path(path).resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        return str(path)


class Record(dict):
    """A JSON record with the path it was read from (``.path``, relative; None if made in
    memory)."""

    def __init__(self, data: dict, path: str | os.PathLike | None = None):
        super().__init__(data)
        self.path = None if path is None else rel(path)


class Run(Record):
    """The ``run.json`` of one NVE job, with its series.

    Parameters
    ----------
    data : the run record
    path : where it was read from
    series : {"energies": (t, ek, ep), "rg": (t, rg)} given directly (tests); otherwise
        each is read from the file the record names on first use
    universes : {"velocities": u, "frames": u} MDAnalysis Universes given directly
    """

    def __init__(self, data: dict, path=None, series: dict | None = None,
                 universes: dict | None = None):
        super().__init__(data, path)
        self._series = dict(series or {})
        # keyed (kind, positions_only); a Universe given directly serves both
        self._universes = {(k, p): u for k, u in (universes or {}).items()
                           for p in (False, True)}

    def _checked(self, path: str) -> str:
        """``path``, vouched for by the NVE job's manifest (a run made in memory, for
        tests, has none to check)."""
        if self.path is None:
            return path
        from .integrity import checked

        checked(path)
        return path

    def _vector(self, key: str):
        """(t, values) of a per-replica file, each retired replica's rows after its
        retirement NaN (:func:`springflow.dynamics.retirement.mask_retired`)."""
        from .dynamics.retirement import mask_retired
        from .lammps.outputs import read_ave_time_vector

        steps, v = read_ave_time_vector(self._checked(self["files"][key]))
        return steps * self["dt"], mask_retired(steps, v, self.get("retired_at_step"))

    def energies(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(t (T,), E_K (T, R), E_P (T, R)): per-replica kinetic and spring energy."""
        if "energies" not in self._series:
            t, v = self._vector("energies")
            self._series["energies"] = (t, v[:, :, 0], v[:, :, 1])
        return self._series["energies"]

    def virial(self) -> dict[str, np.ndarray]:
        """The virial observables (``virial.txt``, written with the energies): ``t`` (T,),
        ``W`` (T, R) the bond virial trace sum_b l_b dU_b/dl_b (k0 l0^2), ``rv`` (T, R)
        sum m r.v, ``com`` and ``vcm`` (T, R, 3)."""
        if "virial" not in self._series:
            t, v = self._vector("virial")
            self._series["virial"] = {"t": t, "W": v[:, :, 0], "rv": v[:, :, 1],
                                      "com": v[:, :, 2:5], "vcm": v[:, :, 5:8]}
        return self._series["virial"]

    def kinetic(self, replica: int = 0) -> tuple[np.ndarray, np.ndarray]:
        """(t, E_K(t)) of one replica."""
        t, ek, _ = self.energies()
        return t, ek[:, replica]

    def rg(self) -> tuple[np.ndarray, np.ndarray]:
        """(t (T,), R_g (T, R)) per replica, l0 (NaN after a replica's retirement)."""
        if "rg" not in self._series:
            t, v = self._vector("rg")
            self._series["rg"] = (t, v[:, :, 0])
        return self._series["rg"]

    def rg2_over_R2(self) -> tuple[np.ndarray, np.ndarray]:
        """(t, R_g^2/R^2) per replica, R the R_g of the undisturbed network."""
        t, rg = self.rg()
        return t, (rg / self["R"]) ** 2

    def speed_histograms(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(t (F,), counts (F, B + 1), edges (B + 1,), <v^2> (F,)) of the in-LAMMPS speed
        histograms (``speeds`` observable), the start (t = 0, counted by the NVE job from
        the velocities it wrote) first; the last column counts speeds above the range."""
        if "speeds" not in self._series:
            a = np.loadtxt(self._checked(self["files"]["speeds"]), ndmin=2)
            first = self["speeds_initial"]
            counts = np.vstack([first["counts"], a[:, 2:]])
            n = counts.sum(axis=1)
            v2 = np.concatenate([[first["sum_v2"]], a[:, 1]]) / n
            t = np.concatenate([[0.0], a[:, 0] * self["dt"]])
            edges = np.arange(counts.shape[1]) * self["speed_width"]
            self._series["speeds"] = (t, counts, edges, v2)
        return self._series["speeds"]

    def universe(self, kind: str, positions_only: bool = False):
        """MDAnalysis Universe of the run's ``velocities`` or ``frames`` dump;
        ``positions_only``: its topology the dump's own (no bonds or masses), for
        analyses of positions alone (:func:`springflow.trajectory.open_universe`)."""
        key = (kind, positions_only)
        if key not in self._universes:
            from .trajectory import open_universe

            # checked against the NVE job's checksums (written once LAMMPS had finished):
            # complete, so open_universe need not parse the last frame to prove it
            self._universes[key] = open_universe(
                self._checked(self["data"]), self._checked(self["files"][kind]), self["dt"],
                verified=self.path is not None, shifted=True,  # analyses use distances
                positions_only=positions_only)
        return self._universes[key]

    def has(self, observable: str) -> bool:
        return (observable, False) in self._universes or observable in self._series or \
            observable in self.get("files", {})


def load(path: str | os.PathLike, config: dict | None = None):
    """One stage output: ``run.json`` -> :class:`Run`, other ``.json`` -> :class:`Record`,
    ``.npz`` -> :class:`~springflow.mesh.base.Mesh`, ``.data`` -> relaxed positions
    (:class:`~springflow.lammps.datafile.DataFile`); every one vouched for by the manifest
    of the job that wrote it, its identity checked against the path and, given, the config
    (:func:`springflow.integrity.checked`).

    Raises
    ------
    ValueError
        A file its manifest does not vouch for (:class:`springflow.io.CorruptFile`), or a
        JSON file that does not parse, naming the file.
    """
    from .integrity import checked, read_json

    p = Path(path)
    if p.suffix == ".json":
        data = read_json(p, config)
        return Run(data, p) if p.name == "run.json" else Record(data, p)
    if p.suffix == ".npz":
        from .mesh.io import load_mesh

        mesh = load_mesh(checked(p, config))
        mesh.meta["source"] = rel(p)  # which network it is (results/meshes/<net>/mesh.npz)
        return mesh
    if p.suffix == ".data":
        from .lammps.datafile import read_data

        return read_data(checked(p, config))
    raise ValueError(f"{p}: no reader for this kind of stage output")


def load_all(inputs: dict[str, list[str]], config: dict | None = None) -> dict[str, list]:
    """{group: [loaded object]} of a product's declared inputs (:func:`load`, each checked
    against its manifest and, given, the config); each file read once."""
    cache: dict[str, object] = {}
    out = {}
    for group, paths in inputs.items():
        out[group] = []
        for p in paths:
            if p not in cache:
                cache[p] = load(p, config)
            out[group].append(cache[p])
    return out


def network_of(path: str) -> str:
    """The network a per-network stage output belongs to (``results/modes/<net>/...``)."""
    return Path(path).parent.name


def provenance(runs: list[Run]) -> list[dict]:
    """The provenance rows of a product's runs."""
    return [{"run": r.path, "dt": r["dt"], "max_rel_energy_error": r["max_rel_energy_error"],
             "lammps_version": r["provenance"]["lammps_version"],
             "config_hash": r["provenance"]["config_hash"], "seeds": r["seeds"],
             # output cadences a budget dt rounded to whole steps (asked, run), if any
             **({"cadences_rounded": r["cadences_rounded"]} if r.get("cadences_rounded")
                else {})} for r in runs]


def net_spec(record: dict) -> dict:
    """The network spec of a record without its name."""
    return {k: v for k, v in record["network"].items() if k != "name"}
