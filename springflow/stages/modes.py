"""The modes stage: the normal modes of a relaxed network."""

from __future__ import annotations

from ..analysis.mode_summary import RADIAL_OVERLAP_MAX_V
from ..io import write_json
from .files import load_built, read_relaxed

__all__ = ["RADIAL_OVERLAP_MAX_V", "modes_files"]


def modes_files(job) -> dict:
    """Normal modes of a relaxed network (:func:`springflow.analysis.mode_summary.
    modes_summary`): soft-mode counts, lowest and largest frequency."""
    from ..analysis.mode_summary import modes_summary

    modes = job.params["modes"]
    mesh = load_built(job.input["mesh"], job.input["topology"], job.config)
    x = read_relaxed(job.input["data"], job.input["relax"], job.config)[0].positions
    rec = modes_summary(x, mesh.bonds, modes["soft_thresholds"], modes["quartic_below"])
    write_json(job.output["json"], rec)
    return rec
