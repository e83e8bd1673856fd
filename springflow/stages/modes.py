"""The modes stage: the normal modes of a relaxed network."""

from __future__ import annotations

from ..analysis.mode_summary import RADIAL_OVERLAP_MAX_V
from ..defaults import DEFAULTS
from ..integrity import write_manifest
from ..io import write_json
from .files import load_built, read_relaxed

__all__ = ["RADIAL_OVERLAP_MAX_V", "modes_files"]


def modes_files(npz: str, topology_json: str, data: str, relax_json: str, out_json: str,
                thresholds: list[float],
                quartic_below: float = DEFAULTS["modes"]["quartic_below"],
                identity: dict | None = None) -> dict:
    """Normal modes of a relaxed network (:func:`springflow.analysis.mode_summary.
    modes_summary`): soft-mode counts, lowest and largest frequency."""
    from ..analysis.mode_summary import modes_summary

    mesh = load_built(npz, topology_json)
    x = read_relaxed(data, relax_json)[0].positions
    rec = modes_summary(x, mesh.bonds, thresholds, quartic_below)
    write_json(out_json, rec)
    write_manifest(out_json, [], identity)
    return rec
