"""The NVE run's observables, each named once: its LAMMPS include, the ``in.nve`` variable
that switches it on and the files it writes.

An observable is switched on by its variable (its cadence in steps; 0 is off) and its
``lammps_inputs/obs.<name>`` include; what it writes lands in the run's LAMMPS folder,
read back by :class:`springflow.records.Run`. The workflow declares these files as the
NVE job's outputs (:func:`springflow.pipeline.nve_files`).
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Observable:
    """One NVE observable: ``include`` (in ``lammps_inputs/``), the ``variable`` of
    ``in.nve`` holding its cadence, the ``files`` it writes and the
    :class:`springflow.records.Run` method that reads them."""

    name: str
    include: str
    variable: str
    files: tuple[str, ...]
    reader: str


OBSERVABLES: dict[str, Observable] = {o.name: o for o in (
    # with the energies, the virial observables (obs.virial: W, sum m r.v, com, vcm)
    Observable("energies", "obs.energies", "energies_every", ("energies.txt", "virial.txt"),
               "energies"),
    Observable("rg", "obs.rg", "rg_every", ("rg.txt",), "rg"),
    Observable("velocities", "obs.velocities", "vel_every", ("velocities.dump",), "universe"),
    Observable("frames", "obs.frames", "frames_every", ("frames.dump",), "universe"),
    Observable("speeds", "obs.speeds", "speeds_cadence", ("speeds.txt",), "speed_histograms"),
)}
"""Every observable a scene can ask for, by name."""

VIRIAL_READERS = {"energy_ratio": ("series_scene", "series_scenes", "window_scene")}
"""Who reads the virial observables: per product (its config section), the keys naming
the scenes whose ``virial.txt`` it reads (energy_ratio's identity, its series and window
cases); no other scene writes them (:func:`virial_scenes`). They cost 1.57 times the loop
of an energies run (benchmarks/RESULTS.md section l)."""

ALWAYS = ("ensemble.data", "nve.log")
"""What every NVE run writes: the ensemble's data file and the LAMMPS log."""


def virial_scenes(config: dict) -> set[str]:
    """The scenes whose runs write the virial observables: those a product that the config
    enables (its section set) reads them from (:data:`VIRIAL_READERS`)."""
    from ..defaults import section

    out: set[str] = set()
    for product, keys in VIRIAL_READERS.items():
        if not config.get(product):
            continue
        sec = section(product, config)
        for key in keys:
            value = sec.get(key)
            out.update([value] if isinstance(value, str) else (value or []))
    return out


def run_files(observables, virial: bool = True) -> list[str]:
    """The file names an NVE run with ``observables`` (names) writes in its LAMMPS folder
    (``virial``: with the energies, also the virial observables)."""
    names = list(ALWAYS)
    for name in observables or ():
        files = OBSERVABLES[name].files
        names += [f for f in files if virial or f != "virial.txt"]
    return names
