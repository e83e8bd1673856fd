"""What a product is, and the one runner that makes any of them.

A product is a module of :mod:`springflow.products` with

- ``NAME``, ``CATEGORY`` (its section of the Snakemake report), ``CAPTION`` (its caption
  there) and optionally ``CONFIG`` (the config section that enables it; default ``NAME``)
  or ``enabled(config)``;
- ``inputs(config) -> {group: [paths]}``: the stage outputs it reads (paths from
  :mod:`springflow.layout`);
- ``options(config) -> dict``: the plain parameters it needs (defaults filled in);
- ``measure(records, options) -> dict``: records in (:mod:`springflow.records` objects,
  grouped as in ``inputs``), numbers out, no files. Keys starting with ``_`` hold what
  only the figure needs and are not written to the JSON;
- ``plot(result) -> Figure``;
- its definitions and the paper's values as data (``PAPER``, ``DEFINITION``).
"""

from __future__ import annotations

from types import ModuleType

from .. import records as rec
from ..io import write_json


def enabled(product: ModuleType, config: dict) -> bool:
    """Whether the config asks for ``product``."""
    if hasattr(product, "enabled"):
        return bool(product.enabled(config))
    return bool(config.get(getattr(product, "CONFIG", product.NAME)))


def public(result: dict) -> dict:
    """The part of a measured result that goes to the product's JSON."""
    return {k: v for k, v in result.items() if not k.startswith("_")}


def figure(product: ModuleType, result: dict):
    """The product's figure, its panels lettered (a), (b), ... and empty panels removed."""
    from ..plotting import panel_letters

    fig = product.plot(result)
    panel_letters(fig)
    return fig


def make(product: ModuleType, inputs: dict[str, list[str]], options: dict, png: str,
         pdf: str, out_json: str, config: dict | None = None) -> dict:
    """Read the records, measure, plot, and write ``png``, ``pdf`` and ``out_json``
    (each atomically, the JSON with the provenance block of ``config``). Returns the JSON
    part of the result."""
    from ..plotting import save_figure
    from ..provenance import keep_config, lammps_versions, provenance

    records = rec.load_all(inputs)
    result = product.measure(records, options)
    save_figure(figure(product, result), png, pdf)
    data = {**public(result), "provenance": provenance(config, lammps_versions(records))}
    if config is not None:
        keep_config(config)
    write_json(out_json, data)
    return data
