"""Product ``speeds_gaussian`` (paper Appendix, Fig. 6): the speed relaxation of
:mod:`.speeds` after isotropic Gaussian-speed starts."""

from __future__ import annotations

from . import speeds

NAME = "speeds_gaussian"
CATEGORY = "Dynamics"
CAPTION = ('Relaxation of the speed distribution from isotropic Gaussian-speed starts (paper '
           'Fig. 6).')
"""Its caption in the Snakemake report (``snakemake --report``)."""
DISTURBANCE = "gaussian"
PAPER = speeds.PAPER
DEFINITION = speeds.DEFINITION


def inputs(config: dict) -> dict[str, list[str]]:
    return speeds.inputs(config, NAME)


def options(config: dict) -> dict:
    return {}


def measure(records: dict, options: dict) -> dict:
    return speeds.measure(records, options, NAME, DISTURBANCE)


plot = speeds.plot
readings = speeds.readings
REPLICA_ROWS = speeds.REPLICA_ROWS


def check(config: dict) -> None:
    speeds.check(config, NAME, DISTURBANCE)


def page(data: dict) -> list[str]:
    """Its section of the results page."""
    return speeds.page(data, NAME)
